#include "texkit/render/raster.h"
#include "texkit/core/parallel.h"


#include <limits>

namespace texkit {

TriangleSetup setup_triangle(const ScreenVertex& p0, const ScreenVertex& p1,
                             const ScreenVertex& p2, int width, int height) {
    TriangleSetup t;
    const ScreenVertex* v[3] = {&p0, &p1, &p2};
    t.z = {p0.z, p1.z, p2.z};
    t.inv_w = {p0.inv_w, p1.inv_w, p2.inv_w};
    // Snap to 1/256 pixel (clamped far outside any image: the guard band).
    constexpr double kLimit = double(1LL << 40);
    for (size_t k = 0; k < 3; ++k) {
        if (!std::isfinite(v[k]->x) || !std::isfinite(v[k]->y))
            return t;
        t.X[k] = std::llround(std::clamp(v[k]->x * 256.0, -kLimit, kLimit));
        t.Y[k] = std::llround(std::clamp(v[k]->y * 256.0, -kLimit, kLimit));
    }
    const __int128 area2 = __int128(t.X[1] - t.X[0]) * (t.Y[2] - t.Y[0]) -
                           __int128(t.X[2] - t.X[0]) * (t.Y[1] - t.Y[0]);
    if (area2 == 0)
        return t;
    t.positive = area2 > 0;
    // Interpolation from the exact vertices (coverage is the snapped
    // triangle's; at its edges l may dip below 0 by 1/512 pixel's worth):
    // l_k is the area of the sub-triangle opposite vertex k over the whole,
    // a plane through the other two vertices, 1 at vertex k.
    const double area = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
    if (!(area != 0) || !std::isfinite(area))
        return t;
    for (int k = 0; k < 3; ++k) {
        const size_t q = size_t((k + 1) % 3), r = size_t((k + 2) % 3);
        const double qx = v[q]->x, qy = v[q]->y, rx = v[r]->x, ry = v[r]->y;
        const double a = (qy - ry) / area, b = (rx - qx) / area;
        t.a[size_t(k)] = a;
        t.b[size_t(k)] = b;
        t.c[size_t(k)] = -(a * qx + b * qy);
        // Top-left: a left edge has the inside to its right (a > 0); a top
        // edge is horizontal with the inside below it (b > 0, y down).
        const long long dy = t.Y[q] - t.Y[r], dx = t.X[r] - t.X[q];
        const int sa = (dy > 0) - (dy < 0), sb = (dx > 0) - (dx < 0);
        const int sign = t.positive ? 1 : -1;
        t.inclusive[size_t(k)] = sa * sign > 0 || (sa == 0 && sb * sign > 0);
    }
    // Pixel bounds: centres inside the vertices' box.
    const double minx = std::min({p0.x, p1.x, p2.x}), maxx = std::max({p0.x, p1.x, p2.x});
    const double miny = std::min({p0.y, p1.y, p2.y}), maxy = std::max({p0.y, p1.y, p2.y});
    // (Clamped as doubles first: guard-band coordinates may be huge.)
    auto clamp = [](double v, int hi) { return int(std::clamp(v, -1.0, double(hi))); };
    t.x0 = std::max(0, clamp(std::floor(minx - 0.5), width));
    t.y0 = std::max(0, clamp(std::floor(miny - 0.5), height));
    t.x1 = std::min(width - 1, clamp(std::ceil(maxx - 0.5), width));
    t.y1 = std::min(height - 1, clamp(std::ceil(maxy - 0.5), height));
    t.empty = t.x0 > t.x1 || t.y0 > t.y1;
    return t;
}

void for_each_band(const Bins& bins, int threads, const std::function<void(int band)>& draw) {
    texkit::parallel_for_chunked(
        0, bins.count(), 1,
        [&](int64_t b0, int64_t b1) {
            for (int64_t b = b0; b < b1; ++b)
                draw(int(b));
        },
        parallel_options(threads));
}

namespace {

// The point of segment a-b nearest p, as the parameter along it.
double nearest_on_segment(double ax, double ay, double bx, double by, double px, double py) {
    const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    return len2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
}

}  // namespace

void rasterize_conservative(const double x[3], const double y[3], int width, int height,
                            const std::function<void(int, int, const TexelHit&)>& texel) {
    const double area2 = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if (!(std::abs(area2) > 0) || !std::isfinite(area2))
        return;
    const int i0 = std::max(0, int(std::floor(std::min({x[0], x[1], x[2]})))),
              i1 = std::min(width - 1, int(std::floor(std::max({x[0], x[1], x[2]})))),
              j0 = std::max(0, int(std::floor(std::min({y[0], y[1], y[2]})))),
              j1 = std::min(height - 1, int(std::floor(std::max({y[0], y[1], y[2]}))));
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const double px = i + 0.5, py = j + 0.5;
            TexelHit h;
            bool inside = true;
            // l_k: the signed area opposite vertex k over the whole; and
            // whether the texel square reaches across edge k (the edge
            // function at the centre plus half the square's extent along
            // the edge's normal).
            bool touches = true;
            for (int k = 0; k < 3; ++k) {
                const int q = (k + 1) % 3, r = (k + 2) % 3;
                const double a = y[q] - y[r], b = x[r] - x[q];  // gradient of l_k times area2
                const double e = (a * (px - x[q]) + b * (py - y[q])) / area2;
                h.l[k] = e;
                inside = inside && e >= 0;
                touches = touches && e + 0.5 * (std::abs(a) + std::abs(b)) / std::abs(area2) >= 0;
            }
            if (!touches)
                continue;
            h.distance = 0;
            h.interior = inside && std::min({h.l[0], h.l[1], h.l[2]}) > 1e-9;
            if (!inside) {
                // The nearest point of the triangle: on one of its edges.
                double best = std::numeric_limits<double>::infinity();
                for (int k = 0; k < 3; ++k) {
                    const int a = (k + 1) % 3, b = (k + 2) % 3;  // edge a-b, opposite k
                    const double t = nearest_on_segment(x[a], y[a], x[b], y[b], px, py);
                    const double qx = x[a] + t * (x[b] - x[a]), qy = y[a] + t * (y[b] - y[a]);
                    const double d = std::hypot(qx - px, qy - py);
                    if (d < best) {
                        best = d;
                        h.l[k] = 0, h.l[a] = 1 - t, h.l[b] = t;
                    }
                }
                h.distance = best;
                if (best > 0.7072)  // beyond the square's corners: the bounds overreached
                    continue;
            }
            texel(i, j, h);
        }
}

}  // namespace texkit
