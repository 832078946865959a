// Lighting for the shading stage (chapter 12.1.2): Blinn-Phong sums over a
// scene's lights, with the shadows a point knows of (maps, or a material's
// shadow texture). Per vertex (Gouraud), per face (flat) or per pixel
// (Phong, and every shadowed light): shading.h decides which.
#pragma once

#include "texkit/scene/scene.h"
#include "texkit/shadow/shadowmap.h"

#include <Imath/ImathVec.h>

#include <vector>

namespace texkit {

// Which lights a lighting sum takes: all of them (with ambient), the
// unshadowed ones (with ambient: the part Gouraud and flat shading evaluate
// per vertex or face), or the shadowed ones (per pixel, no ambient). A light
// is shadowed where it has a shadow map, or where the material has a shadow
// texture for it.
enum class LightSet { All, Unshadowed, Shadowed };

// What a lighting sum knows of shadows at its point.
struct ShadowContext {
    const std::vector<const ShadowMap*>* maps = nullptr;  // per light (null: none)
    int texture_light = -1;         // the light the material's shadow texture is for
    double texture_visibility = 1;  // its value here (it wins over the light's map)
    Imath::V3d dpdx{0, 0, 0}, dpdy{0, 0, 0};  // the point's screen derivatives (moment maps)
};

// Blinn-Phong at world point p with normal n seen from eye, not clamped;
// diffuse, where given, in place of the material's (a vertex colour).
Imath::V3d light_sum(const Scene& scene, const SceneMaterial& m, const Imath::V3d& p, Imath::V3d n,
                     const Imath::V3d& eye, LightSet set, const ShadowContext& shadows,
                     const Imath::V3d* diffuse = nullptr);
// The same clamped to [0, 1].
Imath::V3d light(const Scene& scene, const SceneMaterial& m, const Imath::V3d& p, const Imath::V3d& n,
                 const Imath::V3d& eye, LightSet set, const ShadowContext& shadows,
                 const Imath::V3d* diffuse = nullptr);

}  // namespace texkit
