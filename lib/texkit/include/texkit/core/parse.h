// Numbers and vectors from an option's text.
#pragma once

#include <Imath/ImathVec.h>

#include <string>

namespace texkit {

// "X,Y,Z" -> a vector of finite numbers. Throws UsageError(option, ...)
// saying that text is not what expected says (e.g. "X,Y,Z").
Imath::V3d parse_vec3(const std::string& text, const std::string& option, const std::string& expected);

}  // namespace texkit
