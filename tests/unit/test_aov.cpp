// render/aov.h: the AOVs' words and channels.
#include "texkit/render/aov.h"

#include <gtest/gtest.h>

#include <string>

using namespace texkit;

TEST(Aov, WordsRoundTripAndChannelsMatchTheirValues) {
    for (const auto& w : kAovWords)
        EXPECT_EQ(parse_word(kAovWords, w.word, "--aov"), w.value) << w.word;
    EXPECT_EQ(std::string(word_of(kAovWords, Aov::MipLevel)), "miplevel");
    EXPECT_EQ(aov_channels(Aov::Beauty), 3);
    EXPECT_EQ(aov_channels(Aov::Normal), 3);
    EXPECT_EQ(aov_channels(Aov::Uv), 2);
    EXPECT_EQ(aov_channels(Aov::Depth), 1);
    EXPECT_EQ(aov_channels(Aov::MipLevel), 1);
    EXPECT_THROW(parse_word(kAovWords, "albedo", "--aov"), std::exception);
    // The two "no level" values differ from each other and from any level.
    EXPECT_NE(kLodNothing, kLodUntextured);
    EXPECT_LT(kLodNothing, 0.0f);
    EXPECT_LT(kLodUntextured, 0.0f);
}
