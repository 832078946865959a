// simd.h's lanes and the shading stages written on them: the vector
// extension, the scalar path and the one-fragment formulas give the same
// bits, so texrender's images do not depend on TEXKIT_SIMD.
#include "texkit/render/raster.h"
#include "texkit/render/shading.h"
#include "texkit/core/simd.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

using namespace texkit;

namespace {

uint64_t bits(double v) {
    uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}
uint32_t bits(float v) {
    uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

// Bits equal, or both NaN (a NaN's payload may differ between paths).
::testing::AssertionResult same(double a, double b) {
    if (bits(a) == bits(b) || (std::isnan(a) && std::isnan(b)))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << a << " vs " << b;
}

ScreenVertex random_vertex(std::mt19937& rng) {
    std::uniform_real_distribution<double> xy(-40, 200), z(0, 1), w(0.01, 4);
    return {xy(rng), xy(rng), z(rng), 1 / w(rng)};
}

}  // namespace

TEST(Simd, LanesAreTheScalarOperations) {
    const double specials[] = {0.0, -0.0, 1.0, -3.5, 1e-310, 1e308, std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::quiet_NaN(), 1.0 / 3.0, 7e-5};
    const int n = int(std::size(specials));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double a[4] = {specials[i], specials[j], specials[(i + j) % n], 2.0};
            const double b[4] = {specials[j], specials[i], 0.5, specials[(i * j) % n]};
            const simd::Scalar4 sa = simd::Scalar4::load(a), sb = simd::Scalar4::load(b);
            const simd::D4 va = simd::D4::load(a), vb = simd::D4::load(b);
            for (int k = 0; k < 4; ++k) {
                EXPECT_TRUE(same((sa + sb)[k], a[k] + b[k]));
                EXPECT_TRUE(same((sa - sb)[k], a[k] - b[k]));
                EXPECT_TRUE(same((sa * sb)[k], a[k] * b[k]));
                EXPECT_TRUE(same((sa / sb)[k], a[k] / b[k]));
                EXPECT_TRUE(same((va + vb)[k], a[k] + b[k]));
                EXPECT_TRUE(same((va - vb)[k], a[k] - b[k]));
                EXPECT_TRUE(same((va * vb)[k], a[k] * b[k]));
                EXPECT_TRUE(same((va / vb)[k], a[k] / b[k]));
            }
        }
}

#if TEXKIT_HAS_VECTOR4
TEST(Simd, TheVectorExtensionIsWhatTheBuildUses) {
    // (With TEXKIT_SIMD=OFF the scalar path is D4, and this is skipped.)
    if (!TEXKIT_SIMD)
        GTEST_SKIP() << "built with TEXKIT_SIMD=OFF";
    EXPECT_EQ(sizeof(simd::D4), 4 * sizeof(double));
    EXPECT_TRUE((std::is_same_v<simd::D4, simd::Vector4>));
}
#endif

// PerspectiveLanes (both paths) against PerspectiveInterpolator, fragment by
// fragment, on random triangles and every pixel they cover.
template <class D>
void expect_lanes_match_scalar(std::mt19937& rng) {
    for (int tri = 0; tri < 200; ++tri) {
        const TriangleSetup t = setup_triangle(random_vertex(rng), random_vertex(rng), random_vertex(rng), 160, 160);
        std::vector<std::array<double, 3>> ls;
        rasterize(t, [&](int, int, const double* l) { ls.push_back({l[0], l[1], l[2]}); });
        const double a[3] = {0.25, -3.0, 17.5};
        for (size_t first = 0; first < ls.size(); first += simd::kLanes) {
            const int n = int(std::min<size_t>(simd::kLanes, ls.size() - first));
            double batch[simd::kLanes][3];
            for (int i = 0; i < n; ++i)
                for (int k = 0; k < 3; ++k)
                    batch[i][k] = ls[first + size_t(i)][size_t(k)];
            const PerspectiveLanes<D> lanes(t, batch, n);
            const auto w = lanes.weights();
            D dx, dy;
            const D v = lanes.value(a[0], a[1], a[2], &dx, &dy);
            for (int i = 0; i < n; ++i) {
                const PerspectiveInterpolator one(t, batch[i]);
                const auto w1 = one.weights();
                double dx1, dy1;
                const double v1 = one.value(a[0], a[1], a[2], &dx1, &dy1);
                for (int k = 0; k < 3; ++k)
                    ASSERT_TRUE(same(w[size_t(k)][i], w1[size_t(k)])) << "triangle " << tri << " weight " << k;
                ASSERT_TRUE(same(v[i], v1));
                ASSERT_TRUE(same(dx[i], dx1));
                ASSERT_TRUE(same(dy[i], dy1));
            }
        }
    }
}

TEST(Simd, PerspectiveLanesAreThePerspectiveInterpolator) {
    std::mt19937 rng(12);
    expect_lanes_match_scalar<simd::D4>(rng);
    expect_lanes_match_scalar<simd::Scalar4>(rng);
}

// lane_texcoords against the one-fragment formulas (s/q and the quotient
// rule), with q varying across the triangle (projective texturing).
TEST(Simd, LaneTexcoordsAreTheQuotientRule) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> st(-2, 5), q(0.2, 3);
    for (int tri = 0; tri < 100; ++tri) {
        const TriangleSetup t = setup_triangle(random_vertex(rng), random_vertex(rng), random_vertex(rng), 64, 64);
        std::array<Corner, 3> v;
        for (Corner& c : v)
            c.stq = Imath::V3d(st(rng), st(rng), q(rng));
        double batch[simd::kLanes][3];
        int n = 0;
        rasterize(t, [&](int, int, const double* l) {
            if (n < simd::kLanes)
                batch[n][0] = l[0], batch[n][1] = l[1], batch[n][2] = l[2], ++n;
        });
        if (n == 0)
            continue;
        const LaneTexcoords vec = lane_texcoords(PerspectiveLanes<simd::D4>(t, batch, n), v);
        const LaneTexcoords sca = lane_texcoords(PerspectiveLanes<simd::Scalar4>(t, batch, n), v);
        for (int i = 0; i < n; ++i) {
            const PerspectiveInterpolator in(t, batch[i]);
            double sx, sy, tx, ty, qx, qy;
            const double s = in.value(v[0].stq.x, v[1].stq.x, v[2].stq.x, &sx, &sy);
            const double tt = in.value(v[0].stq.y, v[1].stq.y, v[2].stq.y, &tx, &ty);
            const double qq = in.value(v[0].stq.z, v[1].stq.z, v[2].stq.z, &qx, &qy);
            for (const LaneTexcoords* r : {&vec, &sca}) {
                EXPECT_TRUE(same(r->s[i], s / qq));
                EXPECT_TRUE(same(r->t[i], tt / qq));
                EXPECT_EQ(bits(r->dsdx[i]), bits(float((sx * qq - s * qx) / (qq * qq))));
                EXPECT_EQ(bits(r->dsdy[i]), bits(float((sy * qq - s * qy) / (qq * qq))));
                EXPECT_EQ(bits(r->dtdx[i]), bits(float((tx * qq - tt * qx) / (qq * qq))));
                EXPECT_EQ(bits(r->dtdy[i]), bits(float((ty * qq - tt * qy) / (qq * qq))));
            }
        }
    }
}
