// A shadow texture (shadowbake --bake-object): the object's texels, the
// light's maps looked up at each texel's surface point, the padding.
#pragma once

#include "texkit/core/image.h"
#include "texkit/scene/scene.h"
#include "texkit/shadow/shadowmap.h"

#include <functional>
#include <vector>

namespace texkit {

// A shadow texture: the object's texels covered, and the fraction of the
// light at each, then dilated.
struct ShadowTexture {
    Image visibility;            // one channel
    double covered = 0;          // fraction of the texels covered
    double overlapping = 0;      // fraction of the covered texels inside more than one triangle
};
struct BakeOptions {
    int width = 1024, height = 1024;
    double softness = 1, bias = 0.02;
    int padding = 4;
    int threads = 0;
    // An area light (--light-radius; maps from area_light_points): its
    // radius (world units; directional: degrees). The maps' filters are
    // then sized to the penumbra (shadowtexture.cpp), and the first map
    // must have its min_depths (build_min_depths).
    double light_radius = 0;
    std::function<void(int done, int total)> progress;
};
// maps: one per point of the light (an area light has several); the texel
// value is their mean visibility. objects: indices of scene.objects.
ShadowTexture bake_shadow_texture(const Scene& scene, const std::vector<size_t>& objects,
                                  const SceneLight& light, const std::vector<ShadowMap>& maps,
                                  const BakeOptions& opts);

}  // namespace texkit
