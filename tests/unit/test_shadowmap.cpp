// Shadow maps (shadow/shadowmap.h) against values worked by hand, on a
// 4 x 4 map whose light looks down -z with the identity for both matrices:
// screen x, y are world x, y (the map covers [-1, 1]^2, a texel 0.5 wide),
// and the depth of a point is -z. Every texel holds 2, but texel (1, 1)
// holds a blocker at 1; the receivers are at depth 1.5 unless said.
#include "texkit/shadow/shadowmap.h"

#include "texkit/core/error.h"
#include "texkit/io/oiioconvert.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>

using namespace texkit;
using Imath::V3d;

namespace {

ShadowView flat_view(float blocker = 1) {
    ShadowView v;
    v.depth = Image(4, 4, 1);
    for (float& d : v.depth.pixels)
        d = 2;
    v.depth.at(1, 1)[0] = blocker;
    v.to_camera = v.to_screen = v.from_screen = Imath::M44d();  // identity
    return v;
}

ShadowMap flat_map() {
    ShadowMap m;
    m.views.push_back(flat_view());
    return m;
}

// The world point whose memory position in the map is (fx, fy), at depth d:
// fx = (x + 1) / 2 * 4 - 0.5, fy = (1 - y) / 2 * 4 - 0.5.
V3d at_texel(double fx, double fy, double d = 1.5) { return V3d((fx + 0.5) / 2 - 1, 1 - (fy + 0.5) / 2, -d); }

double lit(const ShadowMap& m, const V3d& p, double bias = 0, double tan_theta = 0, double softness = 0) {
    ShadowQuery q;
    q.p = p;
    q.bias = bias;
    q.tan_theta = tan_theta;
    q.softness = softness;
    return m.visibility(q);
}

}  // namespace

// At a texel's centre the 2x2 filter is that texel alone; halfway between
// two it is their mean; a quarter of the way into the corner of four, the
// blocker's bilinear weight 0.75 x 0.75 is shadow.
TEST(ShadowMap, PercentageCloserFilteringOfTheTexels) {
    const ShadowMap m = flat_map();
    EXPECT_EQ(lit(m, at_texel(1, 1)), 0.0);
    EXPECT_EQ(lit(m, at_texel(2, 1)), 1.0);
    EXPECT_EQ(lit(m, at_texel(0, 3)), 1.0);
    EXPECT_DOUBLE_EQ(lit(m, at_texel(1.5, 1)), 0.5);
    EXPECT_DOUBLE_EQ(lit(m, at_texel(1, 0.5)), 0.5);
    EXPECT_NEAR(lit(m, at_texel(1.25, 1.25)), 1 - 0.75 * 0.75, 1e-12);
    // A receiver nearer the light than the blocker is lit.
    EXPECT_EQ(lit(m, at_texel(1, 1, 0.9)), 1.0);
}

// The constant bias, and the slope-scaled one: 1.5 texels (0.5 world units
// each) times the tangent, the tangent taken up to 10.
TEST(ShadowMap, BiasIsConstantPlusSlopeTimesTexels) {
    const ShadowMap m = flat_map();
    const V3d behind = at_texel(3, 3, 2.05);  // 0.05 behind the stored 2
    EXPECT_EQ(lit(m, behind), 0.0);
    EXPECT_EQ(lit(m, behind, 0.04), 0.0);
    EXPECT_EQ(lit(m, behind, 0.06), 1.0);
    const V3d far_behind = at_texel(3, 3, 2.5);  // 0.5 behind
    EXPECT_EQ(lit(m, far_behind, 0, 0.6), 0.0);  // bias 1.5 x 0.5 x 0.6 = 0.45
    EXPECT_EQ(lit(m, far_behind, 0, 0.7), 1.0);  // 0.525
    EXPECT_EQ(lit(m, at_texel(3, 3, 9.4), 0, 100), 1.0);  // 1.5 x 0.5 x 10 = 7.5
    EXPECT_EQ(lit(m, at_texel(3, 3, 9.6), 0, 100), 0.0);
}

// A softness of 1 texel: 3 x 3 bilinear lookups at offsets -2/3, 0, 2/3.
// Along one axis the blocker's weights are 1/3, 1, 1/3: shadow (5/9)^2.
TEST(ShadowMap, SoftnessAveragesASquareOfLookups) {
    const ShadowMap m = flat_map();
    EXPECT_NEAR(lit(m, at_texel(1, 1), 0, 0, 1), 1 - 25.0 / 81.0, 1e-12);
    EXPECT_NEAR(lit(m, at_texel(3, 3), 0, 0, 1), 1.0, 1e-12);
}

// Outside every view, or behind the light, a point is lit.
TEST(ShadowMap, OutsideTheMapIsLit) {
    const ShadowMap m = flat_map();
    EXPECT_EQ(lit(m, V3d(1.2, 0, -5)), 1.0);
    EXPECT_EQ(lit(m, V3d(0, -1.01, -5)), 1.0);
    ShadowMap none;
    EXPECT_EQ(lit(none, V3d(0, 0, -5)), 1.0);
    ShadowMap behind = flat_map();
    behind.views[0].to_screen[3][3] = -1;  // w = -1: behind the light
    EXPECT_EQ(lit(behind, at_texel(1, 1)), 1.0);
}

// Of overlapping views the one that sees the point nearest its centre is
// looked up: a second view shifted by 0.9 in x, whose blocker is elsewhere.
TEST(ShadowMap, TheViewNearestItsCentreIsTaken) {
    ShadowMap m = flat_map();
    m.views.push_back(flat_view(2));  // no blocker
    m.views[1].to_screen[3][0] = -0.9;  // screen x = world x - 0.9
    m.views[1].from_screen = m.views[1].to_screen.inverse();
    const V3d blocked = at_texel(1, 1);  // x = -0.25: view 0 at -0.25, view 1 at -1.15 (outside)
    EXPECT_EQ(locate(m, blocked).view, &m.views[0]);
    EXPECT_EQ(lit(m, blocked), 0.0);
    const V3d right(0.6, 0.25, -1.5);  // view 0 at 0.6, view 1 at -0.3
    const MapPoint p = locate(m, right);
    EXPECT_EQ(p.view, &m.views[1]);
    EXPECT_NEAR(p.x, (-0.3 + 1) / 2 * 4 - 0.5, 1e-12);
    EXPECT_NEAR(p.y, (1 - 0.25) / 2 * 4 - 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(p.depth, 1.5);
    EXPECT_NEAR(p.texel, 0.5, 1e-12);
    EXPECT_EQ(locate(m, V3d(3, 0, -1)).view, nullptr);
}

// p * M for a row vector: the translation is M's last row.
TEST(ShadowMap, RowTimesAppliesTheLastRowAsTranslation) {
    Imath::M44d m;
    m[3][0] = 2, m[3][1] = 3, m[3][2] = 4;
    m[0][1] = 10;  // x adds 10 x to y
    const Imath::V4d r = row_times(Imath::V4d(1, 1, 1, 1), m);
    EXPECT_EQ(r, Imath::V4d(3, 14, 5, 1));
}

// An area light's pieces: the min-depth pyramid, the blocker search and
// the disc of taps.
TEST(ShadowMap, MinDepthsBlockersAndDiscs) {
    ShadowMap m = flat_map();
    build_min_depths(m);
    const std::vector<Image>& mins = m.views[0].min_depths;
    ASSERT_EQ(mins.size(), 3u);  // 4x4, 2x2, 1x1
    EXPECT_EQ(mins[1].at(0, 0)[0], 1.0f);
    EXPECT_EQ(mins[1].at(1, 0)[0], 2.0f);
    EXPECT_EQ(mins[1].at(1, 1)[0], 2.0f);
    EXPECT_EQ(mins[2].at(0, 0)[0], 1.0f);

    const MapPoint blocked = locate(m, at_texel(1, 1));
    EXPECT_DOUBLE_EQ(blocked.x, 1);
    EXPECT_DOUBLE_EQ(blocked.y, 1);
    EXPECT_EQ(disc_pcf(blocked, 0, 0, 1, 0), 0.0);       // one tap: the texel
    EXPECT_EQ(mean_blocker_depth(blocked, 1.5, {0, 0}, 0, 1), 1.0);
    EXPECT_EQ(mean_blocker_depth(blocked, 1.5, {0, 0}, 1, 2), 1.0);  // taps at 1, 2: one blocker
    EXPECT_EQ(mean_blocker_depth(blocked, 0.5, {0, 0}, 1, 2), 0.0);  // none below a plane at 0.5
    EXPECT_FALSE(clear_of_blockers(blocked, 1, 1.5, {0, 0}));
    EXPECT_TRUE(clear_of_blockers(blocked, 1, 0.9, {0, 0}));  // the plane in front of the blocker
    const MapPoint open = locate(m, at_texel(3, 3));
    EXPECT_NEAR(disc_pcf(open, 0, 0.5, 8, 0.3), 1.0, 1e-12);
}

// EVSM: one depth's moments are exact, a receiver at that depth is lit and
// one far behind it is not; for the mean of two depths' moments a receiver
// at the farther is Chebyshev's 1/2, 1/3 after the light-bleeding reduction
// (1/2 - 1/4) / (3/4).
TEST(ShadowMap, EvsmMomentsAndTheirBound) {
    EvsmParams p;  // near 0, far 1, c+ 40, c- 5, bleed 0.25
    float m[4];
    evsm_moments(0.5, p, m);  // warped to 0: pos = 1, neg = -1
    EXPECT_EQ(m[0], -1.0f);
    EXPECT_EQ(m[1], 1.0f);
    EXPECT_EQ(m[2], 1.0f);
    EXPECT_EQ(m[3], 1.0f);
    EXPECT_EQ(evsm_visibility(m, 0.5, p), 1.0);
    EXPECT_EQ(evsm_visibility(m, 0.2, p), 1.0);
    EXPECT_EQ(evsm_visibility(m, 1.0, p), 0.0);
    float a[4], b[4], mean[4];
    evsm_moments(0.25, p, a);
    evsm_moments(0.75, p, b);
    for (int i = 0; i < 4; ++i)
        mean[i] = (a[i] + b[i]) / 2;
    EXPECT_NEAR(evsm_visibility(mean, 0.75, p), 1.0 / 3.0, 1e-5);
    p.bleed = 0;
    EXPECT_NEAR(evsm_visibility(mean, 0.75, p), 0.5, 1e-5);
}

// A depth file with its matrices reads as one view; a file without
// worldtoscreen is no shadow map, and the error names it.
TEST(ShadowMap, ReadsADepthFileWithItsMatrices) {
    const std::string dir = texkit_test::scratch("shadowmap_read");
    auto write = [](const std::string& path, bool matrices) {
        ImageSpec spec(4, 4, 1, TypeFloat);
        float cam[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -3, 1};
        const float screen[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        spec.attribute("worldtocamera", TypeMatrix44, cam);
        if (matrices)
            spec.attribute("worldtoscreen", TypeMatrix44, screen);
        const ShadowView v = flat_view();
        auto out = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(out && out->open(path, to_oiio(spec)));
        ASSERT_TRUE(out->write_image(OIIO::TypeFloat, v.depth.pixels.data()));
        ASSERT_TRUE(out->close());
    };
    write(dir + "/depth.exr", true);
    const ShadowMap m = read_shadow_map(dir + "/depth.exr", ColorConfig(""), ReadOptions{});
    EXPECT_FALSE(m.moments);
    ASSERT_EQ(m.views.size(), 1u);
    EXPECT_EQ(m.views[0].depth.pixels, flat_view().depth.pixels);
    EXPECT_EQ(m.views[0].to_camera[3][2], -3);
    EXPECT_EQ(m.views[0].to_screen, Imath::M44d());
    write(dir + "/plain.exr", false);
    try {
        read_shadow_map(dir + "/plain.exr", ColorConfig(""), ReadOptions{});
        ADD_FAILURE() << "a file without worldtoscreen was read as a shadow map";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), dir + "/plain.exr");
        EXPECT_NE(std::string(e.what()).find("has no worldtoscreen matrix"), std::string::npos) << e.what();
    }
}
