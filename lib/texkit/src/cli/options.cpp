// The options every tool shares (add_common_options), and those several
// tools declare alike: -d,--datatype and the wrap options (cli.h).
#include "texkit/cli/cli.h"

#include "texkit/sys/pipes.h"

namespace texkit {

const std::vector<std::string>& datatype_words() {
    static const std::vector<std::string> words = {"uint8", "uint16", "half", "float"};
    return words;
}

CLI::Option* add_datatype_option(CLI::App& app, std::string& datatype, const std::string& help) {
    return app.add_option("-d,--datatype", datatype, help)->check(one_of(datatype_words()));
}

void add_wrap_options(CLI::App& app, std::string& both, std::string& s, std::string& t,
                      const std::vector<std::string>& words, const WrapHelp& help,
                      const std::string& group) {
    app.add_option("--wrap", both, help.both)->check(wrap_mode(words))->group(group);
    app.add_option("--swrap", s, help.s)->check(wrap_mode(words))->group(group);
    app.add_option("--twrap", t, help.t)->check(wrap_mode(words))->group(group);
}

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

}  // namespace texkit
