// "Did you mean ...?": the nearest of the words a name could have been, for
// every message about an unknown name (an option, an option's word, a scene
// key or word, a light or an object of a scene, a --procedural key).
#pragma once

#include <string>
#include <vector>

namespace texkit {

// " (did you mean 'periodic'?)" when some candidate is near word (edit
// distance, ignoring case, or a unique prefix), else "". quote goes around
// the suggestion ("" for options: "did you mean --wrap?").
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates,
                         const std::string& quote = "'");

}  // namespace texkit
