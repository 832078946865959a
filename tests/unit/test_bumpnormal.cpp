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
