// The shading stage of the rendering pipeline: what a triangle carries to
// its fragments, and what a fragment becomes.
//
//   per vertex    shade_vertex: Gouraud's Blinn-Phong of the unshadowed lights
//   per triangle  DrawTriangle: set-up, corners, the object; FaceShading:
//                 flat colour, tangent frame (Lengyel) for bump mapping
//   per batch     four fragments' interpolation at once (simd.h), as
//                 draw.h's loop hands them on (FrameShader)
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

#include "texkit/render/assets.h"
#include "texkit/imaging/bump.h"
#include "texkit/render/aov.h"
#include "texkit/render/draw.h"
#include "texkit/render/geometry.h"
#include "texkit/render/lighting.h"
#include "texkit/render/raster.h"
#include "texkit/imaging/sampler.h"
#include "texkit/scene/scene.h"
#include "texkit/core/simd.h"

#include <array>
#include <cstdint>
#include <vector>

namespace texkit {

// What shading needs of a vertex once the triangle is set up: a third of a
// Vertex's size (a million-triangle mesh keeps them all).
struct Corner {
    Imath::V3d stq{0, 0, 1};
    Imath::V3f world{0, 0, 0}, normal{0, 0, 1}, color{0, 0, 0};
    float eye_depth = 0;
};
Corner corner_of(const Vertex& v);

// What the pieces of one scene triangle share, kept only for triangles that
// use it (flat shading, bump mapping).
struct FaceShading {
    bool has_frame = false;
    TangentFrame frame{Imath::V3d(1, 0, 0), Imath::V3d(0, 1, 0), Imath::V3d(0, 0, 1)};  // world: T along +s
    Imath::V3d color{0, 0, 0};  // flat shading
    Imath::V3d normal{0, 0, 1};
};

// One set-up triangle as the fragment shader draws it: 392 bytes (a
// million of them stay in memory until the bands are drawn).
struct DrawTriangle {
    static constexpr uint32_t kNoFace = ~uint32_t(0);
    TriangleSetup setup;
    std::array<Corner, 3> v;
    uint32_t object = 0;      // index into the scene's objects
    uint32_t face = kNoFace;  // index into DrawList::faces
};

// The triangles of a frame in scene order, and their shared face data.
struct DrawList {
    std::vector<DrawTriangle> triangles;
    std::vector<FaceShading> faces;
};

// s/q and t/q of a batch's lanes and their exact screen derivatives (D:
// simd::D4, or simd::Scalar4 for the tests), lane by lane the bits of the
// scalar formulas: s/q, and d(s/q)/dx = (ds/dx q - s dq/dx) / q^2.
struct LaneTexcoords {
    double s[simd::kLanes], t[simd::kLanes];
    float dsdx[simd::kLanes], dsdy[simd::kLanes], dtdx[simd::kLanes], dtdy[simd::kLanes];
};
template <class D>
LaneTexcoords lane_texcoords(const PerspectiveLanes<D>& in, const std::array<Corner, 3>& v) {
    D sx, sy, tx, ty, qx, qy;
    const D s = in.value(v[0].stq.x, v[1].stq.x, v[2].stq.x, &sx, &sy);
    const D t = in.value(v[0].stq.y, v[1].stq.y, v[2].stq.y, &tx, &ty);
    const D q = in.value(v[0].stq.z, v[1].stq.z, v[2].stq.z, &qx, &qy);
    const D S = s / q, T = t / q, q2 = q * q;
    const D dsdx = (sx * q - s * qx) / q2, dsdy = (sy * q - s * qy) / q2;
    const D dtdx = (tx * q - t * qx) / q2, dtdy = (ty * q - t * qy) / q2;
    LaneTexcoords r;
    for (int i = 0; i < simd::kLanes; ++i) {
        r.s[i] = S[i], r.t[i] = T[i];
        r.dsdx[i] = float(dsdx[i]), r.dsdy[i] = float(dsdy[i]);
        r.dtdx[i] = float(dtdx[i]), r.dtdy[i] = float(dtdy[i]);
    }
    return r;
}

class FragmentShader {
public:
    FragmentShader(const Scene& scene, const Camera& camera, const SceneAssets& assets, Aov aov,
                   SampleMode sampling);

    // Vertex::color for geometry.h (Gouraud: the unshadowed lights). Of an
    // object with vertex colours, v.color comes in as the vertex's diffuse
    // colour, and goes on as it is where carries_diffuse().
    Imath::V3d shade_vertex(const SceneObject& o, const Vertex& v) const;
    // Whether o's corners carry their diffuse colour to its faces and
    // fragments rather than a lit colour: vertex colours, shaded flat, Phong,
    // or Gouraud with shadows per pixel (then lit per pixel, as Phong).
    bool carries_diffuse(const SceneObject& o) const;

    // The DrawTriangles of one scene triangle: per-face data once (where
    // the material uses it), then one per set-up piece, appended to out.
    void add_triangle(const GeometryTriangle& t, DrawList& out) const;

    // The AOV's values of a batch of fragments of one triangle of list:
    // their interpolation (perspective weights, texture coordinates and
    // their derivatives) for all lanes at once, then the rest one by one.
    // counts.textured: the fragments that looked up a colour texture.
    void shade(const DrawList& list, const DrawTriangle& d, const FragmentBatch& batch,
               FragmentCounts& counts) const;
    // An alpha-tested triangle's one sample (screen barycentrics l): false,
    // px untouched, where the colour texture's alpha there is not above the
    // material's alpha_test; else its values into px, as shade does.
    bool shade_tested(const DrawList& list, const DrawTriangle& d, const double* l, float* px,
                      FragmentCounts& counts) const;
    bool tests_alpha(const DrawTriangle& d) const;

private:
    struct Fragment;
    struct Triangle;
    void shade_one(const Triangle& d, Fragment& f, float* px, FragmentCounts& counts) const;
    Imath::V3d bumped_normal(const Triangle& d, const Fragment& f, Imath::V3d normal) const;
    Imath::V3d lit_color(const Triangle& d, const Fragment& f, const Imath::V3d& normal) const;
    Imath::V3d textured(const Triangle& d, const Fragment& f, const Imath::V3d& color, float* lod) const;
    Imath::V3d reflected(const Triangle& d, const Fragment& f, const Imath::V3d& normal,
                         const Imath::V3d& color) const;
    Imath::V3d mirror_radiance(const Triangle& d, const Fragment& f, const Imath::V3d& normal,
                               const Environment& env, double min_lod) const;
    // A physical material's environment light (ibl_shading.cpp): the split
    // sum's reflection and the irradiance, added to color.
    Imath::V3d physical(const Triangle& d, const Fragment& f, const Imath::V3d& normal,
                        const Imath::V3d& color) const;
    ShadowContext shadow_context(const Triangle& d, const Fragment& f) const;
    // How the material's texture tex is looked up: its sampling, else
    // --sampling's, with tex's wrap.
    SampleOptions options_for(const SceneMaterial& m, const Texture& tex) const;

    const Scene& scene_;
    const Camera& camera_;
    const SceneAssets& assets_;
    Aov aov_;
    SampleOptions sampling_;
};

// A FragmentShader over one frame's DrawList: the shader (draw.h's
// interface) that render_scene draws the bins with.
struct FrameShader {
    static constexpr int kBatch = simd::kLanes;  // (shade interpolates the lanes together)
    static constexpr bool kAlphaTest = true;
    const FragmentShader& shader;
    const DrawList& list;

    bool tests_alpha(uint32_t i) const { return shader.tests_alpha(list.triangles[i]); }
    bool shade_tested(uint32_t i, const double* l, float* px, FragmentCounts& counts) const {
        return shader.shade_tested(list, list.triangles[i], l, px, counts);
    }
    const TriangleSetup& setup(uint32_t i) const { return list.triangles[i].setup; }
    void shade(uint32_t i, const FragmentBatch& batch, FragmentCounts& counts) const {
        shader.shade(list, list.triangles[i], batch, counts);
    }
};

}  // namespace texkit
