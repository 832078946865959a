// Brute-force truths for the prefilter tests (test_prefilter.cpp): a small
// HDR sky like the samples' one, and the integrals of prefilter.h summed
// over every texel of it, each texel split into sub-points.
#pragma once

#include "texkit/core/image.h"
#include "texkit/env/envmap.h"
#include "texkit/env/prefilter.h"

#include <Imath/ImathVec.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace texkit_test {

// A 2h x h lat-long sky like samples/Makefile's: a blue gradient above the
// horizon, a checkered ground below, a sun of 40 and two blocks.
inline texkit::Image sky_latlong(int h) {
    const int w = 2 * h;
    texkit::Image img(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = img.row(y) + 3 * size_t(x);
            const double t = double(y) / (h - 1);
            if (t < 0.5) {
                const double a = t * 2;
                p[0] = float(0.15 + a * 0.6), p[1] = float(0.3 + a * 0.52), p[2] = float(0.8 + a * 0.15);
            } else {
                const bool c = ((x * 32 / w) + (y * 16 / h)) % 2;
                p[0] = c ? 0.32f : 0.1f, p[1] = c ? 0.22f : 0.26f, p[2] = c ? 0.1f : 0.08f;
            }
        }
    auto box = [&](int x0, int y0, int bw, int bh, float r, float g, float b) {
        for (int y = y0; y < std::min(h, y0 + bh); ++y)
            for (int x = x0; x < std::min(w, x0 + bw); ++x) {
                float* p = img.row(y) + 3 * size_t(x);
                p[0] = r, p[1] = g, p[2] = b;
            }
    };
    box(w * 350 / 512, h * 40 / 256, std::max(1, w * 12 / 512), std::max(1, h * 12 / 256), 40, 38, 30);
    box(w * 60 / 512, h * 88 / 256, std::max(1, w * 24 / 512), std::max(1, h * 40 / 256), 0.8f, 0.1f, 0.05f);
    box(w * 200 / 512, h * 72 / 256, std::max(1, w * 16 / 512), std::max(1, h * 56 / 256), 0.9f, 0.75f, 0.1f);
    return img;
}

// A lat-long image as sub-points: directions, solid angles and the
// bilinear value there (longitude periodic over w - 1 columns, latitude
// clamped, as envmap.h's lat-long map).
struct SubPoints {
    std::vector<Imath::V3d> dir;
    std::vector<double> omega;
    std::vector<Imath::V3d> value;
};

inline SubPoints sub_points(const texkit::Image& img, int k) {
    const int w = img.width, h = img.height;
    const double pi = 3.14159265358979323846;
    const double dlon = 2 * pi / (w - 1) / k, dlat = pi / (h - 1) / k;
    SubPoints s;
    auto texel = [&](int x, int y) {
        x = ((x % (w - 1)) + (w - 1)) % (w - 1);
        y = std::clamp(y, 0, h - 1);
        const float* p = img.row(y) + 3 * size_t(x);
        return Imath::V3d(p[0], p[1], p[2]);
    };
    for (int j = 0; j < (h - 1) * k; ++j)
        for (int i = 0; i < (w - 1) * k; ++i) {
            const double px = (i + 0.5) / k, py = (j + 0.5) / k;
            const Imath::V3d d = texkit::latlong_direction(Imath::V2d(px, py), w, h);
            const int x0 = int(std::floor(px)), y0 = int(std::floor(py));
            const double ax = px - x0, ay = py - y0;
            const Imath::V3d v = (texel(x0, y0) * (1 - ax) + texel(x0 + 1, y0) * ax) * (1 - ay) +
                                 (texel(x0, y0 + 1) * (1 - ax) + texel(x0 + 1, y0 + 1) * ax) * ay;
            s.dir.push_back(d);
            s.omega.push_back(std::sqrt(std::max(0.0, 1 - d.y * d.y)) * dlon * dlat);
            s.value.push_back(v);
        }
    return s;
}

// T(r) of prefilter.h, summed over the sub-points.
inline Imath::V3d truth_ggx(const SubPoints& s, const Imath::V3d& r, double roughness) {
    const double alpha = roughness * roughness;
    Imath::V3d sum(0, 0, 0);
    double total = 0;
    for (size_t i = 0; i < s.dir.size(); ++i) {
        const double nl = r.dot(s.dir[i]);
        if (nl <= 0)
            continue;
        const Imath::V3d hv = (s.dir[i] + r).normalized();
        const double w = texkit::ggx_d(hv.dot(r), alpha) * nl * s.omega[i];
        sum += s.value[i] * w;
        total += w;
    }
    return sum / total;
}

// E(n) of prefilter.h, summed over the sub-points.
inline Imath::V3d truth_irradiance(const SubPoints& s, const Imath::V3d& n) {
    Imath::V3d sum(0, 0, 0);
    for (size_t i = 0; i < s.dir.size(); ++i) {
        const double c = n.dot(s.dir[i]);
        if (c > 0)
            sum += s.value[i] * (c * s.omega[i]);
    }
    return sum / 3.14159265358979323846;
}

// m directions spread evenly over the sphere (a Fibonacci set).
inline std::vector<Imath::V3d> fibonacci_directions(int m) {
    std::vector<Imath::V3d> d;
    const double golden = 3.14159265358979323846 * (3 - std::sqrt(5.0));
    for (int i = 0; i < m; ++i) {
        const double y = 1 - (i + 0.5) * 2 / m, r = std::sqrt(1 - y * y);
        d.emplace_back(r * std::cos(golden * i), y, r * std::sin(golden * i));
    }
    return d;
}

// sqrt(sum |e - t|^2 / sum |t|^2), and the worst |e - t| / |t|.
struct RelativeError {
    double rms = 0, worst = 0;
};
inline RelativeError relative_error(const std::vector<Imath::V3d>& e, const std::vector<Imath::V3d>& t) {
    double num = 0, den = 0;
    RelativeError r;
    for (size_t i = 0; i < e.size(); ++i) {
        num += (e[i] - t[i]).length2();
        den += t[i].length2();
        r.worst = std::max(r.worst, (e[i] - t[i]).length() / t[i].length());
    }
    r.rms = std::sqrt(num / den);
    return r;
}

}  // namespace texkit_test
