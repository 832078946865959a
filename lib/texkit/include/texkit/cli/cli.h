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

#include "texkit/core/options.h"  // CommonOptions, which add_common_options fills
#include "texkit/core/parse.h"    // parse_vec3, for the tools' vectors
#include "texkit/sys/log.h"
#include "texkit/core/suggest.h"  // did_you_mean()

#include <CLI/CLI.hpp>
#include <Imath/ImathVec.h>

#include <functional>
#include <string>
#include <vector>

namespace texkit {



// colour: offer --colorconfig (tools that only read data do not).
void add_common_options(CLI::App& app, CommonOptions& opts, bool colour = true);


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

// The options several tools declare alike, declared once: -d,--datatype (the
// words of datatype_words(), with the tool's own help), and --wrap, --swrap
// and --twrap (wrap_mode(words), each with its help, in group). The option
// is returned for its group.
CLI::Option* add_datatype_option(CLI::App& app, std::string& datatype, const std::string& help);
struct WrapHelp {
    std::string both, s, t;
};
void add_wrap_options(CLI::App& app, std::string& both, std::string& s, std::string& t,
                      const std::vector<std::string>& words, const WrapHelp& help,
                      const std::string& group);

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
