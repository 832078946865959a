// BC4 single-channel blocks, and BC5's two (bcn.h).
#include "texkit/gpu/bcn.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace texkit {

namespace {

using Values = std::array<int, 8>;

// The palette a decoder makes of value0 and value1, by index.
Values palette_of(int v0, int v1) {
    Values p{};
    p[0] = v0, p[1] = v1;
    if (v0 > v1) {
        for (int i = 1; i < 7; ++i)
            p[size_t(1 + i)] = ((7 - i) * v0 + i * v1 + 1) / 7;
    } else {
        for (int i = 1; i < 5; ++i)
            p[size_t(1 + i)] = ((5 - i) * v0 + i * v1 + 1) / 5;
        p[6] = 0, p[7] = 255;
    }
    return p;
}

// The error of the palette of (v0, v1) on the texels, and its indices.
int assign(const uint8_t v[16], int v0, int v1, uint8_t idx[16]) {
    const Values p = palette_of(v0, v1);
    int total = 0;
    for (int i = 0; i < 16; ++i) {
        int best = 1 << 30, bi = 0;
        for (int k = 0; k < 8; ++k) {
            const int d = v[i] - p[size_t(k)];
            if (d * d < best)
                best = d * d, bi = k;
        }
        idx[i] = uint8_t(bi);
        total += best;
    }
    return total;
}

// The error alone of the palette of (v0, v1): the search's inner loop. The
// sixteen texels' distances to an entry are bytes, so SSE2 takes a block in
// one register (the same sums as assign's).
int error_of(const uint8_t v[16], int v0, int v1) {
    const Values p = palette_of(v0, v1);
#if defined(__SSE2__)
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v));
    __m128i m = _mm_set1_epi8(char(0xff));
    for (int k = 0; k < 8; ++k) {
        const __m128i e = _mm_set1_epi8(char(p[size_t(k)]));
        m = _mm_min_epu8(m, _mm_or_si128(_mm_subs_epu8(x, e), _mm_subs_epu8(e, x)));
    }
    const __m128i zero = _mm_setzero_si128(), lo = _mm_unpacklo_epi8(m, zero), hi = _mm_unpackhi_epi8(m, zero);
    __m128i s = _mm_add_epi32(_mm_madd_epi16(lo, lo), _mm_madd_epi16(hi, hi));
    s = _mm_add_epi32(s, _mm_shuffle_epi32(s, _MM_SHUFFLE(1, 0, 3, 2)));
    s = _mm_add_epi32(s, _mm_shuffle_epi32(s, _MM_SHUFFLE(2, 3, 0, 1)));
    return _mm_cvtsi128_si32(s);
#else
    int total = 0;
    for (int i = 0; i < 16; ++i) {
        int best = 1 << 30;
        for (int k = 0; k < 8; ++k) {
            const int d = v[i] - p[size_t(k)];
            best = std::min(best, d * d);
        }
        total += best;
    }
    return total;
#endif
}

// The best palette found so far; its indices are made when wanted.
struct Fit {
    int v0 = 0, v1 = 0, err = 1 << 30;
};

void consider(const uint8_t v[16], int v0, int v1, Fit& best) {
    const int e = error_of(v, v0, v1);
    if (e < best.err)
        best.v0 = v0, best.v1 = v1, best.err = e;
}

// The eight-value palette: a window of endpoints around the extremes (its
// interpolants truncate, so the best endpoints sit just past them).
void search_eight(const uint8_t v[16], int lo, int hi, int radius, Fit& best) {
    for (int a = std::max(hi - radius, 1); a <= std::min(hi + radius, 255); ++a)
        for (int b = std::max(lo - radius, 0); b <= std::min(lo + radius, a - 1); ++b)
            consider(v, a, b, best);
}

// The least-squares endpoints of the eight-value palette for the fit's
// indices (index k > 1 weighs value0 by (8 - k) / 7), rounded; false when
// the indices do not separate them.
bool least_squares_eight(const uint8_t v[16], const Fit& fit, int& v0, int& v1) {
    uint8_t idx[16];
    assign(v, fit.v0, fit.v1, idx);
    double aa = 0, ab = 0, bb = 0, ax = 0, bx = 0;
    for (int i = 0; i < 16; ++i) {
        const int k = idx[i];
        const double a = k == 0 ? 1.0 : k == 1 ? 0.0 : (8 - k) / 7.0, b = 1 - a;
        aa += a * a, ab += a * b, bb += b * b, ax += a * v[i], bx += b * v[i];
    }
    const double det = aa * bb - ab * ab;
    if (std::abs(det) < 1e-9)
        return false;
    v0 = std::clamp(int(std::lround((bb * ax - ab * bx) / det)), 0, 255);
    v1 = std::clamp(int(std::lround((aa * bx - ab * ax) / det)), 0, 255);
    return v0 > v1;
}

// The six-value palette with 0 and 255, over the texels strictly between.
void search_six(const uint8_t v[16], int radius, Fit& best) {
    int lo = 255, hi = 0;
    for (int i = 0; i < 16; ++i)
        if (v[i] != 0 && v[i] != 255)
            lo = std::min(lo, int(v[i])), hi = std::max(hi, int(v[i]));
    if (lo > hi) {
        consider(v, 0, 255, best);
        return;
    }
    for (int a = std::max(lo - radius, 0); a <= std::min(lo + radius, 255); ++a)
        for (int b = std::max(hi - radius, a); b <= std::min(hi + radius, 255); ++b)
            consider(v, a, b, best);
}

void encode_values(const uint8_t* src, int stride, uint8_t out[8], int quality) {
    uint8_t v[16];
    int lo = 255, hi = 0;
    bool extremes = false;
    for (int i = 0; i < 16; ++i) {
        v[i] = src[i * stride];
        lo = std::min(lo, int(v[i])), hi = std::max(hi, int(v[i]));
        extremes = extremes || v[i] == 0 || v[i] == 255;
    }
    Fit best;
    if (lo == hi) {
        consider(v, hi, hi, best);  // every index 0
    } else {
        const int radius = quality >= 1 ? 2 : 0;
        search_eight(v, lo, hi, radius, best);
        // Then around the least-squares endpoints of those indices: with an
        // outlier the best palette spans less than the block's range.
        for (int round = 0; round < (quality >= 1 ? 2 : 0) && best.err > 0; ++round) {
            int a = 0, b = 0;
            const int before = best.err;
            if (!least_squares_eight(v, best, a, b) || (a == best.v0 && b == best.v1))
                break;
            search_eight(v, b, a, 1, best);
            if (best.err == before)
                break;
        }
        if (extremes && best.err > 0)
            search_six(v, radius, best);
    }
    uint8_t idx[16];
    assign(v, best.v0, best.v1, idx);
    uint64_t bits = 0;
    for (int i = 0; i < 16; ++i)
        bits |= uint64_t(idx[i]) << (3 * i);
    out[0] = uint8_t(best.v0), out[1] = uint8_t(best.v1);
    for (int b = 0; b < 6; ++b)
        out[2 + b] = uint8_t(bits >> (8 * b));
}

void decode_values(const uint8_t in[8], uint8_t* dst, int stride) {
    const Values p = palette_of(in[0], in[1]);
    uint64_t bits = 0;
    for (int b = 0; b < 6; ++b)
        bits |= uint64_t(in[2 + b]) << (8 * b);
    for (int i = 0; i < 16; ++i)
        dst[i * stride] = uint8_t(p[size_t((bits >> (3 * i)) & 7)]);
}

}  // namespace

void encode_bc4_block(const uint8_t v[16], uint8_t out[8], int quality) { encode_values(v, 1, out, quality); }

void decode_bc4_block(const uint8_t in[8], uint8_t v[16]) { decode_values(in, v, 1); }

void encode_bc5_block(const uint8_t rg[32], uint8_t out[16], int quality) {
    encode_values(rg, 2, out, quality);
    encode_values(rg + 1, 2, out + 8, quality);
}

void decode_bc5_block(const uint8_t in[16], uint8_t rg[32]) {
    decode_values(in, rg, 2);
    decode_values(in + 8, rg + 1, 2);
}

}  // namespace texkit
