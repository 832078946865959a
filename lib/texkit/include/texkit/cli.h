// What every texkit tool shares on its command line, and its one error
// boundary. A tool's main() builds a CLI::App, adds its own options plus
// add_common_options(), and hands a body to run_tool(), which
//   - prints usage and exits 2 when there are no arguments,
//   - exits 0 after --help or --version,
//   - exits 2 on a bad option or value (UsageError, CLI11 errors),
//   - exits 1 on a runtime Error,
// each error as one line on stderr: "TOOL: error: FILE: what went wrong".
#pragma once

#include "texkit/imageio.h"

#include <CLI/CLI.hpp>
#include <Imath/ImathVec.h>

#include <functional>
#include <string>

namespace texkit {

// "X,Y,Z" -> a vector of finite numbers. Throws UsageError(option, ...)
// saying that text is not what expected says (e.g. "X,Y,Z").
Imath::V3d parse_vec3(const std::string& text, const std::string& option, const std::string& expected);

struct CommonOptions {
    int threads = 0;          // 0: all cores
    bool quiet = false;       // -q: no warnings
    bool verbose = false;     // -v: explain
    bool progress = false;    // --progress: even when stderr is no terminal
    bool update = false;      // -u: skip when up to date
    std::string colorconfig;  // --colorconfig
    std::string depfile;      // --depfile
    Limits limits;
};

// colour: offer --colorconfig (tools that only read data do not).
void add_common_options(CLI::App& app, CommonOptions& opts, bool colour = true);

// Messages on stderr, prefixed with the tool's name.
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

int run_tool(const std::string& name, CLI::App& app, int argc, char** argv,
             const std::function<void()>& body);

}  // namespace texkit
