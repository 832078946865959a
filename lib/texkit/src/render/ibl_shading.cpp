// A physical material's environment light (issue 23): FragmentShader::physical.
#include "texkit/render/shading.h"

#include "shading_detail.h"

#include "texkit/env/prefilter.h"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace texkit {

using Imath::V3d;
using shading_detail::mul;
using shading_detail::to_d;

namespace {

// The split sum's DFG table (prefilter.h), made once a process the first
// time a physical material asks: 32 x 32 texels of 4096 half vectors
// (2.5e-3 of a direct integration at grazing n.v), looked up bilinearly.
constexpr int kDfgSize = 32, kDfgSamples = 4096;

const Image& dfg() {
    static std::once_flag once;
    static Image table;
    std::call_once(once, [] { table = dfg_table(kDfgSize, kDfgSamples); });
    return table;
}

// F0 A + B for the view's n.v and the roughness; at roughness 0 (the
// mirror: A = 1 - Fc, B = Fc exactly) Schlick's F0 + (1 - F0) Fc, so that
// F0 = 1 weighs the mirror by exactly 1.
V3d specular_weight(double nov, double roughness, const V3d& f0) {
    if (roughness <= 0) {
        const double fc = std::pow(1 - nov, 5);
        return f0 + (V3d(1, 1, 1) - f0) * fc;
    }
    const Image& t = dfg();
    const double x = std::clamp(nov * kDfgSize - 0.5, 0.0, kDfgSize - 1.0);
    const double y = std::clamp(roughness * kDfgSize - 0.5, 0.0, kDfgSize - 1.0);
    const int x0 = std::min(int(x), kDfgSize - 2), y0 = std::min(int(y), kDfgSize - 2);
    const double ax = x - x0, ay = y - y0;
    auto at = [&](int xx, int yy, int c) { return double(t.row(yy)[2 * xx + c]); };
    double ab[2];
    for (int c = 0; c < 2; ++c)
        ab[c] = (at(x0, y0, c) * (1 - ax) + at(x0 + 1, y0, c) * ax) * (1 - ay) +
                (at(x0, y0 + 1, c) * (1 - ax) + at(x0 + 1, y0 + 1, c) * ax) * ay;
    return f0 * ab[0] + V3d(ab[1], ab[1], ab[1]);
}

// The fractional chain level of a roughness: between the two levels whose
// texkit:roughness brackets it (the last past the end).
double chain_lod(const std::vector<double>& levels, double roughness) {
    for (size_t k = 1; k < levels.size(); ++k)
        if (roughness <= levels[k])
            return double(k - 1) + (roughness - levels[k - 1]) / std::max(1e-12, levels[k] - levels[k - 1]);
    return double(levels.size() - 1);
}

}  // namespace

// C = color + albedo E(n) + E_spec(r) (F0 A + B): the direct light as
// before (none without lights), the irradiance times the diffuse albedo (the material's diffuse
// through its texture), and the environment at the roughness's chain level
// (mirror_radiance: or the footprint's, if coarser) weighted by the DFG
// table for n.v.
V3d FragmentShader::physical(const Triangle& d, const Fragment& f, const V3d& normal, const V3d& color) const {
    const SceneMaterial& mat = d.object->material;
    const V3d n = normal.length() > 0 ? normal.normalized() : V3d(0, 0, 1);
    // (Without lights a legacy material is unlit, its diffuse colour as it
    // is; a physical one has only its environment's light.)
    V3d out = scene_.lights.empty() ? V3d(0, 0, 0) : color;
    if (d.assets->irradiance || d.assets->sh) {
        V3d albedo = to_d(mat.diffuse);
        if (d.assets->texture) {
            float lod = 0;
            albedo = textured(d, f, albedo, &lod);
        }
        V3d e(0, 0, 0);
        if (d.assets->sh) {
            float v[16];
            sh9_irradiance(*d.assets->sh, n, v);
            e = d.assets->sh->nchannels >= 3 ? V3d(v[0], v[1], v[2]) : V3d(v[0], v[0], v[0]);
        } else {
            const Environment& env = *d.assets->irradiance;
            const int ec = env.map->nchannels();
            float* v = f.texel(ec);
            env.map->lookup_lod(env.eye_space ? camera_.to_eye(n) : n, 0, v);
            e = ec >= 3 ? V3d(v[0], v[1], v[2]) : V3d(v[0], v[0], v[0]);
        }
        out += mul(albedo, e);
    }
    if (d.assets->environment) {
        const Environment& env = *d.assets->environment;
        const V3d P = f.attr(d, [](const Corner& c) { return to_d(c.world); });
        const double nov = std::clamp(n.dot((camera_.pos - P).normalized()), 1e-4, 1.0);
        const double min_lod = mat.roughness > 0 ? chain_lod(env.roughness, mat.roughness) : -1;
        const V3d E = mirror_radiance(d, f, normal, env, min_lod);
        out += mul(E, specular_weight(nov, mat.roughness, to_d(mat.specular_color)));
    }
    return out;
}

}  // namespace texkit
