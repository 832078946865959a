#include "texkit/cli.h"

#include "texkit/atomic.h"
#include "texkit/error.h"
#include "texkit/version.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <new>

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

void add_common_options(CLI::App& app, CommonOptions& o, bool colour) {
    app.add_option("--threads", o.threads,
                   "Worker threads; 0 uses every core. The output is the same bytes whatever N is")
        ->check(CLI::Range(0, 1024))
        ->default_val(0)
        ->group("Common");
    app.add_flag("-q,--quiet", o.quiet, "Print no warnings")->group("Common");
    app.add_flag("-v,--verbose", o.verbose, "Explain what is done")->group("Common");
    app.add_flag("--progress", o.progress,
                 "Show progress even when stderr is not a terminal")
        ->group("Common");
    app.add_flag("-u,--update", o.update,
                 "Skip the work when the output is newer than the input and was made "
                 "from the same pixels, options and version")
        ->group("Common");
    if (colour)
        app.add_option("--colorconfig", o.colorconfig,
                       "OpenColorIO config file (default: $OCIO, else texkit's built-in config)")
            ->check(CLI::ExistingFile)
            ->group("Common");
    app.add_option("--depfile", o.depfile,
                   "Also write a Make dependency file listing what the run read")
        ->check([](const std::string& s) { return s.empty() ? std::string("must name a file") : std::string(); })
        ->group("Common");
    app.add_option("--max-side", o.limits.max_side,
                   "Refuse inputs wider or taller than this many pixels")
        ->check(CLI::Range(int64_t(1), (int64_t(1) << 31) - 1))
        ->default_val(o.limits.max_side)
        ->group("Common");
    app.add_option_function<double>(
           "--max-gib",
           [&o](double gib) { o.limits.max_bytes = int64_t(gib * double(int64_t(1) << 30)); },
           "Refuse inputs whose float pixels need more than this many GiB")
        ->default_str("16")
        ->check(CLI::Range(0.0001, 1.0e6))
        ->group("Common");
}

void Log::warn(const std::string& msg) const {
    if (!quiet_)
        std::cerr << tool_ << ": warning: " << msg << "\n";
}

void Log::info(const std::string& msg) const {
    if (verbose_)
        std::cerr << tool_ << ": " << msg << "\n";
}

int run_tool(const std::string& name, CLI::App& app, int argc, char** argv,
             const std::function<void()>& body) {
    app.set_version_flag("--version", std::string(name) + " (texkit) " + kVersion);
    if (argc <= 1) {
        std::cerr << app.help();
        return 2;
    }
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
        std::cerr << name << ": error: " << e.what() << " (see '" << name << " --help')\n";
        return 2;
    }
    install_signal_cleanup();
    try {
        body();
        return 0;
    } catch (const UsageError& e) {
        std::cerr << name << ": error: " << e.message() << "\n";
        return 2;
    } catch (const Error& e) {
        std::cerr << name << ": error: " << e.message() << "\n";
        return 1;
    } catch (const std::bad_alloc&) {
        std::cerr << name << ": error: out of memory (ask for a smaller output, or check the "
                             "input's size)\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << name << ": error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace texkit
