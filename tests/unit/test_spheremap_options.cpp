// The command line spheremap and cubemap2sphere share
// (cli/spheremap_options.h): its options parse into SpheremapOptions,
// cubemap2sphere's take cube maps only, and spheremap_main checks them.
#include "texkit/cli/spheremap_options.h"

#include "texkit/cli/cli.h"
#include "texkit/env/envinput.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace texkit;

namespace {

// The tool's definitions, as its main() makes them.
struct Tool {
    explicit Tool(bool cube_only) : app("a tool", cube_only ? "cubemap2sphere" : "spheremap") {
        o.cube_only = cube_only;
        o.tool = cube_only ? "cubemap2sphere" : "spheremap";
        app.add_option("INPUT", o.input, "the input");
        add_spheremap_options(app, o, layout);
    }
    // Parses args (after the tool's name), as CLI11 does in run_tool.
    void parse(std::vector<std::string> args) {
        std::vector<std::string> reversed(args.rbegin(), args.rend());
        app.parse(reversed);
    }
    // spheremap_main with args: its exit status.
    int main(std::vector<std::string> args) {
        args.insert(args.begin(), o.tool);
        std::vector<char*> argv;
        for (auto& a : args)
            argv.push_back(a.data());
        return spheremap_main(o.tool, app, int(argv.size()), argv.data(), o, layout);
    }
    SpheremapOptions o;
    std::string layout = "sphere";
    CLI::App app;
};

}  // namespace

TEST(SpheremapOptions, OptionsParseIntoSpheremapOptions) {
    Tool t(false);
    t.parse({"in.exr", "-o", "out.tif", "--layout", "latlong", "--input-layout", "hcross", "--size", "256",
             "--view", "0,0,1:0,1,0", "--samples", "3", "-d", "uint16", "--mip", "--colorspace", "sRGB",
             "--out-colorspace", "linear", "--threads", "2", "-q"});
    EXPECT_EQ(t.o.input, "in.exr");
    EXPECT_EQ(t.o.output, "out.tif");
    EXPECT_EQ(t.layout, "latlong");
    EXPECT_EQ(t.o.input_layout, "hcross");
    EXPECT_EQ(t.o.size, 256);
    EXPECT_EQ(t.o.view, "0,0,1:0,1,0");
    EXPECT_EQ(t.o.samples, 3);
    EXPECT_EQ(t.o.datatype, "uint16");
    EXPECT_TRUE(t.o.mip);
    EXPECT_EQ(t.o.colorspace, "sRGB");
    EXPECT_EQ(t.o.out_colorspace, "linear");
    EXPECT_EQ(t.o.common.threads, 2);  // the common options too
    EXPECT_TRUE(t.o.common.quiet);

    Tool s(false);
    s.parse({"-o", "out.exr", "--scene", "room.json", "--at", "0,1,0", "--exclude", "mirror", "--exclude", "frame"});
    EXPECT_EQ(s.o.scene, "room.json");
    EXPECT_EQ(s.o.at, "0,1,0");
    EXPECT_EQ(s.o.exclude, (std::vector<std::string>{"mirror", "frame"}));
    EXPECT_EQ(s.layout, "sphere");  // the defaults stay
    EXPECT_EQ(s.o.size, 512);
    EXPECT_EQ(s.o.samples, 2);
    EXPECT_FALSE(s.o.mip);
}

TEST(SpheremapOptions, TheWordOptionsTakeTheirWordsOnly) {
    Tool t(false);
    EXPECT_EQ(option_words(t.app.get_option("--layout")), words_of(kEnvLayoutWords));
    EXPECT_EQ(option_words(t.app.get_option("--input-layout")), words_of(kEnvFormWords));
    EXPECT_EQ(option_words(t.app.get_option("--input-layout")),
              (std::vector<std::string>{"latlong", "sphere", "cube", "hcross", "vcross"}));
    EXPECT_EQ(option_words(t.app.get_option("--datatype")), datatype_words());
    EXPECT_TRUE(takes_colour_space(t.app.get_option("--colorspace")));
    EXPECT_TRUE(takes_colour_space(t.app.get_option("--out-colorspace")));
    EXPECT_THROW(t.parse({"in.exr", "-o", "o.exr", "--layout", "sphre"}), CLI::ValidationError);
    EXPECT_THROW(Tool(false).parse({"in.exr", "-o", "o.exr", "-d", "int8"}), CLI::ValidationError);
    EXPECT_THROW(Tool(false).parse({"in.exr"}), CLI::RequiredError);  // -o is required
}

// cubemap2sphere: INPUT is a cube map (one image, six faces or a cross),
// and there is no --scene.
TEST(SpheremapOptions, Cubemap2sphereTakesTheCubeFormsOnly) {
    Tool c(true);
    EXPECT_EQ(option_words(c.app.get_option("--input-layout")),
              (std::vector<std::string>{"cube", "hcross", "vcross"}));
    const std::string help = c.app.get_option("--input-layout")->get_description();
    EXPECT_NE(help.find("do not say: cube, hcross, vcross"), std::string::npos) << help;
    EXPECT_EQ(help.find("latlong"), std::string::npos) << help;
    EXPECT_THROW(c.parse({"in.exr", "-o", "o.exr", "--input-layout", "latlong"}), CLI::ValidationError);
    EXPECT_THROW(Tool(true).parse({"in.exr", "-o", "o.exr", "--input-layout", "sphere"}), CLI::ValidationError);
    Tool v(true);
    v.parse({"in.exr", "-o", "o.exr", "--input-layout", "vcross"});
    EXPECT_EQ(v.o.input_layout, "vcross");
    for (const char* scene : {"--scene", "--at", "--exclude"})
        EXPECT_EQ(c.app.get_option_no_throw(scene), nullptr) << scene;

    Tool s(false);
    EXPECT_NE(s.app.get_option("--input-layout")->get_description().find(
                  "do not say: latlong, sphere, cube, hcross, vcross"),
              std::string::npos);
    for (const char* scene : {"--scene", "--at", "--exclude"})
        EXPECT_NE(s.app.get_option_no_throw(scene), nullptr) << scene;
}

// --check-args: --layout's word parsed into opts.layout, and the checks of
// run_spheremap made without reading INPUT.
TEST(SpheremapOptions, TheMainChecksTheOptions) {
    {
        Tool t(false);
        EXPECT_EQ(t.main({"none.exr", "-o", "cube_%.exr", "--layout", "cube", "--check-args"}), 0);
        EXPECT_EQ(t.o.layout, EnvLayout::Cube);
    }
    {
        Tool t(false);
        EXPECT_EQ(t.main({"none.exr", "-o", "out.exr", "--layout", "latlong", "--check-args"}), 0);
        EXPECT_EQ(t.o.layout, EnvLayout::LatLong);
    }
    // A % pattern is six cube faces.
    EXPECT_EQ(Tool(false).main({"none.exr", "-o", "out_%.exr", "--check-args"}), 2);
    EXPECT_EQ(Tool(false).main({"none.exr", "-o", "out.exr", "--samples", "17", "--check-args"}), 2);
    EXPECT_EQ(Tool(false).main({"none.exr", "-o", "out.exr", "--scene", "s.json", "--at", "0,0,0", "--check-args"}),
              2);  // INPUT or --scene
    EXPECT_EQ(Tool(false).main({"-o", "out.exr", "--scene", "s.json", "--check-args"}), 2);  // no --at
    EXPECT_EQ(Tool(true).main({"none.exr", "-o", "out.exr", "--input-layout", "latlong", "--check-args"}), 2);
    // Without --check-args the input is read: none is an error of the run.
    EXPECT_EQ(Tool(true).main({"none.exr", "-o", "out.exr"}), 1);
}
