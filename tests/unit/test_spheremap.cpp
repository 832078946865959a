#include "texkit/error.h"
#include "texkit/spheremap.h"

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

TEST(Spheremap, DetectsLayouts) {
    OIIO::ImageSpec s(64, 32, 3, OIIO::TypeDesc::HALF);
    EXPECT_EQ(detect_layout(s, "a"), EnvLayout::LatLong);
    s = OIIO::ImageSpec(16, 96, 3, OIIO::TypeDesc::HALF);
    EXPECT_EQ(detect_layout(s, "a"), EnvLayout::Cube);
    s = OIIO::ImageSpec(32, 32, 3, OIIO::TypeDesc::HALF);
    EXPECT_EQ(detect_layout(s, "a"), EnvLayout::Sphere);
    s.attribute("textureformat", "LatLong Environment");  // the attribute wins
    EXPECT_EQ(detect_layout(s, "a"), EnvLayout::LatLong);
    s = OIIO::ImageSpec(50, 30, 3, OIIO::TypeDesc::HALF);
    EXPECT_THROW(detect_layout(s, "a"), Error);
}
