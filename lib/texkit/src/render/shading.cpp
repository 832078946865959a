#include "texkit/render/shading.h"

#include "texkit/core/error.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace texkit {

using Imath::V3d;

namespace {

V3d to_v3d(const Imath::V3f& c) { return {c.x, c.y, c.z}; }

V3d clamp01(const V3d& c) {
    return {std::clamp(c.x, 0.0, 1.0), std::clamp(c.y, 0.0, 1.0), std::clamp(c.z, 0.0, 1.0)};
}

V3d mul(const V3d& a, const V3d& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

V3d to_d(const Imath::V3f& v) { return {v.x, v.y, v.z}; }

// The direction toward light l from p and its attenuation (intensity,
// spot cone); false where the light does not reach p.
bool light_direction(const SceneLight& l, const V3d& p, V3d& L, double& atten) {
    atten = l.intensity;
    if (l.kind == SceneLight::Kind::Directional) {
        L = -l.direction.normalized();
        return true;
    }
    L = (l.position - p);
    const double d = L.length();
    if (d == 0)
        return false;
    L /= d;
    if (l.kind == SceneLight::Kind::Spot) {
        const double cosang = (-L).dot(l.direction.normalized());
        if (cosang < std::cos(l.cone * M_PI / 180.0))
            return false;
        atten *= std::pow(std::max(0.0, cosang), l.falloff);
    }
    return true;
}

}  // namespace

int aov_channels(Aov aov) {
    return aov == Aov::Depth || aov == Aov::MipLevel ? 1 : aov == Aov::Uv ? 2 : 3;
}

V3d light_sum(const Scene& sc, const SceneMaterial& m, const V3d& p, V3d n, const V3d& eye, LightSet set,
              const ShadowContext& shadows, const V3d* diffuse) {
    n = n.length() > 0 ? n.normalized() : n;
    const V3d kd = diffuse ? *diffuse : to_v3d(m.diffuse), ks = to_v3d(m.specular);
    if (sc.lights.empty())
        return set == LightSet::Shadowed ? V3d(0, 0, 0) : kd;  // no lights: unlit, as OpenGL with lighting off
    V3d c(0, 0, 0);
    if (set != LightSet::Shadowed)
        c = mul(to_v3d(sc.ambient), kd);
    const V3d v = (eye - p).normalized();
    for (size_t li = 0; li < sc.lights.size(); ++li) {
        const SceneLight& l = sc.lights[li];
        const ShadowMap* sm = shadows.maps && li < shadows.maps->size() ? (*shadows.maps)[li] : nullptr;
        const bool baked = int(li) == shadows.texture_light;
        const bool shadowed = sm || baked;
        if ((set == LightSet::Unshadowed && shadowed) || (set == LightSet::Shadowed && !shadowed))
            continue;
        V3d L(0, 0, 0);
        double atten = 0;
        if (!light_direction(l, p, L, atten))
            continue;
        const double ndl = n.dot(L);
        if (ndl <= 0)
            continue;
        if (baked) {
            atten *= shadows.texture_visibility;
        } else if (sm) {
            ShadowQuery q;
            q.p = p, q.dpdx = shadows.dpdx, q.dpdy = shadows.dpdy;
            q.bias = l.shadow_bias, q.softness = l.shadow_softness;
            q.tan_theta = std::sqrt(std::max(0.0, 1 - ndl * ndl)) / ndl;
            atten *= sm->visibility(q);
        }
        if (shadowed && atten == 0)
            continue;
        const V3d hv = (L + v).normalized();
        const double spec = std::pow(std::max(0.0, n.dot(hv)), m.shininess);
        const V3d lc = to_v3d(l.color) * atten;
        c += V3d(lc.x * (kd.x * ndl + ks.x * spec), lc.y * (kd.y * ndl + ks.y * spec),
                 lc.z * (kd.z * ndl + ks.z * spec));
    }
    return c;
}

V3d light(const Scene& sc, const SceneMaterial& m, const V3d& p, const V3d& n, const V3d& eye, LightSet set,
          const ShadowContext& shadows, const V3d* diffuse) {
    return clamp01(light_sum(sc, m, p, n, eye, set, shadows, diffuse));
}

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

// A triangle as its fragments see it: the draw list's indices resolved.
struct FragmentShader::Triangle {
    const TriangleSetup& setup;
    const std::array<Corner, 3>& v;
    const SceneObject* object;
    const MaterialAssets* assets;
    const FaceShading& face;
};

// A fragment's interpolation: perspective-correct weights, texture
// coordinates and their exact screen derivatives (lane i of a batch's).
struct FragmentShader::Fragment {
    PerspectiveInterpolator in;
    std::array<double, 3> wv;
    double S = 0, T = 0;
    Footprint fp;
    V3d P{0, 0, 0};  // world position (where something needs it)
    std::vector<float>* scratch;

    Fragment(const TriangleSetup& t, const double* l, const std::array<simd::D4, 3>& w,
             const LaneTexcoords& tc, int i, std::vector<float>* s)
        : in(t, l), wv{w[0][i], w[1][i], w[2][i]}, S(tc.s[i]), T(tc.t[i]), scratch(s) {
        fp.dsdx = tc.dsdx[i], fp.dsdy = tc.dsdy[i], fp.dtdx = tc.dtdx[i], fp.dtdy = tc.dtdy[i];
    }
    template <class Get>
    V3d attr(const Triangle& d, Get get) const {
        return get(d.v[0]) * wv[0] + get(d.v[1]) * wv[1] + get(d.v[2]) * wv[2];
    }
    float* texel(int channels) const {
        if (size_t(channels) > scratch->size())
            scratch->resize(size_t(channels));
        return scratch->data();
    }
};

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

void FragmentShader::shade_one(const Triangle& d, Fragment& f, float* px, FragmentCounts& counts) const {
    ++counts.fragments;
    if (aov_ == Aov::Depth) {
        px[0] = float(f.attr(d, [](const Corner& v) { return V3d(double(v.eye_depth), 0, 0); }).x);
        return;
    }
    const SceneMaterial& mat = d.object->material;
    const bool any_shadow = assets_.any_shadow() || d.assets->shadow_texture;
    // (The normal only where something uses it.)
    const bool wants_normal = aov_ == Aov::Normal || mat.shading == Shading::Phong || d.assets->bump ||
                              d.assets->environment || any_shadow;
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
    if (d.assets->environment && mat.reflectivity > 0)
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
    SampleOptions o = sampling_;
    o.wrap = d.assets->bump->wrap;
    const int bc = d.assets->bump->levels[0].nchannels;
    float* texel = f.texel(bc);
    sample(d.assets->bump->levels, float(f.S), float(f.T), f.fp, o, texel);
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
        SampleOptions o = sampling_;
        o.wrap = st->wrap;
        float* texel = f.texel(st->levels[0].nchannels);
        sample(st->levels, float(f.S / r.x), float(f.T / r.y), fp, o, texel);
        sh.texture_light = d.object->material.shadow_light;
        sh.texture_visibility = std::clamp(double(texel[0]), 0.0, 1.0);
    }
    return sh;
}

// OpenGL's texture environments at Williams' level (the level is returned
// for the miplevel AOV).
V3d FragmentShader::textured(const Triangle& d, const Fragment& f, const V3d& color, float* lod) const {
    const SceneMaterial& mat = d.object->material;
    SampleOptions o = sampling_;
    o.wrap = d.assets->texture->wrap;
    const int tc = d.assets->texture->levels[0].nchannels;
    float* texel = f.texel(tc);
    *lod = sample(d.assets->texture->levels, float(f.S), float(f.T), f.fp, o, texel);
    const V3d cta = tc >= 3 ? V3d(texel[0], texel[1], texel[2]) : V3d(texel[0], texel[0], texel[0]);
    const double at = tc == 4 ? texel[3] : tc == 2 ? texel[1] : 1.0;
    // OpenGL's environments take the texture's colour unassociated (our
    // texels are premultiplied); decal weighs it by alpha itself.
    const V3d ct = at > 0 && at < 1 ? cta / at : at > 0 ? cta : V3d(0, 0, 0);
    const V3d cc = to_v3d(mat.blend_color);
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

namespace {

// The mirror direction of the view ray from eye to p about n (any length
// > 0; zero: +z).
V3d reflect_view(const V3d& eye, const V3d& p, V3d n) {
    n = n.length() > 0 ? n.normalized() : V3d(0, 0, 1);
    const V3d v = (p - eye).normalized();
    return v - n * (2 * n.dot(v));
}

// The same and its derivative for a change dp of p and dn of n.
struct Reflection {
    V3d r, dr;
};
Reflection reflect_view(const V3d& eye, const V3d& p, const V3d& n0, const V3d& dp, const V3d& dn0) {
    const double nl = n0.length();
    const V3d n = nl > 0 ? n0 / nl : V3d(0, 0, 1);
    const V3d dn = nl > 0 ? (dn0 - n * n.dot(dn0)) / nl : V3d(0, 0, 0);
    const double vl = (p - eye).length();
    const V3d v = (p - eye) / vl, dv = (dp - v * v.dot(dp)) / vl;
    const double nv = n.dot(v);
    return {v - n * (2 * nv), dv - (dn * nv + n * (dn.dot(v) + n.dot(dv))) * 2};
}

// A pixel's lookups: up to kMinorLookups across its footprint's minor axis,
// up to kLookups in all.
constexpr int kMinorLookups = 2, kLookups = 32;

}  // namespace

// Environment reflection: R = V - 2 N (N.V), the environment along R
// averaged over the pixel. The footprint is measured in the map's own texels
// (EnvironmentMap::texel_change of R's exact screen derivatives), not as an
// angle: a sphere map's texels grow toward its rim and a cube's shrink toward
// its corners. Its ellipse (the singular values and vectors of the 2 x 2 map
// from a pixel step to texels) says where to look: n1 lookups spread across
// the pixel along the major axis and n2 across the minor one, each at the
// level of its own cell (OpenGL's anisotropic filtering, with the minor
// axis split too: a single lookup at a 1.3-texel footprint blends in a level
// that is blurrier than the pixel's true average). Each lookup's direction
// is the reflection at its point of the pixel, not R plus a step along dR:
// near a silhouette R turns ever faster, and the pixel's average is a band of
// the environment that a linear step overshoots. Composited by reflectivity.
V3d FragmentShader::reflected(const Triangle& d, const Fragment& f, const V3d& normal, const V3d& color) const {
    const SceneMaterial& mat = d.object->material;
    V3d P, Px, Py, Nx, Ny;
    for (int k = 0; k < 3; ++k) {
        double dx, dy;
        P[k] = f.in.value(double(d.v[0].world[k]), double(d.v[1].world[k]), double(d.v[2].world[k]), &dx, &dy);
        Px[k] = dx;
        Py[k] = dy;
    }
    for (int k = 0; k < 3; ++k) {
        double dx, dy;
        f.in.value(double(d.v[0].normal[k]), double(d.v[1].normal[k]), double(d.v[2].normal[k]), &dx, &dy);
        Nx[k] = dx;
        Ny[k] = dy;
    }
    const Environment& env = *d.assets->environment;
    const EnvironmentMap& map = *env.map;
    auto to_map = [&](const V3d& r) { return env.eye_space ? camera_.to_eye(r) : r; };
    const Reflection rx = reflect_view(camera_.pos, P, normal, Px, Nx);
    const Reflection ry = reflect_view(camera_.pos, P, normal, Py, Ny);
    const V3d dir = to_map(rx.r);
    const Imath::V2d a = map.texel_change(dir, to_map(rx.dr)), b = map.texel_change(dir, to_map(ry.dr));
    // The ellipse: eigenvalues of M^T M (M = [a b]) and the screen
    // direction (ex, ey) of the major axis.
    const double A = a.dot(a), B = a.dot(b), C = b.dot(b);
    const double mid = (A + C) / 2, off = std::sqrt((A - C) * (A - C) / 4 + B * B);
    const double major = std::sqrt(mid + off), minor = std::sqrt(std::max(0.0, mid - off));
    int n1 = 1, n2 = 1;
    double cell = 1e30;  // (a footprint without bounds: the coarsest level)
    if (std::isfinite(major)) {
        // Cells of at most a texel where the lookups suffice (a bilinear
        // lookup is then close to its cell's average), else as many as
        // they allow, each at the level of its size.
        n2 = int(std::clamp(std::ceil(minor), 1.0, double(kMinorLookups)));
        n1 = int(std::clamp(std::ceil(major / std::max(minor / n2, 1.0)), 1.0, double(kLookups / n2)));
        cell = std::max(minor / n2, major / n1);
    }
    const double lod = map.lod_for_texels(cell);
    const int ec = map.nchannels();
    float* ev = f.texel(2 * ec);
    if (n1 * n2 == 1) {
        map.lookup_lod(dir, lod, ev);
    } else {
        // The major axis's screen direction (ex, ey): an eigenvector of
        // M^T M, from whichever row of M^T M - major^2 cannot vanish (with
        // A = C and B = 0 the footprint is round and either axis will do).
        double ex = A >= C ? mid + off - C : B, ey = A >= C ? B : mid + off - A;
        const double el = std::hypot(ex, ey);
        ex = el > 0 ? ex / el : 1, ey = el > 0 ? ey / el : 0;
        const V3d dp1 = Px * ex + Py * ey, dn1 = Nx * ex + Ny * ey;  // along the major axis
        const V3d dp2 = Py * ex - Px * ey, dn2 = Ny * ex - Nx * ey;  // across it
        std::fill(ev, ev + ec, 0.0f);
        float* probe = ev + ec;
        const float weight = 1.0f / float(n1 * n2);
        for (int j = 0; j < n2; ++j)
            for (int i = 0; i < n1; ++i) {
                const double t = (i + 0.5) / n1 - 0.5, u = (j + 0.5) / n2 - 0.5;
                const V3d r = reflect_view(camera_.pos, P + dp1 * t + dp2 * u, normal + dn1 * t + dn2 * u);
                map.lookup_lod(to_map(r), lod, probe);
                for (int c = 0; c < ec; ++c)
                    ev[c] += probe[c] * weight;
            }
    }
    const V3d E = ec >= 3 ? V3d(ev[0], ev[1], ev[2]) : V3d(ev[0], ev[0], ev[0]);
    return color * (1 - mat.reflectivity) + E * mat.reflectivity;
}

}  // namespace texkit
