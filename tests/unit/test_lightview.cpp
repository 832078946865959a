// The scene seen from a light (bake/lightview.h): the casters' bounds, the
// lights by name, the light's cameras, its rendered map, EVSM moments and
// an area light's points.
#include "texkit/bake/lightview.h"
#include "texkit/core/error.h"
#include "texkit/render/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace texkit;
using Imath::V3d;

namespace {

// A unit cube on the origin (it casts), under a spot light 5 above it
// looking straight down, and just above the cube a wide plane that casts
// no shadow (inside the depth range that the cube's bounds fit).
Scene cube_under_spot() {
    Scene s;
    s.path = "cube.json";
    SceneObject cube;
    cube.kind = SceneObject::Kind::Cube;
    SceneObject veil;
    veil.kind = SceneObject::Kind::Plane;
    veil.transform.setScale(V3d(50, 1, 50));
    veil.transform *= Imath::M44d().setTranslation(V3d(0, 0.502, 0));
    veil.casts_shadows = false;
    s.objects = {cube, veil};
    SceneLight spot;
    spot.name = "key";
    spot.kind = SceneLight::Kind::Spot;
    spot.position = {0, 5, 0};
    spot.direction = {0, -1, 0};
    spot.cone = 20;
    s.lights = {spot};
    return s;
}

double angle_degrees(const V3d& a, const V3d& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

}  // namespace

// Only the objects that cast shadows bound them; with none, no camera.
TEST(Lightview, CasterBoundsLeaveOutWhatCastsNoShadow) {
    Scene s = cube_under_spot();
    const Imath::Box3d b = caster_bounds(s);
    EXPECT_EQ(b.min, V3d(-0.5, -0.5, -0.5));
    EXPECT_EQ(b.max, V3d(0.5, 0.5, 0.5));
    s.objects[0].casts_shadows = false;
    EXPECT_TRUE(caster_bounds(s).isEmpty());
    EXPECT_THROW(light_cameras(s.lights[0], caster_bounds(s), 64), Error);
}

// A light by its name or its index; anything else is a usage error of
// --light that names the scene.
TEST(Lightview, FindSceneLightByNameOrIndex) {
    Scene s = cube_under_spot();
    SceneLight fill;
    fill.name = "fill";
    s.lights.push_back(fill);
    s.lights.push_back(SceneLight{});
    EXPECT_EQ(find_scene_light(s, "key"), 0u);
    EXPECT_EQ(find_scene_light(s, "fill"), 1u);
    EXPECT_EQ(find_scene_light(s, "2"), 2u);
    try {
        find_scene_light(s, "fil");
        FAIL() << "no error for an unknown light";
    } catch (const UsageError& e) {
        EXPECT_EQ(e.subject(), "--light");
        const std::string what = e.what();
        EXPECT_NE(what.find("cube.json"), std::string::npos) << what;
        EXPECT_NE(what.find("fill"), std::string::npos) << what;  // the near name
    }
}

// A spot light's camera stands at the light, looks along it and spans its
// cone (at most 179 degrees).
TEST(Lightview, SpotCameraLooksAlongTheLight) {
    Scene s = cube_under_spot();
    const std::vector<SceneCamera> cams = light_cameras(s.lights[0], caster_bounds(s), 64);
    ASSERT_EQ(cams.size(), 1u);
    EXPECT_EQ(cams[0].position, s.lights[0].position);
    EXPECT_NEAR(angle_degrees(cams[0].look_at - cams[0].position, s.lights[0].direction), 0, 1e-9);
    EXPECT_NEAR(cams[0].fov, 40, 1e-12);
    EXPECT_FALSE(cams[0].orthographic);
    EXPECT_LE(cams[0].near, 4.5);
    EXPECT_GE(cams[0].far, 5.5);
    s.lights[0].cone = 100;
    EXPECT_EQ(light_cameras(s.lights[0], caster_bounds(s), 64)[0].fov, 179);
}

// The light's map is the depth pass from its camera over the casters only:
// the cube's top, 4.5 below the light, at the centre, not the plane above
// it that casts no shadow; nothing (infinite) past the cube; the matrices
// as add_camera_attributes stores them.
TEST(Lightview, ShadowMapIsTheDepthPassOfTheCasters) {
    const Scene s = cube_under_spot();
    const int n = 64;
    const std::vector<SceneCamera> cams = light_cameras(s.lights[0], caster_bounds(s), n);
    RenderOptions o;
    const ShadowMap map = render_shadow_map(s, cams, n, o);
    ASSERT_EQ(map.views.size(), 1u);
    const Image& d = map.views[0].depth;
    ASSERT_EQ(d.width, n);
    EXPECT_NEAR(d.at(n / 2, n / 2)[0], 4.5f, 1e-5);
    EXPECT_EQ(d.at(0, 0)[0], std::numeric_limits<float>::infinity());
    const Image direct = render_depth(s, cams[0], n, n, [](const SceneObject& ob) { return ob.casts_shadows; }, o);
    EXPECT_EQ(d.pixels, direct.pixels);
    ParamValueList attrs;
    add_camera_attributes(cams[0], n, n, attrs);
    const float* ws = static_cast<const float*>(attrs.find("worldtoscreen")->data());
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            EXPECT_EQ(map.views[0].to_screen[i][j], double(ws[i * 4 + j]));
    const Imath::M44d id = map.views[0].to_screen * map.views[0].from_screen;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            EXPECT_NEAR(id[i][j], i == j ? 1 : 0, 1e-7);
}

// Each texel's moments are evsm_moments of its depth, in the four named
// channels.
TEST(Lightview, DepthToMomentsIsEvsmOfEachTexel) {
    Image depth(3, 1, 1);
    depth.pixels = {1.0f, 2.5f, 7.0f};
    EvsmParams p;
    p.near = 1, p.far = 8;
    const Image m = depth_to_moments(depth, p);
    ASSERT_EQ(m.nchannels, 4);
    EXPECT_EQ(m.channelnames, (std::vector<std::string>{"neg", "neg2", "pos", "pos2"}));
    for (int x = 0; x < 3; ++x) {
        float want[4];
        evsm_moments(double(depth.pixels[size_t(x)]), p, want);
        for (int k = 0; k < 4; ++k)
            EXPECT_EQ(m.at(x, 0)[k], want[k]) << x << " " << k;
    }
}

// A directional area light: its points are unit directions within the
// cone's radius (degrees) of its own, spread around it; a point light's
// points lie on the disc facing the target; one point, or no radius, is the
// light itself.
TEST(Lightview, AreaLightPointsOfDirectionalAndPointLights) {
    SceneLight sun;
    sun.kind = SceneLight::Kind::Directional;
    sun.direction = {1, -2, 0.5};
    const std::vector<SceneLight> dirs = area_light_points(sun, 3, 32, V3d(0, 0, 0));
    ASSERT_EQ(dirs.size(), 32u);
    V3d mean(0, 0, 0);
    double widest = 0;
    for (const SceneLight& p : dirs) {
        EXPECT_NEAR(p.direction.length(), 1, 1e-12);
        widest = std::max(widest, angle_degrees(p.direction, sun.direction));
        mean += p.direction;
    }
    EXPECT_LE(widest, 3 + 1e-9);
    EXPECT_GT(widest, 2.5);  // out to the rim
    EXPECT_LT(angle_degrees(mean, sun.direction), 0.3);
    SceneLight bulb;
    bulb.kind = SceneLight::Kind::Point;
    bulb.position = {2, 3, 4};
    const V3d target(0, 0, 0), axis = (target - bulb.position).normalized();
    for (const SceneLight& p : area_light_points(bulb, 0.25, 9, target)) {
        EXPECT_NEAR((p.position - bulb.position).dot(axis), 0, 1e-12);
        EXPECT_LE((p.position - bulb.position).length(), 0.25 + 1e-12);
    }
    EXPECT_EQ(area_light_points(bulb, 0.25, 1, target)[0].position, bulb.position);
    EXPECT_EQ(area_light_points(sun, 0, 16, target)[0].direction, sun.direction);
}
