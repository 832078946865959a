// CommonOptions (core/options.h): the defaults every tool starts from, and
// the field each common option fills (add_common_options, cli.h).
#include "texkit/cli/cli.h"
#include "texkit/core/options.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

using namespace texkit;

namespace {

// Parses args (after the tool's name) into a fresh CommonOptions.
CommonOptions parsed(std::vector<std::string> args) {
    CommonOptions o;
    CLI::App app{"toy", "toy"};
    add_common_options(app, o);
    args.insert(args.begin(), "toy");
    std::vector<const char*> argv;
    for (const std::string& a : args)
        argv.push_back(a.c_str());
    app.parse(int(argv.size()), argv.data());
    return o;
}

// SLURM_CPUS_PER_TASK unset for one test, and put back after it.
class WithoutSlurm {
public:
    WithoutSlurm() {
        if (const char* v = std::getenv("SLURM_CPUS_PER_TASK"))
            saved_ = v, had_ = true;
        ::unsetenv("SLURM_CPUS_PER_TASK");
    }
    ~WithoutSlurm() {
        if (had_)
            ::setenv("SLURM_CPUS_PER_TASK", saved_.c_str(), 1);
        else
            ::unsetenv("SLURM_CPUS_PER_TASK");
    }

private:
    std::string saved_;
    bool had_ = false;
};

}  // namespace

// The defaults: every core, warnings on, no notes, no forced progress, no
// -u, the default config, no depfile, no --format, a real run; Limits'
// defaults (limits.h).
TEST(CommonOptions, DefaultsAreARunOnEveryCore) {
    const CommonOptions o;
    EXPECT_EQ(o.threads, 0);
    EXPECT_FALSE(o.quiet);
    EXPECT_FALSE(o.verbose);
    EXPECT_FALSE(o.progress);
    EXPECT_FALSE(o.update);
    EXPECT_EQ(o.colorconfig, "");
    EXPECT_EQ(o.depfile, "");
    EXPECT_EQ(o.format, "");
    EXPECT_FALSE(o.check_args);
    EXPECT_EQ(o.limits.max_side, 65536);
    EXPECT_EQ(o.limits.max_bytes, int64_t(16) << 30);
    EXPECT_EQ(o.limits.max_channels, 1024);
}

// No option given: the parse leaves the defaults as they were.
TEST(CommonOptions, NoOptionsKeepTheDefaults) {
    WithoutSlurm clean;
    const CommonOptions o = parsed({});
    const CommonOptions d;
    EXPECT_EQ(o.threads, d.threads);
    EXPECT_EQ(o.quiet, d.quiet);
    EXPECT_EQ(o.verbose, d.verbose);
    EXPECT_EQ(o.update, d.update);
    EXPECT_EQ(o.limits.max_side, d.limits.max_side);
    EXPECT_EQ(o.limits.max_bytes, d.limits.max_bytes);
}

// Each option fills its own field, and only that one.
TEST(CommonOptions, EachOptionFillsItsField) {
    WithoutSlurm clean;
    const std::string config = std::string(TEXKIT_SOURCE_DIR) + "/CMakeLists.txt";  // (an existing file)
    const CommonOptions o = parsed({"--threads", "3", "-q", "-v", "--progress", "-u", "--colorconfig", config,
                                    "--depfile", "out.d", "--format", "exr", "--check-args", "--max-side", "100",
                                    "--max-gib", "0.5", "--limit", "channels=5", "--limit", "json-depth=7"});
    EXPECT_EQ(o.threads, 3);
    EXPECT_TRUE(o.quiet);
    EXPECT_TRUE(o.verbose);
    EXPECT_TRUE(o.progress);
    EXPECT_TRUE(o.update);
    EXPECT_EQ(o.colorconfig, config);
    EXPECT_EQ(o.depfile, "out.d");
    EXPECT_EQ(o.format, "exr");
    EXPECT_TRUE(o.check_args);
    EXPECT_EQ(o.limits.max_side, 100);
    EXPECT_EQ(o.limits.max_bytes, int64_t(1) << 29);  // half a GiB
    EXPECT_EQ(o.limits.max_channels, 5);
    EXPECT_EQ(o.limits.max_json_depth, 7);
    EXPECT_EQ(o.limits.max_face_vertices, Limits{}.max_face_vertices);  // untouched

    const CommonOptions q = parsed({"-q"});
    EXPECT_TRUE(q.quiet);
    EXPECT_FALSE(q.verbose);
    EXPECT_FALSE(q.progress);
}

// Under Slurm the default thread count is the job's CPU share; --threads
// still wins.
TEST(CommonOptions, SlurmsCpuShareIsTheDefaultThreads) {
    WithoutSlurm clean;
    ::setenv("SLURM_CPUS_PER_TASK", "6", 1);
    EXPECT_EQ(parsed({}).threads, 6);
    EXPECT_EQ(parsed({"--threads", "2"}).threads, 2);
}
