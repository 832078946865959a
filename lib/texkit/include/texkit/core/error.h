// texkit's one error model.
//
// The library reports every failure by throwing one of two types:
//   - texkit::Error      a runtime failure (bad file, bad pixels, I/O error);
//                        the tools exit 1.
//   - texkit::UsageError a bad option value or combination; the tools exit 2.
// Both carry the file (or option) they are about, so a tool prints exactly one
// line: "TOOL: error: FILE: what went wrong". Tools catch them once, in main
// (see cli.h, run_tool()).
#pragma once

#include <stdexcept>
#include <string>

namespace texkit {

class Error : public std::runtime_error {
public:
    Error(std::string subject, const std::string& what)
        : std::runtime_error(what), subject_(std::move(subject)) {}
    // The file (or other subject) that the error is about; may be empty.
    const std::string& subject() const noexcept { return subject_; }
    // "subject: what", or just "what" when there is no subject.
    std::string message() const {
        return subject_.empty() ? std::string(what()) : subject_ + ": " + what();
    }

private:
    std::string subject_;
};

class UsageError : public Error {
public:
    using Error::Error;
};

// Invariant check that prints both values when it fails (pbrt's CHECK_EQ).
#define TEXKIT_CHECK_EQ(a, b)                                                  \
    do {                                                                       \
        if (!((a) == (b)))                                                     \
            throw ::texkit::Error("", std::string("internal check failed: ") + \
                                          #a " == " #b " (" +                  \
                                          std::to_string(a) + " vs " +         \
                                          std::to_string(b) + ")");            \
    } while (0)

// Invariant check of a condition.
#define TEXKIT_CHECK(cond)                                                      \
    do {                                                                        \
        if (!(cond))                                                            \
            throw ::texkit::Error("", std::string("internal check failed: " #cond)); \
    } while (0)

}  // namespace texkit
