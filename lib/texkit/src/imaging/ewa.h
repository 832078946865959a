// Elliptical filtering of a MIP pyramid (issue 26), sampler.cpp's
// SampleMode::Ewa, after Heckbert's elliptical weighted average: the texels
// of the level that the footprint's minor axis selects, each weighted by
// how much of the pixel it stands for, summed and normalised.
//
// The weight is not a Gaussian of the footprint. texrender's truth is the
// pixel's area average of the bilinear level 0, which to first order is the
// texture seen through the kernel
//     k = P (x) tent
// with P the pixel's footprint (the unit pixel square mapped through the
// 2 x 2 Jacobian J from pixel steps to texels: a parallelogram) and tent
// the bilinear reconstruction. P is the set |n1.d| <= e1, |n2.d| <= e2
// (n1, n2 the unit normals of its edges, e1, e2 its half-widths across
// them), and k is taken as the product of two profiles across those edges,
//     w(d) = K(n1.d; e1) K(n2.d; e2),  K = box[-e, e] (x) reconstruction
// (the tent has one second moment, 1/6 texel^2, in every direction, so a
// tent of half-width 1 across each pair of edges keeps it). On level 0 the
// reconstruction is that tent; on a coarser level it is a box of one texel,
// since those texels are their cells' averages already (a tent there would
// blur twice). Under magnification P shrinks to a point, and the kernel
// turns into the tents along x and y (filter_level): the lookup becomes
// bilinear, where pbrt's EWA finds no texel in its ellipse.
//
// Level: lod = log2(sigma2 / kMinorTexels) (sigma2 the footprint's minor
// singular value in level-0 texels), the next level blended in over the
// upper half of each octave. Eccentricity: sigma1 / sigma2 is clamped to
// max_aniso by lengthening the minor axis (as pbrt does), which moves the
// lookup up a level; a footprint past the coarsest level is shrunk to it.
// So a lookup reads at most about (2 kMinorTexels max_aniso + 2) x
// (2 kMinorTexels + 2) texels of its finer level.
#pragma once

#include "texkit/core/texspace.h"
#include "texkit/imaging/sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace texkit::ewa {

// The minor axis's length, in texels of the finer level read: 2 to 4.
// On the receding checker plane (tests/cli/texrender/ewa.sh, blending
// over whole octaves) 1 gives 34.8 dB from the truth, 1.5 40.3, 2 43.2 and
// 4 45.2; the work at the coarser levels grows as its square.
inline constexpr float kMinorTexels = 2.0f;

// floor(v) and ceil(v) as ints, for |v| < 2^31 (the callers' coordinates
// are tamed to 1e8): without SSE4.1, std::floor is a call.
inline int ifloor(float v) {
    const int i = int(v);
    return i - (float(i) > v);
}
inline int iceil(float v) {
    const int i = int(v);
    return i + (float(i) < v);
}

// K(q; e): the box [-e, e] convolved with the reconstruction, scaled to a
// peak of 1 (only ratios of weights matter, and a peak of 1 keeps a tiny e
// from underflowing).
class Profile {
public:
    Profile(float e, bool tent) : e_(std::max(e, 1e-4f)), tent_(tent) {
        reach_ = e_ + (tent ? 1.0f : 0.5f);
        const float peak = tent ? 2.0f * tent_cdf(e_) - 1.0f : std::min(2.0f * e_, 1.0f);
        inv_peak_ = 1.0f / peak;
    }
    float reach() const { return reach_; }
    float half_width() const { return e_; }
    template <bool Tent>
    float at(float q) const {
        if constexpr (Tent)
            return (tent_cdf(q + e_) - tent_cdf(q - e_)) * inv_peak_;
        const float len = std::min(q + e_, 0.5f) - std::max(q - e_, -0.5f);
        return std::max(len, 0.0f) * inv_peak_;
    }
    float operator()(float q) const { return tent_ ? at<true>(q) : at<false>(q); }
#if defined(__GNUC__)
    // Four arguments at once, lane by lane the same arithmetic as at().
    typedef float F4 __attribute__((vector_size(16)));
    template <bool Tent>
    F4 at4(F4 q) const {
        const F4 e = {e_, e_, e_, e_};
        if constexpr (Tent)
            return (tent_cdf4(q + e) - tent_cdf4(q - e)) * inv_peak_;
        const F4 half = {0.5f, 0.5f, 0.5f, 0.5f}, zero = {0, 0, 0, 0};
        const F4 hi = q + e, lo = q - e;
        const F4 len = (hi < half ? hi : half) - (lo > -half ? lo : -half);
        return (len > zero ? len : zero) * inv_peak_;
    }
#endif

private:
    float e_, reach_, inv_peak_;
    bool tent_;
    // The integral of the unit-area tent of half-width 1 up to u:
    // 0.5 (u + 1)^2 below 0, 1 - 0.5 (1 - u)^2 above (one expression, no
    // branches).
    static float tent_cdf(float u) {
        const float v = std::clamp(u, -1.0f, 1.0f);
        return 0.5f + v - 0.5f * v * std::fabs(v);
    }
#if defined(__GNUC__)
    static F4 tent_cdf4(F4 u) {
        const F4 one = {1, 1, 1, 1};
        F4 v = u < -one ? -one : u;
        v = v > one ? one : v;
        const F4 av = v < 0 ? -v : v;
        return 0.5f + v - 0.5f * v * av;
    }
#endif
};

// The footprint as a Jacobian: j1, j2 the texel steps (level 0) of one
// pixel step along x and along y; texel rows run down, t up.
struct Jacobian {
    float x1, y1, x2, y2;
};

// J with its minor singular value raised to at least sigma1 / max_aniso
// (and a footprint of no size, or not finite, made a point); writes the
// minor singular value after the clamp.
inline Jacobian clamp_eccentricity(Jacobian j, int max_aniso, float* minor) {
    // NaN: no footprint (a point); infinite: the largest (the coarsest
    // level, as trilinear's lod).
    if (std::isnan(j.x1) || std::isnan(j.y1) || std::isnan(j.x2) || std::isnan(j.y2))
        j = {0, 0, 0, 0};
    auto tame = [](float v) { return std::clamp(v, -1e30f, 1e30f); };
    j = {tame(j.x1), tame(j.y1), tame(j.x2), tame(j.y2)};
    // The singular values and right singular vectors: eigen of J^T J.
    const double a = double(j.x1) * j.x1 + double(j.y1) * j.y1, c = double(j.x2) * j.x2 + double(j.y2) * j.y2;
    const double b = double(j.x1) * j.x2 + double(j.y1) * j.y2;
    const double mid = 0.5 * (a + c), off = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
    const double s1 = std::sqrt(mid + off);
    if (!(s1 > 1e-6)) {
        *minor = 1e-6f;  // a point: the profiles become the reconstruction
        return {1e-6f, 0, 0, 1e-6f};
    }
    // The minor singular value from |det J| = s1 s2 (mid - off loses its
    // digits to cancellation when J's columns are nearly parallel, as on an
    // edge-on triangle).
    const double det = double(j.x1) * j.y2 - double(j.y1) * j.x2;
    const double s2 = std::abs(det) / s1;
    const double s2c = std::max(s2, s1 / double(std::max(1, max_aniso)));
    *minor = float(s2c);
    if (s2c <= s2)
        return j;
    // v1 (pixel space) from the row of J^T J - s1^2 farther from vanishing,
    // u1 = J v1 / s1; then J' = s1 u1 v1^T + s2' u2 v2^T with v2 and u2
    // perpendicular to them, u2's sign keeping J's orientation. (Neither is
    // divided by s2, which may be nothing but noise.)
    double v1x = a >= c ? mid + off - c : b, v1y = a >= c ? b : mid + off - a;
    const double vl = std::hypot(v1x, v1y);
    v1x = vl > 0 ? v1x / vl : (a >= c ? 1 : 0), v1y = vl > 0 ? v1y / vl : (a >= c ? 0 : 1);
    double u1x = j.x1 * v1x + j.x2 * v1y, u1y = j.y1 * v1x + j.y2 * v1y;
    const double ul = std::hypot(u1x, u1y);
    u1x = ul > 0 ? u1x / ul : 1, u1y = ul > 0 ? u1y / ul : 0;
    const double sg = det < 0 ? -1.0 : 1.0;
    const double v2x = -v1y, v2y = v1x, u2x = -u1y * sg, u2y = u1x * sg;
    return {float(s1 * u1x * v1x + s2c * u2x * v2x), float(s1 * u1y * v1x + s2c * u2y * v2x),
            float(s1 * u1x * v1y + s2c * u2x * v2y), float(s1 * u1y * v1y + s2c * u2y * v2y)};
}

// The weight of texel i of a run (a row or a column of one level):
//     alpha k1(q1 + i d1) k2(q2 + i d2) + beta kx(qx + i)
// the product across the footprint's edges, and (beta > 0, a footprint
// under a texel of level 0: filter_level) the tent along the run's axis
// times the other axis's tent, beta.
struct RunWeights {
    const Profile *k1, *k2;
    const float* kx;  // mixed: kx(qx + i) for the run's texels, from texel 0
    float q1, q2, d1, d2, alpha, beta;

    // (Mixed with alpha 0, a footprint under a quarter texel: the tents
    // alone, 0 times the product being 0.)
    template <bool Tent, bool Mixed>
    float at(int i) const {
        const float fi = float(i);
        if (Mixed && alpha == 0.0f)
            return beta * kx[i];
        float w = k1->at<Tent>(q1 + fi * d1) * k2->at<Tent>(q2 + fi * d2);
        if constexpr (Mixed)
            w = alpha * w + beta * kx[i];
        return w;
    }
#if defined(__GNUC__)
    // Texels i to i + 3, lane by lane the same arithmetic as at().
    template <bool Tent, bool Mixed>
    Profile::F4 at4(int i) const {
        const Profile::F4 f = {float(i), float(i + 1), float(i + 2), float(i + 3)};
        Profile::F4 x = {};
        if constexpr (Mixed) {
            std::memcpy(&x, kx + i, sizeof x);
            if (alpha == 0.0f)
                return beta * x;
        }
        Profile::F4 w = k1->at4<Tent>(q1 + f * d1) * k2->at4<Tent>(q2 + f * d2);
        if constexpr (Mixed)
            w = alpha * w + beta * x;
        return w;
    }
#endif
};

// The weighted sum of a run of n texels from p, stride floats apart (nc
// channels each; NC > 0 fixes nc), into acc and sum. Four texels at a
// time, their weights lane by lane (vector arithmetic), then added in
// order.
template <int NC, bool Tent, bool Mixed>
void weigh_run(const float* p, size_t stride, int n, int nc, const RunWeights& rw, float* acc, float& sum) {
    // (Sums in locals: through acc and sum, which might alias p, every
    // texel would store them.)
    constexpr int kMax = NC > 0 ? NC : 1;
    float a[kMax] = {}, total = 0.0f;
    float* to = NC > 0 ? a : acc;
    if constexpr (NC > 0)
        nc = NC;
    auto add = [&](float w, const float* t) {
        total += w;
        for (int c = 0; c < nc; ++c)
            to[c] += w * t[c];
    };
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        float w[4];
#if defined(__GNUC__)
        const Profile::F4 v = rw.at4<Tent, Mixed>(i);
        for (int l = 0; l < 4; ++l)
            w[l] = v[l];
#else
        for (int l = 0; l < 4; ++l)
            w[l] = rw.at<Tent, Mixed>(i + l);
#endif
        for (int l = 0; l < 4; ++l)
            add(w[l], p + size_t(i + l) * stride);
    }
    for (; i < n; ++i)
        add(rw.at<Tent, Mixed>(i), p + size_t(i) * stride);
    sum += total;
    if constexpr (NC > 0)
        for (int c = 0; c < NC; ++c)
            acc[c] += a[c];
}

template <bool Tent, bool Mixed>
void weigh_run(const float* p, size_t stride, int n, int nc, const RunWeights& rw, float* acc, float& sum) {
    if (nc == 4)
        weigh_run<4, Tent, Mixed>(p, stride, n, nc, rw, acc, sum);
    else if (nc == 3)
        weigh_run<3, Tent, Mixed>(p, stride, n, nc, rw, acc, sum);
    else if (nc == 1)
        weigh_run<1, Tent, Mixed>(p, stride, n, nc, rw, acc, sum);
    else
        weigh_run<0, Tent, Mixed>(p, stride, n, nc, rw, acc, sum);
}

// One level's texels and their runs: a run is read in place where it lies
// in the level; elsewhere in pieces of one period of the level along the
// run (where a wrap, or a UDIM set's next tile, takes over), a piece whose
// texels lie evenly along memory in place, any other (mirrored, clamped,
// black) texel by texel through texel(x, y), which gives a texel's
// channels or null for black (its weight still counts, as bilinear's
// does).
template <class Texel>
struct LevelRuns {
    const Image& img;
    const Texel& texel;
    bool columns;  // runs along y (else x)
    bool tent;     // level 0's reconstruction (else a coarser level's box)

    int len() const { return columns ? img.height : img.width; }
    size_t stride() const { return columns ? size_t(img.width) * size_t(img.nchannels) : size_t(img.nchannels); }
    const float* at(int a, int b) const { return columns ? texel(b, a) : texel(a, b); }

    // The run a in [aa, ab] at b, rw's texel 0 at aa.
    template <bool Mixed>
    void add(int b, int aa, int ab, bool inside, const RunWeights& rw, float* out, float& sum) const {
        const int nc = img.nchannels, n_a = len();
        if (inside) {
            const float* p = columns ? img.at(b, aa) : img.at(aa, b);
            dispatch<Mixed>(p, ab - aa + 1, rw, out, sum);
            return;
        }
        for (int pa = aa; pa <= ab;) {
            const int pb = std::min(ab, (floor_div(pa, n_a) + 1) * n_a - 1);
            const int n = pb - pa + 1;
            RunWeights piece = rw;
            const float off = float(pa - aa);
            piece.q1 += off * rw.d1, piece.q2 += off * rw.d2;
            if (Mixed)
                piece.kx += pa - aa;
            const float *first = at(pa, b), *last = at(pb, b);
            if (first && last && uintptr_t(last) == uintptr_t(first) + size_t(n - 1) * stride() * sizeof(float)) {
                dispatch<Mixed>(first, n, piece, out, sum);
            } else {
                for (int i = 0; i < n; ++i) {
                    const float w = tent ? piece.at<true, Mixed>(i) : piece.at<false, Mixed>(i);  // (as weigh_run)
                    sum += w;
                    if (const float* p = at(pa + i, b))
                        for (int c = 0; c < nc; ++c)
                            out[c] += w * p[c];
                }
            }
            pa = pb + 1;
        }
    }

    template <bool Mixed>
    void dispatch(const float* p, int n, const RunWeights& rw, float* out, float& sum) const {
        if (tent)
            weigh_run<true, Mixed>(p, stride(), n, img.nchannels, rw, out, sum);
        else
            weigh_run<false, Mixed>(p, stride(), n, img.nchannels, rw, out, sum);
    }
};

// One level's kernel for the footprint j (in that level's texels): the
// profiles k1, k2 across the edges (normals n1, n2), and where the
// footprint is under a texel of level 0 (mixed) the tents kx, ky along x
// and y over its box, weighted 1 - alpha; DX, DY the box of them all.
struct LevelKernel {
    float n1x, n1y, n2x, n2y, alpha, DX, DY;
    Profile k1, k2, kx, ky;

    LevelKernel(const Jacobian& j, bool tent)
        // (sqrt of the sum, not hypot: the clamped footprint is of texel
        // scale.) n1 is normal to the edges along j2, n2 to those along j1.
        : n1x(-j.y2 / std::sqrt(j.x2 * j.x2 + j.y2 * j.y2)), n1y(j.x2 / std::sqrt(j.x2 * j.x2 + j.y2 * j.y2)),
          n2x(-j.y1 / std::sqrt(j.x1 * j.x1 + j.y1 * j.y1)), n2y(j.x1 / std::sqrt(j.x1 * j.x1 + j.y1 * j.y1)),
          k1(0.5f * std::fabs(det(j)) / std::sqrt(j.x2 * j.x2 + j.y2 * j.y2), tent),
          k2(0.5f * std::fabs(det(j)) / std::sqrt(j.x1 * j.x1 + j.y1 * j.y1), tent),
          kx(0.5f * (std::fabs(j.x1) + std::fabs(j.x2)), true), ky(0.5f * (std::fabs(j.y1) + std::fabs(j.y2)), true) {
        const float A = k1.reach(), B = k2.reach();
        const float dn = std::fabs(n1x * n2y - n1y * n2x);  // != 0: j1, j2 are independent
        DX = (std::fabs(n2y) * A + std::fabs(n1y) * B) / dn;
        DY = (std::fabs(n2x) * A + std::fabs(n1x) * B) / dn;
        // A footprint under a texel of level 0: the reconstruction is most
        // of the kernel, and it lies along the texel axes, not the
        // footprint's edges (a product of tents across a rotated or sheared
        // footprint's edges is no bilinear tent). From a texel down to a
        // quarter, the kernel turns into the tents along x and y over the
        // footprint's box (on testtex's warp, a texel to a quarter is 36.6
        // dB from the truth, half to a quarter 36.0, and all tents along x
        // and y 27.6). (A coarser level is read only where the footprint
        // spans a texel of it or more.)
        alpha = tent ? std::clamp((std::max(k1.half_width(), k2.half_width()) - 0.25f) / 0.75f, 0.0f, 1.0f) : 1.0f;
        if (mixed()) {
            // The runs are rows, over the union of both kernels' boxes.
            DX = alpha > 0.0f ? std::max(DX, kx.reach()) : kx.reach();
            DY = alpha > 0.0f ? std::max(DY, ky.reach()) : ky.reach();
        }
    }
    bool mixed() const { return alpha < 1.0f; }
    static float det(const Jacobian& j) { return j.x1 * j.y2 - j.y1 * j.x2; }
};

// A slab |na (a - ca) + nb db| < reach: on the run db from the centre, an
// interval of a - ca whose ends move by -nb / na a run; with na = 0 it
// bounds db alone.
class Slab {
public:
    Slab(float na, float nb, float reach)
        : open_(!(std::fabs(na) > 1e-6f)), inv_(open_ ? 0.0f : 1.0f / na), nb_(nb), reach_(reach) {}
    // [lo, hi] cut to the slab (emptied: hi < lo).
    void clip(float db, float& lo, float& hi) const {
        const float c = nb_ * db;
        if (open_) {
            if (std::fabs(c) >= reach_)
                hi = lo - 2.0f;
            return;
        }
        const float u = (-reach_ - c) * inv_, v = (reach_ - c) * inv_;
        lo = std::max(lo, std::min(u, v)), hi = std::min(hi, std::max(u, v));
    }

private:
    bool open_;
    float inv_, nb_, reach_;
};

// One level's weighted sum around (cx, cy) (texels of that level) for the
// footprint j (in that level's texels), normalised; tent: level 0.
template <class Texel>
void filter_level(const Image& img, const Texel& texel, float cx, float cy, const Jacobian& j, bool tent,
                  float* out) {
    const int nc = img.nchannels;
    LevelKernel kn(j, tent);
    const bool mixed = kn.mixed();
    const float n1x = kn.n1x, n1y = kn.n1y, n2x = kn.n2x, n2y = kn.n2y, alpha = kn.alpha;
    // Mixed: the tent along x, a column of the box at a time (the same for
    // every row), with room for vector reads past its end.
    constexpr int kCols = 128;
    float kxt[kCols + 4];
    int x0 = 0;
    if (mixed) {
        kn.DX = std::min(kn.DX, float(kCols / 2 - 1));  // (a sheared sliver's box: the kernel is the tents there)
        x0 = iceil(cx - kn.DX);
        const int x1 = ifloor(cx + kn.DX);
        for (int x = x0; x <= x1 + 4 && x - x0 < kCols + 4; ++x)
            kxt[x - x0] = x <= x1 ? kn.kx(float(x) - cx) : 0.0f;
    }
    const float DX = kn.DX, DY = kn.DY, A = kn.k1.reach(), B = kn.k2.reach();
    std::fill(out, out + nc, 0.0f);
    float sum = 0.0f;
    // Runs along the footprint's longer extent, rows or columns: a
    // receding plane's footprint is tall and thin, and a run's set-up
    // costs as much as a few texels. Axis a is along the runs, b across.
    const bool columns = !mixed && DY > DX;
    const LevelRuns<Texel> runs{img, texel, columns, tent};
    const float ca = columns ? cy : cx, cb = columns ? cx : cy;
    const float n1a = columns ? n1y : n1x, n1b = columns ? n1x : n1y;
    const float n2a = columns ? n2y : n2x, n2b = columns ? n2x : n2y;
    const float DA = columns ? DY : DX, DB = columns ? DX : DY;
    const int b0 = iceil(cb - DB), b1 = ifloor(cb + DB);
    // (Where the whole box lies in the level, every run is read in place.)
    const int len_b = columns ? img.width : img.height;
    const bool inside = b0 >= 0 && b1 < len_b && ca - DA >= 0.0f && ca + DA < float(runs.len() - 1);
    const Slab s1(n1a, n1b, A), s2(n2a, n2b, B);
    for (int b = b0; b <= b1; ++b) {
        const float db = float(b) - cb;
        // The run's range along a: inside both slabs, and the box.
        float lo = -DA, hi = DA;
        const float beta = mixed ? (1.0f - alpha) * kn.ky(db) : 0.0f;
        if (alpha > 0.0f) {
            s1.clip(db, lo, hi);
            s2.clip(db, lo, hi);
        } else {
            hi = lo - 2.0f;
        }
        if (beta > 0.0f) {
            // Mixed: with the tents' span along x (within the table's box).
            const float r = kn.kx.reach();
            lo = std::max(hi < lo ? -r : std::min(lo, -r), -DA), hi = std::min(std::max(hi, r), DA);
        }
        const int aa = iceil(ca + lo), ab = ifloor(ca + hi);
        if (ab < aa)
            continue;
        const float da = float(aa) - ca;
        const RunWeights rw{&kn.k1, &kn.k2, mixed ? kxt + (aa - x0) : nullptr, n1a * da + n1b * db, n2a * da + n2b * db,
                            n1a, n2a, alpha, beta};
        if (mixed)
            runs.template add<true>(b, aa, ab, inside, rw, out, sum);
        else
            runs.template add<false>(b, aa, ab, inside, rw, out, sum);
    }
    const float inv = sum > 0.0f ? 1.0f / sum : 0.0f;
    for (int c = 0; c < nc; ++c)
        out[c] *= inv;
}

// The lookup at (s, t) in the levels (a pyramid, or a UDIM set's home
// tile), texel(k, x, y) level k's texels as above. Writes nc floats to out
// (tmp: nc more); returns the lod used.
template <class Texel>
float lookup(const Pyramid& levels, const Texel& texel, float s, float t, const Footprint& fp,
             const SampleOptions& opts, float* out, float* tmp) {
    const int W = levels[0].width, H = levels[0].height, nc = levels[0].nchannels;
    const int nlevels = int(levels.size());
    float minor;
    Jacobian j = clamp_eccentricity({fp.dsdx * float(W), -fp.dtdx * float(H), fp.dsdy * float(W), -fp.dtdy * float(H)},
                                    opts.max_aniso, &minor);
    const int last = nlevels - 1;
    const float base = std::log2(minor / kMinorTexels);
    float lod = base + opts.lod_bias;
    lod = !(lod > 0.0f) ? 0.0f : std::min(lod, float(last));
    if (lod < base) {
        // Past the coarsest level, or a bias toward the finer ones: the
        // footprint shrunk to the level's own size there.
        const float k = std::exp2(lod - base);
        j = {j.x1 * k, j.y1 * k, j.x2 * k, j.y2 * k};
    }
    const int l0 = std::min(int(lod), last);
    const float f = lod - float(l0);
    auto level = [&](int k, float* o) {
        const Image& img = levels[size_t(k)];
        const int w = img.width, h = img.height;
        const float sx = float(w) / float(W), sy = float(h) / float(H);
        float cx, cy;
        st_to_texel(s, t, w, h, cx, cy);
        // (NaN or far coordinates: somewhere inside int range, where every
        // wrap mode still gives texels.)
        auto tame = [](float v) { return std::isnan(v) ? 0.0f : std::clamp(v, -1e8f, 1e8f); };
        cx = tame(cx), cy = tame(cy);
        filter_level(img, [&](int x, int y) { return texel(k, x, y); }, cx, cy,
                     Jacobian{j.x1 * sx, j.y1 * sy, j.x2 * sx, j.y2 * sy}, k == 0, o);
    };
    level(l0, out);
    // The next level blended in over the upper half of each octave only:
    // the finer level is the nearer the truth (its minor axis spans 2 to 4
    // texels, the next's 1 to 2), and a blend over the whole octave costs
    // 1.3 dB on the checker plane (44.3 -> 43.0). The result stays
    // continuous in the footprint.
    const float g = std::clamp(2.0f * f - 1.0f, 0.0f, 1.0f);
    if (g > 0.0f && l0 < last) {
        level(l0 + 1, tmp);
        for (int c = 0; c < nc; ++c)
            out[c] = out[c] * (1.0f - g) + tmp[c] * g;
    }
    return lod;
}

}  // namespace texkit::ewa
