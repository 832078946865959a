// What every texkit tool shares on its command line, and its one error
// boundary. A tool's main() builds a CLI::App, adds its own options plus
// add_common_options(), and hands a body to run_tool(), which
//   - prints usage and exits 2 when there are no arguments,
//   - exits 0 after --help or --version,
//   - prints a bash completion script for --completion bash (and exits 0),
//   - exits 2 on a bad option or value (UsageError, CLI11 errors),
//   - exits 1 on a runtime Error,
//   - with --check-args, parses and checks the options (the tool's check(),
//     which reads no input and writes nothing) and exits 0 or 2 there,
// each error as one line on stderr: "TOOL: error: FILE: what went wrong",
// and for a usage error "TOOL: error: --option: what is wrong", with the
// nearest option or word suggested ("did you mean --wrap?").
//
// Options are declared with the validators below rather than CLI11's own
// (IsMember, Range, ExistingFile): their messages are in the house style, and
// the words they accept are what --completion offers.
#pragma once

#include "texkit/imageio.h"
#include "texkit/suggest.h"  // did_you_mean()

#include <CLI/CLI.hpp>
#include <Imath/ImathVec.h>

#include <functional>
#include <string>
#include <vector>

namespace texkit {

// "X,Y,Z" -> a vector of finite numbers. Throws UsageError(option, ...)
// saying that text is not what expected says (e.g. "X,Y,Z").
Imath::V3d parse_vec3(const std::string& text, const std::string& option, const std::string& expected);

struct CommonOptions {
    int threads = 0;          // 0: all cores
    bool quiet = false;       // -q: no warnings, no progress
    bool verbose = false;     // -v: explain, and log every stage with its time
    bool progress = false;    // --progress: even when stderr is no terminal
    bool update = false;      // -u: skip when up to date
    std::string colorconfig;  // --colorconfig
    std::string depfile;      // --depfile
    std::string format;       // --format: of -o - (standard output; pipes.h)
    bool check_args = false;  // --check-args: check the options, do nothing
    Limits limits;
};

// colour: offer --colorconfig (tools that only read data do not).
void add_common_options(CLI::App& app, CommonOptions& opts, bool colour = true);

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

// --- Validators for option definitions --------------------------------------

// One of words (help shows them as TEXT:{a,b,c}); with stop, only the text
// before the first stop character is checked ("fbm:freq=8" against "fbm").
CLI::Validator one_of(std::vector<std::string> words, char stop = '\0');
// A wrap mode of words; "periodic,clamp" is pointed to --swrap/--twrap.
CLI::Validator wrap_mode(std::vector<std::string> words);
// A whole number, or any finite number, in [lo, hi].
CLI::Validator whole_number(long long lo, long long hi);
CLI::Validator number(double lo, double hi);
// A file that exists (not a folder).
CLI::Validator existing_file();
// The name of a colour space; checked against the OCIO config (--colorconfig,
// $OCIO or the built-in one) by run_tool once the options are parsed.
CLI::Validator colour_space();
// The pixel types every tool's -d takes: uint8, uint16, half, float.
const std::vector<std::string>& datatype_words();

// What --completion and the messages know of an option: the words its
// one_of() or wrap_mode() accepts (none for other options), and whether it
// names a colour space.
std::vector<std::string> option_words(CLI::Option* opt);
bool takes_colour_space(CLI::Option* opt);

// The bash completion script of a tool: its options and the words they take
// (colour spaces from `TOOL --completion colorspaces [CONFIG]`).
std::string bash_completion(CLI::App& app, const std::string& tool);

// check: what the tool checks of its options without reading an input or
// writing anything (word options parsed, names of outputs, -u with -o -...);
// with --check-args it runs instead of body (a UsageError is exit 2, and a
// pass exit 0), for texkit-batch to refuse a manifest line before any task.
// body does its own checks again: check need not run first.
int run_tool(const std::string& name, CLI::App& app, int argc, char** argv,
             const std::function<void()>& check, const std::function<void()>& body);
// A tool with nothing to check beyond its options' own validators.
int run_tool(const std::string& name, CLI::App& app, int argc, char** argv,
             const std::function<void()>& body);

}  // namespace texkit
