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
// sums of products of channels a <= b.
constexpr int kMoments = 16;
using Moments = int[kMoments];

template <int C>
void texel_moments(const int* v, int* m) {
    m[0] = 1;
    for (int c = 0; c < C; ++c)
        m[1 + c] = v[c];
    int k = 1 + C;
    for (int a = 0; a < C; ++a)
        for (int b = a; b < C; ++b)
            m[k++] = v[a] * v[b];
    for (; k < kMoments; ++k)
        m[k] = 0;
}

struct RowTables {
    Moments row[4][16];  // [row][mask of its 4 texels]
    Moments total;

    template <int C>
    void build(const Texels& px) {
        for (int k = 0; k < kMoments; ++k)
            total[k] = 0;
        for (int r = 0; r < 4; ++r) {
            for (int k = 0; k < kMoments; ++k)
                row[r][0][k] = 0;
            for (int mask = 1; mask < 16; ++mask) {
                const int low = mask & -mask, bit = low == 1 ? 0 : low == 2 ? 1 : low == 4 ? 2 : 3;
                Moments one;
                texel_moments<C>(px.v[4 * r + bit], one);
                for (int k = 0; k < kMoments; ++k)
                    row[r][mask][k] = row[r][mask & ~low][k] + one[k];
            }
            for (int k = 0; k < kMoments; ++k)
                total[k] += row[r][15][k];
        }
    }

    // The moments of the texels of a 16-bit mask.
    void of_mask(unsigned mask, int* m) const {
        const int* a = row[0][mask & 15];
        const int* b = row[1][(mask >> 4) & 15];
        const int* c = row[2][(mask >> 8) & 15];
        const int* d = row[3][(mask >> 12) & 15];
        for (int k = 0; k < kMoments; ++k)
            m[k] = a[k] + b[k] + c[k] + d[k];
    }
};

// What a set's texels lie off their best line (summed squares) and their
// spread along it (the largest eigenvalue of their scatter).
template <int C>
void line_fit(const int* m, const float* sw, float& off, float& along) {
    off = along = 0;
    const int n = m[0];
    if (n <= 1)
        return;
    float cov[C][C];
    int k = 1 + C;
    for (int a = 0; a < C; ++a)
        for (int b = a; b < C; ++b, ++k) {
            const float s = (float(m[k]) - float(m[1 + a]) * float(m[1 + b]) / float(n)) * sw[a] * sw[b];
            cov[a][b] = cov[b][a] = s;
        }
    float trace = 0;
    int big = 0;
    for (int c = 0; c < C; ++c) {
        trace += cov[c][c];
        if (cov[c][c] > cov[big][big])
            big = c;
    }
    if (trace <= 0)
        return;
    float v[C], u[C];
    for (int c = 0; c < C; ++c)
        v[c] = cov[big][c];
    float lambda = 0;
    for (int it = 0; it < 3; ++it) {
        float vv = 0, vu = 0, mx = 0;
        for (int a = 0; a < C; ++a) {
            u[a] = 0;
            for (int b = 0; b < C; ++b)
                u[a] += cov[a][b] * v[b];
            vv += v[a] * v[a], vu += v[a] * u[a];
            mx = std::max(mx, std::fabs(u[a]));
        }
        if (vv <= 0 || mx <= 0)
            break;
        lambda = vu / vv;  // the Rayleigh quotient: never above the eigenvalue
        for (int c = 0; c < C; ++c)
            v[c] = u[c] / mx;
    }
    along = lambda;
    off = std::max(0.0f, trace - lambda);
}

template <int C>
PartitionEstimates estimate(const Texels& px, int subsets) {
    RowTables t;
    t.build<C>(px);
    float sw[C];
    for (int c = 0; c < C; ++c)
        sw[c] = std::sqrt(float(px.w[c]));
    PartitionEstimates est;
    est.subsets = subsets;
    for (int p = 0; p < 64; ++p) {
        const uint16_t* masks = (subsets == 2 ? kMasks2 : kMasks3).mask[p];
        Moments m[3];
        for (int s = 1; s < subsets; ++s)
            t.of_mask(masks[s], m[s]);
        for (int k = 0; k < kMoments; ++k)
            m[0][k] = t.total[k] - m[1][k] - (subsets == 3 ? m[2][k] : 0);
        float off = 0, along = 0;
        for (int s = 0; s < subsets; ++s) {
            float o, a;
            line_fit<C>(m[s], sw, o, a);
            off += o, along += a;
        }
        est.off_line[p] = off;
        est.along_line[p] = along;
    }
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
