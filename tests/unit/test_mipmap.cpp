#include "helpers.h"
#include "texkit/core/error.h"
#include "texkit/imaging/mipmap.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace texkit;

TEST(MipLevels, PowerOfTwo) {
    auto s = level_sizes(512, 512);
    ASSERT_EQ(s.size(), 10u);  // 512 .. 1: the chapter's levels i = 1..10
    EXPECT_EQ(s[2], (LevelSize{128, 128}));
    EXPECT_EQ(s[9], (LevelSize{1, 1}));
}

TEST(MipLevels, NonPowerOfTwoRoundsDown) {
    auto s = level_sizes(5, 3);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0], (LevelSize{5, 3}));
    EXPECT_EQ(s[1], (LevelSize{2, 1}));
    EXPECT_EQ(s[2], (LevelSize{1, 1}));
    auto t = level_sizes(640, 480);
    EXPECT_EQ(t.size(), 10u);
    EXPECT_EQ(t[1], (LevelSize{320, 240}));
    EXPECT_EQ(t[7], (LevelSize{5, 3}));
    EXPECT_EQ(t[8], (LevelSize{2, 1}));
}

TEST(MipLevels, OneByNAndNByOne) {
    auto s = level_sizes(1, 8);
    ASSERT_EQ(s.size(), 4u);
    EXPECT_EQ(s[1], (LevelSize{1, 4}));
    EXPECT_EQ(s[3], (LevelSize{1, 1}));
    auto t = level_sizes(7, 1);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[1], (LevelSize{3, 1}));
    EXPECT_EQ(level_sizes(1, 1).size(), 1u);
    EXPECT_TRUE(level_sizes(0, 4).empty());
}

TEST(Pyramid, BoxLevelsAreExactAverages) {
    Image img = texkit_test::noise_image(16, 16, 3, 5);
    MipOptions o;
    o.filter = FilterKind::Box;
    o.wrap = {Wrap::Clamp, Wrap::Clamp};
    Pyramid p = build_pyramid(img, o);
    ASSERT_EQ(p.size(), 5u);
    // The last level is the mean of the whole image.
    for (int c = 0; c < 3; ++c) {
        double sum = 0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                sum += img.at(x, y)[c];
        EXPECT_NEAR(p[4].at(0, 0)[c], sum / 256.0, 1e-5);
    }
    // Level 2 texel (1, 2) is the mean of the 4x4 block it covers.
    double block = 0;
    for (int y = 8; y < 12; ++y)
        for (int x = 4; x < 8; ++x)
            block += img.at(x, y)[0];
    EXPECT_NEAR(p[2].at(1, 2)[0], block / 16.0, 1e-5);
}

TEST(Pyramid, Level0AndPreviousAgreeForBoxAndDifferForSharpFilters) {
    Image img = texkit_test::noise_image(32, 32, 1, 9);
    MipOptions a, b;
    a.filter = b.filter = FilterKind::Box;
    a.wrap = b.wrap = {Wrap::Periodic, Wrap::Periodic};
    b.source = MipSource::Level0;
    Pyramid pa = build_pyramid(img, a), pb = build_pyramid(img, b);
    for (size_t k = 0; k < pa.size(); ++k)
        for (size_t i = 0; i < pa[k].pixels.size(); ++i)
            ASSERT_NEAR(pa[k].pixels[i], pb[k].pixels[i], 1e-5);
    a.filter = b.filter = FilterKind::Lanczos3;
    pa = build_pyramid(img, a);
    pb = build_pyramid(img, b);
    double diff = 0;
    for (size_t i = 0; i < pa[3].pixels.size(); ++i)
        diff += std::abs(pa[3].pixels[i] - pb[3].pixels[i]);
    EXPECT_GT(diff, 1e-4);
}

TEST(Pyramid, PeriodicStaysTileableAtEveryLevel) {
    // A tileable texture shifted by 2^k texels gives every level k' <= k
    // shifted by 2^(k-k'), with wrap-around: no seam appears at any level.
    Image img = texkit_test::noise_image(32, 32, 1, 4);
    Image shifted(32, 32, 1);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            shifted.at((x + 8) % 32, (y + 8) % 32)[0] = img.at(x, y)[0];
    MipOptions o;
    o.filter = FilterKind::Kaiser;
    o.wrap = {Wrap::Periodic, Wrap::Periodic};
    Pyramid a = build_pyramid(img, o), b = build_pyramid(shifted, o);
    for (int k = 1; k <= 3; ++k) {
        const int n = 32 >> k, sh = 8 >> k;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                ASSERT_NEAR(b[k].at((x + sh) % n, (y + sh) % n)[0], a[k].at(x, y)[0], 1e-5)
                    << "level " << k;
    }
}

TEST(Pyramid, NormalMapLevelsStayUnitLength) {
    // Random unit normals in the upper hemisphere, encoded N/2 + 1/2.
    Image img = texkit_test::noise_image(16, 8, 3, 2);
    for (size_t i = 0; i < img.npixels(); ++i) {
        float* p = img.pixels.data() + 3 * i;
        double x = 2 * p[0] - 1, y = 2 * p[1] - 1, z = 0.2 + p[2];
        double l = std::sqrt(x * x + y * y + z * z);
        p[0] = float(x / l * 0.5 + 0.5);
        p[1] = float(y / l * 0.5 + 0.5);
        p[2] = float(z / l * 0.5 + 0.5);
    }
    MipOptions o;
    o.normal_map = true;
    o.wrap = {Wrap::Periodic, Wrap::Periodic};
    Pyramid p = build_pyramid(img, o);
    for (const auto& l : p)
        for (size_t i = 0; i < l.npixels(); ++i) {
            const float* q = l.pixels.data() + 3 * i;
            double x = 2 * q[0] - 1, y = 2 * q[1] - 1, z = 2 * q[2] - 1;
            ASSERT_NEAR(std::sqrt(x * x + y * y + z * z), 1.0, 1e-5);
        }
    // The plain average would be shorter than 1: renormalising did something.
    MipOptions plain = o;
    plain.normal_map = false;
    Pyramid q = build_pyramid(img, plain);
    const float* last = q.back().pixels.data();
    double x = 2 * last[0] - 1, y = 2 * last[1] - 1, z = 2 * last[2] - 1;
    EXPECT_LT(std::sqrt(x * x + y * y + z * z), 0.99);
}

TEST(Pyramid, ProgressIsCalledForEveryLevel) {
    Image img(8, 4, 1);
    int calls = 0, last_total = 0;
    build_pyramid(img, MipOptions{}, [&](int done, int total) {
        ++calls;
        last_total = total;
        EXPECT_EQ(done, calls);
    });
    EXPECT_EQ(calls, 4);
    EXPECT_EQ(last_total, 4);
}

TEST(Pyramid, OptionsPrintAndCompare) {
    MipOptions a, b;
    EXPECT_TRUE(a == b);
    b.wrap.t = Wrap::Mirror;
    EXPECT_FALSE(a == b);
    EXPECT_EQ(b.to_string(), "filter=mitchell source=previous wrap=black,mirror normalmap=0");
    EXPECT_EQ(parse_mipsource("level0"), MipSource::Level0);
    EXPECT_THROW(parse_mipsource("chain"), UsageError);
}

TEST(Pyramid, BlackWrapDoesNotDarkenTheBorders) {
    // Black is what a lookup returns outside [0,1]^2; inside, every level of
    // a constant texture stays that constant, whatever the filter.
    Image img(20, 12, 1);
    std::fill(img.pixels.begin(), img.pixels.end(), 0.5f);
    for (FilterKind f : {FilterKind::Lanczos3, FilterKind::Mitchell, FilterKind::Gaussian}) {
        MipOptions o;
        o.filter = f;
        o.wrap = {Wrap::Black, Wrap::Black};
        for (const auto& l : build_pyramid(img, o))
            for (float v : l.pixels)
                ASSERT_NEAR(v, 0.5f, 1e-5) << to_string(f);
    }
    EXPECT_EQ(filter_wrap({Wrap::Black, Wrap::Mirror}).s, Wrap::Clamp);
    EXPECT_EQ(filter_wrap({Wrap::Black, Wrap::Mirror}).t, Wrap::Mirror);
}
