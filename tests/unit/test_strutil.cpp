// core/strutil.h: the string helpers every layer uses.
#include "texkit/core/strutil.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(StrUtil, PrefixesCaseAndFirstLines) {
    EXPECT_TRUE(starts_with("--completion=bash", "--completion"));
    EXPECT_FALSE(starts_with("--comp", "--completion"));
    EXPECT_TRUE(iequals("PNG", "png"));
    EXPECT_FALSE(iequals("png", "pn"));
    EXPECT_TRUE(istarts_with("OpenEXR file", "openexr"));
    EXPECT_EQ(first_line("first\nsecond"), "first");
    EXPECT_EQ(first_line(""), "unknown error");
    EXPECT_EQ(shortest(0.1), "0.1");
    EXPECT_EQ(shortest(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(shortest(0.1f), "0.1");
}
