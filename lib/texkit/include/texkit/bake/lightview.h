// The scene seen from a light (chapter 12.1.2): the light's cameras fitted to
// the casters, its depth maps rendered, the EVSM moments of a depth image, and
// the points of an area light.
#pragma once

#include "texkit/core/image.h"
#include "texkit/render/render.h"
#include "texkit/scene/scene.h"
#include "texkit/shadow/shadowmap.h"

#include <Imath/ImathBox.h>

#include <string>
#include <vector>

namespace texkit {

// The light's cameras: one (spot, directional) or six (point: +X, -X, +Y,
// -Y, +Z, -Z), for maps of size x size, fitted to the bounds of the casters.
// Throws Error(scene) when nothing casts a shadow in the light's reach.
std::vector<SceneCamera> light_cameras(const SceneLight& light, const Imath::Box3d& casters, int size);

// The world bounds of the objects that cast shadows.
Imath::Box3d caster_bounds(const Scene& scene);

// Which light a name or an index names; throws UsageError("--light", ...).
size_t find_scene_light(const Scene& scene, const std::string& name);

// The light's shadow map, rendered (depth; one view per camera).
ShadowMap render_shadow_map(const Scene& scene, const std::vector<SceneCamera>& cameras, int size,
                            const RenderOptions& opts);

// The EVSM moments of a depth image (four channels neg, neg2, pos, pos2).
Image depth_to_moments(const Image& depth, const EvsmParams& params);
// Points of an area light: n lights spread over a disc of the radius
// (spot, point: world units, facing toward target; directional: a cone of
// that many degrees around its direction), deterministic.
std::vector<SceneLight> area_light_points(const SceneLight& light, double radius, int n,
                                          const Imath::V3d& target);

}  // namespace texkit
