// shadowbake (chapter 12.1.2): the scene imaged from a light. Two assets:
//
//  - a shadow map (default): depth along the light's axis, the file
//    convention of shadowmap.h. A spot light gets a perspective map over its
//    cone; a directional light an orthographic map along its direction,
//    fitted to the bounds of the objects that cast shadows (or --box); a
//    point light six cube-face maps (OpenEXR's face frames, envmap.h). Near
//    and far are fitted to the casters. --kind moments stores EVSM moments
//    instead (shadowmap.h), which mipgen --data can pyramid.
//
//  - a shadow texture (--bake-object NAME): for each texel of the object's
//    texture space, the fraction of the light that reaches the surface point
//    there, the chapter's percentage-of-illumination texture C(s, t) that
//    modulates I(u, v). The object's triangles are rasterised by their
//    (s, t) conservatively (every texel a triangle touches), each texel's
//    surface point taken inside its triangle, projected into the light's
//    map and filtered (PCF of --softness map texels); an area light
//    (--light-radius) averages the maps of several points of the light.
//    Covered texels are dilated by --padding texels.
//
// run_shadowbake is the whole operation; tools/shadowbake only parses.
#pragma once

#include "texkit/cli.h"
#include "texkit/image.h"
#include "texkit/render.h"
#include "texkit/scene.h"
#include "texkit/shadowmap.h"
#include "texkit/words.h"

#include <Imath/ImathBox.h>

#include <string>
#include <vector>

namespace texkit {

enum class ShadowKind { Depth, Moments };
inline constexpr Word<ShadowKind> kShadowKindWords[] = {{ShadowKind::Depth, "depth"},
                                                        {ShadowKind::Moments, "moments"}};

struct ShadowbakeOptions {
    std::string scene, light, output;  // light: a name or an index
    int size = 1024;                   // the map's side, or the shadow texture's
    int map_size = 0;                  // --bake-object: the side of the light's maps (0: map_side()'s)
    ShadowKind kind = ShadowKind::Depth;
    std::string box;                   // "X0,Y0,Z0,X1,Y1,Z1": a directional light's fit
    std::string bake_object;           // a shadow texture of this object
    double softness = 1;               // PCF radius, in shadow-map texels
    double light_radius = 0;           // world units (spot, point), degrees (directional)
    int light_samples = 16;            // points of an area light
    int padding = 4;                   // texels
    double bias = -1;                  // world units; < 0: the light's shadow_bias
    std::string datatype;              // "" (float), half or float
    CommonOptions common;

    // What shapes the output (texkit:options, compared by -u).
    std::string canonical() const;
};

// The side of the light's maps for a shadow texture: --map-size, else 2048
// for a point light or an area light of up to 16 points, and for N points
// more 2048 sqrt(16 / N) (at least 256): the maps of all the points hold as
// many texels as 16 of 2048^2 do. Each map's filter is the share of the
// light its point stands for, so more points need no sharper maps: 64
// points on maps of 1024 are 39.9 dB from 256 on maps of 2048 over the
// penumbra, on 2048 39.3 dB (bench/shadow_penumbra.sh).
int map_side(const ShadowbakeOptions& o);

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

// Points of an area light: n lights spread over a disc of the radius
// (spot, point: world units, facing toward target; directional: a cone of
// that many degrees around its direction), deterministic.
std::vector<SceneLight> area_light_points(const SceneLight& light, double radius, int n,
                                          const Imath::V3d& target);

struct ShadowbakeResult {
    bool skipped = false;
    int views = 0;
    double covered = 0, overlapping = 0;
    // What the run did and how long its phases took, in seconds (for -v and
    // the benchmarks): the scene with its OBJ files, then the casters'
    // bounds and the inputs' provenance hash, the maps (stats has their
    // triangles, fragments, geometry and raster times), the shadow
    // texture's texels, and the write.
    RenderStats stats;
    double read_seconds = 0, prepare_seconds = 0, render_seconds = 0, bake_seconds = 0, write_seconds = 0;
};
ShadowbakeResult run_shadowbake(const ShadowbakeOptions& opts, const Log& log);
// What run_shadowbake() checks without the scene (--check-args): the
// checks that need its light (its kind, cone) come once it is read.
void check_shadowbake_options(const ShadowbakeOptions& opts);

}  // namespace texkit
