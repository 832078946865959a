#include "texkit/core/error.h"
#include "texkit/ops/spheremap.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(Spheremap, ParsesViews) {
    ViewFrame f = parse_view("1,0,0");
    EXPECT_EQ(f.look, Imath::V3d(1, 0, 0));
    EXPECT_EQ(f.up, Imath::V3d(0, 1, 0));
    f = parse_view("0,-1,0:0,0,1");
    EXPECT_EQ(f.up, Imath::V3d(0, 0, 1));
    EXPECT_EQ(parse_view("").look, Imath::V3d(0, 0, -1));
    for (const char* bad : {"1,0", "1,0,0,0", "a,b,c", "0,1,0:0,2,0", "0,0,0", "1,0,0:"})
        EXPECT_THROW(parse_view(bad), UsageError) << bad;
}
