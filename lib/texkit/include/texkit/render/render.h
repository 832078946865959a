// texrender's pipeline (issue 5, chapter 12.2) as a composition of stages,
// each in a header of its own:
//
//   assets.h    textures, environments, shadow maps: each read once
//   geometry.h  objects to world, then clip space, clipped and set up
//   raster.h    binning into bands of rows, coverage (edge functions)
//   draw.h      the one rasteriser loop: coverage, the depth test, a shader
//   shading.h   per vertex, per triangle and per fragment (lighting.h)
//   resolve.h   the sample buffer, and n x n samples to pixels
//
// Rows are shaded in bands, in parallel, each band drawing its triangles in
// scene order: the image is the same whatever the thread count.
// render_scene, render_cube_faces (texrender --cubemap-at, spheremap
// --scene) and render_depth (shadowbake) are compositions of them; the
// colour and the depth pass are draw.h's loop with two shaders.
#pragma once

#include "texkit/imaging/color.h"
#include "texkit/render/geometry.h"
#include "texkit/core/image.h"
#include "texkit/io/imageio.h"
#include "texkit/render/resolve.h"
#include "texkit/imaging/sampler.h"
#include "texkit/scene/scene.h"
#include "texkit/render/shading.h"

#include <functional>
#include <string>
#include <vector>

namespace texkit {

// What a render did, for -v and the benchmarks.
struct RenderStats {
    long long triangles = 0;  // drawn (after clipping), all views
    long long fragments = 0;  // shaded (passed the depth test)
    long long textured = 0;   // of those, with a texture lookup
    // render_depth's two phases, in seconds: geometry (meshes, transforms,
    // clipping, set-up and binning) and rasterisation (coverage, depth).
    double geometry_seconds = 0, raster_seconds = 0;
};

struct RenderOptions {
    Aov aov = Aov::Beauty;
    SampleMode sampling = SampleMode::Trilinear;
    int threads = 0;
    std::function<void(int done, int total)> progress;  // rows, now and then
    RenderStats* stats = nullptr;                       // added to when given
    Limits limits;                                      // on the image and on every asset read
    // Beauty: a fourth channel A, the pixel's coverage (1 everywhere where
    // the scene gives a background, an opaque plate), so that with no
    // background RGB is premultiplied by A, as OpenEXR and compositing want.
    bool alpha = false;
};

// Linear RGB (beauty, normal), one channel (depth: distance along the view
// axis; miplevel: the level chosen, -1 where nothing textured was drawn), or
// (s, t) for uv. warnings gets the scene's own (Scene::warnings: what its
// OBJ files forgave) and one line per texture used without levels.
Image render_scene(const Scene& scene, const ColorConfig& config, const RenderOptions& opts,
                   std::vector<std::string>* warnings = nullptr);

// The six 90-degree views from a point (12.1.5) as one OpenEXR cube image of
// faces size x size (W x 6W, +X, -X, +Y, -Y, +Z, -Z, each face oriented and
// sampled as envmap.h's cube_direction says: pixel centres on the face
// edges, so each view spans 2 atan(size / (size - 1)), a little over 90
// degrees). Objects named in exclude are left out (the object the map is
// for). Throws Error naming an unknown excluded name.
Image render_cube_faces(const Scene& scene, const Imath::V3d& at, int size,
                        const std::vector<std::string>& exclude, const ColorConfig& config,
                        const RenderOptions& opts, std::vector<std::string>* warnings = nullptr);

// The scene as a render of aov sees it: without the objects named in
// exclude (an unknown name is a UsageError("--exclude")), and without the
// files that aov does not read. A depth, normal or uv render reads only
// the geometry (the scene, its OBJ files), a miplevel render the colour
// textures too, a beauty render everything. So scene_files() of it is what
// the render reads: its depfile, its -u inputs, its provenance. (By value:
// a caller done with its scene moves it in, and its meshes are not copied.)
Scene scene_for_render(Scene scene, Aov aov, const std::vector<std::string>& exclude);

// load_scene() for a render of aov without exclude: the files the render
// does not read need not exist (the cube map that the excluded mirror
// reflects, which this very run makes; the textures of a depth render).
// A file it reads that does not exist is an Error naming its JSON path.
// (opts.require_assets is this function's to set.)
Scene load_scene_for_render(const std::string& path, Aov aov, const std::vector<std::string>& exclude,
                            SceneReadOptions opts = {});

// A depth-only pass: the distance along camera's view axis of the nearest
// surface at each pixel of a width x height image (infinite where nothing
// is), drawing only the objects include() accepts (all when null); no
// assets are read, nothing is shaded. This is the shadow map of a light
// whose camera this is.
Image render_depth(const Scene& scene, const SceneCamera& camera, int width, int height,
                   const std::function<bool(const SceneObject&)>& include, const RenderOptions& opts);

}  // namespace texkit
