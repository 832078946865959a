// Elliptical filtering (SampleMode::Ewa, src/imaging/ewa.h): known answers
// and the truth it tends to, the pixel's area average of bilinear level 0.
#include "helpers.h"
#include "texkit/core/texspace.h"
#include "texkit/imaging/sampler.h"
#include "../../lib/texkit/src/imaging/ewa.h"  // (the kernel's clamp, tested on its own)

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace texkit;

namespace {

SampleOptions ewa_options(Wrap w) {
    SampleOptions o;
    o.mode = SampleMode::Ewa;
    o.wrap = {w, w};
    return o;
}

Pyramid pyramid_of(const Image& img, Wrap w, FilterKind f = FilterKind::Box) {
    MipOptions mo;
    mo.filter = f;
    mo.wrap = {w, w};
    return build_pyramid(img, mo);
}

// A footprint of a pixel whose axes are a x b texels of a size x size map,
// the a axis at angle radians from s.
Footprint rotated(float a, float b, float angle, int size) {
    const float c = std::cos(angle), s = std::sin(angle);
    return {a * c / float(size), a * s / float(size), -b * s / float(size), b * c / float(size)};
}

// The truth for an affine pixel: the mean of bilinear level 0 over the
// pixel's parallelogram, n x n points.
float area_average(const Image& level0, float s, float t, const Footprint& fp, WrapModes wrap, int n = 48) {
    double sum = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float u = (float(i) + 0.5f) / float(n) - 0.5f, v = (float(j) + 0.5f) / float(n) - 0.5f;
            float out;
            sample_bilinear(level0, s + u * fp.dsdx + v * fp.dsdy, t + u * fp.dtdx + v * fp.dtdy, wrap, &out);
            sum += out;
        }
    return float(sum / (double(n) * n));
}

Image checker(int size, int square) {
    Image img(size, size, 1);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            img.at(x, y)[0] = float(((x / square) + (y / square)) & 1);
    return img;
}

// A one-channel image of two 64^2 tiles as a UDIM set, side by side
// (tiles (0, 0) and (1, 0)) or one above the other ((0, 1) above (0, 0):
// texture space's t runs up, memory's rows down), beside the image's own
// pyramid with the set's levels (down to 1 x 1 of a tile). Box levels and
// clamp: a box halving never crosses a tile's edge.
struct TwoTiles {
    UdimPyramids set;
    Pyramid big;
    TwoTiles(const Image& whole, bool side_by_side) {
        Image first(64, 64, 1), second(64, 64, 1);  // left and right, or bottom and top
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                first.at(x, y)[0] = side_by_side ? whole.at(x, y)[0] : whole.at(x, y + 64)[0];
                second.at(x, y)[0] = side_by_side ? whole.at(x + 64, y)[0] : whole.at(x, y)[0];
            }
        MipOptions mo;
        mo.filter = FilterKind::Box;
        mo.wrap = {Wrap::Clamp, Wrap::Clamp};
        set.add(0, 0, build_pyramid(first, mo));
        set.add(side_by_side ? 1 : 0, side_by_side ? 0 : 1, build_pyramid(second, mo));
        big = build_pyramid(whole, mo);
        big.resize(set.first().size());
    }
};

}  // namespace

// The weights are normalised: a constant texture gives its constant for any
// footprint, long, thin, rotated, tiny or larger than the texture.
TEST(Ewa, AConstantTextureGivesItsConstant) {
    Image img(32, 32, 3);
    for (size_t i = 0; i < img.npixels(); ++i)
        img.pixels[3 * i] = 0.25f, img.pixels[3 * i + 1] = 0.5f, img.pixels[3 * i + 2] = 0.75f;
    for (Wrap w : {Wrap::Clamp, Wrap::Periodic, Wrap::Mirror}) {
        const Pyramid p = pyramid_of(img, w, FilterKind::Mitchell);
        for (float a : {0.01f, 1.0f, 5.0f, 40.0f, 1000.0f})
            for (float ratio : {1.0f, 3.0f, 30.0f})
                for (float angle : {0.0f, 0.4f, 1.3f}) {
                    float out[3];
                    sample(p, 0.93f, 0.07f, rotated(a, a / ratio, angle, 32), ewa_options(w), out);
                    EXPECT_NEAR(out[0], 0.25f, 1e-5f) << a << " " << ratio << " " << angle;
                    EXPECT_NEAR(out[1], 0.5f, 1e-5f);
                    EXPECT_NEAR(out[2], 0.75f, 1e-5f);
                }
    }
}

// Under magnification the footprint is a point and the kernel the tent:
// the lookup is bilinear (where pbrt's EWA finds no texel).
TEST(Ewa, UnderMagnificationItIsBilinear) {
    const Image img = texkit_test::noise_image(16, 16, 1, 7);
    const Pyramid p = pyramid_of(img, Wrap::Periodic);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> st(-0.5f, 1.5f);
    for (int k = 0; k < 200; ++k) {
        const float s = st(rng), t = st(rng);
        float e, b;
        const float lod = sample(p, s, t, rotated(0.001f, 0.0005f, 0.3f, 16), ewa_options(Wrap::Periodic), &e);
        sample_bilinear(img, s, t, {Wrap::Periodic, Wrap::Periodic}, &b);
        EXPECT_EQ(lod, 0.0f);
        EXPECT_NEAR(e, b, 2e-4f) << s << ", " << t;
    }
}

// The kernel of level 0 (the footprint's box convolved with the bilinear
// tent) reproduces a linear function: on a ramp in s every footprint that
// level 0 serves gives s itself. A coarser level's texels are cells (a box,
// not a tent), which bias a ramp by up to 4% of one of its texels.
TEST(Ewa, ARampIsReproduced) {
    const Image img = texkit_test::ramp_s(256, 256);
    const Pyramid p = pyramid_of(img, Wrap::Clamp);
    float want;
    sample_bilinear(img, 0.4f, 0.55f, {Wrap::Clamp, Wrap::Clamp}, &want);
    for (float a : {0.5f, 1.5f, 3.0f, 12.0f, 40.0f})
        for (float ratio : {1.0f, 4.0f, 16.0f})
            for (float angle : {0.0f, 0.7f, 1.5708f}) {
                float out;
                const float lod = sample(p, 0.4f, 0.55f, rotated(a, a / ratio, angle, 256), ewa_options(Wrap::Clamp), &out);
                const float texel = std::exp2(std::ceil(lod)) / 256;  // (the coarser level's texel, in s)
                EXPECT_NEAR(out, want, lod == 0.0f ? 2e-4f : 0.05f * texel)
                    << a << " " << ratio << " " << angle << " lod " << lod;
            }
}

// A footprint one period wide across stripes averages them exactly: the
// pixel's box has no response at the stripes' frequency and its harmonics.
TEST(Ewa, AFootprintOfOnePeriodGivesTheMean) {
    Image stripes(64, 64, 1);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            stripes.at(x, y)[0] = float((x / 4) & 1);
    const Pyramid p = pyramid_of(stripes, Wrap::Periodic);
    for (float s : {0.0f, 0.013f, 0.3f, 0.77f}) {
        float out;
        // 8 texels (one period) across, 1 along the stripes.
        sample(p, s, 0.5f, Footprint{8.0f / 64, 0, 0, 1.0f / 64}, ewa_options(Wrap::Periodic), &out);
        EXPECT_NEAR(out, 0.5f, 1e-5f) << s;
    }
}

// The eccentricity is clamped to max_aniso by lengthening the minor axis:
// 64 x 1 texels with max_aniso 16 is read as 64 x 4, at the level where 4
// texels are 2 (kMinorTexels).
TEST(Ewa, EccentricityIsClampedAndMovesUpALevel) {
    const Pyramid p = pyramid_of(checker(256, 8), Wrap::Periodic);
    SampleOptions o = ewa_options(Wrap::Periodic);
    float out;
    EXPECT_NEAR(sample(p, 0.5f, 0.5f, Footprint{64.0f / 256, 0, 0, 1.0f / 256}, o, &out), 1.0f, 1e-4f);
    o.max_aniso = 64;
    EXPECT_NEAR(sample(p, 0.5f, 0.5f, Footprint{64.0f / 256, 0, 0, 1.0f / 256}, o, &out), 0.0f, 1e-4f);
    // A footprint past the coarsest level reads the coarsest.
    EXPECT_EQ(sample(p, 0.5f, 0.5f, rotated(1e5f, 1e4f, 0.2f, 256), o, &out), float(p.size() - 1));
    EXPECT_NEAR(out, 0.5f, 1e-5f);
}

// Closer to the truth (the pixel's area average) than the anisotropic
// probes, over long rotated footprints on a checker.
TEST(Ewa, CloserToTheAreaAverageThanAnisotropic) {
    const Image img = checker(128, 4);
    const Pyramid p = pyramid_of(img, Wrap::Periodic, FilterKind::Mitchell);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> st(0.0f, 1.0f), ang(0.0f, 3.1416f), len(1.5f, 14.0f);
    SampleOptions an = ewa_options(Wrap::Periodic);
    an.mode = SampleMode::Anisotropic;
    double err_ewa = 0, err_aniso = 0;
    const int n = 150;
    for (int k = 0; k < n; ++k) {
        const float a = len(rng);
        const Footprint fp = rotated(a, a / 6.0f, ang(rng), 128);
        const float s = st(rng), t = st(rng);
        const float truth = area_average(img, s, t, fp, an.wrap);
        float e, v;
        sample(p, s, t, fp, ewa_options(Wrap::Periodic), &e);
        sample(p, s, t, fp, an, &v);
        err_ewa += double(e - truth) * (e - truth);
        err_aniso += double(v - truth) * (v - truth);
    }
    const double rms_ewa = std::sqrt(err_ewa / n), rms_aniso = std::sqrt(err_aniso / n);
    EXPECT_LT(rms_ewa, 0.6 * rms_aniso) << "EWA " << rms_ewa << ", anisotropic " << rms_aniso;
    EXPECT_LT(rms_ewa, 0.05) << "EWA " << rms_ewa;
}

// On a UDIM set a footprint across a tile edge reads the neighbour as one
// big texture would: a 2 x 1 set of the halves of one image (box levels,
// which never cross the edge) against the whole image.
TEST(Ewa, AUdimSetReadsAcrossItsTiles) {
    const TwoTiles two(texkit_test::noise_image(128, 64, 1, 5), true);
    const UdimPyramids& set = two.set;
    const Pyramid& big = two.big;
    // (And the anisotropic probes, each bilinear tap from the tile it falls in.)
    for (const SampleMode mode : {SampleMode::Ewa, SampleMode::Anisotropic}) {
        SampleOptions o = ewa_options(Wrap::Clamp);
        o.mode = mode;
        for (float s : {0.9f, 0.98f, 1.0f, 1.03f, 1.2f})
            for (float a : {1.0f, 4.0f, 9.0f}) {
                const Footprint tile_fp = rotated(a, a / 3.0f, 0.5f, 64);
                const Footprint big_fp{tile_fp.dsdx / 2, tile_fp.dtdx, tile_fp.dsdy / 2, tile_fp.dtdy};
                float u, b;
                const float lu = sample(set, s, 0.5f, tile_fp, o, &u);
                const float lb = sample(big, s / 2, 0.5f, big_fp, o, &b);
                EXPECT_NEAR(lu, lb, 1e-4f);
                EXPECT_NEAR(u, b, 1e-4f) << to_string(mode) << " " << s << " " << a;
            }
    }
}

// The clamp on footprints whose axes are nearly parallel (an edge-on
// triangle): the minor singular value from the determinant, not from
// mid - off, whose digits cancel; J' has exactly the clamped minor axis.
TEST(Ewa, TheClampHoldsForNearlyParallelAxes) {
    const ewa::Jacobian cases[] = {{45.07588577f, 0.67793471f, 18.59579277f, 0.27967802f},
                                   {-1.5459621f, 26.515064f, -0.6099563f, 10.461467f},
                                   {30, 0.5f, 30, -0.5f},
                                   {64, 0, 0, 1}};
    for (const ewa::Jacobian& j : cases) {
        float minor;
        const ewa::Jacobian c = ewa::clamp_eccentricity(j, 16, &minor);
        // J'^T J''s eigenvalues: the squares of its singular values.
        const double a = double(c.x1) * c.x1 + double(c.y1) * c.y1, cc = double(c.x2) * c.x2 + double(c.y2) * c.y2;
        const double b = double(c.x1) * c.x2 + double(c.y1) * c.y2;
        const double s1 = std::sqrt(0.5 * (a + cc) + std::sqrt(0.25 * (a - cc) * (a - cc) + b * b));
        const double s2 = std::abs(double(c.x1) * c.y2 - double(c.y1) * c.x2) / s1;
        const double want1 = std::sqrt(double(j.x1) * j.x1 + double(j.y1) * j.y1 + double(j.x2) * j.x2 +
                                       double(j.y2) * j.y2);  // (the minor is negligible beside it)
        EXPECT_NEAR(s1, want1, 0.01 * want1) << j.x1;
        EXPECT_NEAR(s2, s1 / 16, 1e-3 * s1) << j.x1;
        EXPECT_NEAR(minor, s1 / 16, 1e-3 * s1) << j.x1;
    }
}

// Slivers past the default eccentricity, under a texel across (the mixed
// kernel), with a constant texture: every weight read is a real one.
TEST(Ewa, SliversReadOnlyTheirOwnWeights) {
    Image img(256, 256, 1);
    std::fill(img.pixels.begin(), img.pixels.end(), 0.625f);
    const Pyramid p = pyramid_of(img, Wrap::Periodic);
    for (int max_aniso : {16, 64, 256}) {
        SampleOptions o = ewa_options(Wrap::Periodic);
        o.max_aniso = max_aniso;
        const Footprint fps[] = {{40.0f / 256, -0.5f / 256, 40.0f / 256, 0.5f / 256},
                                 {45.07588577f / 256, -0.67793471f / 256, 18.59579277f / 256, -0.27967802f / 256},
                                 {100.0f / 256, 0, 0, 0.01f / 256}};
        for (const Footprint& fp : fps)
            for (float s : {0.5f, 0.01f, 0.99f}) {
                float out = -1;
                sample(p, s, 0.5f, fp, o, &out);
                EXPECT_NEAR(out, 0.625f, 1e-5f) << max_aniso << " at " << s;
            }
    }
}

// A lod bias moves the level and shrinks the footprint to it: a large
// negative bias is level 0 at a bounded cost, a large positive one the
// coarsest level.
TEST(Ewa, ALodBiasMovesTheLevel) {
    const Pyramid p = pyramid_of(checker(256, 8), Wrap::Periodic);
    SampleOptions o = ewa_options(Wrap::Periodic);
    float out;
    const Footprint big = rotated(5000, 3000, 0.3f, 256);
    o.lod_bias = -100;
    EXPECT_EQ(sample(p, 0.5f, 0.5f, big, o, &out), 0.0f);
    EXPECT_TRUE(out >= 0.0f && out <= 1.0f);
    o.lod_bias = 100;
    EXPECT_EQ(sample(p, 0.5f, 0.5f, rotated(4, 4, 0.3f, 256), o, &out), float(p.size() - 1));
    EXPECT_NEAR(out, 0.5f, 1e-5f);
    // An infinite footprint is the coarsest level, as trilinear's.
    o.lod_bias = 0;
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(sample(p, 0.5f, 0.5f, Footprint{inf, 0, 0, inf}, o, &out), float(p.size() - 1));
}

// The same across a tile's top edge: a 1 x 2 set (tile (0, 1) above (0, 0),
// as texture space's t runs up and memory's rows down) against the whole.
TEST(Ewa, AUdimSetReadsAcrossItsTopEdge) {
    const TwoTiles two(texkit_test::noise_image(64, 128, 1, 9), false);
    const UdimPyramids& set = two.set;
    const Pyramid& big = two.big;
    const SampleOptions o = ewa_options(Wrap::Clamp);
    for (float t : {0.9f, 0.98f, 1.0f, 1.03f, 1.2f})
        for (float a : {1.0f, 4.0f, 9.0f}) {
            const Footprint tile_fp = rotated(a, a / 3.0f, 1.1f, 64);
            const Footprint big_fp{tile_fp.dsdx, tile_fp.dtdx / 2, tile_fp.dsdy, tile_fp.dtdy / 2};
            float u, b;
            EXPECT_NEAR(sample(set, 0.5f, t, tile_fp, o, &u), sample(big, 0.5f, t / 2, big_fp, o, &b), 1e-4f);
            EXPECT_NEAR(u, b, 1e-4f) << t << " " << a;
        }
}
