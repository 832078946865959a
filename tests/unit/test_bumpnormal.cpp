#include "texkit/ops/bumpnormal.h"
#include "texkit/core/error.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(Bumpnormal, ParsesSizes) {
    EXPECT_EQ(parse_size("1024x512"), (LevelSize{1024, 512}));
    EXPECT_EQ(parse_size("1x1"), (LevelSize{1, 1}));
    for (const char* bad : {"", "x", "10", "10x", "x10", "0x10", "10x0", "-3x4", " 10x10",
                            "10x10 ", "10X10", "99999999999x1", "1.5x2"})
        EXPECT_THROW(parse_size(bad), UsageError) << bad;
}

// Issue 21 (12b): texkit:options prints each number as the shortest decimal
// that reads back as it, not %.9g's 0.0199999996 for --scale 0.02.
TEST(Bumpnormal, OptionsPrintShortestNumbers) {
    BumpnormalOptions o;
    o.slopes.scale = 0.02f;
    const std::string s = o.canonical();
    EXPECT_NE(s.find(" scale=0.02 "), std::string::npos) << s;
    o.slopes.scale = 1.0f / 3.0f;
    const std::string t = o.canonical();
    const size_t at = t.find(" scale=") + 7;
    EXPECT_EQ(std::stof(t.substr(at, t.find(' ', at) - at)), 1.0f / 3.0f) << t;
}

// --mip's texture is laid out as mipgen's (TextureLayout): its tiles and
// compression are checked with the options, not once the levels are made.
TEST(Bumpnormal, MipTilesAndCompressionAreCheckedWithTheOptions) {
    BumpnormalOptions o;
    o.procedural = "fbm";
    o.width = o.height = 8;
    o.output = "n.tx";
    o.mip = true;
    auto refusal = [&] {
        try {
            check_bumpnormal_options(o);
        } catch (const UsageError& e) {
            return e.message();
        }
        return std::string();
    };
    EXPECT_EQ(refusal(), "");
    o.tile_w = o.tile_h = 24;
    EXPECT_EQ(refusal(), "--tile: TIFF tiles must be multiples of 16, not 24x24");
    o.tile_w = 0;
    EXPECT_EQ(refusal(), "--tile: tile sizes must be between 1 and 4096, not 0x24");
    o.output = "n.exr";
    o.tile_w = o.tile_h = 8;  // OpenEXR's tiles need not be multiples of 16
    o.compression = "piz";
    EXPECT_EQ(refusal(), "");
    o.output = "n.tx";
    o.tile_w = o.tile_h = 64;
    EXPECT_NE(refusal().find("--compression: 'piz' is not a TIFF compression"), std::string::npos);
    o.mip = false;  // a flat TIFF: its compression only
    o.output = "n.tif";
    o.tile_w = 0;
    EXPECT_NE(refusal().find("--compression: 'piz' is not a TIFF compression"), std::string::npos);
    o.compression = "zip";
    EXPECT_EQ(refusal(), "");
}
