// The mipgen operation, in process (the tool itself is tested in tests/cli).
#include "helpers.h"
#include "texkit/core/error.h"
#include "texkit/ops/mipgen.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

using namespace texkit;
namespace fs = std::filesystem;

namespace {

void write_image(const std::string& path, int w, int h, int c, OIIO::TypeDesc type,
                 const std::vector<float>& px) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(w, h, c, type);
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeFloat, px.data()));
    out->close();
}

std::vector<uint8_t> read_level_u8(const std::string& path, int level, int* w = nullptr) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in->seek_subimage(0, level));
    const auto& spec = in->spec();
    std::vector<uint8_t> px(spec.image_pixels() * spec.nchannels);
    EXPECT_TRUE(in->read_image(0, level, 0, spec.nchannels, OIIO::TypeDesc::UINT8, px.data()));
    if (w)
        *w = spec.width;
    return px;
}

const Log quiet("mipgen", true, false);

}  // namespace

TEST(Mipgen, CheckerboardFiltersInLinearLight) {
    // The classic: a one-pixel black-and-white sRGB checker has level 1 of
    // linear 0.5, which is sRGB 188, not the 128 of filtering the codes.
    std::string dir = texkit_test::scratch("mipgen_checker");
    std::vector<float> px(16 * 16 * 3);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            for (int c = 0; c < 3; ++c)
                px[(y * 16 + x) * 3 + c] = float((x + y) & 1);
    write_image(dir + "/checker.png", 16, 16, 3, OIIO::TypeDesc::UINT8, px);
    for (FilterKind f : {FilterKind::Box, FilterKind::Mitchell, FilterKind::Kaiser}) {
        MipgenOptions o;
        o.input = dir + "/checker.png";
        o.output = dir + "/checker.tx";
        o.mip.filter = f;
        o.mip.wrap = {Wrap::Periodic, Wrap::Periodic};
        MipgenResult r = run_mipgen(o, quiet);
        EXPECT_EQ(r.nlevels, 5);
        for (uint8_t v : read_level_u8(o.output, 1))
            ASSERT_EQ(int(v), 188) << to_string(f);
    }
}

TEST(Mipgen, RefusesNanUnlessAskedToRepair) {
    std::string dir = texkit_test::scratch("mipgen_nan");
    std::vector<float> px(8 * 8, 0.25f);
    px[8 * 3 + 5] = std::numeric_limits<float>::quiet_NaN();
    px[8 * 6 + 1] = std::numeric_limits<float>::infinity();
    write_image(dir + "/nan.exr", 8, 8, 1, OIIO::TypeDesc::FLOAT, px);
    MipgenOptions o;
    o.input = dir + "/nan.exr";
    o.output = dir + "/out.exr";
    try {
        run_mipgen(o, quiet);
        FAIL() << "NaN accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), o.input);
        EXPECT_NE(std::string(e.what()).find("has 2 NaN"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("(5, 3)"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(o.output));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    o.fixnan = FixNan::Box3;
    run_mipgen(o, quiet);
    EXPECT_TRUE(fs::exists(o.output));
}

TEST(Mipgen, UpdateSkipsOnlyWhenNothingChanged) {
    std::string dir = texkit_test::scratch("mipgen_update");
    write_image(dir + "/in.exr", 4, 4, 1, OIIO::TypeDesc::HALF, std::vector<float>(16, 0.5f));
    MipgenOptions o;
    o.input = dir + "/in.exr";
    o.output = dir + "/out.exr";
    o.common.update = true;
    EXPECT_FALSE(run_mipgen(o, quiet).skipped);
    EXPECT_TRUE(run_mipgen(o, quiet).skipped);
    o.mip.filter = FilterKind::Box;
    EXPECT_FALSE(run_mipgen(o, quiet).skipped);
    EXPECT_TRUE(run_mipgen(o, quiet).skipped);
}

TEST(Mipgen, ResizeToPowerOfTwo) {
    EXPECT_EQ(power_of_two_size(640, 480, ResizeMode::Up), (LevelSize{1024, 512}));
    EXPECT_EQ(power_of_two_size(640, 480, ResizeMode::Down), (LevelSize{512, 256}));
    EXPECT_EQ(power_of_two_size(640, 480, ResizeMode::Nearest), (LevelSize{512, 512}));
    EXPECT_EQ(power_of_two_size(640, 480, ResizeMode::None), (LevelSize{640, 480}));
    EXPECT_EQ(power_of_two_size(256, 1, ResizeMode::Up), (LevelSize{256, 1}));
}

TEST(Mipgen, LevelFilenames) {
    EXPECT_EQ(level_filename("a_%d.png", 3), "a_3.png");
    EXPECT_EQ(level_filename("dir/a_%02d.exr", 3), "dir/a_03.exr");
    EXPECT_THROW(level_filename("a.png", 0), UsageError);
    EXPECT_THROW(level_filename("a_%s.png", 0), UsageError);
    EXPECT_THROW(level_filename("a_%d_%d.png", 0), UsageError);
    EXPECT_THROW(level_filename("a_%99d.png", 0), UsageError);
    EXPECT_THROW(level_filename("a_%5d.png", 0), UsageError);
    EXPECT_EQ(level_filename("a_%03d.png", 7), "a_007.png");
}

TEST(Mipgen, CanonicalOptionsChangeWithEveryPixelShapingChoice) {
    MipgenOptions a, b;
    EXPECT_EQ(a.canonical(), b.canonical());
    b.common.threads = 7;  // does not shape pixels
    b.common.verbose = true;
    EXPECT_EQ(a.canonical(), b.canonical());
    b.compression = "lzw";
    EXPECT_NE(a.canonical(), b.canonical());
    b = a;
    b.mip.wrap.s = Wrap::Periodic;
    EXPECT_NE(a.canonical(), b.canonical());
    b = a;
    b.env = "latlong";  // the layout shapes the levels (a cube's) and the tags
    EXPECT_NE(a.canonical(), b.canonical());
}
