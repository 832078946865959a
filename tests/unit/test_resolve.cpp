// The resolve stage (render/resolve.h): the sample buffer, n x n samples to
// a pixel per AOV, coverage as alpha, and the miplevel heat map.
#include "texkit/render/resolve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace texkit;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

std::vector<float> values(const Image& img) { return std::vector<float>(img.pixels.begin(), img.pixels.end()); }

// A 2 x 2-sample image of one pixel holding v (one channel).
Image four_samples(float a, float b, float c, float d) {
    Image img(2, 2, 1);
    img.at(0, 0)[0] = a, img.at(1, 0)[0] = b, img.at(0, 1)[0] = c, img.at(1, 1)[0] = d;
    return img;
}

}  // namespace

// Cleared rows hold the AOV's background and an infinite z-buffer; the
// channels are named for the AOV.
TEST(Resolve, SampleBufferClearsToEachAovsBackground) {
    struct Case {
        Aov aov;
        int channels;
        float clear0;
        const char* name0;
    };
    const Case cases[] = {{Aov::Beauty, 3, 0.25f, "R"},
                          {Aov::Depth, 1, kInf, "Z"},
                          {Aov::Uv, 2, 0.0f, "s"},
                          {Aov::MipLevel, 1, kLodNothing, "Y"}};
    for (const Case& c : cases) {
        SampleBuffer buf(5, 7, c.aov, Imath::V3f(0.25f, 0.5f, 0.75f));
        ASSERT_EQ(buf.samples.nchannels, c.channels);
        EXPECT_EQ(buf.samples.channelnames[0], c.name0);
        buf.clear_rows(2, 4);
        for (int y = 2; y <= 4; ++y)
            for (int x = 0; x < 5; ++x) {
                ASSERT_EQ(buf.depth(x, y), kInf);
                ASSERT_EQ(buf.samples.at(x, y)[0], c.clear0) << int(c.aov);
                if (c.aov == Aov::Beauty) {
                    ASSERT_EQ(buf.samples.at(x, y)[2], 0.75f);
                }
            }
    }
}

// Known sample sets: beauty is the mean; depth the nearest (a mean across
// an edge would be a depth where nothing is); miplevel the mean of the
// textured samples, else "untextured" where a surface was drawn, else
// "nothing".
TEST(Resolve, KnownSamplesGiveTheKnownPixel) {
    EXPECT_EQ(values(resolve(four_samples(0, 1, 2, 5), 2, Aov::Beauty)), std::vector<float>{2.0f});
    EXPECT_EQ(values(resolve(four_samples(3, 1, kInf, 2), 2, Aov::Depth)), std::vector<float>{1.0f});
    EXPECT_EQ(values(resolve(four_samples(kInf, kInf, kInf, kInf), 2, Aov::Depth)), std::vector<float>{kInf});
    EXPECT_EQ(values(resolve(four_samples(kLodNothing, 2, 3, kLodUntextured), 2, Aov::MipLevel)),
              std::vector<float>{2.5f});
    EXPECT_EQ(values(resolve(four_samples(kLodNothing, kLodUntextured, kLodNothing, kLodNothing), 2, Aov::MipLevel)),
              std::vector<float>{kLodUntextured});
    EXPECT_EQ(values(resolve(four_samples(kLodNothing, kLodNothing, kLodNothing, kLodNothing), 2, Aov::MipLevel)),
              std::vector<float>{kLodNothing});
    // Each channel on its own, each pixel its own samples.
    Image uv(4, 2, 2);
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 2; ++y)
            uv.at(x, y)[0] = float(x), uv.at(x, y)[1] = float(10 * y);
    const Image px = resolve(uv, 2, Aov::Uv);
    ASSERT_EQ(px.width, 2);
    ASSERT_EQ(px.height, 1);
    EXPECT_EQ(values(px), (std::vector<float>{0.5f, 5.0f, 2.5f, 5.0f}));
    // One sample a pixel: the samples are the pixels.
    const Image one = four_samples(1, 2, 3, 4);
    EXPECT_EQ(values(resolve(one, 1, Aov::Beauty)), values(one));
}

// Coverage: 1 where something was drawn (finite depth) or everywhere on an
// opaque background; with_alpha appends it as the alpha channel.
TEST(Resolve, CoverageBecomesAlpha) {
    SampleBuffer buf(3, 2, Aov::Beauty, Imath::V3f(0, 0, 0));
    buf.clear_rows(0, 1);
    buf.depth(1, 0) = 0.5f;
    buf.depth(2, 1) = 0.0f;
    const Image cov = sample_coverage(buf, false, 2);
    EXPECT_EQ(values(cov), (std::vector<float>{0, 1, 0, 0, 0, 1}));
    EXPECT_EQ(values(sample_coverage(buf, true)), std::vector<float>(6, 1.0f));
    Image rgb(3, 2, 3);
    for (size_t i = 0; i < rgb.pixels.size(); ++i)
        rgb.pixels[i] = float(i);
    rgb.channelnames = {"R", "G", "B"};
    const Image rgba = with_alpha(rgb, cov, 2);
    ASSERT_EQ(rgba.nchannels, 4);
    EXPECT_EQ(rgba.alpha_channel, 3);
    EXPECT_EQ(rgba.channelnames, (std::vector<std::string>{"R", "G", "B", "A"}));
    EXPECT_EQ(rgba.at(1, 0)[0], 3.0f);
    EXPECT_EQ(rgba.at(1, 0)[2], 5.0f);
    EXPECT_EQ(rgba.at(1, 0)[3], 1.0f);
    EXPECT_EQ(rgba.at(0, 1)[3], 0.0f);
}

// The heat map: level 0 blue, 1 cyan, 2 green, blended between; 7 and up
// white; grey where a surface has no colour texture; black where nothing
// was drawn.
TEST(Resolve, HeatMapColoursTheLevels) {
    Image lod(6, 1, 1);
    lod.pixels = {0.0f, 1.0f, 1.5f, 9.0f, kLodUntextured, kLodNothing};
    const Image h = miplevel_heatmap(lod);
    ASSERT_EQ(h.nchannels, 3);
    auto rgb = [&](int x) { return std::vector<float>(h.at(x, 0), h.at(x, 0) + 3); };
    EXPECT_EQ(rgb(0), (std::vector<float>{0, 0, 1}));
    EXPECT_EQ(rgb(1), (std::vector<float>{0, 1, 1}));
    EXPECT_EQ(rgb(2), (std::vector<float>{0, 1, 0.5f}));
    EXPECT_EQ(rgb(3), (std::vector<float>{1, 1, 1}));
    EXPECT_EQ(rgb(4), (std::vector<float>{0.3f, 0.3f, 0.3f}));
    EXPECT_EQ(rgb(5), (std::vector<float>{0, 0, 0}));
}

// The legend: a band along the bottom left on a picture large enough for
// it, the rest of the picture untouched; none on a small one.
TEST(Resolve, HeatMapLegendOnlyWhereItFits) {
    Image lod(200, 120, 1);
    for (float& v : lod.pixels)
        v = 3.0f;  // yellow everywhere
    const Image plain = miplevel_heatmap(lod), legend = miplevel_heatmap(lod, true);
    int changed = 0;
    for (int y = 0; y < lod.height; ++y)
        for (int x = 0; x < lod.width; ++x) {
            const bool differs = plain.at(x, y)[2] != legend.at(x, y)[2] || plain.at(x, y)[0] != legend.at(x, y)[0];
            changed += differs;
            if (differs) {
                ASSERT_TRUE(y >= lod.height - 12 && x < 100) << x << "," << y;  // the band: 9 cells of 8
            }
        }
    EXPECT_GT(changed, 500);
    Image small(20, 20, 1);
    EXPECT_EQ(miplevel_heatmap(small, true).pixels, miplevel_heatmap(small).pixels);
}
