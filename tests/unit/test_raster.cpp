#include "texkit/render/raster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

using namespace texkit;

namespace {

using Pixels = std::set<std::pair<int, int>>;

Pixels covered(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, int w, int h) {
    Pixels p;
    rasterize(setup_triangle(a, b, c, w, h), [&](int x, int y, const double*) {
        EXPECT_TRUE(p.insert({x, y}).second) << "pixel visited twice";
    });
    return p;
}

}  // namespace

// Exercise 12.6, triangle 1: (0,0,0.4), (6,0,0.4), (3,8,0.8) in device
// coordinates. By hand, with pixel centres at (i + 1/2, j + 1/2): row j spans
// x from 3(j + 1/2)/8 to 6 - 3(j + 1/2)/8, so rows 0..7 hold 6, 4, 4, 4, 2,
// 2, 2 and 0 pixels (no centre lies on an edge): 24 pixels, the triangle's
// area. Texture coordinates (0,0), (1,0), (1,1) give s = x/6 + y/16,
// t = y/8, and z = 0.4 + 0.05 y.
TEST(Raster, Exercise12_6FirstTriangleByHand) {
    const ScreenVertex a{0, 0, 0.4}, b{6, 0, 0.4}, c{3, 8, 0.8};
    const TriangleSetup t = setup_triangle(a, b, c, 16, 16);
    std::map<int, int> per_row;
    int n = 0;
    rasterize(t, [&](int x, int y, const double* l) {
        ++per_row[y];
        ++n;
        const PerspectiveInterpolator in(t, l);
        const double px = x + 0.5, py = y + 0.5;
        EXPECT_NEAR(in.value(0, 1, 1), px / 6 + py / 16, 1e-12) << x << "," << y;
        EXPECT_NEAR(in.value(0, 0, 1), py / 8, 1e-12);
        EXPECT_NEAR(in.value(a.z, b.z, c.z), 0.4 + 0.05 * py, 1e-12);
    });
    EXPECT_EQ(n, 24);
    const int expected[8] = {6, 4, 4, 4, 2, 2, 2, 0};
    for (int j = 0; j < 8; ++j)
        EXPECT_EQ(per_row[j], expected[j]) << "row " << j;
    // Row 0 is x = 0..5; row 4 is x = 2, 3.
    const Pixels p = covered(a, b, c, 16, 16);
    for (int i = 0; i < 6; ++i)
        EXPECT_TRUE(p.count({i, 0}));
    EXPECT_TRUE(p.count({2, 4}) && p.count({3, 4}) && !p.count({1, 4}) && !p.count({4, 4}));
}

// Exercise 12.6 as a whole: both triangles into one z-buffer (nearer z wins).
// Triangle 2: (2,2,0.6), (8,1,0.2), (5,7,0.2); same texture coordinates.
// The plane of triangle 2 is z = 0.2 + 0.4 l0 with l0 its first barycentric,
// and where both cover a pixel the smaller z must be kept.
TEST(Raster, Exercise12_6ZBuffer) {
    const ScreenVertex a{0, 0, 0.4}, b{6, 0, 0.4}, c{3, 8, 0.8};
    const ScreenVertex d{2, 2, 0.6}, e{8, 1, 0.2}, f{5, 7, 0.2};
    const int w = 10, h = 10;
    std::vector<double> z(size_t(w * h), 1e9);
    std::vector<int> owner(size_t(w * h), -1);
    int tri = 0;
    for (const auto& v : {std::array<ScreenVertex, 3>{a, b, c}, std::array<ScreenVertex, 3>{d, e, f}}) {
        const TriangleSetup t = setup_triangle(v[0], v[1], v[2], w, h);
        rasterize(t, [&](int x, int y, const double* l) {
            const double depth = PerspectiveInterpolator(t, l).value(v[0].z, v[1].z, v[2].z);
            if (depth < z[size_t(y * w + x)]) {
                z[size_t(y * w + x)] = depth;
                owner[size_t(y * w + x)] = tri;
            }
        });
        ++tri;
    }
    // Pixel (3, 3), centre (3.5, 3.5): triangle 1 has z = 0.575 there.
    // Triangle 2 has twice its area (8-2)(7-2) - (5-2)(1-2) = 33 and, at the
    // centre, l0 = ((5-8)(3.5-1) - (7-1)(3.5-8))/33 = 19.5/33, so
    // z = 0.2 + 0.4 * 19.5/33 = 0.436: it wins.
    EXPECT_EQ(owner[3 * w + 3], 1);
    EXPECT_NEAR(z[3 * w + 3], 0.2 + 0.4 * 19.5 / 33, 1e-12);
    // Pixel (1, 0) only triangle 1 covers; pixel (6, 3) only triangle 2
    // (its barycentrics there are 1.5, 18 and 13.5 over 33); pixel (7, 2)
    // neither (l0 = -1.5/33).
    EXPECT_EQ(owner[0 * w + 1], 0);
    EXPECT_EQ(owner[3 * w + 6], 1);
    EXPECT_EQ(owner[2 * w + 7], -1);
    EXPECT_NEAR(z[0 * w + 1], 0.4 + 0.05 * 0.5, 1e-12);
}

// Two triangles sharing an edge cover every pixel of their union once: no
// gaps, no double coverage, for edges of every slope through pixel centres.
TEST(Raster, SharedEdgesHaveNoGapsOrOverlaps) {
    const int w = 24, h = 24;
    const ScreenVertex corners[4] = {{2, 2}, {20.5, 3}, {21, 21}, {3, 20.5}};
    for (int rot = 0; rot < 4; ++rot) {
        const ScreenVertex& p = corners[rot];
        const ScreenVertex& q = corners[(rot + 1) % 4];
        const ScreenVertex& r = corners[(rot + 2) % 4];
        const ScreenVertex& s = corners[(rot + 3) % 4];
        std::vector<int> count(size_t(w * h), 0);
        for (const auto& tri : {std::array<ScreenVertex, 3>{p, q, r}, std::array<ScreenVertex, 3>{p, r, s}})
            rasterize(setup_triangle(tri[0], tri[1], tri[2], w, h),
                      [&](int x, int y, const double*) { ++count[size_t(y * w + x)]; });
        for (int i = 0; i < w * h; ++i)
            ASSERT_LE(count[size_t(i)], 1) << "pixel " << i % w << "," << i / w;
        // Pixels wholly inside the quad are covered.
        for (int y = 5; y < 18; ++y)
            for (int x = 5; x < 18; ++x)
                ASSERT_EQ(count[size_t(y * w + x)], 1) << x << "," << y;
    }
    // A fan of triangles around a centre on a pixel centre, edges through
    // pixel centres (ties everywhere): each pixel of the square exactly once.
    std::vector<int> count(size_t(w * h), 0);
    const ScreenVertex centre{12.5, 12.5};
    const ScreenVertex ring[8] = {{4.5, 4.5}, {12.5, 4.5}, {20.5, 4.5}, {20.5, 12.5},
                                  {20.5, 20.5}, {12.5, 20.5}, {4.5, 20.5}, {4.5, 12.5}};
    for (int k = 0; k < 8; ++k)
        rasterize(setup_triangle(centre, ring[k], ring[(k + 1) % 8], w, h),
                  [&](int x, int y, const double*) { ++count[size_t(y * w + x)]; });
    int total = 0;
    for (int i = 0; i < w * h; ++i) {
        ASSERT_LE(count[size_t(i)], 1);
        total += count[size_t(i)];
    }
    EXPECT_EQ(total, 16 * 16);  // centres 4.5 .. 19.5: the top-left edges are in, the others out
}

TEST(Raster, DegenerateAndOffscreenTrianglesCoverNothing) {
    EXPECT_TRUE(setup_triangle({0, 0}, {5, 5}, {10, 10}, 16, 16).empty);
    EXPECT_TRUE(setup_triangle({-50, -50}, {-40, -50}, {-45, -40}, 16, 16).empty);
    EXPECT_TRUE(setup_triangle({1e300, 0}, {2e300, 0}, {1e300, 1e300}, 16, 16).empty);
    // Huge (guard-band) coordinates still cover the visible part.
    int n = 0;
    rasterize(setup_triangle({-1e7, -1e7}, {1e7, -1e7}, {0, 1e7}, 8, 8),
              [&](int, int, const double*) { ++n; });
    EXPECT_EQ(n, 64);
}

// Perspective correctness: a segment from w = 1 to w = 4 in screen space;
// the attribute is linear in the world, not on the screen.
TEST(Raster, PerspectiveInterpolationAndDerivatives) {
    // Vertices with inv_w 1, 1/4, 1/4; attribute u = 0, 1, 1.
    const ScreenVertex a{0, 0, 0, 1.0}, b{64, 0, 0, 0.25}, c{0, 64, 0, 0.25};
    const TriangleSetup t = setup_triangle(a, b, c, 64, 64);
    int checked = 0;
    rasterize(t, [&](int x, int y, const double* l) {
        if (y != 0 || x % 8)
            return;
        const PerspectiveInterpolator in(t, l);
        double dudx = 0;
        const double u = in.value(0, 1, 1, &dudx);
        // Along the row y = 0.5: screen fraction f = l1 + l2; the world
        // fraction is f/4 / ((1 - f) + f/4).
        const double f = l[1] + l[2];
        EXPECT_NEAR(u, (f / 4) / ((1 - f) + f / 4), 1e-12);
        // The derivative against a central difference of the same formula.
        auto uf = [&](double px) {
            const double ff = t.a[1] * px + t.b[1] * 0.5 + t.c[1] + t.a[2] * px + t.b[2] * 0.5 + t.c[2];
            return (ff / 4) / ((1 - ff) + ff / 4);
        };
        EXPECT_NEAR(dudx, (uf(x + 0.5 + 1e-4) - uf(x + 0.5 - 1e-4)) / 2e-4, 1e-6);
        ++checked;
    });
    EXPECT_GT(checked, 5);
}

// The stepped 64-bit edge functions visit exactly the pixels that the exact
// edge_value test (128 bits, per pixel) admits, in the same order, with the
// same barycentrics; on random triangles with vertices on the sub-pixel
// grid and on pixel centres (ties everywhere), of both windings, and on
// guard-band triangles too large for 64 bits. rasterize_rows of a band is
// band_part's rasterize.
TEST(Raster, SteppedEdgesMatchTheExactTest) {
    const int w = 40, h = 30;
    uint64_t state = 12345;
    auto next = [&](double lo, double hi, double grid) {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        const double u = double(state >> 11) / double(1ULL << 53);
        return std::round((lo + u * (hi - lo)) / grid) * grid;
    };
    auto exact = [](const TriangleSetup& t) {
        std::vector<std::pair<int, int>> p;
        if (t.empty)
            return p;
        for (int y = t.y0; y <= t.y1; ++y)
            for (int x = t.x0; x <= t.x1; ++x) {
                bool in = true;
                for (int k = 0; k < 3 && in; ++k) {
                    const __int128 e = edge_value(t, k, (2LL * x + 1) * 128, (2LL * y + 1) * 128);
                    in = e > 0 || (e == 0 && t.inclusive[size_t(k)]);
                }
                if (in)
                    p.push_back({x, y});
            }
        return p;
    };
    int fast = 0, wide = 0;
    for (int i = 0; i < 3000; ++i) {
        const double grid = i % 3 == 0 ? 0.5 : 1.0 / 256;  // i % 3 == 0: corners and centres
        const double span = i % 20 == 0 ? 3e7 : 60;        // now and then past 64-bit reach
        ScreenVertex v[3];
        for (auto& p : v)
            p = {next(-span / 4, span, grid), next(-span / 4, span, grid), 0.5, 1};
        const TriangleSetup t = setup_triangle(v[0], v[1], v[2], w, h);
        (fits_64bit_edges(t) ? fast : wide) += !t.empty;
        std::vector<std::pair<int, int>> got;
        rasterize(t, [&](int x, int y, const double* l) {
            got.push_back({x, y});
            for (int k = 0; k < 3; ++k)
                ASSERT_EQ(l[k], t.a[size_t(k)] * (x + 0.5) + t.b[size_t(k)] * (y + 0.5) + t.c[size_t(k)]);
        });
        ASSERT_EQ(got, exact(t)) << "triangle " << i;
        for (int y0 = 0; y0 < h; y0 += 16) {
            std::vector<std::pair<int, int>> rows, part;
            rasterize_rows(t, y0, y0 + 15, [&](int x, int y, const double*) { rows.push_back({x, y}); });
            rasterize(band_part(t, y0, y0 + 15), [&](int x, int y, const double*) { part.push_back({x, y}); });
            ASSERT_EQ(rows, part) << "triangle " << i << ", band from row " << y0;
        }
    }
    EXPECT_GT(fast, 1000);
    EXPECT_GT(wide, 20);
}

// Binning: each band holds, in order, exactly the triangles whose rows
// reach it; binning into bins used before (a pass drawn a chunk at a
// time) gives what fresh bins do, whatever they held.
TEST(Raster, BinsHoldTheTrianglesOfEachBandInOrder) {
    const int w = 50, h = 5 * kBandRows + 3;
    std::vector<TriangleSetup> tris;
    for (int i = 0; i < 40; ++i) {
        const double y = (i * 37) % (h + 20) - 10.0, x = (i * 13) % w;
        const double tall = 1 + (i % 7) * 6;
        const TriangleSetup t = setup_triangle({x, y, 0.5}, {x + 9, y + 2, 0.5}, {x + 3, y + tall, 0.5}, w, h);
        if (!t.empty)  // (the geometry stage hands on no empty piece)
            tris.push_back(t);
    }
    ASSERT_GT(tris.size(), 20u);
    auto setup = [&](size_t i) -> const TriangleSetup& { return tris[i]; };
    const Bins fresh = bin_triangles(tris.size(), h, setup);
    ASSERT_EQ(fresh.count(), 6);
    EXPECT_EQ(fresh.last_row(5), h - 1);
    size_t placed = 0;
    for (int b = 0; b < fresh.count(); ++b) {
        std::vector<uint32_t> want;
        for (size_t i = 0; i < tris.size(); ++i)
            if (tris[i].y0 <= fresh.last_row(b) && tris[i].y1 >= fresh.first_row(b))
                want.push_back(uint32_t(i));
        EXPECT_EQ(fresh.band[size_t(b)], want) << "band " << b;
        placed += want.size();
    }
    EXPECT_GT(placed, tris.size());  // some reach two bands
    Bins reused = bin_triangles(7, 2 * h, setup);  // other bins, other height
    bin_triangles(tris.size(), h, setup, reused);
    EXPECT_EQ(reused.height, fresh.height);
    EXPECT_EQ(reused.band, fresh.band);
}
