// The BC6H encoder (bc6h.h).
//
// Everything is fitted in the unquantised 16-bit space u, where a decoder
// interpolates: the half it gives is u * 31 / 64 (rounded down), so a texel
// whose half has bit pattern q wants u = (q + 1/2) * 64 / 31. Error is the
// squared difference of half bit patterns (about relative error), exactly as
// the decoder would give them.
//
// The search:
//   1. One region: a line through the texels (principal axis), its ends
//      quantised at the finest precision whose deltas fit (modes 14, 13, 12,
//      then 11, which has no deltas and always fits), indices chosen against
//      the decoded palette, then least-squares refinement of the ends.
//   2. Two regions, unless one already has less error than two could reach
//      (kTwoRegionFloor; qualities 0 and 1): every partition's error
//      estimated from its regions' moments (bc6h_fit.cpp); the best few
//      (1, 3, 12 by quality) encoded in full as in 1, over
//      the precisions 11 (modes 3-5), 10 (1), 9 (6), 8 (7-9), 7 (2) and 6
//      (10, no deltas). A precision whose deltas do not fit is passed over
//      for the next one down.
//   3. Quality 2 then moves each quantised endpoint channel by one step while
//      that lowers the error.
#include "texkit/gpu/bc6h.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace texkit {

namespace {

constexpr float kToU = 64.0f / 31.0f;

// The texels to encode.
struct Target {
    int q[3][16];    // half bit patterns, 0..0x7BFF
    float u[3][16];  // where the interpolated 16-bit value should be
};

// One way to encode the block: the mode, the partition, the endpoints at the
// mode's precision (A0 B0 A1 B1, deltas not yet taken) and the indices.
struct Encoding {
    int mode = 0;
    int partition = 0;
    int c[4][3] = {};
    uint8_t idx[16] = {};
    uint64_t err = UINT64_MAX;
};

// Modes of one endpoint precision, in the order they are tried (they give
// the same palette; only their delta bits differ).
struct Level {
    int bits;
    int modes[3];
    int count;
};
constexpr Level kTwoRegionLevels[6] = {{11, {3, 4, 5}, 3}, {10, {1}, 1}, {9, {6}, 1},
                                       {8, {7, 8, 9}, 3},  {7, {2}, 1},  {6, {10}, 1}};
constexpr Level kOneRegionLevels[4] = {{16, {14}, 1}, {12, {13}, 1}, {11, {12}, 1}, {10, {11}, 1}};

// What each quality searches (bc6h.h describes them).
struct Params {
    int partitions;   // two-region partitions encoded in full
    int refinements;  // least-squares rounds at most
    bool all_levels;  // every precision that fits, not only the finest
    bool may_skip;    // skip two regions when one already beats their floor
    bool perturb;     // endpoint search by single steps
};
constexpr Params kParams[3] = {{1, 1, false, true, false}, {3, 2, false, true, false}, {12, 4, true, false, true}};

// The least error two regions can be expected to reach (below it two are not
// tried, qualities 0 and 1): 16 texels x 3 channels of the interpolated error that quantising endpoints
// to 11 bits leaves (steps of 32 in u, 15.5 in half bits: 15.5^2 / 12, about
// two thirds of it after interpolation).
constexpr float kTwoRegionFloor = 48.0f * 13.0f;

void prepare(const float rgb[48], Target& t) {
    for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 3; ++c) {
            float x = rgb[3 * i + c];
            if (!(x > 0.0f))  // negative, zero and NaN
                x = 0.0f;
            if (x > 65504.0f)
                x = 65504.0f;
            const int q = half(x).bits();
            t.q[c][i] = q;
            t.u[c][i] = std::min((float(q) + 0.5f) * kToU, 65535.0f);
        }
}

// The endpoint value of `bits` bits whose unquantised value is nearest u.
// Inside the range a value's bin [c, c + 1) * 2^(16 - bits) has its
// unquantised value at the centre; only the ends (0 and 0xFFFF) are off
// centre, so only near them are the neighbours compared.
int quantize(float u, int bits) {
    const int top = (1 << bits) - 1;
    if (bits >= 15)
        return std::min(std::max(int(u + 0.5f), 0), top);
    const int c = std::min(std::max(int(u * float(1 << bits) * (1.0f / 65536.0f)), 0), top);
    if (c > 1 && c < top - 1)
        return c;
    int best = c;
    float best_e = std::fabs(float(bc6h_unquantize(c, bits)) - u);
    for (int d = c - 1; d <= c + 1; d += 2) {
        if (d < 0 || d > top)
            continue;
        const float e = std::fabs(float(bc6h_unquantize(d, bits)) - u);
        if (e < best_e) {
            best_e = e;
            best = d;
        }
    }
    return best;
}

// A delta as a decoder adds it: wrapped to the endpoint bits, signed.
int wrapped_delta(int to, int from, int bits) {
    const int half_range = 1 << (bits - 1);
    return ((to - from + half_range) & ((1 << bits) - 1)) - half_range;
}

bool fits(const int c[4][3], int regions, const Bc6hMode& m) {
    if (!m.transformed)
        return true;
    for (int e = 1; e < 2 * regions; ++e)
        for (int ch = 0; ch < 3; ++ch) {
            const int d = wrapped_delta(c[e][ch], c[0][ch], m.endpoint_bits);
            const int lim = 1 << (m.delta_bits[ch] - 1);
            if (d < -lim || d >= lim)
                return false;
        }
    return true;
}

// The first of the level's modes whose deltas fit, or 0.
int fitting_mode(const int c[4][3], int regions, const Level& level) {
    for (int k = 0; k < level.count; ++k)
        if (fits(c, regions, bc6h_mode(level.modes[k])))
            return level.modes[k];
    return 0;
}

// Whether some mode of the level could fit once region 0's ends are in
// either order (which the anchor decides later).
bool may_fit(const int c[4][3], int regions, const Level& level) {
    if (fitting_mode(c, regions, level))
        return true;
    int s[4][3];
    std::memcpy(s, c, sizeof(s));
    for (int ch = 0; ch < 3; ++ch)
        std::swap(s[0][ch], s[1][ch]);
    return fitting_mode(s, regions, level) != 0;
}

// The halves each region's indices decode to: pal[region][channel][index].
void palette(const int c[4][3], int regions, int bits, int pal[2][3][16]) {
    const int n = regions == 2 ? 8 : 16;
    const int* weights = regions == 2 ? kBc6hWeights3 : kBc6hWeights4;
    for (int s = 0; s < 2; ++s)
        for (int ch = 0; ch < 3; ++ch) {
            const int e = s < regions ? s : 0;
            const int a = bc6h_unquantize(c[2 * e][ch], bits);
            const int b = bc6h_unquantize(c[2 * e + 1][ch], bits);
            for (int k = 0; k < n; ++k)
                pal[s][ch][k] = ((((64 - weights[k]) * a + weights[k] * b + 32) >> 6) * 31) >> 6;
        }
}

// Each texel's nearest palette entry, chosen in float over the texels in
// lanes (exact below 2^24, which is all that matters for choosing); the
// total squared error, exact.
uint64_t assign_indices(const Target& t, const int pal[2][3][16], int n, uint16_t regions, uint8_t idx[16]) {
    float best[16], in1[16], q[3][16];
    int best_k[16];
    for (int i = 0; i < 16; ++i) {
        best[i] = 3.4e38f;
        best_k[i] = 0;
        in1[i] = float((regions >> i) & 1);
        for (int c = 0; c < 3; ++c)
            q[c][i] = float(t.q[c][i]);
    }
    for (int k = 0; k < n; ++k) {
        float p0[3], p1[3];
        for (int c = 0; c < 3; ++c) {
            p0[c] = float(pal[0][c][k]);
            p1[c] = float(pal[1][c][k]) - p0[c];
        }
        for (int i = 0; i < 16; ++i) {
            const float dr = p0[0] + in1[i] * p1[0] - q[0][i];
            const float dg = p0[1] + in1[i] * p1[1] - q[1][i];
            const float db = p0[2] + in1[i] * p1[2] - q[2][i];
            const float e = dr * dr + dg * dg + db * db;
            best_k[i] = e < best[i] ? k : best_k[i];  // (a float select would not vectorise)
            best[i] = std::min(e, best[i]);
        }
    }
    uint64_t total = 0;
    for (int i = 0; i < 16; ++i) {
        idx[i] = uint8_t(best_k[i]);
        for (int c = 0; c < 3; ++c) {
            const int64_t d = pal[in1[i] > 0.0f ? 1 : 0][c][best_k[i]] - t.q[c][i];
            total += uint64_t(d * d);
        }
    }
    return total;
}

// Swaps a region's ends where its anchor's index has the top bit set (the
// block stores that index without it); the palette mirrors exactly.
void fix_anchors(int c[4][3], int regions, int partition, uint8_t idx[16]) {
    const int n = regions == 2 ? 8 : 16;
    const uint16_t in1 = regions == 2 ? kBc6hPartitions[partition] : 0;
    for (int s = 0; s < regions; ++s) {
        const int anchor = s == 0 ? 0 : kBc6hAnchors[partition];
        if (idx[anchor] < n / 2)
            continue;
        for (int ch = 0; ch < 3; ++ch)
            std::swap(c[2 * s][ch], c[2 * s + 1][ch]);
        for (int i = 0; i < 16; ++i)
            if (int((in1 >> i) & 1) == s)
                idx[i] = uint8_t(n - 1 - idx[i]);
    }
}

// Encodes with quantised endpoints at the level's precision; false when no
// mode of the level has room for the deltas.
bool evaluate(const Target& t, const Level& level, int regions, int partition, const int c[4][3], Encoding& out) {
    Encoding e;
    std::memcpy(e.c, c, sizeof(e.c));
    int pal[2][3][16];
    palette(e.c, regions, level.bits, pal);
    const uint16_t in1 = regions == 2 ? kBc6hPartitions[partition] : 0;
    e.err = assign_indices(t, pal, regions == 2 ? 8 : 16, in1, e.idx);
    fix_anchors(e.c, regions, partition, e.idx);
    e.mode = fitting_mode(e.c, regions, level);
    if (e.mode == 0)
        return false;
    e.partition = regions == 2 ? partition : 0;
    out = e;
    return true;
}

// evaluate() of float endpoints in u (A0 B0 A1 B1).
bool try_ends(const Target& t, const Level& level, int regions, int partition, const float ends[4][3],
              Encoding& out) {
    int c[4][3] = {};
    for (int e = 0; e < 2 * regions; ++e)
        for (int ch = 0; ch < 3; ++ch)
            c[e][ch] = quantize(ends[e][ch], level.bits);
    if (!may_fit(c, regions, level))
        return false;
    return evaluate(t, level, regions, partition, c, out);
}

const Level& level_of(int mode) {
    for (const Level& l : kTwoRegionLevels)
        for (int k = 0; k < l.count; ++k)
            if (l.modes[k] == mode)
                return l;
    for (const Level& l : kOneRegionLevels)
        if (l.modes[0] == mode)
            return l;
    return kOneRegionLevels[3];
}

// Least-squares rounds on an encoding while they lower its error.
void refine(const Target& t, int rounds, Encoding& e) {
    const Bc6hMode& m = bc6h_mode(e.mode);
    const Level& level = level_of(e.mode);
    const uint16_t in1 = m.regions == 2 ? kBc6hPartitions[e.partition] : 0;
    const int* weights = m.regions == 2 ? kBc6hWeights3 : kBc6hWeights4;
    for (int round = 0; round < rounds; ++round) {
        float ends[4][3] = {};
        for (int k = 0; k < 2 * m.regions; ++k)
            for (int ch = 0; ch < 3; ++ch)
                ends[k][ch] = float(bc6h_unquantize(e.c[k][ch], level.bits));
        bc6h_refit(t.u, uint16_t(~in1), e.idx, weights, ends[0], ends[1]);
        if (m.regions == 2)
            bc6h_refit(t.u, in1, e.idx, weights, ends[2], ends[3]);
        Encoding f;
        if (!try_ends(t, level, m.regions, e.partition, ends, f) || f.err >= e.err)
            return;
        e = f;
    }
}

// The encodings of one region, or of two by one partition, into best where
// they are better.
void search(const Target& t, int regions, int partition, const Params& p, Encoding& best) {
    const uint16_t in1 = regions == 2 ? kBc6hPartitions[partition] : 0;
    float ends[4][3] = {};
    bc6h_fit_line(t.u, uint16_t(~in1), ends[0], ends[1]);
    if (regions == 2)
        bc6h_fit_line(t.u, in1, ends[2], ends[3]);
    const Level* levels = regions == 2 ? kTwoRegionLevels : kOneRegionLevels;
    const int count = regions == 2 ? 6 : 4;
    for (int l = 0; l < count; ++l) {
        Encoding e;
        if (!try_ends(t, levels[l], regions, partition, ends, e))
            continue;
        refine(t, p.refinements, e);
        if (e.err < best.err)
            best = e;
        if (!p.all_levels)
            return;
    }
}

// Single steps of each quantised endpoint channel, kept while they lower the
// error (quality 2).
void perturb(const Target& t, Encoding& best) {
    const Level& level = level_of(best.mode);
    const int regions = bc6h_mode(best.mode).regions;
    const int top = (1 << level.bits) - 1;
    for (int pass = 0; pass < 2; ++pass) {
        bool better = false;
        for (int e = 0; e < 2 * regions; ++e)
            for (int ch = 0; ch < 3; ++ch)
                for (int d = -1; d <= 1; d += 2) {
                    int c[4][3];
                    std::memcpy(c, best.c, sizeof(c));
                    c[e][ch] += d;
                    if (c[e][ch] < 0 || c[e][ch] > top)
                        continue;
                    Encoding f;
                    if (evaluate(t, level, regions, best.partition, c, f) && f.err < best.err) {
                        best = f;
                        better = true;
                    }
                }
        if (!better)
            return;
    }
}

void pack(const Encoding& e, uint8_t out[16]) {
    const Bc6hMode& m = bc6h_mode(e.mode);
    Bc6hBlock b;
    b.mode = e.mode;
    b.partition = e.partition;
    for (int k = 0; k < 2 * m.regions; ++k)
        for (int ch = 0; ch < 3; ++ch) {
            int v = e.c[k][ch];
            if (k > 0 && m.transformed)
                v = wrapped_delta(v, e.c[0][ch], m.endpoint_bits) & ((1 << m.delta_bits[ch]) - 1);
            b.fields[k][ch] = uint16_t(v);
        }
    std::memcpy(b.indices, e.idx, 16);
    pack_bc6h_block(b, out);
}

}  // namespace

void encode_bc6h_block(const float rgb[48], uint8_t out[16], const Bc6hOptions& options) {
    const Params& p = kParams[std::min(std::max(options.quality, 0), 2)];
    Target t;
    prepare(rgb, t);
    Encoding best;
    search(t, 1, 0, p, best);
    if (!(p.may_skip && float(best.err) <= kTwoRegionFloor)) {
        float est[32];
        bc6h_estimate_partitions(t.u, est);
        for (int k = 0; k < p.partitions; ++k) {
            // The next best estimate (the lower number on a tie), then
            // passed over.
            int next = 0;
            for (int j = 1; j < 32; ++j)
                if (est[j] < est[next])
                    next = j;
            search(t, 2, next, p, best);
            est[next] = std::numeric_limits<float>::infinity();
        }
    }
    if (p.perturb)
        perturb(t, best);
    pack(best, out);
}

}  // namespace texkit
