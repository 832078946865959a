// What the fuzz targets share: a scratch folder of their own for the files
// texkit's readers want by path, and the rule every target checks.
//
// The rule: on any bytes, texkit either succeeds or throws texkit::Error (the
// tools' one-line error naming the file). Anything else -- a crash, a
// sanitizer report, another exception, a hang -- is a finding: the target
// lets it escape, and libFuzzer (or the replay driver) reports it.
#pragma once

#include "texkit/core/error.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace texkit_fuzz {

// A folder in $TMPDIR (else /tmp) made for this process, removed with what
// it holds when the process exits normally.
const std::string& scratch_dir();

// Writes size bytes to scratch_dir()/name and returns the path.
std::string write_scratch(const std::string& name, const uint8_t* data, size_t size);
std::string write_scratch(const std::string& name, const std::string& text);

// Runs f; texkit::Error (a clean refusal) is swallowed, anything else
// escapes. Returns whether f succeeded.
template <class F>
bool refused_cleanly_or_ran(F&& f) {
    try {
        f();
        return true;
    } catch (const texkit::Error&) {
        return false;
    }
}

// A finding that is not a crash (different bytes at two thread counts, an
// asset texkit cannot read back): a message on stderr, then abort().
[[noreturn]] void finding(const std::string& what);

}  // namespace texkit_fuzz
