// BC1 colour blocks, and BC3 (BC4 alpha + BC1 colour) (bcn.h).
#include "texkit/gpu/bcn.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace texkit {

namespace {

// round(v * 255 / 31) and round(v * 255 / 63): the exact value of the
// specification's v / 31 and v / 63, to 8 bits.
int expand5(int v) { return (v * 527 + 23) >> 6; }
int expand6(int v) { return (v * 259 + 33) >> 6; }

struct Endpoints {
    int c[2][3];  // 5:6:5 fields of colour0 and colour1
    uint16_t packed(int e) const { return uint16_t(c[e][0] << 11 | c[e][1] << 5 | c[e][2]); }
};

using Palette = std::array<std::array<int, 3>, 4>;

void unpack565(uint16_t v, std::array<int, 3>& rgb) {
    rgb = {expand5(v >> 11), expand6((v >> 5) & 63), expand5(v & 31)};
}

// The palette a decoder makes of colour0 and colour1.
Palette palette_of(uint16_t c0, uint16_t c1, bool four) {
    Palette p;
    unpack565(c0, p[0]);
    unpack565(c1, p[1]);
    for (int c = 0; c < 3; ++c) {
        if (four) {
            p[2][size_t(c)] = (2 * p[0][size_t(c)] + p[1][size_t(c)] + 1) / 3;
            p[3][size_t(c)] = (p[0][size_t(c)] + 2 * p[1][size_t(c)] + 1) / 3;
        } else {
            p[2][size_t(c)] = (p[0][size_t(c)] + p[1][size_t(c)] + 1) / 2;
            p[3][size_t(c)] = 0;
        }
    }
    return p;
}

// The block's texels as ints, channel by channel, and the error of the
// best palette entry of each (sum of squared differences), the indices it
// picks.
struct Texels {
    int c[3][16];
};

// Stops early (returning at least `stop`) once the error reaches stop: the
// endpoint search rejects most trials after a few texels.
int assign(const Texels& t, const Palette& p, uint8_t idx[16], int stop = 1 << 30) {
    int total = 0;
    for (int i = 0; i < 16 && total < stop; ++i) {
        int best = 1 << 30, bi = 0;
        for (int k = 0; k < 4; ++k) {
            const int dr = t.c[0][i] - p[size_t(k)][0], dg = t.c[1][i] - p[size_t(k)][1],
                      db = t.c[2][i] - p[size_t(k)][2];
            const int e = dr * dr + dg * dg + db * db;
            if (e < best)
                best = e, bi = k;
        }
        idx[i] = uint8_t(bi);
        total += best;
    }
    return total;
}

int evaluate(const Texels& t, const Endpoints& e, uint8_t idx[16], int stop = 1 << 30) {
    return assign(t, palette_of(e.packed(0), e.packed(1), true), idx, stop);
}

int quantise(double v, int bits) {
    const int top = (1 << bits) - 1;
    return std::clamp(int(std::lround(v / 255.0 * top)), 0, top);
}

Endpoints quantised(const double a[3], const double b[3]) {
    Endpoints e;
    for (int k = 0; k < 2; ++k) {
        const double* v = k == 0 ? a : b;
        e.c[k][0] = quantise(v[0], 5);
        e.c[k][1] = quantise(v[1], 6);
        e.c[k][2] = quantise(v[2], 5);
    }
    return e;
}

// The endpoints along the texels' principal axis, at their extreme
// projections.
Endpoints principal_endpoints(const Texels& t) {
    double mean[3] = {0, 0, 0};
    for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 3; ++c)
            mean[c] += t.c[c][i] / 16.0;
    double cov[6] = {0, 0, 0, 0, 0, 0};  // rr rg rb gg gb bb
    for (int i = 0; i < 16; ++i) {
        const double r = t.c[0][i] - mean[0], g = t.c[1][i] - mean[1], b = t.c[2][i] - mean[2];
        cov[0] += r * r, cov[1] += r * g, cov[2] += r * b, cov[3] += g * g, cov[4] += g * b, cov[5] += b * b;
    }
    double axis[3] = {cov[0] + cov[1] + cov[2], cov[1] + cov[3] + cov[4], cov[2] + cov[4] + cov[5]};
    for (int it = 0; it < 6; ++it) {
        const double x = cov[0] * axis[0] + cov[1] * axis[1] + cov[2] * axis[2];
        const double y = cov[1] * axis[0] + cov[3] * axis[1] + cov[4] * axis[2];
        const double z = cov[2] * axis[0] + cov[4] * axis[1] + cov[5] * axis[2];
        const double m = std::max({std::abs(x), std::abs(y), std::abs(z)});
        if (m <= 1e-12)
            break;
        axis[0] = x / m, axis[1] = y / m, axis[2] = z / m;
    }
    if (std::max({std::abs(axis[0]), std::abs(axis[1]), std::abs(axis[2])}) <= 1e-12)
        axis[0] = axis[1] = axis[2] = 1;
    double lo = 1e30, hi = -1e30;
    for (int i = 0; i < 16; ++i) {
        const double d = (t.c[0][i] - mean[0]) * axis[0] + (t.c[1][i] - mean[1]) * axis[1] +
                         (t.c[2][i] - mean[2]) * axis[2];
        lo = std::min(lo, d), hi = std::max(hi, d);
    }
    const double n2 = axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2];
    double a[3], b[3];
    for (int c = 0; c < 3; ++c) {
        a[c] = std::clamp(mean[c] + axis[c] * hi / n2, 0.0, 255.0);
        b[c] = std::clamp(mean[c] + axis[c] * lo / n2, 0.0, 255.0);
    }
    return quantised(a, b);
}

// The least-squares endpoints for the indices (the 4-colour palette's
// weights 1, 0, 2/3, 1/3 on colour0); false when the indices do not
// separate them.
bool least_squares(const Texels& t, const uint8_t idx[16], Endpoints& out) {
    static constexpr double kW0[4] = {1, 0, 2.0 / 3, 1.0 / 3};
    double aa = 0, ab = 0, bb = 0, ax[3] = {0, 0, 0}, bx[3] = {0, 0, 0};
    for (int i = 0; i < 16; ++i) {
        const double a = kW0[idx[i]], b = 1 - a;
        aa += a * a, ab += a * b, bb += b * b;
        for (int c = 0; c < 3; ++c)
            ax[c] += a * t.c[c][i], bx[c] += b * t.c[c][i];
    }
    const double det = aa * bb - ab * ab;
    if (std::abs(det) < 1e-9)
        return false;
    double e0[3], e1[3];
    for (int c = 0; c < 3; ++c) {
        e0[c] = std::clamp((bb * ax[c] - ab * bx[c]) / det, 0.0, 255.0);
        e1[c] = std::clamp((aa * bx[c] - ab * ax[c]) / det, 0.0, 255.0);
    }
    out = quantised(e0, e1);
    return true;
}

// Each 5:6:5 field of each endpoint one step either way, while the error
// falls (rounds of the twelve moves).
int refine_by_search(const Texels& t, Endpoints& best, int err, uint8_t idx[16], int rounds) {
    static constexpr int kTop[3] = {31, 63, 31};
    uint8_t trial[16];
    for (int round = 0; round < rounds; ++round) {
        bool better = false;
        for (int k = 0; k < 2; ++k)
            for (int c = 0; c < 3; ++c)
                for (int step : {-1, 1}) {
                    Endpoints e = best;
                    e.c[k][c] += step;
                    if (e.c[k][c] < 0 || e.c[k][c] > kTop[c])
                        continue;
                    const int te = evaluate(t, e, trial, err);
                    if (te < err) {
                        err = te, best = e, better = true;
                        std::memcpy(idx, trial, 16);
                    }
                }
        if (!better)
            break;
    }
    return err;
}

// For one 8-bit value, the 5- or 6-bit endpoints (a, b) whose palette
// entry (2 a + b + 1) / 3 comes nearest it (stb_dxt's and libsquish's
// single-colour fit): a block of one colour takes them, index 2.
struct SingleFit {
    uint8_t a[256], b[256];
};

SingleFit single_fit(int bits) {
    SingleFit f{};
    const int top = (1 << bits) - 1;
    for (int v = 0; v < 256; ++v) {
        int best = 1 << 30;
        for (int a = 0; a <= top; ++a)
            for (int b = 0; b <= top; ++b) {
                const int ea = bits == 5 ? expand5(a) : expand6(a), eb = bits == 5 ? expand5(b) : expand6(b);
                const int e = std::abs((2 * ea + eb + 1) / 3 - v) * 1024 + std::abs(ea - eb);  // then the nearer pair
                if (e < best)
                    best = e, f.a[v] = uint8_t(a), f.b[v] = uint8_t(b);
            }
    }
    return f;
}

// The block of one colour: colour0 and colour1 of the single fits, every
// index 2 (or 3 when colour1 > colour0 must swap them).
bool encode_single_colour(const Texels& t, uint8_t out[8]) {
    for (int c = 0; c < 3; ++c)
        for (int i = 1; i < 16; ++i)
            if (t.c[c][i] != t.c[c][0])
                return false;
    static const SingleFit five = single_fit(5), six = single_fit(6);
    const int r = t.c[0][0], g = t.c[1][0], b = t.c[2][0];
    uint16_t c0 = uint16_t(five.a[r] << 11 | six.a[g] << 5 | five.a[b]);
    uint16_t c1 = uint16_t(five.b[r] << 11 | six.b[g] << 5 | five.b[b]);
    uint32_t bits = 0xAAAAAAAAu;  // index 2 everywhere
    if (c0 < c1)
        std::swap(c0, c1), bits = 0xFFFFFFFFu;  // index 3: (c0 + 2 c1 + 1) / 3 of the swapped pair
    else if (c0 == c1)
        bits = 0;  // (a == b: index 0 is the colour itself)
    const uint8_t block[8] = {uint8_t(c0),   uint8_t(c0 >> 8),  uint8_t(c1),        uint8_t(c1 >> 8),
                              uint8_t(bits), uint8_t(bits >> 8), uint8_t(bits >> 16), uint8_t(bits >> 24)};
    std::memcpy(out, block, 8);
    return true;
}

// The colour block for 16 texels, always of the 4-colour palette (colour0
// > colour1, or both equal and every index 0).
void encode_colour(const uint8_t* rgba, int stride, uint8_t out[8], int quality) {
    Texels t;
    for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 3; ++c)
            t.c[c][i] = rgba[i * stride + c];
    if (encode_single_colour(t, out))
        return;
    Endpoints best = principal_endpoints(t);
    uint8_t idx[16];
    int err = evaluate(t, best, idx);
    for (int it = 0; it < 2 && err > 0; ++it) {
        Endpoints e;
        uint8_t trial[16];
        if (!least_squares(t, idx, e))
            break;
        const int te = evaluate(t, e, trial);
        if (te >= err)
            break;
        err = te, best = e;
        std::memcpy(idx, trial, 16);
    }
    if (quality >= 1 && err > 0)
        err = refine_by_search(t, best, err, idx, quality >= 2 ? 16 : 2);
    uint16_t c0 = best.packed(0), c1 = best.packed(1);
    if (c0 < c1) {
        std::swap(c0, c1);
        static constexpr uint8_t kSwapped[4] = {1, 0, 3, 2};
        for (auto& i : idx)
            i = kSwapped[i];
    } else if (c0 == c1) {
        std::fill(idx, idx + 16, uint8_t(0));
    }
    uint32_t bits = 0;
    for (int i = 0; i < 16; ++i)
        bits |= uint32_t(idx[i]) << (2 * i);
    const uint8_t block[8] = {uint8_t(c0),   uint8_t(c0 >> 8),  uint8_t(c1),        uint8_t(c1 >> 8),
                              uint8_t(bits), uint8_t(bits >> 8), uint8_t(bits >> 16), uint8_t(bits >> 24)};
    std::memcpy(out, block, 8);
}

void decode_colour(const uint8_t in[8], uint8_t* rgba, int stride, bool always_four) {
    const uint16_t c0 = uint16_t(in[0] | in[1] << 8), c1 = uint16_t(in[2] | in[3] << 8);
    const bool four = always_four || c0 > c1;
    const Palette p = palette_of(c0, c1, four);
    const uint32_t bits = uint32_t(in[4]) | uint32_t(in[5]) << 8 | uint32_t(in[6]) << 16 | uint32_t(in[7]) << 24;
    for (int i = 0; i < 16; ++i) {
        const int k = int(bits >> (2 * i)) & 3;
        for (int c = 0; c < 3; ++c)
            rgba[i * stride + c] = uint8_t(p[size_t(k)][size_t(c)]);
        if (stride == 4)
            rgba[i * 4 + 3] = !four && k == 3 ? 0 : 255;
    }
}

}  // namespace

void encode_bc1_block(const uint8_t rgba[64], uint8_t out[8], int quality) { encode_colour(rgba, 4, out, quality); }

void decode_bc1_block(const uint8_t in[8], uint8_t rgba[64]) { decode_colour(in, rgba, 4, false); }

void encode_bc3_block(const uint8_t rgba[64], uint8_t out[16], int quality) {
    uint8_t alpha[16];
    for (int i = 0; i < 16; ++i)
        alpha[i] = rgba[4 * i + 3];
    encode_bc4_block(alpha, out, quality);
    encode_colour(rgba, 4, out + 8, quality);
}

void decode_bc3_block(const uint8_t in[16], uint8_t rgba[64]) {
    uint8_t alpha[16];
    decode_bc4_block(in, alpha);
    decode_colour(in + 8, rgba, 4, true);
    for (int i = 0; i < 16; ++i)
        rgba[4 * i + 3] = alpha[i];
}

}  // namespace texkit
