// Environment reflection (12.1.1, 12.1.4-5): FragmentShader::reflected.
#include "texkit/render/shading.h"

#include "shading_detail.h"

#include <algorithm>
#include <cmath>

namespace texkit {

using Imath::V3d;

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

// A corner attribute (attr(corner), three floats) at the fragment, and its
// screen derivatives along x and y.
template <class Tri, class Frag, class Attr>
V3d with_slopes(const Tri& d, const Frag& f, Attr attr, V3d& dx, V3d& dy) {
    V3d v;
    for (int k = 0; k < 3; ++k) {
        double x, y;
        v[k] = f.in.value(double(attr(d.v[0])[k]), double(attr(d.v[1])[k]), double(attr(d.v[2])[k]), &x, &y);
        dx[k] = x;
        dy[k] = y;
    }
    return v;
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
    const V3d E = mirror_radiance(d, f, normal, *d.assets->environment, -1);
    return color * (1 - mat.reflectivity) + E * mat.reflectivity;
}

// The environment along the pixel's reflection, as above; a min_lod >= 0
// (a GGX chain's level for the roughness) makes it one lookup at that level
// or at the footprint's, whichever is coarser.
V3d FragmentShader::mirror_radiance(const Triangle& d, const Fragment& f, const V3d& normal, const Environment& env,
                                    double min_lod) const {
    V3d Px, Py, Nx, Ny;
    const V3d P = with_slopes(d, f, [](const auto& c) { return c.world; }, Px, Py);
    with_slopes(d, f, [](const auto& c) { return c.normal; }, Nx, Ny);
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
    const int ec = map.nchannels();
    float* ev = f.texel(2 * ec);
    // EWA (a sphere map's, a cube face's): each cell's own elliptical
    // lookup, its footprint its part of the pixel's at its own direction;
    // where the map has none (a lat-long map, a cell across a cube face's
    // edge), the probe.
    const SceneMaterial& mat = d.object->material;
    const bool ewa = min_lod < 0 && (mat.sampling ? *mat.sampling : sampling_.mode) == SampleMode::Ewa;
    if (ewa && n1 * n2 == 1 && map.lookup_ewa(dir, to_map(rx.dr), to_map(ry.dr), ev) >= 0)
        return ec >= 3 ? V3d(ev[0], ev[1], ev[2]) : V3d(ev[0], ev[0], ev[0]);
    if (min_lod >= 0) {
        map.lookup_lod(dir, std::max(min_lod, map.lod_for_texels(std::isfinite(major) ? major : 1e30)), ev);
        return ec >= 3 ? V3d(ev[0], ev[1], ev[2]) : V3d(ev[0], ev[0], ev[0]);
    }
    const double lod = map.lod_for_texels(cell);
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
                // (EWA: the cell's sides, 1/n1 of a pixel along (ex, ey), 1/n2 across.)
                if (!ewa || map.lookup_ewa(to_map(r), to_map((rx.dr * ex + ry.dr * ey) / n1),
                                           to_map((ry.dr * ex - rx.dr * ey) / n2), probe) < 0)
                    map.lookup_lod(to_map(r), lod, probe);
                for (int c = 0; c < ec; ++c)
                    ev[c] += probe[c] * weight;
            }
    }
    return ec >= 3 ? V3d(ev[0], ev[1], ev[2]) : V3d(ev[0], ev[0], ev[0]);
}

}  // namespace texkit
