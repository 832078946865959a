// The shading stage (shading.h): vertices, triangles and fragments; the
// lighting sums are lighting.cpp's, the environment reflection
// reflection.cpp's.
#include "texkit/render/shading.h"

#include "shading_detail.h"

#include "texkit/core/error.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace texkit {

using Imath::V3d;
using shading_detail::clamp01;
using shading_detail::mul;
using shading_detail::to_d;

Corner corner_of(const Vertex& v) {
    Corner c;
    c.world = Imath::V3f(float(v.world.x), float(v.world.y), float(v.world.z));
    c.normal = Imath::V3f(float(v.normal.x), float(v.normal.y), float(v.normal.z));
    c.color = Imath::V3f(float(v.color.x), float(v.color.y), float(v.color.z));
    c.stq = v.stq;
    c.eye_depth = float(v.eye_depth);
    return c;
}

FragmentShader::FragmentShader(const Scene& scene, const Camera& camera, const SceneAssets& assets, Aov aov,
                               SampleMode sampling)
    : scene_(scene), camera_(camera), assets_(assets), aov_(aov) {
    sampling_.mode = sampling;
}

SampleOptions FragmentShader::options_for(const SceneMaterial& m, const Texture& tex) const {
    SampleOptions o = sampling_;
    if (m.sampling)
        o.mode = *m.sampling;
    o.wrap = tex.wrap;
    return o;
}

bool FragmentShader::carries_diffuse(const SceneObject& o) const {
    return !o.colors.empty() && (o.material.shading != Shading::Gouraud || assets_.any_shadow() ||
                                 !o.material.shadow_texture.empty());
}

V3d FragmentShader::shade_vertex(const SceneObject& o, const Vertex& v) const {
    if (carries_diffuse(o))
        return v.color;
    if (o.material.shading != Shading::Gouraud)
        return {0, 0, 0};
    ShadowContext sh;
    sh.maps = &assets_.shadows();
    sh.texture_light = o.material.shadow_texture.empty() ? -1 : o.material.shadow_light;
    return light(scene_, o.material, v.world, v.normal, camera_.pos, LightSet::Unshadowed, sh,
                 o.colors.empty() ? nullptr : &v.color);
}

void FragmentShader::add_triangle(const GeometryTriangle& t, DrawList& out) const {
    const SceneObject& o = scene_.objects[t.object];
    const MaterialAssets& assets = assets_.material(t.object);
    const Vertex &a = *t.v[0], &b = *t.v[1], &c = *t.v[2];
    DrawTriangle d;
    d.object = uint32_t(t.object);
    const bool flat = o.material.shading == Shading::Flat;
    const bool bump = assets.bump && a.stq.z > 0 && b.stq.z > 0 && c.stq.z > 0;  // (q <= 0: no frame)
    if (flat || bump) {
        FaceShading face;
        if (flat) {
            V3d fn = (b.world - a.world).cross(c.world - a.world);
            if (fn.dot(a.normal + b.normal + c.normal) < 0)
                fn = -fn;  // a mirroring transform turns the winding: follow the normals
            ShadowContext sh;
            sh.maps = &assets_.shadows();
            sh.texture_light = assets.shadow_texture ? o.material.shadow_light : -1;
            const V3d kd = (a.color + b.color + c.color) / 3.0;  // (vertex colours)
            face.color = light(scene_, o.material, (a.world + b.world + c.world) / 3.0, fn, camera_.pos,
                               LightSet::Unshadowed, sh, carries_diffuse(o) ? &kd : nullptr);
            face.normal = fn;
        }
        if (bump) {
            auto st = [](const Vertex& v) { return Imath::V2d(v.stq.x / v.stq.z, v.stq.y / v.stq.z); };
            try {
                face.frame = tangent_frame(a.world, b.world, c.world, st(a), st(b), st(c));
                face.has_frame =
                    std::isfinite(face.frame.tangent.length()) && std::isfinite(face.frame.bitangent.length());
            } catch (const Error&) {
                // degenerate texture coordinates: no bump on this triangle
            }
        }
        d.face = uint32_t(out.faces.size());
        out.faces.push_back(face);
    }
    for (const TrianglePiece& p : *t.pieces) {
        d.setup = p.setup;
        d.v = {corner_of(*p.v[0]), corner_of(*p.v[1]), corner_of(*p.v[2])};
        out.triangles.push_back(d);
    }
}

// (A million are kept until the bands are drawn: keep them small.)
static_assert(sizeof(DrawTriangle) <= 392, "DrawTriangle grew: see shading.h");

void FragmentShader::shade(const DrawList& list, const DrawTriangle& t, const FragmentBatch& batch,
                           FragmentCounts& counts) const {
    static const FaceShading kNoFace;
    thread_local std::vector<float> scratch(16);
    const Triangle d{t.setup, t.v, &scene_.objects[t.object], &assets_.material(t.object),
                     t.face == DrawTriangle::kNoFace ? kNoFace : list.faces[t.face]};
    const PerspectiveLanes<simd::D4> lanes(t.setup, batch.l, batch.n);
    const std::array<simd::D4, 3> w = lanes.weights();
    const LaneTexcoords tc = lane_texcoords(lanes, t.v);
    for (int i = 0; i < batch.n; ++i) {
        Fragment f(t.setup, batch.l[i], w, tc, i, &scratch);
        shade_one(d, f, batch.px[i], counts);
    }
}

bool FragmentShader::tests_alpha(const DrawTriangle& t) const {
    return scene_.objects[t.object].material.alpha_test >= 0;
}

bool FragmentShader::shade_tested(const DrawList& list, const DrawTriangle& t, const double* l, float* px,
                                  FragmentCounts& counts) const {
    static const FaceShading kNoFace;
    thread_local std::vector<float> scratch(16);
    const Triangle d{t.setup, t.v, &scene_.objects[t.object], &assets_.material(t.object),
                     t.face == DrawTriangle::kNoFace ? kNoFace : list.faces[t.face]};
    FragmentBatch one;
    one.add(l, px);
    const PerspectiveLanes<simd::D4> lanes(t.setup, one.l, 1);
    const std::array<simd::D4, 3> w = lanes.weights();
    const LaneTexcoords tc = lane_texcoords(lanes, t.v);
    Fragment f(t.setup, one.l[0], w, tc, 0, &scratch);
    if (const Texture* tex = d.assets->texture) {
        // The texture's alpha at the fragment, looked up as textured() does.
        const SampleOptions o = options_for(d.object->material, *tex);
        const int nc = tex->base().nchannels;
        float* texel = f.texel(nc);
        tex->sample(float(f.S), float(f.T), f.fp, o, texel);
        const double alpha = nc == 4 ? texel[3] : nc == 2 ? texel[1] : 1.0;
        if (!(alpha > d.object->material.alpha_test))
            return false;
    } else if (!(1.0 > d.object->material.alpha_test)) {
        return false;
    }
    shade_one(d, f, px, counts);
    return true;
}

void FragmentShader::shade_one(const Triangle& d, Fragment& f, float* px, FragmentCounts& counts) const {
    if (aov_ == Aov::Depth) {
        px[0] = float(f.attr(d, [](const Corner& v) { return V3d(double(v.eye_depth), 0, 0); }).x);
        return;
    }
    const SceneMaterial& mat = d.object->material;
    const bool any_shadow = assets_.any_shadow() || d.assets->shadow_texture;
    // (The normal only where something uses it.)
    const bool wants_normal = aov_ == Aov::Normal || mat.shading == Shading::Phong || d.assets->bump ||
                              d.assets->environment || any_shadow || mat.physical;
    V3d normal = wants_normal ? f.attr(d, [](const Corner& v) { return to_d(v.normal); }) : V3d(0, 0, 1);
    if (aov_ == Aov::Normal) {
        normal = normal.length() > 0 ? normal.normalized() : normal;
        px[0] = float(normal.x), px[1] = float(normal.y), px[2] = float(normal.z);
        return;
    }
    if (aov_ == Aov::Uv) {
        px[0] = float(f.S), px[1] = float(f.T);
        return;
    }
    if (d.assets->bump && d.face.has_frame)
        normal = bumped_normal(d, f, normal);
    if (any_shadow || mat.shading == Shading::Phong)
        f.P = f.attr(d, [](const Corner& v) { return to_d(v.world); });
    V3d color = lit_color(d, f, normal);
    float lod = kLodUntextured;  // (the miplevel AOV of a surface without a colour texture)
    if (d.assets->texture) {
        ++counts.textured;
        color = textured(d, f, color, &lod);
    }
    if (mat.physical)
        color = physical(d, f, normal, color);
    else if (d.assets->environment && mat.reflectivity > 0)
        color = reflected(d, f, normal, color);
    if (aov_ == Aov::MipLevel) {
        px[0] = lod;
        return;
    }
    px[0] = float(color.x), px[1] = float(color.y), px[2] = float(color.z);
}

// Bump mapping, per pixel (12.1.3): a tangent-space normal map, or Blinn's
// perturbation from slopes.
V3d FragmentShader::bumped_normal(const Triangle& d, const Fragment& f, V3d normal) const {
    const SceneMaterial& mat = d.object->material;
    const SampleOptions o = options_for(mat, *d.assets->bump);
    const int bc = d.assets->bump->base().nchannels;
    float* texel = f.texel(bc);
    d.assets->bump->sample(float(f.S), float(f.T), f.fp, o, texel);
    const double k = mat.bump_scale;
    if (!mat.normal_map.empty() && bc >= 3) {
        const V3d nt((texel[0] * 2 - 1) * k, (texel[1] * 2 - 1) * k, texel[2] * 2 - 1);
        TangentFrame frame = d.face.frame;
        frame.normal = normal;
        return tangent_to_surface(frame, nt);
    }
    if (bc >= 3) {
        // Blinn's perturbation (bump.h) of the face's r_s x r_t, carried
        // onto the smooth normal.
        const V3d& rs = d.face.frame.tangent;
        const V3d& rt = d.face.frame.bitangent;
        const V3d nf = rs.cross(rt);
        V3d D = blinn_normal(rs, rt, texel[1] * k, texel[2] * k) - nf;
        const V3d nn = normal.length() > 0 ? normal.normalized() : normal;
        if (nf.dot(nn) < 0)
            D = -D;  // mirrored texture coordinates: r_s x r_t points inward
        return nn * nf.length() + D;
    }
    return normal;
}

// The lit colour before texturing: Gouraud's interpolated vertex colours,
// the flat face's, or Phong's per pixel; lights with shadow maps are always
// evaluated per pixel (a vertex cannot know where a shadow falls).
V3d FragmentShader::lit_color(const Triangle& d, const Fragment& f, const V3d& normal) const {
    const SceneMaterial& mat = d.object->material;
    const bool per_pixel = assets_.any_shadow() || d.assets->shadow_texture;
    const ShadowContext shadows = per_pixel ? shadow_context(d, f) : ShadowContext{};
    const bool carried = carries_diffuse(*d.object);  // (vertex colours)
    const V3d kd = carried ? f.attr(d, [](const Corner& v) { return to_d(v.color); }) : V3d(0, 0, 0);
    const V3d* diffuse = carried ? &kd : nullptr;
    if (mat.shading == Shading::Phong || (carried && mat.shading == Shading::Gouraud))
        return light(scene_, mat, f.P, normal, camera_.pos, LightSet::All, shadows, diffuse);
    V3d color = mat.shading == Shading::Gouraud ? f.attr(d, [](const Corner& v) { return to_d(v.color); })
                                                : d.face.color;
    if (per_pixel) {
        const V3d n = mat.shading == Shading::Flat ? d.face.normal : normal;
        color = clamp01(color + light_sum(scene_, mat, f.P, n, camera_.pos, LightSet::Shadowed, shadows, diffuse));
    }
    return color;
}

// The shadows at a fragment: the lights' maps (with the point's screen
// derivatives, for moment maps) and the material's shadow texture, looked
// up in the object's own texture space (before its repeat).
ShadowContext FragmentShader::shadow_context(const Triangle& d, const Fragment& f) const {
    ShadowContext sh;
    sh.maps = &assets_.shadows();
    if (assets_.any_moments())
        for (int k = 0; k < 3; ++k) {
            double dx, dy;
            f.in.value(double(d.v[0].world[k]), double(d.v[1].world[k]), double(d.v[2].world[k]), &dx, &dy);
            sh.dpdx[k] = dx;
            sh.dpdy[k] = dy;
        }
    if (const Texture* st = d.assets->shadow_texture) {
        const Imath::V2d& r = d.object->repeat;
        Footprint fp = f.fp;
        fp.dsdx = float(fp.dsdx / r.x), fp.dsdy = float(fp.dsdy / r.x);
        fp.dtdx = float(fp.dtdx / r.y), fp.dtdy = float(fp.dtdy / r.y);
        const SampleOptions o = options_for(d.object->material, *st);
        float* texel = f.texel(st->base().nchannels);
        st->sample(float(f.S / r.x), float(f.T / r.y), fp, o, texel);
        sh.texture_light = d.object->material.shadow_light;
        sh.texture_visibility = std::clamp(double(texel[0]), 0.0, 1.0);
    }
    return sh;
}

// OpenGL's texture environments at Williams' level (the level is returned
// for the miplevel AOV).
V3d FragmentShader::textured(const Triangle& d, const Fragment& f, const V3d& color, float* lod) const {
    const SceneMaterial& mat = d.object->material;
    const SampleOptions o = options_for(mat, *d.assets->texture);
    const int tc = d.assets->texture->base().nchannels;
    float* texel = f.texel(tc);
    *lod = d.assets->texture->sample(float(f.S), float(f.T), f.fp, o, texel);
    const V3d cta = tc >= 3 ? V3d(texel[0], texel[1], texel[2]) : V3d(texel[0], texel[0], texel[0]);
    const double at = tc == 4 ? texel[3] : tc == 2 ? texel[1] : 1.0;
    // OpenGL's environments take the texture's colour unassociated (our
    // texels are premultiplied); decal weighs it by alpha itself.
    const V3d ct = at > 0 && at < 1 ? cta / at : at > 0 ? cta : V3d(0, 0, 0);
    const V3d cc = to_d(mat.blend_color);
    switch (mat.mode) {
    case TextureMode::Replace: return ct;
    case TextureMode::Modulate: return mul(color, ct);
    case TextureMode::Decal:
        // C = Cf (1 - At) + Ct At, Ct At being the premultiplied texel.
        return color * (1 - at) + cta;
    case TextureMode::Blend:
        return V3d(color.x * (1 - ct.x) + cc.x * ct.x, color.y * (1 - ct.y) + cc.y * ct.y,
                   color.z * (1 - ct.z) + cc.z * ct.z);
    }
    return color;
}

}  // namespace texkit
