#include "texkit/cli/cli.h"
#include "texkit/core/error.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace texkit;

TEST(Validators, OneOfNamesTheWordsAndTheNearest) {
    CLI::Validator v = one_of({"box", "mitchell", "lanczos3"});
    std::string s = "box";
    EXPECT_EQ(v(s), "");
    s = "lanczso";
    EXPECT_EQ(v(s), "'lanczso' is not one of box, mitchell, lanczos3 (did you mean 'lanczos3'?)");
    EXPECT_EQ(v.get_description(), "{box,mitchell,lanczos3}");
}

TEST(Validators, OneOfWithAStopChecksTheKindOnly) {
    CLI::Validator v = one_of({"perlin", "fbm"}, ':');
    std::string s = "fbm:freq=8:periodic=1";
    EXPECT_EQ(v(s), "");
    s = "fbn:freq=8";
    EXPECT_EQ(v(s), "'fbn' is not one of perlin, fbm (did you mean 'fbm'?)");
}

TEST(Validators, WrapModeSendsTwoModesToSwrapAndTwrap) {
    CLI::Validator v = wrap_mode({"clamp", "periodic", "mirror"});
    std::string s = "periodic,clamp";
    EXPECT_EQ(v(s), "'periodic,clamp' is two modes; give one for both axes, or one for each with "
                    "--swrap periodic --twrap clamp");
    s = "periodic,clmap";
    EXPECT_EQ(v(s), "'periodic,clmap' is two modes; give one for both axes, or one for each with "
                    "--swrap and --twrap");
    s = "mirror";
    EXPECT_EQ(v(s), "");
    s = "mirorr";
    EXPECT_NE(v(s).find("did you mean 'mirror'?"), std::string::npos);
}

TEST(Validators, NumbersAndRanges) {
    CLI::Validator w = whole_number(16, 4096);
    std::string s = "64";
    EXPECT_EQ(w(s), "");
    for (const char* bad : {"64.5", "x", "", " 64", "64x64", "1e3"}) {
        s = bad;
        EXPECT_EQ(w(s), "'" + s + "' is not a whole number") << bad;
    }
    s = "5000";
    EXPECT_EQ(w(s), "must be between 16 and 4096, not 5000");
    EXPECT_EQ(w.get_description(), "INT in [16 - 4096]");
    CLI::Validator f = number(0.0001, 1e6);
    s = "0.5";
    EXPECT_EQ(f(s), "");
    s = "inf";
    EXPECT_EQ(f(s), "'inf' is not a number");
    s = "0";
    EXPECT_EQ(f(s), "must be between 0.0001 and 1000000, not 0");
}

TEST(Validators, ExistingFile) {
    const std::string dir = texkit_test::scratch("cli_existing_file");
    std::ofstream(dir + "/a.ocio") << "x";
    CLI::Validator v = existing_file();
    std::string s = dir + "/a.ocio";
    EXPECT_EQ(v(s), "");
    s = dir + "/none.ocio";
    EXPECT_EQ(v(s), "'" + s + "' does not exist");
    s = dir;
    EXPECT_EQ(v(s), "'" + s + "' is a folder, not a file");
}

namespace {

struct Toy {
    std::string input, output, wrap = "clamp", cs;
    int size = 8;
    bool flag = false;
    CommonOptions common;
};

void define(CLI::App& app, Toy& t) {
    app.add_option("INPUT", t.input)->required();
    app.add_option("-o,--output", t.output)->required();
    app.add_option("--wrap", t.wrap)->check(wrap_mode({"clamp", "periodic"}));
    app.add_option("--size", t.size);
    app.add_option("--colorspace", t.cs)->check(colour_space());
    app.add_flag("--flag", t.flag);
    add_common_options(app, t.common);
}

int run(std::vector<std::string> args, const std::function<void()>& body = [] {}) {
    Toy t;
    CLI::App app{"toy", "toy"};
    define(app, t);
    args.insert(args.begin(), "toy");
    std::vector<char*> argv;
    for (auto& a : args)
        argv.push_back(a.data());
    return run_tool("toy", app, int(argv.size()), argv.data(), body);
}

}  // namespace

TEST(RunTool, ExitCodes) {
    EXPECT_EQ(run({}), 2);  // no arguments: usage
    EXPECT_EQ(run({"in", "-o", "out"}), 0);
    EXPECT_EQ(run({"--help"}), 0);
    EXPECT_EQ(run({"--version"}), 0);
    EXPECT_EQ(run({"in", "-o", "out", "--wrp", "clamp"}), 2);
    EXPECT_EQ(run({"in", "-o", "out", "--wrap", "periodic,clamp"}), 2);
    EXPECT_EQ(run({"in", "-o", "out", "--size", "8x8"}), 2);
    EXPECT_EQ(run({"in", "-o"}), 2);
    EXPECT_EQ(run({"in"}), 2);
    EXPECT_EQ(run({"in", "extra", "-o", "out"}), 2);
    EXPECT_EQ(run({"in", "-o", "out", "--colorspace", "sRBG"}), 2);
    EXPECT_EQ(run({"in", "-o", "out", "--colorspace", "srgb"}), 0);  // OCIO's names ignore case
    EXPECT_EQ(run({"in", "-o", "out"}, [] { throw UsageError("--size", "too big"); }), 2);
    EXPECT_EQ(run({"in", "-o", "out"}, [] { throw Error("in", "cannot read"); }), 1);
    EXPECT_EQ(run({"in", "-o", "out"}, [] { throw std::runtime_error("boom"); }), 1);
}

// --check-args: the options parsed and check() run instead of the body.
TEST(RunTool, CheckArgsRunsTheCheckAndNotTheBody) {
    Toy t;
    CLI::App app{"toy", "toy"};
    define(app, t);
    int checked = 0, ran = 0;
    auto call = [&](std::vector<std::string> args, const std::function<void()>& check) {
        args.insert(args.begin(), "toy");
        std::vector<char*> argv;
        for (auto& a : args)
            argv.push_back(a.data());
        return run_tool("toy", app, int(argv.size()), argv.data(), check, [&] { ++ran; });
    };
    EXPECT_EQ(call({"in", "-o", "out", "--check-args"}, [&] { ++checked; }), 0);
    EXPECT_EQ(checked, 1);
    EXPECT_EQ(ran, 0);
    EXPECT_TRUE(t.common.check_args);
    EXPECT_EQ(call({"in", "-o", "out", "--check-args"}, [] { throw UsageError("--size", "too big"); }), 2);
    EXPECT_EQ(call({"in", "-o", "out", "--check-args", "--wrp", "clamp"}, [&] { ++checked; }), 2);
    EXPECT_EQ(checked, 1);  // a parse error comes first
    EXPECT_EQ(ran, 0);
}

TEST(RunTool, ColourSpacesAreCheckedInTheBodysErrorBoundary) {
    bool ran = false;
    EXPECT_EQ(run({"in", "-o", "out", "--colorspace", "nope"}, [&] { ran = true; }), 2);
    EXPECT_FALSE(ran);
}

TEST(Completion, EveryOptionAndItsWords) {
    Toy t;
    CLI::App app{"toy", "toy"};
    define(app, t);
    EXPECT_EQ(option_words(app.get_option("--wrap")), (std::vector<std::string>{"clamp", "periodic"}));
    EXPECT_TRUE(option_words(app.get_option("--size")).empty());
    EXPECT_TRUE(takes_colour_space(app.get_option("--colorspace")));
    EXPECT_FALSE(takes_colour_space(app.get_option("--wrap")));
    const std::string s = bash_completion(app, "toy");
    EXPECT_NE(s.find("complete -F _texkit_toy toy\n"), std::string::npos);
    EXPECT_NE(s.find("        --wrap)\n            COMPREPLY=($(compgen -W 'clamp periodic' -- \"$cur\"))"),
              std::string::npos);
    EXPECT_NE(s.find("--colorspace)\n            local IFS"), std::string::npos);
    // Numbers take no completion; files do.
    EXPECT_NE(s.find("--size|--threads|--max-side|--max-gib|--limit)\n            COMPREPLY=()"), std::string::npos);
    EXPECT_NE(s.find("-o|--output|--colorconfig|--depfile)\n            COMPREPLY=($(compgen -f"), std::string::npos);
    for (const char* opt : {"--output", "--wrap", "--size", "--flag", "-q", "--quiet", "--progress", "--completion"})
        EXPECT_NE(s.find(std::string(" ") + opt + " "), std::string::npos) << opt;
}
