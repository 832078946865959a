// BC6H encoder stages (bc6h.h): lines through texels, least-squares ends and
// the partitions' estimates, in the unquantised 16-bit space u.
#include "texkit/gpu/bc6h.h"

#include <algorithm>
#include <cmath>

namespace texkit {

namespace {

float clamp_u(float u) { return u > 0.0f ? std::min(u, 65535.0f) : 0.0f; }  // NaN to 0

// For each partition (bit t of in1[t][p]: texel t in region 1), as floats
// to multiply by.
struct Selectors {
    float in1[16][32];
    float count1[32];
};
constexpr Selectors make_selectors() {
    Selectors s{};
    for (int p = 0; p < 32; ++p)
        for (int t = 0; t < 16; ++t) {
            s.in1[t][p] = (kBc6hPartitions[p] >> t) & 1 ? 1.0f : 0.0f;
            s.count1[p] += s.in1[t][p];
        }
    return s;
}
constexpr Selectors kSelectors = make_selectors();

// The principal axis (unit length) of a covariance matrix: power iteration
// from its largest column; (1, 1, 1) / sqrt(3) when it is all zero.
void principal_axis(const float m[3][3], float v[3]) {
    int k = 0;
    for (int c = 1; c < 3; ++c)
        if (m[c][c] > m[k][k])
            k = c;
    for (int r = 0; r < 3; ++r)
        v[r] = m[r][k];
    for (int it = 0; it < 4; ++it) {
        float w[3];
        for (int r = 0; r < 3; ++r)
            w[r] = m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2];
        const float s = std::max(std::fabs(w[0]), std::max(std::fabs(w[1]), std::fabs(w[2])));
        if (!(s > 0.0f))
            break;
        for (int r = 0; r < 3; ++r)
            v[r] = w[r] / s;
    }
    const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int r = 0; r < 3; ++r)
        v[r] = len > 0.0f ? v[r] / len : 0.57735027f;
}

}  // namespace

// The line through the member texels along their principal axis, from the
// least to the greatest projection.
void bc6h_fit_line(const float u[3][16], uint16_t members, float a[3], float b[3]) {
    float mean[3] = {0, 0, 0};
    int n = 0;
    for (int i = 0; i < 16; ++i)
        if ((members >> i) & 1) {
            ++n;
            for (int c = 0; c < 3; ++c)
                mean[c] += u[c][i];
        }
    for (int c = 0; c < 3; ++c)
        a[c] = b[c] = mean[c] /= float(std::max(n, 1));
    float cov[3][3] = {};
    for (int i = 0; i < 16; ++i)
        if ((members >> i) & 1)
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    cov[r][c] += (u[r][i] - mean[r]) * (u[c][i] - mean[c]);
    if (!(std::max(cov[0][0], std::max(cov[1][1], cov[2][2])) > 1e-6f))
        return;  // all alike
    float v[3];
    principal_axis(cov, v);
    float lo = 0.0f, hi = 0.0f;
    for (int i = 0; i < 16; ++i)
        if ((members >> i) & 1) {
            const float p = (u[0][i] - mean[0]) * v[0] + (u[1][i] - mean[1]) * v[1] + (u[2][i] - mean[2]) * v[2];
            lo = std::min(lo, p);
            hi = std::max(hi, p);
        }
    for (int c = 0; c < 3; ++c) {
        a[c] = clamp_u(mean[c] + lo * v[c]);
        b[c] = clamp_u(mean[c] + hi * v[c]);
    }
}

// The ends that interpolate the member texels best for their indices (least
// squares, per channel); unchanged when the indices are all alike.
void bc6h_refit(const float u[3][16], uint16_t members, const uint8_t idx[16], const int* weights, float a[3],
                float b[3]) {
    float aa = 0, ab = 0, bb = 0, au[3] = {0, 0, 0}, bu[3] = {0, 0, 0};
    for (int i = 0; i < 16; ++i)
        if ((members >> i) & 1) {
            const float w = float(weights[idx[i]]) * (1.0f / 64.0f), v = 1.0f - w;
            aa += v * v;
            ab += v * w;
            bb += w * w;
            for (int c = 0; c < 3; ++c) {
                au[c] += v * u[c][i];
                bu[c] += w * u[c][i];
            }
        }
    const float det = aa * bb - ab * ab;
    if (!(det > 1e-4f))
        return;
    for (int c = 0; c < 3; ++c) {
        a[c] = clamp_u((bb * au[c] - ab * bu[c]) / det);
        b[c] = clamp_u((aa * bu[c] - ab * au[c]) / det);
    }
}

namespace {

// The sums over each partition's regions of the texels' values and products
// (centred on the block's mean: 0 1 2, 00 01 02 11 12 22), in lanes: region 0
// of partition p in lane p, region 1 in lane 32 + p; and the block's
// covariance.
void region_sums(const float u[3][16], float s[9][64], float n[64], float cov[3][3]) {
    float mean[3];
    for (int c = 0; c < 3; ++c) {
        mean[c] = 0.0f;
        for (int i = 0; i < 16; ++i)
            mean[c] += u[c][i];
        mean[c] *= 1.0f / 16.0f;
    }
    float v[9][16], total[9] = {}, in1[9][32] = {};
    for (int i = 0; i < 16; ++i) {
        const float x = u[0][i] - mean[0], y = u[1][i] - mean[1], z = u[2][i] - mean[2];
        const float row[9] = {x, y, z, x * x, x * y, x * z, y * y, y * z, z * z};
        for (int j = 0; j < 9; ++j) {
            v[j][i] = row[j];
            total[j] += row[j];
        }
    }
    for (int i = 0; i < 16; ++i)
        for (int j = 0; j < 9; ++j)
            for (int p = 0; p < 32; ++p)
                in1[j][p] += kSelectors.in1[i][p] * v[j][i];
    for (int j = 0; j < 9; ++j)
        for (int p = 0; p < 32; ++p) {
            s[j][p] = total[j] - in1[j][p];
            s[j][32 + p] = in1[j][p];
        }
    for (int p = 0; p < 32; ++p) {
        n[p] = 16.0f - kSelectors.count1[p];
        n[32 + p] = kSelectors.count1[p];
    }
    const float block[3][3] = {{total[3], total[4], total[5]}, {total[4], total[6], total[7]}, {total[5], total[7], total[8]}};
    std::copy(&block[0][0], &block[0][0] + 9, &cov[0][0]);
}

}  // namespace

// Each partition's estimated error, in u. A region's scatter along its axis
// is estimated from power iteration started on the block's axis (the same
// for all 64 regions, so that they go in lanes).
void bc6h_estimate_partitions(const float u[3][16], float est[32]) {
    float s[9][64], n[64], cov[3][3], a[3], cost[64];
    region_sums(u, s, n, cov);
    principal_axis(cov, a);
    for (int l = 0; l < 64; ++l) {
        const float inv = 1.0f / n[l];
        const float mx = s[0][l] * inv, my = s[1][l] * inv, mz = s[2][l] * inv;
        const float c00 = s[3][l] - n[l] * mx * mx, c01 = s[4][l] - n[l] * mx * my, c02 = s[5][l] - n[l] * mx * mz;
        const float c11 = s[6][l] - n[l] * my * my, c12 = s[7][l] - n[l] * my * mz, c22 = s[8][l] - n[l] * mz * mz;
        const float trace = c00 + c11 + c22, it = 1.0f / std::max(trace, 1e-30f);
        const float v0 = (c00 * a[0] + c01 * a[1] + c02 * a[2]) * it, v1 = (c01 * a[0] + c11 * a[1] + c12 * a[2]) * it,
                    v2 = (c02 * a[0] + c12 * a[1] + c22 * a[2]) * it;
        const float w0 = (c00 * v0 + c01 * v1 + c02 * v2) * it, w1 = (c01 * v0 + c11 * v1 + c12 * v2) * it,
                    w2 = (c02 * v0 + c12 * v1 + c22 * v2) * it;
        const float x0 = c00 * w0 + c01 * w1 + c02 * w2, x1 = c01 * w0 + c11 * w1 + c12 * w2,
                    x2 = c02 * w0 + c12 * w1 + c22 * w2;
        const float rayleigh = (w0 * x0 + w1 * x1 + w2 * x2) / std::max(w0 * w0 + w1 * w1 + w2 * w2, 1e-30f);
        const float along = std::min(std::max(rayleigh, 0.0f), std::max(trace, 0.0f));
        cost[l] = (trace - along) + along * (1.0f / 49.0f);  // 7 index steps
    }
    for (int p = 0; p < 32; ++p)
        est[p] = cost[p] + cost[32 + p];
}

}  // namespace texkit
