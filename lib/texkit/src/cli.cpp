#include "texkit/cli.h"

#include "texkit/pipes.h"

#include "texkit/atomic.h"
#include "texkit/color.h"
#include "texkit/error.h"
#include "texkit/files.h"
#include "texkit/parallel.h"
#include "texkit/progress.h"
#include "texkit/version.h"
#include "texkit/codecs.h"
#include "texkit/oiioplugin.h"

#include "texkit/spec.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <new>
#include <sstream>
#include <system_error>

namespace texkit {

Imath::V3d parse_vec3(const std::string& text, const std::string& option, const std::string& expected) {
    double v[3];
    char c1 = 0, c2 = 0, extra = 0;
    std::istringstream in(text);
    in >> v[0] >> c1 >> v[1] >> c2 >> v[2];
    if (!in || c1 != ',' || c2 != ',' || (in >> extra) || !std::isfinite(v[0]) ||
        !std::isfinite(v[1]) || !std::isfinite(v[2]))
        throw UsageError(option, "'" + text + "' is not " + expected);
    return {v[0], v[1], v[2]};
}

namespace {

std::string join(const std::vector<std::string>& words, const std::string& sep = ", ") {
    std::string s;
    for (const auto& w : words)
        s += (s.empty() ? "" : sep) + w;
    return s;
}

}  // namespace

// --- Validators ------------------------------------------------------------------

const std::vector<std::string>& datatype_words() {
    static const std::vector<std::string> words = {"uint8", "uint16", "half", "float"};
    return words;
}

CLI::Validator one_of(std::vector<std::string> words, char stop) {
    const std::string desc = "{" + join(words, ",") + "}";
    return CLI::Validator(
        [words = std::move(words), stop](std::string& value) -> std::string {
            const std::string key = stop ? value.substr(0, value.find(stop)) : value;
            if (std::find(words.begin(), words.end(), key) != words.end())
                return "";
            return "'" + key + "' is not one of " + join(words) + did_you_mean(key, words);
        },
        desc, "words");
}

CLI::Validator wrap_mode(std::vector<std::string> words) {
    CLI::Validator check = one_of(words);
    return CLI::Validator(
        [check, words](std::string& value) -> std::string {
            const size_t comma = value.find(',');
            if (comma == std::string::npos)
                return check(value);
            const std::string s = value.substr(0, comma), t = value.substr(comma + 1);
            const bool known = std::count(words.begin(), words.end(), s) &&
                               std::count(words.begin(), words.end(), t);
            return "'" + value + "' is two modes; give one for both axes, or one for each with " +
                   (known ? "--swrap " + s + " --twrap " + t : std::string("--swrap and --twrap"));
        },
        "{" + join(words, ",") + "}", "words");
}

namespace {

// The text as a whole number or a finite number, or an error message.
std::string parse_number(const std::string& text, bool whole, double& out) {
    const char* s = text.c_str();
    char* end = nullptr;
    errno = 0;
    if (whole) {
        const long long v = std::strtoll(s, &end, 10);
        out = double(v);
    } else {
        out = std::strtod(s, &end);
    }
    const bool ok = !text.empty() && end && *end == '\0' && errno == 0 && std::isfinite(out) &&
                    !std::isspace(static_cast<unsigned char>(text[0]));
    if (ok)
        return "";
    return "'" + text + "' is not " + (whole ? "a whole number" : "a number");
}

std::string number_text(double v) {
    if (v == std::floor(v) && std::fabs(v) < 1e15)
        return std::to_string((long long)v);
    std::ostringstream s;
    s << v;
    return s.str();
}

CLI::Validator range_check(double lo, double hi, bool whole) {
    const std::string type = whole ? "INT" : "FLOAT";
    return CLI::Validator(
        [lo, hi, whole](std::string& value) -> std::string {
            double v = 0;
            std::string err = parse_number(value, whole, v);
            if (err.empty() && (v < lo || v > hi))
                err = "must be between " + number_text(lo) + " and " + number_text(hi) + ", not " + value;
            return err;
        },
        type + " in [" + number_text(lo) + " - " + number_text(hi) + "]", "range");
}

}  // namespace

CLI::Validator whole_number(long long lo, long long hi) { return range_check(double(lo), double(hi), true); }

CLI::Validator number(double lo, double hi) { return range_check(lo, hi, false); }

CLI::Validator existing_file() {
    return CLI::Validator(
        [](std::string& path) -> std::string {
            if (!file_exists(path))
                return "'" + path + "' does not exist";
            const std::string problem = input_file_problem(path);
            return problem.empty() ? problem : "'" + path + "' " + problem;
        },
        "FILE", "file");
}

CLI::Validator colour_space() {
    return CLI::Validator([](std::string&) { return std::string(); }, "", "colorspace");
}

namespace {

bool has_validator(CLI::Option* opt, const std::string& name) {
    try {
        return opt->get_validator(name) != nullptr;
    } catch (const CLI::OptionNotFound&) {
        return false;
    }
}

}  // namespace

// The words of one_of(), kept in its description "{a,b,c}".
std::vector<std::string> option_words(CLI::Option* opt) {
    if (!has_validator(opt, "words"))
        return {};
    const std::string desc = opt->get_validator("words")->get_description();
    std::vector<std::string> words;
    std::string w;
    for (char c : desc.substr(1, desc.size() >= 2 ? desc.size() - 2 : 0) + ",") {
        if (c != ',')
            w += c;
        else if (!w.empty())
            words.push_back(w), w.clear();
    }
    return words;
}

bool takes_colour_space(CLI::Option* opt) { return has_validator(opt, "colorspace"); }

// --- The options every tool shares -------------------------------------------------

void add_common_options(CLI::App& app, CommonOptions& o, bool colour) {
    app.add_option("--threads", o.threads,
                   "Worker threads; 0 uses every core. The output is the same bytes whatever N is. "
                   "Under Slurm (srun -c N) the default is the job's CPU share")
        ->check(whole_number(0, 1024))
        ->default_val(0)
        ->envname("SLURM_CPUS_PER_TASK")
        ->group("Common");
    app.add_flag("-q,--quiet", o.quiet, "Print no warnings and no progress")->group("Common");
    app.add_flag("-v,--verbose", o.verbose, "Explain what is done, and log each stage with its time")
        ->group("Common");
    app.add_flag("--progress", o.progress,
                 "Show progress even when stderr is not a terminal (and with -q)")
        ->group("Common");
    app.add_flag("-u,--update", o.update,
                 "Skip the work when the output was made from the same pixels, options "
                 "and version (content, not file times)")
        ->group("Common");
    if (colour)
        app.add_option("--colorconfig", o.colorconfig,
                       "OpenColorIO config file (default: $OCIO, else texkit's built-in config)")
            ->check(existing_file())
            ->group("Common");
    app.add_option("--depfile", o.depfile,
                   "Also write a Make dependency file listing what the run read")
        ->check([](const std::string& s) { return s.empty() ? std::string("must name a file") : std::string(); })
        ->group("Common");
    app.add_option("--format", o.format,
                   "Format of -o - (standard output): png, tif, tiff, exr or tx (default: the "
                   "input's, when the tool writes it)")
        ->check(one_of(stream_format_words()))
        ->group("Common");
    app.add_option("--max-side", o.limits.max_side,
                   "Refuse inputs wider or taller than this many pixels")
        ->check(whole_number(1, (int64_t(1) << 31) - 1))
        ->default_val(o.limits.max_side)
        ->group("Common");
    app.add_option_function<double>(
           "--max-gib",
           [&o](double gib) { o.limits.max_bytes = int64_t(gib * double(int64_t(1) << 30)); },
           "Refuse inputs whose float pixels need more than this many GiB")
        ->default_str("16")
        ->check(number(0.0001, 1.0e6))
        ->group("Common");
    app.add_option_function<std::vector<std::string>>(
           "--limit",
           [&o](const std::vector<std::string>& v) {
               for (const std::string& kv : v)
                   parse_limit(kv, o.limits);
           },
           std::string("Raise (or lower) another limit on what inputs may hold, KEY=N: ") + limit_keys())
        ->type_name("KEY=N")
        ->check(CLI::Validator(
            [](std::string& kv) {
                Limits scratch;
                return parse_limit(kv, scratch);
            },
            "KEY=N", "limit"))
        ->group("Common");
    app.add_flag("--check-args", o.check_args,
                 "Check the options and their values (not the inputs) and exit: 0 when the run "
                 "would start, else 2 with the error; nothing is read or written")
        ->group("Common");
    app.add_option("--completion", "Print the bash completion script of the tool (bash) and exit")
        ->type_name("SHELL")
        ->check(one_of({"bash"}))
        ->group("Common");
}

void Log::warn(const std::string& msg) const {
    if (!quiet_)
        write_stderr_line(tool_ + ": warning: " + msg);
}

void Log::info(const std::string& msg) const {
    if (verbose_)
        write_stderr_line(tool_ + ": " + msg);
}

// --- Usage errors in the house style -------------------------------------------------

namespace {

using Args = std::vector<std::string>;

std::vector<std::string> long_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* opt : app.get_options())
        for (const auto& l : opt->get_lnames())
            names.push_back("--" + l);
    return names;
}

bool is_flag(const CLI::Option* opt) { return opt->get_items_expected_max() == 0; }

bool is_long_name(const CLI::App& app, const std::string& name) {
    const auto names = long_names(app);
    return std::find(names.begin(), names.end(), "--" + name) != names.end();
}

std::string unknown_option(const CLI::App& app, const std::string& name) {
    const std::string hint = did_you_mean(name, long_names(app), "");
    return name + ": unknown option" + (hint.empty() ? " (see '" + app.get_name() + " --help')" : hint);
}

// The message for the first argument that looks like an option and is not
// one of app's, or "". Follows CLI11's reading: "--name[=value]"; "-abc" as
// flags -a -b then -c, whose value may follow in the same word; "-1" and
// "-.5" are values. A long name after one dash ("-wrap") is taken for a typo.
std::string first_unknown_option(const CLI::App& app, const Args& args) {
    for (const std::string& a : args) {
        if (a == "--")
            break;
        if (a.size() < 2 || a[0] != '-')
            continue;
        if (a[1] == '-') {
            const std::string name = a.substr(0, a.find('='));
            if (!app.get_option_no_throw(name))
                return unknown_option(app, name);
            continue;
        }
        if (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.')
            continue;
        if (a.size() > 2 && is_long_name(app, a.substr(1)))
            return a + ": unknown option (did you mean -" + a + "?)";
        for (size_t k = 1; k < a.size(); ++k) {
            const CLI::Option* opt = app.get_option_no_throw(std::string("-") + a[k]);
            if (!opt)
                return unknown_option(app, k == 1 ? a : std::string("-") + a[k]);
            if (!is_flag(opt))
                break;  // the rest of the word is its value
        }
    }
    return "";
}

// The option that a CLI11 message is about: the first word of it that names
// one of app's options (CLI11 names it by get_name(): --long, -s or INPUT).
CLI::Option* option_named_in(CLI::App& app, const std::string& message) {
    std::string word;
    for (size_t i = 0; i <= message.size(); ++i) {
        const char c = i < message.size() ? message[i] : ' ';
        if (std::isspace(static_cast<unsigned char>(c)) || c == ':' || c == '=' || c == ',') {
            if (!word.empty())
                if (CLI::Option* opt = app.get_option_no_throw(word))
                    return opt;
            word.clear();
        } else {
            word += c;
        }
    }
    return nullptr;
}

std::string base_type(const CLI::Option* opt) {
    const std::string t = opt->get_type_name();
    return t.substr(0, t.find(':'));
}

// What one value of opt is: "a whole number", "one of a, b, c", "a value".
std::string value_kind(CLI::Option* opt) {
    const std::string t = base_type(opt);
    if (t == "INT" || t == "UINT")
        return "a whole number";
    if (t == "FLOAT")
        return "a number";
    const auto words = option_words(opt);
    if (!words.empty())
        return "one of " + join(words);
    return "a value";
}

// "--size: '512x512' is not a whole number (give one, e.g. --size 512)".
std::string conversion_message(CLI::Option* opt) {
    const std::string name = opt->get_name();
    if (is_flag(opt))
        return name + ": is a switch and takes no value";
    const std::string kind = value_kind(opt);
    const bool whole = kind == "a whole number";
    for (const std::string& r : opt->results()) {
        double v;
        if (kind != "a number" && !whole)
            break;
        if (parse_number(r, whole, v).empty())
            continue;
        std::string msg = name + ": '" + r + "' is not " + kind;
        const size_t x = r.find_first_of("xX,");
        if (x != std::string::npos && x > 0 && parse_number(r.substr(0, x), whole, v).empty())
            msg += " (it takes one, e.g. " + name + " " + r.substr(0, x) + ")";
        return msg;
    }
    return name + ": a value of the wrong kind; it takes " + kind;
}

// How many values follow the last occurrence of opt in args.
size_t values_given(const CLI::Option* opt, const Args& args) {
    size_t given = 0;
    bool after = false;
    for (const std::string& a : args) {
        if (a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1])) && a[1] != '.') {
            after = opt->check_name(a.substr(0, a.find('=')));
            if (after)
                given = a.find('=') != std::string::npos ? 1 : 0;
        } else if (after) {
            ++given;
        }
    }
    return given;
}

// "--tile: needs 2 whole numbers, got 1"; "--output: needs a value".
std::string count_message(CLI::Option* opt, const Args& args) {
    const std::string name = opt->get_name();
    const int want = opt->get_items_expected_min();
    const std::string kind = value_kind(opt);
    if (want <= 1)
        return name + ": needs " + kind;
    const size_t got = std::min<size_t>(values_given(opt, args), size_t(want) - 1);
    std::string what = kind == "a whole number" ? "whole numbers" : kind == "a number" ? "numbers" : "values";
    return name + ": needs " + std::to_string(want) + " " + what + ", got " + std::to_string(got);
}

std::string positional_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* opt : app.get_options())
        if (opt->get_positional())
            names.push_back(opt->get_name(true));
    return names.empty() ? "no arguments but options" : "one " + join(names, " and one ");
}

// An argument that nothing takes: a second input, or a word after an option
// that takes one value ("--wrap periodic clamp").
std::string extra_message(CLI::App& app, const std::string& tool, const Args& args) {
    const Args extras = app.remaining();
    if (extras.empty())
        return "";
    const std::string& extra = extras.front();
    const auto at = std::find(args.begin(), args.end(), extra);
    if (at != args.end() && at - args.begin() >= 2) {
        const CLI::Option* opt = app.get_option_no_throw(*(at - 2));
        if (opt && !is_flag(opt) && !opt->get_positional() && opt->get_items_expected_max() == 1)
            return extra + ": unexpected argument after '" + *(at - 2) + " " + *(at - 1) + "' (" +
                   opt->get_name() + " takes one value)";
    }
    return extra + ": unexpected argument (" + tool + " takes " + positional_names(app) + ")";
}

}  // namespace

namespace {

// The one line (without "TOOL: error: ") for a CLI11 parse error.
std::string usage_message(CLI::App& app, const std::string& tool, const CLI::ParseError& e,
                          const Args& args) {
    const std::string unknown = first_unknown_option(app, args);
    if (!unknown.empty())
        return unknown;
    const std::string what = e.what();
    CLI::Option* opt = option_named_in(app, what);
    if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
        const std::string msg = extra_message(app, tool, args);
        if (!msg.empty())
            return msg;
    } else if (dynamic_cast<const CLI::ValidationError*>(&e)) {
        return what;  // our validators: "--option: what is wrong"
    } else if (opt && dynamic_cast<const CLI::ConversionError*>(&e)) {
        return conversion_message(opt);
    } else if (opt && dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
        return count_message(opt, args);
    } else if (opt && dynamic_cast<const CLI::RequiredError*>(&e)) {
        return opt->get_name() + ": missing (see '" + tool + " --help')";
    }
    return what + " (see '" + tool + " --help')";
}

}  // namespace

// --- Colour spaces, checked against the config once the options are parsed --------

namespace {

std::string option_value(CLI::App& app, const std::string& name) {
    const CLI::Option* opt = app.get_option_no_throw(name);
    return opt && !opt->results().empty() ? opt->results().back() : std::string();
}

void check_colour_spaces(CLI::App& app) {
    std::vector<CLI::Option*> named;
    for (CLI::Option* opt : app.get_options())
        if (opt->count() > 0 && has_validator(opt, "colorspace"))
            named.push_back(opt);
    if (named.empty())
        return;
    const ColorConfig config(option_value(app, "--colorconfig"));
    for (CLI::Option* opt : named)
        for (const std::string& name : opt->results())
            if (config.resolve(name).empty())
                throw UsageError(opt->get_name(),
                                 "'" + name + "' is not a colour space of the OCIO config (" +
                                     config.source() + "), which has " + join(config.names(false)) +
                                     did_you_mean(name, config.names(true)));
}

// --completion: the script (bash), or the colour spaces of the config named
// after it (for the script's --colorspace).
int print_completion(CLI::App& app, const std::string& tool, const Args& args) {
    auto at = std::find_if(args.begin(), args.end(), [](const std::string& a) {
        return a == "--completion" || a.rfind("--completion=", 0) == 0;
    });
    std::string mode;
    if (at->size() > 13)
        mode = at->substr(13);
    else if (++at != args.end())
        mode = *at;
    if (mode == "colorspaces") {
        const std::string path = at != args.end() && at + 1 != args.end() ? *(at + 1) : "";
        try {
            for (const std::string& n : ColorConfig(path).names(false))
                std::cout << n << "\n";
        } catch (const Error&) {
            return 1;
        }
        return 0;
    }
    if (mode != "bash") {
        write_stderr_line(tool + ": error: --completion: " +
                          (mode.empty() ? std::string("needs one of bash")
                                        : "'" + mode + "' is not one of bash" + did_you_mean(mode, {"bash"})));
        return 2;
    }
    std::cout << bash_completion(app, tool);
    return 0;
}

bool asks_for_completion(const Args& args) {
    for (const std::string& a : args) {
        if (a == "--")
            return false;
        if (a == "--completion" || a.rfind("--completion=", 0) == 0)
            return true;
    }
    return false;
}

// --version -v: the version, then what reads and writes files: texkit's
// own codecs and whether OpenImageIO's plugin is there (loading it).
bool asks_for_verbose_version(const Args& args) {
    bool version = false, verbose = false;
    for (const std::string& a : args) {
        if (a == "--")
            break;
        version = version || a == "--version";
        verbose = verbose || a == "-v" || a == "--verbose";
    }
    return version && verbose;
}

int print_verbose_version(const std::string& name) {
    std::cout << name << " (texkit) " << kVersion << "\n"
              << "codecs: " << native_codecs() << "\n";
    if (const OiioPlugin* p = oiio_plugin())
        std::cout << "plugin: " << oiio_plugin_path() << " (OpenImageIO " << p->version()
                  << "): every other format\n";
    else
        std::cout << "plugin: missing (" << oiio_plugin_error()
                  << "): only the formats above can be read and written\n";
    return 0;
}

}  // namespace


int run_tool(const std::string& name, CLI::App& app, int argc, char** argv,
             const std::function<void()>& body) {
    return run_tool(name, app, argc, argv, nullptr, body);
}

int run_tool(const std::string& name, CLI::App& app, int argc, char** argv,
             const std::function<void()>& check, const std::function<void()>& body) {
    stderr_is_terminal();  // settled before any codec is kept quiet (progress.h)
    app.set_version_flag("--version", std::string(name) + " (texkit) " + kVersion);
    if (argc <= 1) {
        std::cerr << app.help();
        return 2;
    }
    const Args args(argv + 1, argv + argc);
    if (asks_for_completion(args))
        return print_completion(app, name, args);
    if (asks_for_verbose_version(args))
        return print_verbose_version(name);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return 0;
    } catch (const CLI::CallForAllHelp&) {
        std::cout << app.help("", CLI::AppFormatMode::All);
        return 0;
    } catch (const CLI::CallForVersion& e) {
        std::cout << e.what() << "\n";
        return 0;
    } catch (const CLI::ParseError& e) {
        write_stderr_line(name + ": error: " + usage_message(app, name, e, args));
        return 2;
    }
    install_signal_cleanup();
    try {
        check_colour_spaces(app);
        const CLI::Option* checking = app.get_option_no_throw("--check-args");
        if (checking && checking->count() > 0) {
            if (check)
                check();
            return 0;
        }
        // -v: the thread count of the run (--threads, else SLURM_CPUS_PER_TASK, else every core).
        const CLI::Option* threads = app.get_option_no_throw("--threads");
        const CLI::Option* verbose = app.get_option_no_throw("--verbose");
        if (threads && verbose && verbose->count() > 0) {
            const int n = resolve_threads(threads->as<int>());
            write_stderr_line(name + ": using " + std::to_string(n) + (n == 1 ? " thread" : " threads"));
        }
        body();
        return 0;
    } catch (const UsageError& e) {
        write_stderr_line(name + ": error: " + e.message());
        return 2;
    } catch (const Error& e) {
        const std::string why = write_failure_note();
        write_stderr_line(name + ": error: " + e.message() + (why.empty() ? "" : " (" + why + ")"));
        return 1;
    } catch (const std::bad_alloc&) {
        write_stderr_line(name + ": error: out of memory (ask for a smaller output, or check the "
                                 "input's size)");
        return 1;
    } catch (const std::system_error& e) {  // a thread that cannot start: memory, or ulimit -u
        const bool resources = e.code() == std::errc::resource_unavailable_try_again;
        write_stderr_line(name + ": error: " +
                          (resources ? std::string("out of memory or threads (cannot start a thread: ") +
                                           e.what() + ")"
                                     : std::string(e.what())));
        return 1;
    } catch (const std::exception& e) {
        write_stderr_line(name + ": error: " + e.what());
        return 1;
    }
}

}  // namespace texkit
