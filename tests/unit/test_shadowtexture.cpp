// A shadow texture (bake/shadowtexture.h): an object's texels, the light's
// maps looked up at each texel's surface point, the padding.
#include "texkit/bake/lightview.h"
#include "texkit/bake/shadowtexture.h"
#include "texkit/render/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

using namespace texkit;
using Imath::V3d;

namespace {

// A 4 x 4 floor (texture s along +x, t along -z) under a light straight
// down; with a blocker, a unit cube standing 1 above the floor's centre.
Scene floor_scene(bool blocker, SceneLight::Kind kind = SceneLight::Kind::Directional) {
    Scene s;
    SceneObject floor;
    floor.kind = SceneObject::Kind::Plane;
    floor.transform.setScale(V3d(4, 1, 4));
    s.objects = {floor};
    if (blocker) {
        SceneObject box;
        box.kind = SceneObject::Kind::Cube;
        box.transform.setTranslation(V3d(0, 1.5, 0));
        s.objects.push_back(box);
    }
    SceneLight l;
    l.kind = kind;
    l.direction = {0, -1, 0};
    l.position = {0, 6, 0};
    l.cone = 40;
    s.lights = {l};
    return s;
}

ShadowTexture bake_floor(const Scene& s, int size, BakeOptions bo = {}) {
    const std::vector<ShadowMap> maps = {
        render_shadow_map(s, light_cameras(s.lights[0], caster_bounds(s), 256), 256, RenderOptions{})};
    bo.width = bo.height = size;
    return bake_shadow_texture(s, {0}, s.lights[0], maps, bo);
}

// The texel of the floor at world (x, z), in a size x size texture.
float at(const ShadowTexture& t, double x, double z) {
    const int size = t.visibility.width;
    const int i = int((x / 4 + 0.5) * size), j = int((1 - (0.5 - z / 4)) * size);  // (rows down: t up)
    return t.visibility.at(i, j)[0];
}

}  // namespace

// Nothing between the light and the floor: every texel lit, every texel
// covered (the floor's texture space is the whole square), once.
TEST(ShadowTexture, AnUnblockedFloorIsLitEverywhere) {
    for (SceneLight::Kind kind : {SceneLight::Kind::Directional, SceneLight::Kind::Spot}) {
        const ShadowTexture t = bake_floor(floor_scene(false, kind), 32);
        EXPECT_EQ(t.covered, 1.0);
        EXPECT_EQ(t.overlapping, 0.0);
        for (float v : t.visibility.pixels)
            ASSERT_EQ(v, 1.0f);
    }
}

// A unit cube above the floor's centre, a light straight down: the square
// below it is dark, the floor away from it lit; the shadow's edge lies at
// the cube's (x = +-0.5).
TEST(ShadowTexture, ABlockerDarkensTheTexelsBelowIt) {
    const ShadowTexture t = bake_floor(floor_scene(true), 64);
    EXPECT_EQ(t.covered, 1.0);
    EXPECT_LT(at(t, 0, 0), 0.01f);
    EXPECT_LT(at(t, 0.35, -0.35), 0.01f);
    EXPECT_GT(at(t, 0.7, 0), 0.99f);
    EXPECT_GT(at(t, -1.5, 1.5), 0.99f);
    EXPECT_GT(at(t, 0, -0.8), 0.99f);
    // Lit and dark in about the cube's share of the floor (1 of 16).
    int dark = 0;
    for (float v : t.visibility.pixels)
        dark += v < 0.5f;
    EXPECT_NEAR(double(dark) / double(t.visibility.pixels.size()), 1.0 / 16, 0.01);
}

// Texels outside the object's texture space take their covered
// neighbours' mean, a pass a texel (padding), then the mean of all the
// covered and padded ones.
TEST(ShadowTexture, UncoveredTexelsArePadded) {
    Scene s = floor_scene(true);
    // The floor's texture space squeezed to s < 0.45: of 32 columns, 0..14
    // are covered (14 is cut at 14.4; conservative coverage takes it), 15
    // (0.6 texels off) is not.
    SceneObject& f = s.objects[0];
    const Mesh m = make_mesh(f);
    f.kind = SceneObject::Kind::Triangles;
    for (int k : m.tri) {
        f.positions.push_back(m.p[size_t(k)]);
        f.stq.push_back(V3d(m.stq[size_t(k)].x * 0.45, m.stq[size_t(k)].y, 1));
    }
    BakeOptions bo;
    bo.padding = 2;
    const ShadowTexture t = bake_floor(s, 32, bo);
    EXPECT_EQ(t.covered, 15.0 / 32);
    const Image& v = t.visibility;
    auto column_mean = [&](int x, int y) {  // of rows y - 1 .. y + 1 in the image
        double sum = 0;
        int n = 0;
        for (int yy = std::max(0, y - 1); yy <= std::min(31, y + 1); ++yy)
            sum += v.at(x, yy)[0], ++n;
        return sum / n;
    };
    int shadowed_rows = 0;
    for (int y = 0; y < 32; ++y) {
        EXPECT_NEAR(v.at(15, y)[0], column_mean(14, y), 1e-6) << y;
        EXPECT_NEAR(v.at(16, y)[0], column_mean(15, y), 1e-6) << y;
        shadowed_rows += v.at(7, y)[0] < 0.5f;  // (the cube's shadow: columns 5 .. 9)
    }
    EXPECT_GT(shadowed_rows, 4);
    double sum = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x <= 16; ++x)
            sum += v.at(x, y)[0];
    const double rest = sum / (17 * 32);
    EXPECT_LT(rest, 0.99);  // the shadow's share
    for (int y = 0; y < 32; ++y)
        for (int x = 17; x < 32; ++x)
            ASSERT_NEAR(v.at(x, y)[0], rest, 1e-6) << x << "," << y;
}

// An area light's maps need the first map's min_depths.
TEST(ShadowTexture, AnAreaLightWithoutMinDepthsIsRefused) {
    const Scene s = floor_scene(true, SceneLight::Kind::Spot);
    std::vector<ShadowMap> maps;
    for (const SceneLight& p : area_light_points(s.lights[0], 0.2, 2, V3d(0, 0, 0)))
        maps.push_back(render_shadow_map(s, light_cameras(p, caster_bounds(s), 64), 64, RenderOptions{}));
    BakeOptions bo;
    bo.width = bo.height = 16;
    bo.light_radius = 0.2;
    EXPECT_THROW(bake_shadow_texture(s, {0}, s.lights[0], maps, bo), std::invalid_argument);
    build_min_depths(maps[0]);
    EXPECT_NO_THROW(bake_shadow_texture(s, {0}, s.lights[0], maps, bo));
}
