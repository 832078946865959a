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

#include "texkit/core/options.h"
#include "texkit/sys/log.h"
#include "texkit/core/image.h"
#include "texkit/render/render.h"
#include "texkit/scene/scene.h"
#include "texkit/bake/lightview.h"
#include "texkit/bake/shadowtexture.h"
#include "texkit/core/words.h"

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
