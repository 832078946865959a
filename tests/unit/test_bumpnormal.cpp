#include "texkit/bumpnormal.h"
#include "texkit/error.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(Bumpnormal, ParsesSizes) {
    EXPECT_EQ(parse_size("1024x512"), (LevelSize{1024, 512}));
    EXPECT_EQ(parse_size("1x1"), (LevelSize{1, 1}));
    for (const char* bad : {"", "x", "10", "10x", "x10", "0x10", "10x0", "-3x4", " 10x10",
                            "10x10 ", "10X10", "99999999999x1", "1.5x2"})
        EXPECT_THROW(parse_size(bad), UsageError) << bad;
}
