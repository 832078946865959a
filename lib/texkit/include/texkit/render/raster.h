// Triangle rasterisation (chapter 12.2, issue 5): the scanline core of
// texrender, in screen space.
//
// Screen space: x to the right and y down, in pixels; pixel (i, j) covers
// [i, i+1) x [j, j+1) and is sampled at its centre (i + 1/2, j + 1/2).
// Vertices are snapped to 1/256 of a pixel and coverage is decided with
// exact integer edge functions (as Direct3D's 8 bits of sub-pixel precision):
// triangles that share a vertex or an edge decide every tie the same way, so
// a closed mesh is watertight.
// A pixel belongs to a triangle when its centre is inside, or on an edge that
// is a top edge (horizontal, the other vertex below it) or a left edge: the
// top-left rule of Direct3D and OpenGL implementations, so that two triangles
// sharing an edge cover every pixel along it exactly once. Triangles of
// either winding are drawn; degenerate ones (zero area) cover nothing.
//
// Each covered pixel is visited once, rows top to bottom, pixels left to
// right, with its screen-space barycentrics l0, l1, l2 (linear in x and y,
// summing to 1). TriangleSetup carries their gradients, so that shaders can
// interpolate perspective-correctly and take exact per-pixel derivatives
// (PerspectiveInterpolator), as Williams' level selection needs.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "texkit/core/simd.h"

namespace texkit {

struct ScreenVertex {
    double x = 0, y = 0;  // pixels
    double z = 0;         // depth, 0 near .. 1 far
    double inv_w = 1;     // 1 / clip-space w (1 for device-space input)
};

struct TriangleSetup {
    // Per vertex: depth and 1 / w (what fragments interpolate; the
    // positions live on as the edges below).
    std::array<double, 3> z{}, inv_w{1, 1, 1};
    // l_k(x, y) = a[k] x + b[k] y + c[k].
    std::array<double, 3> a{}, b{}, c{};
    // Snapped vertices (1/256 pixel).
    std::array<long long, 3> X{}, Y{};
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // pixel bounds (inclusive), clipped to the image
    // Per edge k (opposite vertex k): whether pixels exactly on it are in.
    std::array<bool, 3> inclusive{};
    bool positive = true;  // orientation of the snapped triangle
    bool empty = true;
};

// Edge setup; empty when the triangle has no area or misses the image.
TriangleSetup setup_triangle(const ScreenVertex& p0, const ScreenVertex& p1,
                             const ScreenVertex& p2, int width, int height);

// The edge function of edge k at sub-pixel point (px, py), exact, with the
// sign making the inside positive.
inline __int128 edge_value(const TriangleSetup& t, int k, long long px, long long py) {
    const size_t q = size_t((k + 1) % 3), r = size_t((k + 2) % 3);
    const __int128 e = __int128(t.X[r] - t.X[q]) * (py - t.Y[q]) - __int128(t.Y[r] - t.Y[q]) * (px - t.X[q]);
    return t.positive ? e : -e;
}

// Whether the triangle's snapped coordinates are small enough for 64-bit
// edge functions: every |X|, |Y| and pixel centre under 2^29 sub-pixels
// (2^21 pixels; the guard band of a 32768-pixel image), so that products
// of differences stay under 2^61.
inline bool fits_64bit_edges(const TriangleSetup& t) {
    constexpr long long kMax = 1LL << 29;
    for (size_t k = 0; k < 3; ++k)
        if (t.X[k] <= -kMax || t.X[k] >= kMax || t.Y[k] <= -kMax || t.Y[k] >= kMax)
            return false;
    return 256LL * (t.x1 + 1) < kMax && 256LL * (t.y1 + 1) < kMax;
}

// Visits every pixel the triangle covers: fragment(x, y, l) with l[3] the
// barycentrics at the pixel centre.
// The edge functions are stepped from pixel to pixel (one 64-bit add per
// edge), each row started from its exact value: the same integers as
// edge_value, so the same pixels; triangles too large for 64 bits are
// evaluated per pixel in 128 bits.
template <class Fragment>
void rasterize_rows(const TriangleSetup& t, int row0, int row1, Fragment&& fragment);
template <class Fragment>
void rasterize(const TriangleSetup& t, Fragment&& fragment) {
    rasterize_rows(t, t.y0, t.y1, std::forward<Fragment>(fragment));
}

// The same, restricted to rows row0 .. row1 (a band; band_part without the
// copy).
template <class Fragment>
void rasterize_rows(const TriangleSetup& t, int row0, int row1, Fragment&& fragment) {
    const int y0 = std::max(t.y0, row0), y1 = std::min(t.y1, row1);
    if (t.empty || y0 > y1)
        return;
    auto visit = [&](int x, int y, double py) {
        const double px = x + 0.5;
        double l[3];
        for (int k = 0; k < 3; ++k)
            l[k] = t.a[size_t(k)] * px + t.b[size_t(k)] * py + t.c[size_t(k)];
        fragment(x, y, static_cast<const double*>(l));
    };
    if (!fits_64bit_edges(t)) {
        for (int y = y0; y <= y1; ++y) {
            const double py = y + 0.5;
            const long long sy = (2LL * y + 1) * 128;
            for (int x = t.x0; x <= t.x1; ++x) {
                const long long sx = (2LL * x + 1) * 128;
                bool in = true;
                for (int k = 0; k < 3 && in; ++k) {
                    const __int128 e = edge_value(t, k, sx, sy);
                    in = e > 0 || (e == 0 && t.inclusive[size_t(k)]);
                }
                if (in)
                    visit(x, y, py);
            }
        }
        return;
    }
    // e_k(sx, sy) = A_k sx + B_k sy + C_k with the inside positive; an edge
    // that does not own its pixels is lowered by one, so that a pixel is
    // in exactly when all three are >= 0.
    long long A[3], B[3], C[3];
    for (size_t k = 0; k < 3; ++k) {
        const size_t q = (k + 1) % 3, r = (k + 2) % 3;
        const long long dx = t.X[r] - t.X[q], dy = t.Y[r] - t.Y[q];
        A[k] = -dy, B[k] = dx, C[k] = dy * t.X[q] - dx * t.Y[q];
        if (!t.positive)
            A[k] = -A[k], B[k] = -B[k], C[k] = -C[k];
        if (!t.inclusive[k])
            C[k] -= 1;
    }
    const long long sx0 = (2LL * t.x0 + 1) * 128;
    for (int y = y0; y <= y1; ++y) {
        const long long sy = (2LL * y + 1) * 128;
        long long e0 = A[0] * sx0 + B[0] * sy + C[0], e1 = A[1] * sx0 + B[1] * sy + C[1],
                  e2 = A[2] * sx0 + B[2] * sy + C[2];
        const long long s0 = 256 * A[0], s1 = 256 * A[1], s2 = 256 * A[2];
        const double py = y + 0.5;
        for (int x = t.x0; x <= t.x1; ++x, e0 += s0, e1 += s1, e2 += s2)
            if ((e0 | e1 | e2) >= 0)
                visit(x, y, py);
    }
}

// Perspective-correct interpolation of a vertex attribute at a pixel, and
// its exact derivatives along x and y: with W = sum l_k / w_k and
// A = sum l_k a_k / w_k (both linear in screen space), a = A / W and
// da/dx = (dA/dx - a dW/dx) / W.
struct PerspectiveInterpolator {
    double W = 1, dWdx = 0, dWdy = 0;
    const TriangleSetup* t = nullptr;
    const double* l = nullptr;

    PerspectiveInterpolator(const TriangleSetup& setup, const double* lambda) : t(&setup), l(lambda) {
        W = dWdx = dWdy = 0;
        for (size_t k = 0; k < 3; ++k) {
            W += l[k] * t->inv_w[k];
            dWdx += t->a[k] * t->inv_w[k];
            dWdy += t->b[k] * t->inv_w[k];
        }
    }
    // Perspective-correct weights of the three vertices (summing to 1).
    std::array<double, 3> weights() const {
        return {l[0] * t->inv_w[0] / W, l[1] * t->inv_w[1] / W, l[2] * t->inv_w[2] / W};
    }
    // The attribute with vertex values a0, a1, a2, and its derivatives.
    double value(double a0, double a1, double a2, double* ddx = nullptr, double* ddy = nullptr) const {
        const double av[3] = {a0, a1, a2};
        double A = 0, Ax = 0, Ay = 0;
        for (size_t k = 0; k < 3; ++k) {
            const double aw = av[k] * t->inv_w[k];
            A += l[k] * aw;
            Ax += t->a[k] * aw;
            Ay += t->b[k] * aw;
        }
        const double v = A / W;
        if (ddx)
            *ddx = (Ax - v * dWdx) / W;
        if (ddy)
            *ddy = (Ay - v * dWdy) / W;
        return v;
    }
};

// PerspectiveInterpolator for simd::kLanes fragments of one triangle at
// once (D: simd::D4 or simd::Scalar4), lane i at barycentrics l[i]: the
// same operations in the same order, so each lane's results are the bits
// PerspectiveInterpolator gives it.
template <class D>
struct PerspectiveLanes {
    D W, dWdx, dWdy;
    D l[3];
    const TriangleSetup* t;

    PerspectiveLanes(const TriangleSetup& setup, const double (*lambda)[3], int n) : t(&setup) {
        for (size_t k = 0; k < 3; ++k) {
            double lk[simd::kLanes] = {};
            for (int i = 0; i < simd::kLanes; ++i)
                lk[i] = lambda[i < n ? i : 0][k];  // (unused lanes repeat lane 0)
            l[k] = D::load(lk);
        }
        W = D(0.0);
        double wx = 0, wy = 0;
        for (size_t k = 0; k < 3; ++k) {
            W += l[k] * D(t->inv_w[k]);
            wx += t->a[k] * t->inv_w[k];
            wy += t->b[k] * t->inv_w[k];
        }
        dWdx = D(wx), dWdy = D(wy);
    }
    std::array<D, 3> weights() const {
        return {l[0] * D(t->inv_w[0]) / W, l[1] * D(t->inv_w[1]) / W, l[2] * D(t->inv_w[2]) / W};
    }
    D value(double a0, double a1, double a2, D* ddx = nullptr, D* ddy = nullptr) const {
        const double av[3] = {a0, a1, a2};
        D A(0.0);
        double Ax = 0, Ay = 0;
        for (size_t k = 0; k < 3; ++k) {
            const double aw = av[k] * t->inv_w[k];
            A += l[k] * D(aw);
            Ax += t->a[k] * aw;
            Ay += t->b[k] * aw;
        }
        const D v = A / W;
        if (ddx)
            *ddx = (D(Ax) - v * dWdx) / W;
        if (ddy)
            *ddy = (D(Ay) - v * dWdy) / W;
        return v;
    }
};

// Binning: the image is drawn in bands of kBandRows rows, each band drawing
// the triangles that reach it in their order (so each band draws the same
// sequence whatever thread takes it, and the image does not depend on the
// thread count). No band scans every triangle.
inline constexpr int kBandRows = 16;

struct Bins {
    int height = 0;                           // rows of the image
    std::vector<std::vector<uint32_t>> band;  // each band's triangles, in order
    int count() const { return int(band.size()); }
    int first_row(int b) const { return b * kBandRows; }
    int last_row(int b) const { return std::min(height - 1, b * kBandRows + kBandRows - 1); }
};

// Bins n triangles of an image height rows tall into bins (whose storage
// is reused: a pass drawn a chunk at a time); setup(i) gives triangle i's
// TriangleSetup.
template <class GetSetup>
void bin_triangles(size_t n, int height, GetSetup setup, Bins& bins) {
    bins.height = height;
    bins.band.resize(size_t((height + kBandRows - 1) / kBandRows));
    for (std::vector<uint32_t>& b : bins.band)
        b.clear();
    const int nbands = bins.count();
    for (size_t i = 0; i < n; ++i) {
        const TriangleSetup& t = setup(i);
        for (int b = t.y0 / kBandRows; b <= t.y1 / kBandRows && b < nbands; ++b)
            bins.band[size_t(b)].push_back(uint32_t(i));
    }
}
template <class GetSetup>
Bins bin_triangles(size_t n, int height, GetSetup setup) {
    Bins bins;
    bin_triangles(n, height, setup, bins);
    return bins;
}

// The triangle restricted to rows y0 .. y1 (a band).
inline TriangleSetup band_part(const TriangleSetup& t, int y0, int y1) {
    TriangleSetup r = t;
    r.y0 = std::max(r.y0, y0);
    r.y1 = std::min(r.y1, y1);
    return r;
}

// Runs draw(band) for every band, in parallel on threads (0: all).
void for_each_band(const Bins& bins, int threads, const std::function<void(int band)>& draw);

// Conservative rasterisation in texel space (shadow textures): visits every
// texel of a width x height grid whose square the triangle touches (x to
// the right, y down, texel (i, j) covering [i, i+1) x [j, j+1)), with the
// barycentrics of the triangle's point nearest the texel centre (the
// centre's own when it is inside) and that point's distance from the
// centre in texels (0 inside): texel(i, j, hit). Triangles of
// either winding; degenerate ones visit nothing.
struct TexelHit {
    double l[3];
    double distance;
    bool interior;  // the centre is inside, off the edges by more than rounding
};
void rasterize_conservative(const double x[3], const double y[3], int width, int height,
                            const std::function<void(int, int, const TexelHit&)>& texel);

}  // namespace texkit
