// MipCascade (imaging/cascade.h): a pyramid made band by band. Its box
// levels against a direct box filter of level 0 (the mean of each 2^k x 2^k
// block), every level against the in-memory pyramid bit for bit whatever
// the bands, each row handed out once, the rows of level 0 checked, and
// the clamp range applied.
#include "texkit/imaging/cascade.h"
#include "texkit/core/error.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace texkit;

namespace {

// Puts the rows handed out back into images, one a level, and counts how
// often each row came and the most rows of a level held at once.
class Collect final : public CascadeSink {
public:
    Collect(const std::vector<LevelSize>& sizes, int nchannels) {
        for (const LevelSize& s : sizes) {
            levels.emplace_back(s.width, s.height, nchannels);
            seen.emplace_back(size_t(s.height), 0);
        }
    }
    void put_rows(const LevelRows& r) override {
        EXPECT_TRUE(std::is_sorted(r.ys.begin(), r.ys.end())) << "level " << r.level;
        ASSERT_EQ(r.ys.size(), r.rows.size());
        Image& img = levels[size_t(r.level)];
        EXPECT_EQ(r.width, img.width);
        EXPECT_EQ(r.nchannels, img.nchannels);
        for (size_t i = 0; i < r.ys.size(); ++i) {
            ASSERT_EQ(r.rows[i].size(), size_t(img.width) * size_t(img.nchannels));
            std::copy(r.rows[i].begin(), r.rows[i].end(), img.row(r.ys[i]));
            ++seen[size_t(r.level)][size_t(r.ys[i])];
        }
    }
    std::vector<Image> levels;
    std::vector<std::vector<int>> seen;  // level -> row -> times handed out
};

// Runs the cascade on img in bands of band rows.
Collect cascade(const Image& img, FilterKind f, WrapModes wrap, int band) {
    const std::vector<LevelSize> sizes = level_sizes(img.width, img.height);
    Collect sink(sizes, img.nchannels);
    MipCascade c(sizes, img.nchannels, f, wrap, ChannelRange{}, sink, 2);
    for (int y = 0; y < img.height; y += band)
        c.push_level0(y, std::min(img.height, y + band), img.row(y));
    c.finish();
    return sink;
}

}  // namespace

// A 16 x 8 box pyramid: level k's texel (x, y) is the mean of level 0's
// 2^k x 2^k block at (2^k x, 2^k y), summed here directly from level 0.
TEST(Cascade, BoxLevelsAreTheMeansOfLevel0sBlocks) {
    const Image img = texkit_test::noise_image(16, 8, 2, 3);
    const Collect got = cascade(img, FilterKind::Box, {Wrap::Clamp, Wrap::Clamp}, 3);
    ASSERT_EQ(got.levels.size(), 5u);  // 16x8, 8x4, 4x2, 2x1, 1x1
    for (size_t k = 1; k < got.levels.size(); ++k) {
        const Image& lvl = got.levels[k];
        const int bw = img.width / lvl.width, bh = img.height / lvl.height;  // (1x1: the whole)
        for (int y = 0; y < lvl.height; ++y)
            for (int x = 0; x < lvl.width; ++x)
                for (int c = 0; c < 2; ++c) {
                    double sum = 0;
                    for (int j = 0; j < bh; ++j)
                        for (int i = 0; i < bw; ++i)
                            sum += img.at(x * bw + i, y * bh + j)[c];
                    EXPECT_NEAR(lvl.at(x, y)[c], sum / (bw * bh), 1e-6)
                        << "level " << k << " texel " << x << "," << y << " channel " << c;
                }
    }
}

// Whatever the bands (one row, a few, all at once) and the filter and wrap,
// the levels are build_pyramid's, bit for bit, and every row of every
// level comes out exactly once (periodic wrap makes the first rows of a
// level wait for the last rows of the one above).
TEST(Cascade, LevelsAreTheInMemoryPyramidsWhateverTheBands) {
    const Image img = texkit_test::noise_image(45, 30, 3, 8);
    for (FilterKind f : {FilterKind::Box, FilterKind::Mitchell, FilterKind::Lanczos3})
        for (Wrap w : {Wrap::Clamp, Wrap::Periodic, Wrap::Mirror}) {
            MipOptions o;
            o.filter = f;
            o.wrap = {w, w};
            const Pyramid want = build_pyramid(img, o);
            for (int band : {1, 7, 30}) {
                const Collect got = cascade(img, f, {w, w}, band);
                ASSERT_EQ(got.levels.size(), want.size());
                for (size_t k = 1; k < want.size(); ++k) {
                    EXPECT_EQ(got.levels[k].pixels, want[k].pixels)
                        << to_string(f) << " " << to_string(w) << " bands of " << band << ", level " << k;
                    for (int n : got.seen[k])
                        ASSERT_EQ(n, 1) << "level " << k << ": a row handed out " << n << " times";
                }
            }
        }
}

// A single-level pyramid has nothing to make; level 0's rows are not the
// sink's (the caller writes them).
TEST(Cascade, OneLevelHandsOutNothing) {
    const Image img = texkit_test::noise_image(1, 1, 1);
    const Collect got = cascade(img, FilterKind::Box, {}, 1);
    ASSERT_EQ(got.levels.size(), 1u);
    EXPECT_EQ(got.seen[0][0], 0);
}

// finish() says when level 0 stopped short, and bands out of order are
// refused.
TEST(Cascade, FinishChecksEveryRowCameOut) {
    const Image img = texkit_test::noise_image(8, 8, 1);
    const std::vector<LevelSize> sizes = level_sizes(8, 8);
    Collect sink(sizes, 1);
    MipCascade c(sizes, 1, FilterKind::Box, {}, ChannelRange{}, sink);
    c.push_level0(0, 4, img.row(0));
    EXPECT_THROW(c.finish(), Error);
    EXPECT_THROW(c.push_level0(5, 8, img.row(5)), Error);  // rows 4.. expected
    c.push_level0(4, 8, img.row(4));
    EXPECT_NO_THROW(c.finish());
}

// A clamp range is applied to every level: Lanczos rings a step below 0
// and above 1, the clamped cascade does not.
TEST(Cascade, LevelsAreClampedToTheRange) {
    Image img(32, 32, 1);
    for (int y = 0; y < 32; ++y)
        for (int x = 16; x < 32; ++x)
            img.at(x, y)[0] = 1;
    const std::vector<LevelSize> sizes = level_sizes(32, 32);
    ChannelRange range;
    range.lo = {0};
    range.hi = {1};
    for (bool clamped : {false, true}) {
        Collect sink(sizes, 1);
        MipCascade c(sizes, 1, FilterKind::Lanczos3, {}, clamped ? range : ChannelRange{}, sink);
        c.push_level0(0, 32, img.row(0));
        c.finish();
        float lo = 0, hi = 1;
        for (size_t k = 1; k < sink.levels.size(); ++k)
            for (float v : sink.levels[k].pixels)
                lo = std::min(lo, v), hi = std::max(hi, v);
        if (clamped) {
            EXPECT_EQ(lo, 0.0f);
            EXPECT_EQ(hi, 1.0f);
        } else {
            EXPECT_LT(lo, -0.01f) << "no ringing to clamp: the test shows nothing";
            EXPECT_GT(hi, 1.01f);
        }
    }
}
