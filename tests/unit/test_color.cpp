#include "helpers.h"
#include "texkit/imaging/color.h"
#include "texkit/core/error.h"

#include <gtest/gtest.h>

#include <cstring>
#include <cmath>
#include <limits>
#include <vector>
#include <cstdlib>

using namespace texkit;

namespace {
float bits_float(uint32_t b) {
    float f;
    std::memcpy(&f, &b, sizeof f);
    return f;
}
double srgb_to_linear(double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}
}  // namespace

TEST(Color, BundledConfigLoadsAndResolvesOIIONames) {
    unsetenv("OCIO");
    ColorConfig cfg;
    EXPECT_EQ(cfg.source(), "built-in");
    EXPECT_EQ(cfg.linear(), "linear");
    EXPECT_EQ(cfg.resolve("sRGB"), "sRGB");
    EXPECT_EQ(cfg.resolve("srgb_texture"), "sRGB");
    EXPECT_EQ(cfg.resolve("Linear"), "linear");  // what OIIO writes for EXR
    EXPECT_EQ(cfg.resolve("lin_srgb"), "linear");
    EXPECT_EQ(cfg.resolve("Raw"), "raw");
    EXPECT_EQ(cfg.resolve("scene_linear"), "linear");  // a role
    EXPECT_EQ(cfg.resolve("no such space"), "");
    EXPECT_TRUE(cfg.is_data("raw"));
    EXPECT_FALSE(cfg.is_data("sRGB"));
}

TEST(Color, SrgbTableMatchesTheIecFormula) {
    ColorConfig cfg;
    auto t = cfg.table("sRGB", "linear", 256);
    for (int k = 0; k < 256; ++k)
        EXPECT_NEAR(t[k], srgb_to_linear(k / 255.0), 2e-6) << k;
    EXPECT_NEAR(t[188], 0.5, 0.003);  // why a black-and-white checker shrinks to sRGB 188
}

TEST(Color, ConvertRoundTripsAndLeavesAlphaAlone) {
    ColorConfig cfg;
    Image img = texkit_test::noise_image(7, 5, 4, 3);
    img.alpha_channel = 3;
    Image orig = img;
    cfg.convert(img, "sRGB", "linear", false);
    EXPECT_NEAR(img.pixels[0], srgb_to_linear(orig.pixels[0]), 1e-5);
    EXPECT_EQ(img.pixels[3], orig.pixels[3]);
    cfg.convert(img, "linear", "sRGB", false);
    for (size_t i = 0; i < img.pixels.size(); ++i)
        EXPECT_NEAR(img.pixels[i], orig.pixels[i], 1e-5);
}

TEST(Color, ConvertUnpremultipliesWhenAsked) {
    ColorConfig cfg;
    Image img(1, 1, 4);
    img.alpha_channel = 3;
    // Premultiplied sRGB 0.5 at alpha 0.5.
    img.pixels = {0.25f, 0.25f, 0.25f, 0.5f};
    cfg.convert(img, "sRGB", "linear", true);
    EXPECT_NEAR(img.pixels[0], 0.5 * srgb_to_linear(0.5), 1e-5);
    EXPECT_EQ(img.pixels[3], 0.5f);
}

TEST(Color, GreyImagesConvertToo) {
    ColorConfig cfg;
    Image img(3, 1, 1);
    img.pixels = {0.0f, 0.5f, 1.0f};
    cfg.convert(img, "sRGB", "linear", false);
    EXPECT_NEAR(img.pixels[1], srgb_to_linear(0.5), 1e-5);
    EXPECT_NEAR(img.pixels[2], 1.0f, 1e-6);
}

TEST(Color, UnknownSpaceIsAnError) {
    ColorConfig cfg;
    Image img(1, 1, 3);
    EXPECT_THROW(cfg.convert(img, "sRGB", "ACEScg", false), Error);
}

TEST(Color, ConfigFromAFileAndFromOCIO) {
    std::string dir = texkit_test::scratch("color_config");
    std::string path = dir + "/config.ocio";
    {
        FILE* f = std::fopen(path.c_str(), "w");
        std::fputs(ColorConfig::config_text(), f);
        std::fclose(f);
    }
    ColorConfig a(path);
    EXPECT_EQ(a.source(), path);
    setenv("OCIO", path.c_str(), 1);
    ColorConfig b;
    EXPECT_EQ(b.source(), path);
    unsetenv("OCIO");
    EXPECT_THROW(ColorConfig(dir + "/missing.ocio"), Error);
}

TEST(Color, TransparentPixelsKeepTheirColourThroughAConversion) {
    ColorConfig cfg;
    Image img(1, 1, 4);
    img.alpha_channel = 3;
    img.pixels = {0.5f, 0.5f, 0.5f, 0.0f};
    cfg.convert(img, "linear", "sRGB", true);
    EXPECT_GT(img.pixels[0], 0.5f);  // converted, not zeroed
    EXPECT_EQ(img.pixels[3], 0.0f);
}

TEST(Color, EncoderSendsNanToZero) {
    ColorConfig cfg;
    Encoder enc(cfg, "");
    float src[3] = {std::nanf(""), 2.0f, -1.0f};
    uint8_t dst[3];
    enc.to_codes(src, dst, 1, 3, -1, false, 255.0f);
    EXPECT_EQ(dst[0], 0);
    EXPECT_EQ(dst[1], 255);
    EXPECT_EQ(dst[2], 0);
}

// 8-bit colour codes come from a table of each step's code where the step
// has one: they must be, float for float, the rounding of encode() itself.
TEST(Color, EightBitCodesAreTheRoundedEncoding) {
    ColorConfig cfg;
    for (const char* space : {"sRGB", "Gamma2.2"}) {
        Encoder enc(cfg, cfg.resolve(space));
        ASSERT_FALSE(enc.identity()) << space;
        std::vector<float> v;
        // Every 37th float from 0 to 1.5 (both ends of many steps, and many
        // code boundaries), then the edges: NaN, negatives, zero, infinity,
        // the table's top and past it.
        for (uint32_t b = 0; b <= 0x3fc00000u; b += 37)
            v.push_back(bits_float(b));
        for (uint32_t b = 0x3f000000u; b < 0x3f000000u + 70000u; ++b)  // a dense run: every float
            v.push_back(bits_float(b));
        for (float x : {std::nanf(""), -1.0f, -0.0f, 0.0f, 1e-30f, 1.0f, 255.9f, 256.0f, 300.0f,
                        std::numeric_limits<float>::infinity()})
            v.push_back(x);
        std::vector<uint8_t> got(v.size());
        enc.to_codes(v.data(), got.data(), v.size(), 1, -1, false, 255.0f);
        size_t wrong = 0, first = v.size();
        for (size_t i = 0; i < v.size(); ++i) {
            float q = enc.encode(v[i]) * 255.0f + 0.5f;
            q = q >= 0.0f ? (q > 255.0f ? 255.0f : q) : 0.0f;
            if (got[i] != uint8_t(q) && wrong++ == 0)
                first = i;
        }
        EXPECT_EQ(wrong, 0u) << space << ": first at " << (first < v.size() ? v[first] : 0.0f);
        // The same through the alpha paths that share the table: opaque, and
        // unassociated (PNG) colour divided by its alpha.
        const float px[8] = {0.2f, 0.5f, 0.8f, 1.0f, 0.1f, 0.2f, 0.3f, 0.5f};
        uint8_t codes[8];
        enc.to_codes(px, codes, 2, 4, 3, true, 255.0f);
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(codes[c], uint8_t(enc.encode(px[c]) * 255.0f + 0.5f)) << space;
            EXPECT_EQ(codes[4 + c], uint8_t(enc.encode(px[4 + c] / 0.5f) * 255.0f + 0.5f)) << space;
        }
    }
}
