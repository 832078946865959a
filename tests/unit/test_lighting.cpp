// render/lighting.h: Blinn-Phong sums against hand-computed values.
#include "texkit/render/lighting.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace texkit;
using Imath::V3d;

namespace {

Scene one_light(SceneLight::Kind kind) {
    Scene sc;
    sc.ambient = Imath::V3f(0.1f, 0.2f, 0.3f);
    SceneLight l;
    l.kind = kind;
    l.direction = V3d(0, -1, 0);  // straight down
    l.position = V3d(0, 2, 0);
    l.color = Imath::V3f(1, 0.5f, 0.25f);
    l.intensity = 2;
    sc.lights.push_back(l);
    return sc;
}

}  // namespace

TEST(Lighting, DirectionalDiffuseIsAmbientPlusLambert) {
    const Scene sc = one_light(SceneLight::Kind::Directional);
    SceneMaterial m;
    m.diffuse = Imath::V3f(0.5f, 0.5f, 0.5f);
    m.specular = Imath::V3f(0, 0, 0);
    const ShadowContext none;
    // A surface tilted 60 degrees from the light: n.l = cos 60 = 1/2.
    const V3d n(std::sin(M_PI / 3), std::cos(M_PI / 3), 0);
    const V3d c = light_sum(sc, m, V3d(0, 0, 0), n, V3d(0, 5, 5), LightSet::All, none);
    // kd (ambient + I c (n.l)): 0.5 (0.1 + 2 * 1 * 0.5) = 0.55, and so on.
    EXPECT_NEAR(c.x, 0.5 * (0.1 + 2 * 1.0 * 0.5), 1e-6);
    EXPECT_NEAR(c.y, 0.5 * (0.2 + 2 * 0.5 * 0.5), 1e-6);
    EXPECT_NEAR(c.z, 0.5 * (0.3 + 2 * 0.25 * 0.5), 1e-6);
    // Facing away, only the ambient.
    const V3d back = light_sum(sc, m, V3d(0, 0, 0), -n, V3d(0, 5, 5), LightSet::All, none);
    EXPECT_NEAR(back.x, 0.05, 1e-6);
    // The shadowed set of a light with no shadow is empty (and no ambient).
    const V3d shadowed = light_sum(sc, m, V3d(0, 0, 0), n, V3d(0, 5, 5), LightSet::Shadowed, none);
    EXPECT_NEAR(shadowed.length(), 0.0, 1e-12);
}

TEST(Lighting, SpecularPeaksOnTheHalfVectorAndLightClamps) {
    const Scene sc = one_light(SceneLight::Kind::Directional);
    SceneMaterial m;
    m.diffuse = Imath::V3f(0, 0, 0);
    m.specular = Imath::V3f(1, 1, 1);
    m.shininess = 16;
    const ShadowContext none;
    const V3d n(0, 1, 0);
    // Eye straight above: h = n, (n.h)^shininess = 1; off to the side less.
    const V3d on = light_sum(sc, m, V3d(0, 0, 0), n, V3d(0, 5, 0), LightSet::All, none);
    const V3d off = light_sum(sc, m, V3d(0, 0, 0), n, V3d(5, 5, 0), LightSet::All, none);
    EXPECT_NEAR(on.x, 2.0, 1e-6);  // I c (n.h)^s, no ambient on black diffuse
    EXPECT_LT(off.x, on.x);
    EXPECT_GT(off.x, 0.0);
    // light() is light_sum clamped to [0, 1].
    const V3d clamped = light(sc, m, V3d(0, 0, 0), n, V3d(0, 5, 0), LightSet::All, none);
    EXPECT_DOUBLE_EQ(clamped.x, 1.0);
}

TEST(Lighting, GivenDiffuseReplacesTheMaterials) {
    const Scene sc = one_light(SceneLight::Kind::Directional);
    SceneMaterial m;
    m.diffuse = Imath::V3f(1, 1, 1);
    const ShadowContext none;
    const V3d vertex(0.2, 0.4, 0.6);
    const V3d c = light_sum(sc, m, V3d(0, 0, 0), V3d(0, 1, 0), V3d(0, 5, 5), LightSet::All, none, &vertex);
    EXPECT_NEAR(c.x, 0.2 * (0.1 + 2 * 1.0), 1e-6);
    EXPECT_NEAR(c.z, 0.6 * (0.3 + 2 * 0.25), 1e-6);
}
