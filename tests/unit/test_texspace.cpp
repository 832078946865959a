// core/texspace.h: texture space, texel centres, memory rows, (s,t,p,q).
#include "texkit/core/texspace.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(TexSpace, TexelCentresRoundTripAndTRunsUp) {
    const int w = 8, h = 4;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float s, t, fx, fy;
            texel_to_st(x, y, w, h, s, t);
            st_to_texel(s, t, w, h, fx, fy);
            EXPECT_FLOAT_EQ(fx, float(x));
            EXPECT_FLOAT_EQ(fy, float(y));
        }
    float s, t;
    texel_to_st(0, 0, w, h, s, t);  // memory row 0 is the TOP row
    EXPECT_FLOAT_EQ(s, 0.5f / w);
    EXPECT_FLOAT_EQ(t, 1.0f - 0.5f / h);
    float x, y;
    st_to_texel(0, 0, w, h, x, y);  // (0,0) is the bottom-left corner
    EXPECT_FLOAT_EQ(x, -0.5f);
    EXPECT_FLOAT_EQ(y, h - 0.5f);
}

TEST(TexSpace, ProjectDividesByQ) {
    TexCoord4 c{1.0f, 0.5f, 0.0f, 2.0f};
    float s, t;
    project(c, s, t);
    EXPECT_FLOAT_EQ(s, 0.5f);
    EXPECT_FLOAT_EQ(t, 0.25f);
    float ss, tt;
    texel_to_st(0, 0, 4, 2, ss, tt);
    EXPECT_FLOAT_EQ(ss, 0.125f);
    EXPECT_FLOAT_EQ(tt, 0.75f);
    project(TexCoord4{0.3f, 0.6f}, s, t);  // q defaults to 1
    EXPECT_FLOAT_EQ(s, 0.3f);
    EXPECT_FLOAT_EQ(t, 0.6f);
}
