#include "helpers.h"
#include "texkit/core/error.h"
#include "texkit/imaging/filter.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace texkit;

namespace {
const FilterKind kAll[] = {FilterKind::Box,        FilterKind::Triangle, FilterKind::Gaussian,
                           FilterKind::Mitchell,   FilterKind::CatmullRom,
                           FilterKind::Lanczos3,   FilterKind::Kaiser};
}

TEST(Filter, ParseAndPrintRoundTrip) {
    for (FilterKind f : kAll)
        EXPECT_EQ(parse_filter(to_string(f)), f);
    EXPECT_THROW(parse_filter("sinc"), UsageError);
}

TEST(Filter, KernelsPeakAtZeroAndVanishPastTheirRadius) {
    for (FilterKind f : kAll) {
        EXPECT_GT(filter_eval(f, 0.0f), 0.0f) << to_string(f);
        EXPECT_EQ(filter_eval(f, filter_radius(f) + 0.01f), 0.0f) << to_string(f);
        EXPECT_FLOAT_EQ(filter_eval(f, 0.3f), filter_eval(f, -0.3f)) << to_string(f);
    }
    // Interpolating kernels are 1 at 0 and 0 at the other integers.
    for (FilterKind f : {FilterKind::CatmullRom, FilterKind::Lanczos3, FilterKind::Kaiser}) {
        EXPECT_NEAR(filter_eval(f, 0.0f), 1.0f, 1e-6) << to_string(f);
        EXPECT_NEAR(filter_eval(f, 1.0f), 0.0f, 1e-6) << to_string(f);
        EXPECT_NEAR(filter_eval(f, 2.0f), 0.0f, 1e-6) << to_string(f);
    }
    EXPECT_NEAR(filter_eval(FilterKind::Mitchell, 0.0f), 8.0f / 9.0f, 1e-6);
}

TEST(Filter, WeightsSumToOneForEveryFilterRatioAndWrap) {
    for (FilterKind f : kAll)
        for (auto [nin, nout] : {std::pair{64, 32}, {37, 18}, {5, 2}, {3, 1}, {8, 1},
                                 {16, 40}, {1, 1}, {7, 7}})
            for (Wrap w : {Wrap::Clamp, Wrap::Periodic, Wrap::Mirror}) {
                AxisWeights aw = axis_weights(f, nin, nout, w);
                ASSERT_EQ(int(aw.offset.size()), nout + 1);
                for (int i = 0; i < nout; ++i) {
                    double sum = 0;
                    for (int k = aw.offset[i]; k < aw.offset[i + 1]; ++k) {
                        sum += aw.weight[k];
                        EXPECT_GE(aw.index[k], 0);
                        EXPECT_LT(aw.index[k], nin);
                    }
                    EXPECT_NEAR(sum, 1.0, 1e-5)
                        << to_string(f) << " " << nin << "->" << nout << " i=" << i;
                }
            }
}

TEST(Filter, BlackWrapLosesTheWeightOfOutsideTexels) {
    // A constant 1 image shrunk with a wide filter darkens at a black border
    // and nowhere else.
    AxisWeights aw = axis_weights(FilterKind::Lanczos3, 16, 8, Wrap::Black);
    double edge = 0, mid = 0;
    for (int k = aw.offset[0]; k < aw.offset[1]; ++k)
        edge += aw.weight[k];
    for (int k = aw.offset[4]; k < aw.offset[5]; ++k)
        mid += aw.weight[k];
    EXPECT_LT(edge, 0.999);
    EXPECT_NEAR(mid, 1.0, 1e-5);
}

TEST(Filter, BoxHalvingIsTheExact2x2Average) {
    Image img = texkit_test::noise_image(8, 6, 2);
    Image half = resample(img, 4, 3, FilterKind::Box, {Wrap::Clamp, Wrap::Clamp});
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x)
            for (int c = 0; c < 2; ++c) {
                float expect = (img.at(2 * x, 2 * y)[c] + img.at(2 * x + 1, 2 * y)[c] +
                                img.at(2 * x, 2 * y + 1)[c] + img.at(2 * x + 1, 2 * y + 1)[c]) /
                               4.0f;
                EXPECT_NEAR(half.at(x, y)[c], expect, 1e-6);
            }
}

// Issue 21 (item 8): a box halving sums as maketx does, the mean of the two
// row pairs' means, to the bit (in another order a float ulp above 8 is
// already more than idiff's 1e-6).
TEST(Filter, BoxHalvingSumsAsMaketx) {
    Image img(64, 32, 3);
    uint32_t state = 12345;
    for (float& v : img.pixels) {
        state = state * 1664525u + 1013904223u;
        v = float(state >> 8) / float(1 << 24) * 5000.0f;
    }
    const Image out = resample(img, 32, 16, FilterKind::Box, {Wrap::Periodic, Wrap::Clamp});
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x)
            for (int c = 0; c < 3; ++c) {
                const float a = img.at(2 * x, 2 * y)[c], b = img.at(2 * x + 1, 2 * y)[c];
                const float d = img.at(2 * x, 2 * y + 1)[c], e = img.at(2 * x + 1, 2 * y + 1)[c];
                const float s0 = 0.5f * (a + b), s1 = 0.5f * (d + e);
                ASSERT_EQ(out.at(x, y)[c], 0.5f * (s0 + s1)) << x << "," << y << "," << c;
            }
}

TEST(Filter, NonPowerOfTwoKeepsTexelCentresAligned) {
    // A ramp holding s at each texel must still hold s at each texel centre of
    // the smaller image (away from the clamped borders). A half-texel shift
    // would be off by 0.5/37 = 0.0135; what remains is the small error of
    // sampling a kernel at non-integer offsets of a step ramp (< 3e-4).
    Image ramp = texkit_test::ramp_s(37, 3);
    for (FilterKind f : {FilterKind::Box, FilterKind::Triangle, FilterKind::Gaussian,
                         FilterKind::Mitchell}) {
        Image out = resample(ramp, 18, 1, f, {Wrap::Clamp, Wrap::Clamp});
        for (int x = 3; x < 15; ++x)
            EXPECT_NEAR(out.at(x, 0)[0], (x + 0.5f) / 18.0f, 1e-3) << to_string(f) << " x=" << x;
    }
}

TEST(Filter, PeriodicResamplingCommutesWithAShift) {
    // Tileable in, tileable out: shifting the input by 2 texels shifts the
    // half-size output by exactly 1, wrapping around.
    Image img = texkit_test::noise_image(16, 12, 1, 7);
    Image shifted(16, 12, 1);
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 16; ++x)
            shifted.at((x + 2) % 16, y)[0] = img.at(x, y)[0];
    for (FilterKind f : {FilterKind::Box, FilterKind::Lanczos3, FilterKind::Kaiser}) {
        Image a = resample(img, 8, 6, f, {Wrap::Periodic, Wrap::Periodic});
        Image b = resample(shifted, 8, 6, f, {Wrap::Periodic, Wrap::Periodic});
        for (int y = 0; y < 6; ++y)
            for (int x = 0; x < 8; ++x)
                EXPECT_NEAR(b.at((x + 1) % 8, y)[0], a.at(x, y)[0], 1e-5) << to_string(f);
    }
}

TEST(Filter, MirrorAtTheBorderMatchesAMirroredImage) {
    // Mirror wrap must equal resampling the image with its reflection attached.
    Image img = texkit_test::noise_image(8, 1, 1, 3);
    Image wide(16, 1, 1);
    for (int x = 0; x < 8; ++x) {
        wide.at(x, 0)[0] = img.at(7 - x, 0)[0];
        wide.at(8 + x, 0)[0] = img.at(x, 0)[0];
    }
    Image a = resample(img, 4, 1, FilterKind::Triangle, {Wrap::Mirror, Wrap::Clamp});
    Image b = resample(wide, 8, 1, FilterKind::Triangle, {Wrap::Periodic, Wrap::Clamp});
    for (int x = 0; x < 4; ++x)
        EXPECT_NEAR(a.at(x, 0)[0], b.at(4 + x, 0)[0], 1e-6);
}

TEST(Filter, ResampleIsTheSameWhateverTheThreadCount) {
    Image img = texkit_test::noise_image(97, 61, 3, 11);
    Image a = resample(img, 40, 23, FilterKind::Lanczos3, {Wrap::Mirror, Wrap::Black}, 1);
    Image b = resample(img, 40, 23, FilterKind::Lanczos3, {Wrap::Mirror, Wrap::Black}, 2);
    Image c = resample(img, 40, 23, FilterKind::Lanczos3, {Wrap::Mirror, Wrap::Black}, 7);
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_EQ(a.pixels, c.pixels);
}
