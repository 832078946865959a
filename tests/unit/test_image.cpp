#include "texkit/core/error.h"
#include "texkit/core/image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace texkit;

TEST(Image, LayoutAndDefaults) {
    Image img(3, 2, 4);
    EXPECT_EQ(img.nvalues(), 24u);
    EXPECT_EQ(img.alpha_channel, 3);
    EXPECT_EQ(img.channelnames, (std::vector<std::string>{"R", "G", "B", "A"}));
    img.at(2, 1)[1] = 5.0f;
    EXPECT_EQ(img.pixels[(1 * 3 + 2) * 4 + 1], 5.0f);
    EXPECT_EQ(Image(1, 1, 1).alpha_channel, -1);
    EXPECT_EQ(default_channel_names(2), (std::vector<std::string>{"Y", "A"}));
}

TEST(Image, PremultiplyRoundTrip) {
    Image img(2, 1, 4);
    img.pixels = {1.0f, 0.5f, 0.25f, 0.5f, 0.3f, 0.3f, 0.3f, 0.0f};
    premultiply(img);
    EXPECT_FLOAT_EQ(img.pixels[0], 0.5f);
    EXPECT_FLOAT_EQ(img.pixels[3], 0.5f);
    EXPECT_FLOAT_EQ(img.pixels[4], 0.0f);
    unpremultiply(img);
    EXPECT_FLOAT_EQ(img.pixels[0], 1.0f);
    EXPECT_FLOAT_EQ(img.pixels[2], 0.25f);
}

TEST(Image, FindsNonFiniteValuesAndTheFirstPosition) {
    Image img(4, 3, 2);
    EXPECT_EQ(find_nonfinite(img).count, 0u);
    img.at(2, 1)[1] = std::numeric_limits<float>::quiet_NaN();
    img.at(3, 2)[0] = std::numeric_limits<float>::infinity();
    NonFinite r = find_nonfinite(img);
    EXPECT_EQ(r.count, 2u);
    EXPECT_EQ(r.x, 2);
    EXPECT_EQ(r.y, 1);
    EXPECT_EQ(r.c, 1);
}

// Issue 21 (item 13): each channel's own range, and values put back in it.
TEST(Image, ChannelRangeAndClampToIt) {
    Image img(2, 2, 2);
    img.pixels = {0.5f, -0.0003f, 2000.0f, 0.1f, 0.25f, 0.0f, 1.0f, 0.2f};
    const ChannelRange r = channel_range(img);
    ASSERT_EQ(r.lo.size(), 2u);
    EXPECT_EQ(r.lo[0], 0.25f);
    EXPECT_EQ(r.hi[0], 2000.0f);
    EXPECT_EQ(r.lo[1], -0.0003f);
    EXPECT_EQ(r.hi[1], 0.2f);
    Image level(1, 2, 2);
    level.pixels = {-27.9f, -27.9f, 2100.0f, 0.15f};
    EXPECT_EQ(clamp_to_range(level, r), 3u);
    EXPECT_EQ(std::vector<float>(level.pixels.begin(), level.pixels.end()),
              (std::vector<float>{0.25f, -0.0003f, 2000.0f, 0.15f}));
    EXPECT_EQ(clamp_to_range(level, ChannelRange{}), 0u);
}

TEST(Image, FixNanBlackAndBox3) {
    Image img(3, 3, 1);
    for (int i = 0; i < 9; ++i)
        img.pixels[i] = float(i);
    img.at(1, 1)[0] = std::numeric_limits<float>::quiet_NaN();
    Image b = img;
    EXPECT_EQ(fix_nonfinite(b, FixNan::Black), 1u);
    EXPECT_EQ(b.at(1, 1)[0], 0.0f);
    Image c = img;
    EXPECT_EQ(fix_nonfinite(c, FixNan::Box3), 1u);
    EXPECT_FLOAT_EQ(c.at(1, 1)[0], (0 + 1 + 2 + 3 + 5 + 6 + 7 + 8) / 8.0f);
    EXPECT_EQ(find_nonfinite(c).count, 0u);
    EXPECT_THROW(parse_fixnan("zero"), UsageError);
}
