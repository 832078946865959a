// BC7's encoder: the cheap estimate that ranks the 64 partitions of two or
// three subsets before any is fitted. Each subset's count, sums and sums of
// products of its texels' channels come from four tables (one per row of
// the block: the moments of each of the row's 16 subsets of texels), so a
// partition costs four additions a subset; the subset's covariance then
// tells what its texels lie off their best line (its trace less its largest
// eigenvalue, by power iteration) and how far they spread along it.
#include "bc7_internal.h"

#include <algorithm>
#include <cmath>

namespace texkit::bc7 {
namespace {

// Moments of a set of texels: [0] the count, [1 + c] the sums, then the
// sums of products of channels a <= b: 10 for 3 channels, 15 for 4.
constexpr int moments(int c) { return 1 + c + c * (c + 1) / 2; }

template <int C>
struct RowTables {
    static constexpr int K = moments(C);
    int row[4][16][K];  // [row][mask of its 4 texels]
    int total[K];

    explicit RowTables(const Texels& px) {
        for (int k = 0; k < K; ++k)
            total[k] = 0;
        for (int r = 0; r < 4; ++r) {
            for (int k = 0; k < K; ++k)
                row[r][0][k] = 0;
            for (int mask = 1; mask < 16; ++mask) {
                const int low = mask & -mask, bit = low == 1 ? 0 : low == 2 ? 1 : low == 4 ? 2 : 3;
                const int* v = px.v[4 * r + bit];
                int one[K];
                one[0] = 1;
                for (int c = 0; c < C; ++c)
                    one[1 + c] = v[c];
                int k = 1 + C;
                for (int a = 0; a < C; ++a)
                    for (int b = a; b < C; ++b)
                        one[k++] = v[a] * v[b];
                for (k = 0; k < K; ++k)
                    row[r][mask][k] = row[r][mask & ~low][k] + one[k];
            }
            for (int k = 0; k < K; ++k)
                total[k] += row[r][15][k];
        }
    }

    // The moments of the texels of a 16-bit mask, into column p of m.
    void of_mask(unsigned mask, float (*m)[64], int p) const {
        const int* a = row[0][mask & 15];
        const int* b = row[1][(mask >> 4) & 15];
        const int* c = row[2][(mask >> 8) & 15];
        const int* d = row[3][(mask >> 12) & 15];
        for (int k = 0; k < K; ++k)
            m[k][p] = float(a[k] + b[k] + c[k] + d[k]);
    }
};

// For the sets of the 64 columns of m at once: what the texels lie off
// their best line, summed squares, and their spread along it (the largest
// eigenvalue of their scatter, by power iteration on the scatter over its
// trace, from the scatter times its diagonal), added to off and along.
// The loops over the columns have neither branches nor comparisons (which
// may trap, so the compiler keeps them apart), so that they vectorise.
template <int C>
void line_fits(const float (*m)[64], const float* sw, float* off, float* along) {
    constexpr int kCov = C * (C + 1) / 2;
    float cov[kCov][64], trace[64], inv[64];
    for (int p = 0; p < 64; ++p)
        inv[p] = 1.0f / (m[0][p] + 1e-30f);  // no texels: no moments either
    int k = 0;
    for (int a = 0; a < C; ++a)
        for (int b = a; b < C; ++b, ++k) {
            const float w = sw[a] * sw[b];
            for (int p = 0; p < 64; ++p)
                cov[k][p] = (m[1 + C + k][p] - m[1 + a][p] * m[1 + b][p] * inv[p]) * w;
        }
    for (int p = 0; p < 64; ++p) {
        float t = 0;
        for (int c = 0, d = 0; c < C; d += C - c, ++c)
            t += cov[d][p];
        trace[p] = t;
        inv[p] = 1.0f / (std::fabs(t) + 1e-6f);
    }
    for (int p = 0; p < 64; ++p) {
        float n[C][C];
        #pragma GCC unroll 4
        for (int a = 0, i = 0; a < C; ++a)
            #pragma GCC unroll 4
            for (int b = a; b < C; ++b, ++i)
                n[a][b] = n[b][a] = cov[i][p] * inv[p];
        float v[C] = {};
        #pragma GCC unroll 4
        for (int r = 0; r < C; ++r)
            #pragma GCC unroll 4
            for (int c = 0; c < C; ++c)
                v[c] += n[r][r] * n[r][c];
        float vv = 0, vu = 0;
        #pragma GCC unroll 4
        for (int it = 0; it < 3; ++it) {
            float u[C];
            vv = 0, vu = 0;
            #pragma GCC unroll 4
            for (int a = 0; a < C; ++a) {
                u[a] = 0;
                #pragma GCC unroll 4
                for (int b = 0; b < C; ++b)
                    u[a] += n[a][b] * v[b];
                vv += v[a] * v[a], vu += v[a] * u[a];
            }
            #pragma GCC unroll 4
            for (int c = 0; c < C; ++c)
                v[c] = u[c];
        }
        // The Rayleigh quotient: never above the eigenvalue.
        const float lambda = vu / (vv + 1e-30f) * trace[p];
        along[p] += lambda;
        off[p] += trace[p] - lambda;
    }
}

template <int C>
PartitionEstimates estimate(const Texels& px, int subsets) {
    constexpr int K = moments(C);
    const RowTables<C> t(px);
    float sw[C];
    for (int c = 0; c < C; ++c)
        sw[c] = std::sqrt(float(px.w[c]));
    const SubsetMasks& masks = subsets == 2 ? kMasks2 : kMasks3;
    float m[3][K][64];
    for (int p = 0; p < 64; ++p)
        for (int s = 1; s < subsets; ++s)
            t.of_mask(masks.mask[p][s], m[s], p);
    for (int k = 0; k < K; ++k)
        for (int p = 0; p < 64; ++p)
            m[0][k][p] = float(t.total[k]) - m[1][k][p];
    if (subsets == 3)
        for (int k = 0; k < K; ++k)
            for (int p = 0; p < 64; ++p)
                m[0][k][p] -= m[2][k][p];
    PartitionEstimates est;
    est.subsets = subsets;
    for (int s = 0; s < subsets; ++s)
        line_fits<C>(m[s], sw, est.off_line, est.along_line);
    return est;
}

}  // namespace

PartitionEstimates estimate_partitions(const Texels& px, int channels, int subsets) {
    return channels == 4 ? estimate<4>(px, subsets) : estimate<3>(px, subsets);
}

void best_partitions(const PartitionEstimates& est, int count, int index_bits, int k, int* out) {
    const float steps = float((1 << index_bits) - 1);
    const float spread = 1.0f / (steps * steps);
    float best[64];
    int n = 0;
    for (int p = 0; p < count; ++p) {
        const float e = est.off_line[p] + est.along_line[p] * spread;
        if (n == k && !(e < best[k - 1]))
            continue;
        int i = n < k ? n++ : k - 1;  // the slot freed: the end, or the worst kept
        for (; i > 0 && e < best[i - 1]; --i)
            best[i] = best[i - 1], out[i] = out[i - 1];
        best[i] = e, out[i] = p;
    }
}

}  // namespace texkit::bc7
