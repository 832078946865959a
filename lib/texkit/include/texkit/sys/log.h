// Messages on stderr, prefixed with the tool's name (warnings unless -q, notes
// only with -v), through the one stderr that progress lines share.
#pragma once

#include <string>
#include <utility>

namespace texkit {

// Messages on stderr, prefixed with the tool's name. They clear a progress
// line drawn on the terminal first (progress.h).
class Log {
public:
    Log(std::string tool, bool quiet, bool verbose)
        : tool_(std::move(tool)), quiet_(quiet), verbose_(verbose) {}
    void warn(const std::string& msg) const;  // unless quiet
    void info(const std::string& msg) const;  // only when verbose
    const std::string& tool() const { return tool_; }

private:
    std::string tool_;
    bool quiet_, verbose_;
};

}  // namespace texkit
