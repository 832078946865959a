// BC7's encoder: the endpoints and indices of one subset. The principal
// axis of the texels gives the first endpoints (the extremes of their
// projections on it); then, a few times, the endpoints are quantised (with
// the p-bits that fit them best), each texel takes its nearest palette entry
// and least squares moves the endpoints to fit those indices.
#include "bc7_internal.h"

#include <algorithm>
#include <cmath>

namespace texkit::bc7 {
namespace {

struct Target {
    float e[2][4];  // the two endpoints wanted, per fitted channel
};

// The code of `bits` bits (and p-bit p, or none for p < 0) whose 8-bit value
// is nearest each value of 0, 0.5, 1, ... 255 (the lower code on a tie), and
// that value.
struct Quantized {
    uint8_t code[511], value[511];
};
Quantized quantized(int bits, int p) {
    Quantized q{};
    const int width = p < 0 ? bits : bits + 1;
    if (width > 8)
        return q;
    for (int v = 0; v < 511; ++v) {
        int best = 0, best_d = 1 << 20;
        for (int k = 0; k < (1 << bits); ++k) {
            const int x = 2 * expand(p < 0 ? k : (k << 1) | p, width);
            const int d = x > v ? x - v : v - x;
            if (d < best_d)
                best_d = d, best = k;
        }
        q.code[v] = uint8_t(best);
        q.value[v] = uint8_t(expand(p < 0 ? best : (best << 1) | p, width));
    }
    return q;
}
struct QuantTables {
    Quantized t[5][3];  // [bits - 4][p + 1]
};
QuantTables quant_tables() {
    QuantTables q{};
    for (int b = 4; b <= 8; ++b)
        for (int p = -1; p <= 1; ++p)
            q.t[b - 4][p + 1] = quantized(b, p);
    return q;
}
// Made on the first use (not at every tool's start, and too long for
// clang's constant evaluation).
const QuantTables& quant() {
    static const QuantTables q = quant_tables();
    return q;
}

inline int quantize(float v, int bits, int p, int& value) {
    const Quantized& q = quant().t[bits - 4][p + 1];
    const int i = int(2.0f * v + 0.5f);  // v is in [0, 255]
    value = q.value[i];
    return q.code[i];
}

template <int C>
struct Fitter {
    const Texels& px;
    const uint8_t* members;
    int n;
    const FitSpec& spec;
    int x[16][C];  // the members' values
    float w[C];

    Fitter(const Texels& p, const uint8_t* m, int count, const FitSpec& s) : px(p), members(m), n(count), spec(s) {
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < C; ++c)
                x[i][c] = px.v[members[i]][spec.first + c];
        for (int c = 0; c < C; ++c)
            w[c] = float(px.w[spec.first + c]);
    }

    // Endpoint e quantised with p-bit p (or none): codes, values and the
    // weighted squared error of the values.
    float quantize_end(const Target& t, int e, int p, uint8_t* code, int* value) const {
        float err = 0;
        for (int c = 0; c < C; ++c) {
            code[c] = uint8_t(quantize(t.e[e][c], spec.bits[c], p, value[c]));
            const float d = float(value[c]) - t.e[e][c];
            err += w[c] * d * d;
        }
        return err;
    }

    // The members' indices into the palette between the values v0 and v1,
    // and the squared error.
    int assign(const int* v0, const int* v1, uint8_t* index) const {
        const int count = 1 << spec.index_bits;
        const uint8_t* wt = weights(spec.index_bits);
        int pal[16][C] = {};
        for (int k = 0; k < count; ++k)
            for (int c = 0; c < C; ++c)
                pal[k][c] = interpolate(v0[c], v1[c], wt[k]);
        return spec.exhaustive ? assign_nearest(pal, count, index) : assign_projected(pal, count, index);
    }

    int texel_error(const int* p, const int* v) const {
        int e = 0;
        for (int c = 0; c < C; ++c) {
            const int d = p[c] - v[c];
            e += px.w[spec.first + c] * d * d;
        }
        return e;
    }

    int assign_nearest(const int (*pal)[C], int count, uint8_t* index) const {
        int total = 0;
        for (int i = 0; i < n; ++i) {
            int best = 0, best_e = kHugeError;
            for (int k = 0; k < count; ++k) {
                const int e = texel_error(pal[k], x[i]);
                if (e < best_e)
                    best_e = e, best = k;
            }
            index[i] = uint8_t(best);
            total += best_e;
        }
        return total;
    }

    // The palette lies on a line (up to rounding): each texel takes the entry
    // nearest its projection on the line.
    int assign_projected(const int (*pal)[C], int count, uint8_t* index) const {
        int dir[C], dots[16], mid[15];
        for (int c = 0; c < C; ++c)
            dir[c] = (pal[count - 1][c] - pal[0][c]) * px.w[spec.first + c];
        for (int k = 0; k < count; ++k) {
            dots[k] = 0;
            for (int c = 0; c < C; ++c)
                dots[k] += dir[c] * pal[k][c];
        }
        for (int k = 0; k + 1 < count; ++k)
            mid[k] = dots[k] + dots[k + 1];
        int total = 0;
        for (int i = 0; i < n; ++i) {
            int d = 0;
            for (int c = 0; c < C; ++c)
                d += dir[c] * x[i][c];
            d *= 2;
            int k = 0;
            for (int j = 0; j + 1 < count; ++j)
                k += d > mid[j];
            index[i] = uint8_t(k);
            total += texel_error(pal[k], x[i]);
        }
        return total;
    }

    // The first target: the extremes of the members along their principal axis.
    Target principal_target() const {
        float mean[C] = {};
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < C; ++c)
                mean[c] += float(x[i][c]);
        for (int c = 0; c < C; ++c)
            mean[c] /= float(n);
        float axis[C];
        principal_axis(mean, axis);
        float lo = 1e30f, hi = -1e30f;
        for (int i = 0; i < n; ++i) {
            float t = 0;
            for (int c = 0; c < C; ++c)
                t += (float(x[i][c]) - mean[c]) * axis[c];
            lo = std::min(lo, t), hi = std::max(hi, t);
        }
        Target t;
        for (int c = 0; c < C; ++c) {
            t.e[0][c] = std::clamp(mean[c] + axis[c] * lo, 0.0f, 255.0f);
            t.e[1][c] = std::clamp(mean[c] + axis[c] * hi, 0.0f, 255.0f);
        }
        return t;
    }

    // A unit vector along the members' principal axis (power iteration on
    // their weighted covariance), or zero when they are all alike.
    void principal_axis(const float* mean, float* axis) const {
        float cov[C][C] = {};
        float sw[C];
        for (int c = 0; c < C; ++c)
            sw[c] = std::sqrt(w[c]);
        for (int i = 0; i < n; ++i) {
            float d[C];
            for (int c = 0; c < C; ++c)
                d[c] = (float(x[i][c]) - mean[c]) * sw[c];
            for (int a = 0; a < C; ++a)
                for (int b = 0; b < C; ++b)
                    cov[a][b] += d[a] * d[b];
        }
        int k = 0;
        for (int c = 1; c < C; ++c)
            if (cov[c][c] > cov[k][k])
                k = c;
        float v[C];
        for (int c = 0; c < C; ++c)
            v[c] = cov[k][c];
        for (int it = 0; it < 4; ++it) {
            float u[C] = {}, m = 0;
            for (int a = 0; a < C; ++a) {
                for (int b = 0; b < C; ++b)
                    u[a] += cov[a][b] * v[b];
                m = std::max(m, std::fabs(u[a]));
            }
            if (m <= 0)
                break;
            for (int c = 0; c < C; ++c)
                v[c] = u[c] / m;
        }
        float len = 0;
        for (int c = 0; c < C; ++c) {
            v[c] /= sw[c];  // back to unweighted units
            len += v[c] * v[c];
        }
        len = std::sqrt(len);
        for (int c = 0; c < C; ++c)
            axis[c] = len > 0 ? v[c] / len : 0.0f;
    }

    // The endpoints that best fit the indices in the least-squares sense; false
    // when the indices do not tell two endpoints apart.
    bool least_squares(const uint8_t* index, Target& t) const {
        const uint8_t* wt = weights(spec.index_bits);
        float aa = 0, ab = 0, bb = 0, ra[C] = {}, rb[C] = {};
        for (int i = 0; i < n; ++i) {
            const float b = float(wt[index[i]]) * (1.0f / 64.0f), a = 1.0f - b;
            aa += a * a, ab += a * b, bb += b * b;
            for (int c = 0; c < C; ++c)
                ra[c] += a * float(x[i][c]), rb[c] += b * float(x[i][c]);
        }
        const float det = aa * bb - ab * ab;
        if (det < 1e-3f)
            return false;
        for (int c = 0; c < C; ++c) {
            t.e[0][c] = std::clamp((bb * ra[c] - ab * rb[c]) / det, 0.0f, 255.0f);
            t.e[1][c] = std::clamp((aa * rb[c] - ab * ra[c]) / det, 0.0f, 255.0f);
        }
        return true;
    }

    // The p-bit pairs to try for a target: each endpoint's best by itself, or
    // (all_pbits) every pair the mode allows. Returns their count.
    int pbit_choices(const Target& t, int (*pairs)[2]) const {
        if (spec.pbits == kNoPbit) {
            pairs[0][0] = pairs[0][1] = -1;
            return 1;
        }
        if (spec.pbit_one) {
            pairs[0][0] = pairs[0][1] = 1;
            return 1;
        }
        if (spec.all_pbits) {
            const int count = spec.pbits == kSharedPbit ? 2 : 4;
            for (int i = 0; i < count; ++i)
                pairs[i][0] = i & 1, pairs[i][1] = spec.pbits == kSharedPbit ? (i & 1) : (i >> 1);
            return count;
        }
        uint8_t code[C];
        int value[C];
        float err[2][2];
        for (int e = 0; e < 2; ++e)
            for (int p = 0; p < 2; ++p)
                err[e][p] = quantize_end(t, e, p, code, value);
        if (spec.pbits == kSharedPbit) {
            const int p = err[0][1] + err[1][1] < err[0][0] + err[1][0] ? 1 : 0;
            pairs[0][0] = pairs[0][1] = p;
        } else {
            pairs[0][0] = err[0][1] < err[0][0] ? 1 : 0;
            pairs[0][1] = err[1][1] < err[1][0] ? 1 : 0;
        }
        return 1;
    }

    // The target quantised with each p-bit choice; `best` keeps the best.
    void try_target(const Target& t, SubsetFit& best) const {
        int pairs[4][2];
        const int count = pbit_choices(t, pairs);
        for (int i = 0; i < count; ++i) {
            SubsetFit f;
            int v0[C], v1[C];
            quantize_end(t, 0, pairs[i][0], f.code[0], v0);
            quantize_end(t, 1, pairs[i][1], f.code[1], v1);
            f.error = assign(v0, v1, f.index);
            if (f.error < best.error) {
                f.pbit[0] = uint8_t(std::max(pairs[i][0], 0));
                f.pbit[1] = uint8_t(std::max(pairs[i][1], 0));
                best = f;
            }
        }
    }

    SubsetFit run() const {
        SubsetFit best;
        Target t = principal_target();
        try_target(t, best);
        for (int it = 0; it < spec.iterations && best.error > 0; ++it) {
            const int before = best.error;
            if (!least_squares(best.index, t))
                break;
            try_target(t, best);
            if (best.error == before)
                break;
        }
        return best;
    }
};

}  // namespace

SubsetFit fit_subset(const Texels& px, const uint8_t* members, int n, const FitSpec& spec) {
    SubsetFit f;
    switch (spec.channels) {
    case 1: f = Fitter<1>(px, members, n, spec).run(); break;
    case 3: f = Fitter<3>(px, members, n, spec).run(); break;
    default: f = Fitter<4>(px, members, n, spec).run(); break;
    }
    // SubsetFit's codes are by channel from 0; move them to `first`.
    if (spec.first)
        for (int e = 0; e < 2; ++e) {
            for (int c = spec.channels - 1; c >= 0; --c)
                f.code[e][spec.first + c] = f.code[e][c];
            for (int c = 0; c < spec.first; ++c)
                f.code[e][c] = 0;
        }
    return f;
}

}  // namespace texkit::bc7
