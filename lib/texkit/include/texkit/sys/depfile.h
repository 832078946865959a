// Make's depfiles (--depfile): the text, and its commit beside the outputs.
#pragma once

#include <string>
#include <vector>

namespace texkit {

class AtomicFile;
// Commits a written output, with its depfile (when depfile is not empty)
// written to a temporary first, so that either both appear or neither.
void commit_with_depfile(AtomicFile& output, const std::string& depfile,
                         const std::vector<std::string>& deps);
// The same for several outputs (commit_all), the depfile's targets named
// (a run's declared outputs, whatever order they were written in).
void commit_with_depfile(const std::vector<AtomicFile*>& outputs, const std::string& depfile,
                         const std::vector<std::string>& targets, const std::vector<std::string>& deps);

// Writes a depfile now, atomically (for runs that -u found up to date).
void write_depfile(const std::string& depfile, const std::vector<std::string>& targets,
                   const std::vector<std::string>& deps);

// Make syntax "target: dep1 dep2 ...", with spaces and '$' escaped.
std::string depfile_text(const std::vector<std::string>& targets,
                         const std::vector<std::string>& deps);

}  // namespace texkit
