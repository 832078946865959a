// BC6H encoder stages (bc6h.h): lines through texels, least-squares ends and
// the partitions' estimates, in the unquantised 16-bit space u.
#include "texkit/gpu/bc6h.h"

#include <algorithm>
#include <cmath>

namespace texkit {

namespace {

float clamp_u(float u) { return u > 0.0f ? std::min(u, 65535.0f) : 0.0f; }  // NaN to 0

// The largest eigenvalue of a symmetric 3x3 matrix (a lower bound: power
// iteration from its largest column, then the Rayleigh quotient).
float largest_eigenvalue(const float m[3][3]) {
    int k = 0;
    for (int c = 1; c < 3; ++c)
        if (m[c][c] > m[k][k])
            k = c;
    float v[3] = {m[0][k], m[1][k], m[2][k]};
    for (int it = 0; it < 3; ++it) {
        float w[3];
        for (int r = 0; r < 3; ++r)
            w[r] = m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2];
        const float s = std::max(std::fabs(w[0]), std::max(std::fabs(w[1]), std::fabs(w[2])));
        if (!(s > 0.0f))
            return 0.0f;
        for (int r = 0; r < 3; ++r)
            v[r] = w[r] / s;
    }
    float vmv = 0.0f;
    for (int r = 0; r < 3; ++r)
        vmv += v[r] * (m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2]);
    return vmv / (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

// The estimated squared error (in u) of a region from its sums: of the
// centred values (s[0..2]) and their products (s[3..8]: 00 01 02 11 12 22).
float region_cost(const float s[9], int n, float steps) {
    if (n == 0)
        return 0.0f;
    const float mean[3] = {s[0] / float(n), s[1] / float(n), s[2] / float(n)};
    const int pair[3][3] = {{3, 4, 5}, {4, 6, 7}, {5, 7, 8}};
    float m[3][3];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m[r][c] = s[pair[r][c]] - float(n) * mean[r] * mean[c];
    const float trace = m[0][0] + m[1][1] + m[2][2];
    const float axis = std::min(std::max(largest_eigenvalue(m), 0.0f), trace);
    return (trace - axis) + axis / (steps * steps);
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
    int k = 0;
    for (int c = 1; c < 3; ++c)
        if (cov[c][c] > cov[k][k])
            k = c;
    if (!(cov[k][k] > 1e-6f))
        return;  // all alike
    float v[3] = {cov[0][k], cov[1][k], cov[2][k]};
    for (int it = 0; it < 4; ++it) {
        float w[3];
        for (int r = 0; r < 3; ++r)
            w[r] = cov[r][0] * v[0] + cov[r][1] * v[1] + cov[r][2] * v[2];
        const float m = std::max(std::fabs(w[0]), std::max(std::fabs(w[1]), std::fabs(w[2])));
        if (!(m > 0.0f))
            break;
        for (int r = 0; r < 3; ++r)
            v[r] = w[r] / m;
    }
    const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int c = 0; c < 3; ++c)
        v[c] /= len;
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

// Each partition's estimated error, in u.
void bc6h_estimate_partitions(const float u[3][16], float est[32]) {
    float mean[3];
    for (int c = 0; c < 3; ++c) {
        mean[c] = 0.0f;
        for (int i = 0; i < 16; ++i)
            mean[c] += u[c][i];
        mean[c] *= 1.0f / 16.0f;
    }
    float v[9][16], total[9];
    for (int i = 0; i < 16; ++i) {
        const float x = u[0][i] - mean[0], y = u[1][i] - mean[1], z = u[2][i] - mean[2];
        const float row[9] = {x, y, z, x * x, x * y, x * z, y * y, y * z, z * z};
        for (int j = 0; j < 9; ++j)
            v[j][i] = row[j];
    }
    for (int j = 0; j < 9; ++j) {
        total[j] = 0.0f;
        for (int i = 0; i < 16; ++i)
            total[j] += v[j][i];
    }
    for (int p = 0; p < 32; ++p) {
        float sel[16], s1[9], s0[9];
        int n1 = 0;
        for (int i = 0; i < 16; ++i) {
            sel[i] = float((kBc6hPartitions[p] >> i) & 1);
            n1 += (kBc6hPartitions[p] >> i) & 1;
        }
        for (int j = 0; j < 9; ++j) {
            s1[j] = 0.0f;
            for (int i = 0; i < 16; ++i)
                s1[j] += sel[i] * v[j][i];
            s0[j] = total[j] - s1[j];
        }
        est[p] = region_cost(s0, 16 - n1, 7.0f) + region_cost(s1, n1, 7.0f);
    }
}

}  // namespace texkit
