#include "helpers.h"
#include "texkit/imaging/sampler.h"
#include "texkit/core/texspace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace texkit;

namespace {
// The footprint of a pixel whose pre-image is n x n texels of a size x size map.
Footprint square_preimage(float n, int size) { return {n / size, 0.0f, 0.0f, n / size}; }
}  // namespace

TEST(Williams, Exercise12_11) {
    // A 512x512 image. The chapter's level i satisfies 2^(i-1) = rho; our
    // level index is i - 1 = log2(rho).
    // 1. A 4x4-texel pre-image: rho = 4, i = 3, our level 2 (128x128).
    EXPECT_FLOAT_EQ(williams_rho(square_preimage(4, 512), 512, 512), 4.0f);
    EXPECT_FLOAT_EQ(williams_lod(square_preimage(4, 512), 512, 512), 2.0f);
    EXPECT_EQ(level_sizes(512, 512)[2], (LevelSize{128, 128}));
    // 2. 128x128 texels: rho = 128, i = 8, our level 7 (4x4).
    EXPECT_FLOAT_EQ(williams_lod(square_preimage(128, 512), 512, 512), 7.0f);
    EXPECT_EQ(level_sizes(512, 512)[7], (LevelSize{4, 4}));
    // 3. 200x200 texels: 2^(i-1) = 200, i = 8.64: between our levels 7 (4x4)
    //    and 8 (2x2), nearer 8; trilinear blends them 36% / 64%.
    const float lod = williams_lod(square_preimage(200, 512), 512, 512);
    EXPECT_NEAR(lod, std::log2(200.0f), 1e-5);
    EXPECT_NEAR(lod + 1.0f, 8.64f, 0.01f);
    EXPECT_EQ(int(std::lround(lod)), 8);
}

TEST(Williams, TakesTheLargerOfTheTwoPixelAxes) {
    Footprint fp{3.0f / 64, 4.0f / 64, 1.0f / 64, 0.0f};  // |du| = 5 texels, |dv| = 1
    EXPECT_FLOAT_EQ(williams_rho(fp, 64, 64), 5.0f);
}

TEST(Sampler, BilinearReproducesARampExactly) {
    Image ramp = texkit_test::ramp_s(16, 4);
    for (float s : {0.05f, 0.25f, 0.5f, 0.61f, 0.9f}) {
        float v;
        sample_bilinear(ramp, s, 0.5f, {Wrap::Clamp, Wrap::Clamp}, &v);
        EXPECT_NEAR(v, s, 1e-6) << s;
    }
}

TEST(Sampler, TCountsFromTheBottomRow) {
    Image img(2, 2, 1);
    img.at(0, 0)[0] = 1.0f;  // memory row 0 is the top of the picture
    img.at(1, 0)[0] = 1.0f;
    float top, bottom;
    sample_nearest(img, 0.5f, 0.9f, {Wrap::Clamp, Wrap::Clamp}, &top);
    sample_nearest(img, 0.5f, 0.1f, {Wrap::Clamp, Wrap::Clamp}, &bottom);
    EXPECT_EQ(top, 1.0f);
    EXPECT_EQ(bottom, 0.0f);
    float x, y;
    st_to_texel(0.25f, 0.75f, 2, 2, x, y);  // centre of the top-left texel
    EXPECT_FLOAT_EQ(x, 0.0f);
    EXPECT_FLOAT_EQ(y, 0.0f);
}

TEST(Sampler, WrapModesAtTheEdge) {
    Image ramp = texkit_test::ramp_s(4, 1);  // 0.125 0.375 0.625 0.875
    float v;
    const float s = 0.0f;  // halfway between texel 3 (wrapped) and texel 0
    sample_bilinear(ramp, s, 0.5f, {Wrap::Periodic, Wrap::Clamp}, &v);
    EXPECT_NEAR(v, 0.5f, 1e-6);
    sample_bilinear(ramp, s, 0.5f, {Wrap::Clamp, Wrap::Clamp}, &v);
    EXPECT_NEAR(v, 0.125f, 1e-6);
    sample_bilinear(ramp, s, 0.5f, {Wrap::Mirror, Wrap::Clamp}, &v);
    EXPECT_NEAR(v, 0.125f, 1e-6);
    sample_bilinear(ramp, s, 0.5f, {Wrap::Black, Wrap::Clamp}, &v);
    EXPECT_NEAR(v, 0.0625f, 1e-6);
    sample_nearest(ramp, -0.1f, 0.5f, {Wrap::Black, Wrap::Clamp}, &v);
    EXPECT_EQ(v, 0.0f);
    sample_nearest(ramp, 1.2f, 0.5f, {Wrap::Periodic, Wrap::Clamp}, &v);
    EXPECT_NEAR(v, 0.125f, 1e-6);
    sample_nearest(ramp, 1.2f, 0.5f, {Wrap::Mirror, Wrap::Clamp}, &v);
    EXPECT_NEAR(v, 0.875f, 1e-6);
}

TEST(Sampler, TrilinearOnACheckerboardFadesToGreyWithDistance) {
    Image checker(64, 64, 1);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            checker.at(x, y)[0] = float((x + y) & 1);
    MipOptions mo;
    mo.filter = FilterKind::Box;
    mo.wrap = {Wrap::Periodic, Wrap::Periodic};
    Pyramid p = build_pyramid(checker, mo);
    SampleOptions so;
    so.wrap = mo.wrap;
    float v;
    // One texel per pixel, at a texel centre: level 0, the texel itself.
    float lod = sample(p, 0.5f / 64, 0.5f / 64, square_preimage(1, 64), so, &v);
    EXPECT_FLOAT_EQ(lod, 0.0f);
    EXPECT_FLOAT_EQ(v, float((0 + 63) & 1));
    // Two or more texels per pixel: every level above 0 is uniform 0.5.
    for (float n : {2.0f, 3.0f, 8.0f, 100.0f}) {
        lod = sample(p, 0.3f, 0.7f, square_preimage(n, 64), so, &v);
        EXPECT_NEAR(v, 0.5f, 1e-6) << n;
        EXPECT_NEAR(lod, std::min(std::log2(n), 6.0f), 1e-5);
    }
    // Halfway between level 0 and 1 at a texel centre: half texel, half grey.
    lod = sample(p, 0.5f / 64, 0.5f / 64, square_preimage(std::sqrt(2.0f), 64), so, &v);
    EXPECT_NEAR(lod, 0.5f, 1e-5);
    EXPECT_NEAR(v, 0.5f * 1.0f + 0.5f * 0.5f, 1e-5);
}

TEST(Sampler, AnisotropicKeepsDetailAlongTheMinorAxis) {
    // Vertical stripes (vary with s) seen with a footprint long in t and one
    // texel wide in s: trilinear blurs them (lod from the major axis),
    // anisotropic keeps them (lod from the minor axis).
    Image stripes(64, 64, 1);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            stripes.at(x, y)[0] = float((x / 4) & 1);
    MipOptions mo;
    mo.filter = FilterKind::Box;
    mo.wrap = {Wrap::Periodic, Wrap::Periodic};
    Pyramid p = build_pyramid(stripes, mo);
    Footprint fp{1.0f / 64, 0.0f, 0.0f, 16.0f / 64};
    SampleOptions tri, aniso;
    tri.wrap = aniso.wrap = mo.wrap;
    aniso.mode = SampleMode::Anisotropic;
    float vt, va;
    const float s = 2.0f / 64;  // inside the first (black) stripe
    float lt = sample(p, s, 0.5f, fp, tri, &vt);
    float la = sample(p, s, 0.5f, fp, aniso, &va);
    EXPECT_NEAR(lt, 4.0f, 1e-5);
    EXPECT_NEAR(la, 0.0f, 1e-5);
    EXPECT_NEAR(vt, 0.5f, 1e-5);
    EXPECT_NEAR(va, 0.0f, 1e-5);
}

TEST(Sampler, NonFiniteCoordinatesAreSafe) {
    // texrender can divide by a q near 0: NaN or huge s must not be UB.
    Image img = texkit_test::ramp_s(4, 4);
    float v = -1.0f;
    for (float s : {std::nanf(""), 1e30f, -1e30f, INFINITY}) {
        sample_bilinear(img, s, 0.5f, {Wrap::Periodic, Wrap::Clamp}, &v);
        EXPECT_TRUE(v >= 0.0f && v <= 1.0f) << s;
        sample_nearest(img, s, 0.5f, {Wrap::Black, Wrap::Clamp}, &v);
        EXPECT_EQ(v, 0.0f) << s;
    }
}

// Non-finite coordinates and footprints (q = 0 in a renderer, a broken OBJ)
// give some value, never a crash: a value of the texture (a constant texture
// gives its constant under every wrap mode that has texels everywhere, and
// black or part of it under black), never NaN; NaN levels fall back to
// level 0, other bad footprints stay inside the pyramid.
TEST(Sampler, NonFiniteInputsAreSafe) {
    const float c[3] = {0.25f, 0.5f, 0.75f};
    texkit::Image img(16, 16, 3);
    for (size_t i = 0; i < img.npixels(); ++i)
        std::copy(c, c + 3, img.pixels.begin() + std::ptrdiff_t(3 * i));
    texkit::MipOptions mo;
    const texkit::Pyramid pyr = texkit::build_pyramid(img, mo);
    const float last = float(pyr.size() - 1);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float bad[] = {nan, inf, -inf, 1e30f, -1e30f};
    for (const auto wrap : {texkit::Wrap::Clamp, texkit::Wrap::Periodic, texkit::Wrap::Mirror, texkit::Wrap::Black})
        for (const auto mode : {texkit::SampleMode::Nearest, texkit::SampleMode::Bilinear,
                                texkit::SampleMode::Trilinear, texkit::SampleMode::Anisotropic, texkit::SampleMode::Ewa})
            for (const float v : bad) {
                texkit::SampleOptions o;
                o.mode = mode;
                o.wrap = {wrap, wrap};
                const texkit::Footprint fp{v, v, v, v};
                const struct {
                    float s, t;
                    texkit::Footprint fp;
                } cases[] = {{v, 0.5f, fp}, {0.5f, v, texkit::Footprint{}}, {0.5f, 0.5f, fp}};
                for (const auto& k : cases) {
                    float out[3] = {-1, -1, -1};
                    const float lod = texkit::sample(pyr, k.s, k.t, k.fp, o, out);
                    SCOPED_TRACE(::testing::Message() << "wrap " << int(wrap) << " mode " << int(mode) << " v " << v
                                                      << " at (" << k.s << ", " << k.t << ")");
                    EXPECT_GE(lod, 0.0f);
                    EXPECT_LE(lod, last);
                    if (std::isnan(v) && std::isnan(k.fp.dsdx)) {
                        EXPECT_EQ(lod, 0.0f) << "a NaN footprint must fall back to level 0";
                    }
                    for (int ch = 0; ch < 3; ++ch) {
                        ASSERT_TRUE(std::isfinite(out[ch])) << "channel " << ch;
                        if (wrap == texkit::Wrap::Black) {
                            EXPECT_GE(out[ch], 0.0f);
                            EXPECT_LE(out[ch], c[ch] + 1e-6f);
                        } else {
                            EXPECT_NEAR(out[ch], c[ch], 1e-6f) << "channel " << ch;
                        }
                    }
                }
            }
}
