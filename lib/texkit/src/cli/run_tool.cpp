// run_tool (cli.h): the requests answered before the options are parsed
// (--completion, --version -v), the parse, the colour spaces checked against
// the config, and the one error boundary of every tool.
#include "texkit/cli/cli.h"

#include "cli_detail.h"

#include "texkit/sys/atomic.h"
#include "texkit/sys/bigpages.h"
#include "texkit/imaging/color.h"
#include "texkit/core/error.h"
#include "texkit/core/parallel.h"
#include "texkit/sys/progress.h"
#include "texkit/version.h"
#include "texkit/io/codecs.h"
#include "texkit/io/oiioplugin.h"

#include <algorithm>
#include <iostream>
#include <new>
#include <system_error>

namespace texkit {

namespace {

using Args = std::vector<std::string>;
using cli_detail::has_validator;
using cli_detail::join;
using cli_detail::usage_message;

// --- Colour spaces, checked against the config once the options are parsed --------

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
    use_big_pages();       // before the first big buffer (bigpages.h)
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
