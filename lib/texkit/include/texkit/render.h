// texrender's pipeline (issue 5, chapter 12.2): model, view and projection
// in homogeneous coordinates; clipping against the near and far planes (a
// guard band for the rest: the rasteriser clips to the image); viewport;
// edge-function rasterisation with the top-left rule (raster.h); a z-buffer;
// perspective-correct s/w, t/w, q/w and 1/w; per-pixel derivatives of
// (s/q, t/q) for Williams' level selection; trilinear or anisotropic lookups
// in mipgen's files honouring their wrap modes (sampler.h); Gouraud, Phong
// or flat Blinn-Phong shading; OpenGL's texture environments; n x n
// supersampling. Rows are shaded in bands, in parallel, each band drawing
// every triangle in scene order: the image is the same whatever the thread
// count.
#pragma once

#include "texkit/color.h"
#include "texkit/imageio.h"
#include "texkit/image.h"
#include "texkit/sampler.h"
#include "texkit/scene.h"

#include <OpenImageIO/paramlist.h>

#include <functional>
#include <string>
#include <vector>

namespace texkit {

enum class Aov { Beauty, Depth, Normal, Uv, MipLevel };
inline constexpr Word<Aov> kAovWords[] = {{Aov::Beauty, "beauty"},
                                          {Aov::Depth, "depth"},
                                          {Aov::Normal, "normal"},
                                          {Aov::Uv, "uv"},
                                          {Aov::MipLevel, "miplevel"}};

// What a render did, for -v and the benchmarks.
struct RenderStats {
    long long triangles = 0;  // drawn (after clipping), all views
    long long fragments = 0;  // shaded (passed the depth test)
    long long textured = 0;   // of those, with a texture lookup
};

struct RenderOptions {
    Aov aov = Aov::Beauty;
    SampleMode sampling = SampleMode::Trilinear;
    int threads = 0;
    std::function<void(int done, int total)> progress;  // rows, now and then
    RenderStats* stats = nullptr;                       // added to when given
    Limits limits;                                      // on the image and on every asset read
};

// An object's triangles in object space, as the renderer draws them (also
// what the OpenGL reference program in tests/reference draws).
struct Mesh {
    std::vector<Imath::V3d> p, n, stq;  // positions, normals, (s, t, q)
    std::vector<int> tri;               // three indices a triangle
    void quad(const Imath::V3d& a, const Imath::V3d& b, const Imath::V3d& c, const Imath::V3d& d,
              const Imath::V3d& normal);
};
Mesh make_mesh(const SceneObject& object);

// The camera's world -> eye matrix (eye looks down -z, +y up) and its
// OpenGL-style eye -> clip projection, both for column vectors (m[row][col]).
Imath::M44d view_matrix(const SceneCamera& camera);
Imath::M44d projection_matrix(const SceneCamera& camera, double aspect);

// The camera as OpenImageIO's renderers record it: worldtocamera and
// worldtoscreen, row vectors (p * M), for an image of w x h. A depth render
// from a light with these is the shadow map ShadowMap reads.
void add_camera_attributes(const SceneCamera& camera, int w, int h, OIIO::ParamValueList& attrs);

// Linear RGB (beauty, normal), one channel (depth: distance along the view
// axis; miplevel: the level chosen, -1 where nothing textured was drawn), or
// (s, t) for uv. warnings gets one line per texture used without levels.
Image render_scene(const Scene& scene, const ColorConfig& config, const RenderOptions& opts,
                   std::vector<std::string>* warnings = nullptr);

// The miplevel AOV as a picture (for 8- and 16-bit files): each level its
// own colour, blended between levels (0 blue, 1 cyan, 2 green, 3 yellow,
// 4 orange, 5 red, 6 magenta, 7 and up white), black where nothing
// textured was drawn: the classic picture of Williams' selection.
Image miplevel_heatmap(const Image& lod);

// The six 90-degree views from a point (12.1.5) as one OpenEXR cube image of
// faces size x size (W x 6W, +X, -X, +Y, -Y, +Z, -Z, each face oriented and
// sampled as envmap.h's cube_direction says: pixel centres on the face
// edges, so each view spans 2 atan(size / (size - 1)), a little over 90
// degrees). Objects named in exclude are left out (the object the map is
// for). Throws Error naming an unknown excluded name.
Image render_cube_faces(const Scene& scene, const Imath::V3d& at, int size,
                        const std::vector<std::string>& exclude, const ColorConfig& config,
                        const RenderOptions& opts, std::vector<std::string>* warnings = nullptr);

}  // namespace texkit
