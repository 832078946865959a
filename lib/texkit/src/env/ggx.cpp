// GGX's distribution, the chain's roughness and the DFG table (prefilter.h).
#include "texkit/env/prefilter.h"

#include "texkit/core/error.h"
#include "texkit/core/parallel.h"

#include <algorithm>
#include <cmath>

namespace texkit {

namespace {

constexpr double kPi = 3.14159265358979323846;

// A half vector of the GGX lobe about +z for the point u of [0, 1)^2
// (inverting the CDF of D(h) (n.h)).
Imath::V3d ggx_half_vector(const Imath::V2d& u, double alpha) {
    const double a2 = alpha * alpha;
    const double cos_h = std::sqrt((1 - u.x) / (1 + (a2 - 1) * u.x));
    const double sin_h = std::sqrt(std::max(0.0, 1 - cos_h * cos_h));
    const double phi = 2 * kPi * u.y;
    return {sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h};
}

}  // namespace

double ggx_d(double n_dot_h, double alpha) {
    const double a2 = alpha * alpha;
    const double d = n_dot_h * n_dot_h * (a2 - 1) + 1;
    return a2 / (kPi * d * d);
}

std::vector<double> ggx_chain_roughness(int levels, int spread) {
    spread = std::clamp(spread, 2, std::max(2, levels));
    std::vector<double> r(size_t(std::max(levels, 1)), 1.0);
    for (int k = 0; k < std::min(levels, spread); ++k)
        r[size_t(k)] = double(k) / (spread - 1);
    return r;
}

int ggx_chain_levels(int size) {
    int levels = 1;
    while ((size >> levels) >= 1)
        ++levels;
    return levels;
}

int ggx_chain_spread(int size) {
    int spread = 0;
    while ((size >> spread) >= 8)
        ++spread;
    return std::max(2, spread);
}

Imath::V2d hammersley(unsigned i, unsigned n) {
    unsigned bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return {(i + 0.5) / n, bits * 2.3283064365386963e-10};
}

Imath::V2d dfg_value(double n_dot_v, double roughness, int samples) {
    const double nov = std::clamp(n_dot_v, 1e-6, 1.0);
    const double alpha = roughness * roughness, a2 = alpha * alpha;
    const Imath::V3d v(std::sqrt(1 - nov * nov), 0, nov);
    double a = 0, b = 0;
    for (int i = 0; i < samples; ++i) {
        const Imath::V3d h = ggx_half_vector(hammersley(unsigned(i), unsigned(samples)), alpha);
        const double voh = v.dot(h);
        const Imath::V3d l = h * (2 * voh) - v;
        const double nol = l.z, noh = h.z;
        if (nol <= 0 || voh <= 0)
            continue;
        const double vis =
            0.5 / (nol * std::sqrt(nov * nov * (1 - a2) + a2) + nov * std::sqrt(nol * nol * (1 - a2) + a2));
        // f (n.l) / pdf(l) without F: D Vis (n.l) 4 (v.h) / (D (n.h)).
        const double g = vis * 4 * nol * voh / noh;
        const double fc = std::pow(1 - voh, 5);
        a += (1 - fc) * g;
        b += fc * g;
    }
    return {a / samples, b / samples};
}

Image dfg_table(int n, int samples, int threads) {
    if (n < 1 || samples < 1)
        throw UsageError("--dfg-table", "needs a size of at least 1");
    Image out(n, n, 2);
    out.channelnames = {"R", "G"};
    texkit::parallel_for(
        0, n,
        [&](int64_t y) {
            for (int x = 0; x < n; ++x) {
                const Imath::V2d ab = dfg_value((x + 0.5) / n, (y + 0.5) / n, samples);
                float* p = out.row(int(y)) + 2 * size_t(x);
                p[0] = float(ab.x), p[1] = float(ab.y);
            }
        },
        parallel_options(threads));
    return out;
}

}  // namespace texkit
