// The shading stage of the rendering pipeline: what a triangle carries to
// its fragments, and what a fragment becomes.
//
//   per vertex    shade_vertex: Gouraud's Blinn-Phong of the unshadowed lights
//   per triangle  DrawTriangle: corners, the material's assets, flat colour,
//                 tangent frame (Lengyel) for bump mapping
//   per fragment  FragmentShader: perspective-correct attributes -> normal ->
//                 s/q, t/q with exact derivatives -> bump (12.1.3) -> lit
//                 colour (shadowed lights per pixel) -> OpenGL's texture
//                 environment at Williams' level -> environment reflection
//                 (12.1.1, 12.1.4-5) -> the AOV's value
//
// Lit colours clamp to [0, 1], as OpenGL's fixed function clamps them (the
// texture environments are defined on such colours); HDR comes from
// textures and environment maps.
#pragma once

#include "texkit/assets.h"
#include "texkit/bump.h"
#include "texkit/geometry.h"
#include "texkit/raster.h"
#include "texkit/sampler.h"
#include "texkit/scene.h"
#include "texkit/words.h"

#include <array>
#include <vector>

namespace texkit {

enum class Aov { Beauty, Depth, Normal, Uv, MipLevel };
inline constexpr Word<Aov> kAovWords[] = {{Aov::Beauty, "beauty"},
                                          {Aov::Depth, "depth"},
                                          {Aov::Normal, "normal"},
                                          {Aov::Uv, "uv"},
                                          {Aov::MipLevel, "miplevel"}};
// Channels of an AOV: 3 (beauty, normal), 2 (uv) or 1 (depth, miplevel).
int aov_channels(Aov aov);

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

// Blinn-Phong at world point p with normal n seen from eye, not clamped.
Imath::V3d light_sum(const Scene& scene, const SceneMaterial& m, const Imath::V3d& p, Imath::V3d n,
                     const Imath::V3d& eye, LightSet set, const ShadowContext& shadows);
// The same clamped to [0, 1].
Imath::V3d light(const Scene& scene, const SceneMaterial& m, const Imath::V3d& p, const Imath::V3d& n,
                 const Imath::V3d& eye, LightSet set, const ShadowContext& shadows);

// What shading needs of a vertex once the triangle is set up: a third of a
// Vertex's size (a million-triangle mesh keeps them all).
struct Corner {
    Imath::V3f world{0, 0, 0}, normal{0, 0, 1}, color{0, 0, 0};
    Imath::V3d stq{0, 0, 1};
    float eye_depth = 0;
};
Corner corner_of(const Vertex& v);

// One set-up triangle as the fragment shader draws it.
struct DrawTriangle {
    TriangleSetup setup;
    std::array<Corner, 3> v;
    const SceneObject* object = nullptr;
    const MaterialAssets* assets = nullptr;
    bool has_frame = false;
    TangentFrame frame{Imath::V3d(1, 0, 0), Imath::V3d(0, 1, 0), Imath::V3d(0, 0, 1)};  // world: T along +s
    Imath::V3d face_color{0, 0, 0};  // flat shading
    Imath::V3d face_normal{0, 0, 1};
};

// Counts for RenderStats.
struct FragmentCounts {
    long long fragments = 0, textured = 0;
};

class FragmentShader {
public:
    FragmentShader(const Scene& scene, const Camera& camera, const SceneAssets& assets, Aov aov,
                   SampleMode sampling);

    // Vertex::color for geometry.h (Gouraud: the unshadowed lights).
    Imath::V3d shade_vertex(const SceneObject& o, const Vertex& v) const;

    // The DrawTriangles of one scene triangle: per-face data once, then
    // one per set-up piece, appended to out.
    void add_triangle(const GeometryTriangle& t, std::vector<DrawTriangle>& out) const;

    // The AOV's value of the fragment of d at screen barycentrics l (after
    // the depth test), written to px.
    void shade(const DrawTriangle& d, const double* l, float* px, FragmentCounts& counts) const;

private:
    struct Fragment;
    Imath::V3d bumped_normal(const DrawTriangle& d, const Fragment& f, Imath::V3d normal) const;
    Imath::V3d lit_color(const DrawTriangle& d, const Fragment& f, const Imath::V3d& normal) const;
    Imath::V3d textured(const DrawTriangle& d, const Fragment& f, const Imath::V3d& color, float* lod) const;
    Imath::V3d reflected(const DrawTriangle& d, const Fragment& f, const Imath::V3d& normal,
                         const Imath::V3d& color) const;

    const Scene& scene_;
    const Camera& camera_;
    ShadowContext shadow_context(const DrawTriangle& d, const Fragment& f) const;

    const SceneAssets& assets_;
    Aov aov_;
    SampleOptions sampling_;
};

}  // namespace texkit
