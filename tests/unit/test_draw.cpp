// The one rasteriser loop (render/draw.h): the depth test is the loop's,
// whatever the shader; the depth-only pass is that loop with DepthShader.
#include "texkit/render/draw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace texkit;

namespace {

constexpr int kW = 40, kH = 40;

// A screen triangle at window depth z (all three corners), its eye depth
// eye at every corner.
DepthTriangle flat_triangle(double x0, double y0, double x1, double y1, double x2, double y2, double z, float eye) {
    const TriangleSetup t = setup_triangle({x0, y0, z}, {x1, y1, z}, {x2, y2, z}, kW, kH);
    return {t, {eye, eye, eye}};
}

Bins bins_of(const std::vector<DepthTriangle>& tris, int height = kH) {
    return bin_triangles(tris.size(), height, [&](size_t i) -> const TriangleSetup& { return tris[i].setup; });
}

// A shader that writes which triangle drew a sample (as a "colour", three
// channels) and checks the loop's batches: at most kBatch samples, all of
// the triangle it names, each sample once.
struct IndexShader {
    static constexpr int kBatch = simd::kLanes;
    const std::vector<DepthTriangle>& triangles;
    mutable long long shaded = 0;  // (one thread in the tests that read it)

    const TriangleSetup& setup(uint32_t i) const { return triangles[i].setup; }
    void shade(uint32_t i, const FragmentBatch& batch, FragmentCounts& counts) const {
        EXPECT_GE(batch.n, 1);
        EXPECT_LE(batch.n, kBatch);
        for (int k = 0; k < batch.n; ++k) {
            const double sum = batch.l[k][0] + batch.l[k][1] + batch.l[k][2];
            EXPECT_NEAR(sum, 1.0, 1e-9);  // barycentrics of one triangle
            for (int j = 0; j < k; ++j)
                EXPECT_NE(batch.px[k], batch.px[j]) << "a sample twice in one batch";
            batch.px[k][0] = float(i), batch.px[k][1] = float(i) + 0.5f, batch.px[k][2] = -1.0f;
        }
        counts.textured += batch.n;  // (any count the shader keeps is added up)
        shaded += batch.n;
    }
};

std::vector<float> zbuffer(const SampleBuffer& b) {
    return std::vector<float>(b.z.get(), b.z.get() + size_t(b.samples.width) * size_t(b.samples.height));
}

// Pixels a triangle covers, by the rasteriser alone.
std::set<std::pair<int, int>> covered(const TriangleSetup& t) {
    std::set<std::pair<int, int>> p;
    rasterize(t, [&](int x, int y, const double*) { p.insert({x, y}); });
    return p;
}

// n triangles at random positions and depths over the image.
std::vector<DepthTriangle> random_triangles(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-5, kW + 5), depth(0.05, 0.95);
    std::vector<DepthTriangle> tris;
    for (int i = 0; i < n; ++i) {
        const double z[3] = {depth(rng), depth(rng), depth(rng)};
        const double x[3] = {pos(rng), pos(rng), pos(rng)}, y[3] = {pos(rng), pos(rng), pos(rng)};
        const double iw[3] = {1 / (1 + 9 * z[0]), 1 / (1 + 9 * z[1]), 1 / (1 + 9 * z[2])};
        DepthTriangle d;
        d.setup = setup_triangle({x[0], y[0], z[0], iw[0]}, {x[1], y[1], z[1], iw[1]}, {x[2], y[2], z[2], iw[2]},
                                 kW, kH);
        d.eye_depth = {float(1 / iw[0]), float(1 / iw[1]), float(1 / iw[2])};
        tris.push_back(d);
    }
    return tris;
}

}  // namespace

// Two overlapping triangles, one nearer: the nearer one's depth and value
// wherever it covers, whichever is drawn first; the z-buffers and the
// samples of the two orders are the same bits.
TEST(Draw, NearerTriangleWinsInEitherOrder) {
    const DepthTriangle near_tri = flat_triangle(2, 2, 30, 4, 10, 34, 0.25, 2.0f);
    const DepthTriangle far_tri = flat_triangle(5, 1, 38, 20, 3, 30, 0.75, 6.0f);
    const std::set<std::pair<int, int>> in_near = covered(near_tri.setup), in_far = covered(far_tri.setup);
    ASSERT_GT(in_near.size(), 100u);
    ASSERT_GT(in_far.size(), 100u);
    std::vector<std::vector<float>> depths;
    std::vector<PixelBuffer> values;
    using Order = std::vector<DepthTriangle>;
    for (const Order& order : {Order{near_tri, far_tri}, Order{far_tri, near_tri}}) {
        SampleBuffer buf(kW, kH, Aov::Depth, Imath::V3f(0, 0, 0));
        const FragmentCounts c = draw_bins(bins_of(order), DepthShader{order}, buf);
        int overlap = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const bool n = in_near.count({x, y}) > 0, f = in_far.count({x, y}) > 0;
                overlap += n && f;
                const float v = buf.samples.at(x, y)[0];
                if (n) {
                    ASSERT_EQ(v, 2.0f) << x << "," << y;
                    ASSERT_EQ(buf.depth(x, y), 0.25f) << x << "," << y;
                } else if (f) {
                    ASSERT_EQ(v, 6.0f) << x << "," << y;
                } else {
                    ASSERT_EQ(v, std::numeric_limits<float>::infinity()) << x << "," << y;
                    ASSERT_EQ(buf.depth(x, y), std::numeric_limits<float>::infinity());
                }
            }
        ASSERT_GT(overlap, 50);
        // Far first: every sample of both passes; near first: the far
        // one's samples behind it fail the test and are not counted.
        const bool near_first = order[0].eye_depth[0] == 2.0f;
        EXPECT_EQ(c.fragments, (long long)(in_near.size() + in_far.size()) - (near_first ? overlap : 0));
        depths.push_back(zbuffer(buf));
        values.push_back(buf.samples.pixels);
    }
    EXPECT_EQ(depths[0], depths[1]);
    EXPECT_EQ(values[0], values[1]);
}

// Of two triangles at the same depth, the first drawn keeps its samples
// (the test is strict), in either order.
TEST(Draw, EqualDepthsKeepTheFirstDrawn) {
    const DepthTriangle a = flat_triangle(0, 0, 40, 0, 0, 40, 0.5, 1.0f);
    const DepthTriangle b = flat_triangle(0, 0, 40, 0, 0, 40, 0.5, 3.0f);
    using Order = std::vector<DepthTriangle>;
    for (const Order& order : {Order{a, b}, Order{b, a}}) {
        SampleBuffer buf(kW, kH, Aov::Depth, Imath::V3f(0, 0, 0));
        const FragmentCounts c = draw_bins(bins_of(order), DepthShader{order}, buf);
        const size_t n = covered(a.setup).size();
        EXPECT_EQ(c.fragments, (long long)n);
        for (const auto& p : covered(a.setup))
            ASSERT_EQ(buf.samples.at(p.first, p.second)[0], order[0].eye_depth[0]) << p.first << "," << p.second;
    }
}

// The depth pass (DepthShader, one channel, no colour) and a colour pass
// (a shader of three channels, in batches of four) over the same triangles
// leave the same z-buffer, bit for bit, and the same count of fragments;
// every sample the colour shader wrote names the triangle whose depth won.
TEST(Draw, DepthPassAndColourPassLeaveTheSameDepthBuffer) {
    const std::vector<DepthTriangle> tris = random_triangles(60, 7);
    const Bins bins = bins_of(tris);
    SampleBuffer depth(kW, kH, Aov::Depth, Imath::V3f(0, 0, 0));
    SampleBuffer colour(kW, kH, Aov::Beauty, Imath::V3f(0.25f, 0.5f, 0.75f));
    DrawOptions one;
    one.threads = 1;
    const FragmentCounts cd = draw_bins(bins, DepthShader{tris}, depth, one);
    const IndexShader shader{tris};
    const FragmentCounts cc = draw_bins(bins, shader, colour, one);
    EXPECT_EQ(zbuffer(depth), zbuffer(colour));
    EXPECT_EQ(cd.fragments, cc.fragments);
    EXPECT_EQ(cd.textured, 0);  // the depth pass textures nothing
    EXPECT_EQ(cc.textured, cc.fragments);
    EXPECT_EQ(shader.shaded, cc.fragments);
    int drawn = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const float* c = colour.samples.at(x, y);
            if (colour.depth(x, y) == std::numeric_limits<float>::infinity()) {
                ASSERT_EQ(c[0], 0.25f);  // the background
                ASSERT_EQ(c[2], 0.75f);
                continue;
            }
            ++drawn;
            // The winner's own window depth at this sample is the z-buffer's.
            const TriangleSetup& t = tris[size_t(c[0])].setup;
            ASSERT_EQ(c[1], c[0] + 0.5f);
            bool found = false;
            rasterize(t, [&](int px, int py, const double* l) {
                if (px == x && py == y) {
                    found = true;
                    EXPECT_EQ(float(l[0] * t.z[0] + l[1] * t.z[1] + l[2] * t.z[2]), colour.depth(x, y));
                }
            });
            ASSERT_TRUE(found) << x << "," << y;
        }
    EXPECT_GT(drawn, kW * kH / 2);
}

// DepthShader's value is the eye depth interpolated perspective-correctly:
// with eye depths w_k at corners of 1/w = inv_w_k, 1 / sum(l_k / w_k).
TEST(Draw, DepthShaderInterpolatesEyeDepthWithPerspective) {
    const double w[3] = {1, 4, 10};
    DepthTriangle d;
    d.setup = setup_triangle({0, 0, 0.1, 1 / w[0]}, {40, 0, 0.5, 1 / w[1]}, {0, 40, 0.9, 1 / w[2]}, kW, kH);
    d.eye_depth = {float(w[0]), float(w[1]), float(w[2])};
    const std::vector<DepthTriangle> tris = {d};
    SampleBuffer buf(kW, kH, Aov::Depth, Imath::V3f(0, 0, 0));
    draw_bins(bins_of(tris), DepthShader{tris}, buf);
    int checked = 0;
    rasterize(d.setup, [&](int x, int y, const double* l) {
        const double expect = 1 / (l[0] / w[0] + l[1] / w[1] + l[2] / w[2]);
        ASSERT_NEAR(buf.samples.at(x, y)[0], expect, expect * 1e-6) << x << "," << y;
        ++checked;
    });
    EXPECT_GT(checked, 700);
    // Far from the screen-space mean at the centroid: perspective, not affine.
    EXPECT_LT(buf.samples.at(13, 13)[0], 4.0f);
}

// The same buffers whatever the thread count, and a pass drawn a chunk of
// triangles at a time into a buffer cleared once (render_depth) is one
// draw of them all.
TEST(Draw, ThreadsAndChunksChangeNothing) {
    const std::vector<DepthTriangle> tris = random_triangles(200, 3);
    const Bins bins = bins_of(tris);
    std::vector<std::vector<float>> z;
    std::vector<PixelBuffer> v;
    for (int threads : {1, 2, 3}) {
        SampleBuffer buf(kW, kH, Aov::Depth, Imath::V3f(0, 0, 0));
        DrawOptions o;
        o.threads = threads;
        draw_bins(bins, DepthShader{tris}, buf, o);
        z.push_back(zbuffer(buf));
        v.push_back(buf.samples.pixels);
    }
    SampleBuffer chunked(kW, kH, Aov::Depth, Imath::V3f(0, 0, 0));
    const std::vector<DepthTriangle> none;
    draw_bins(bins_of(none), DepthShader{none}, chunked);  // the clear
    Bins reused;
    for (size_t at = 0; at < tris.size(); at += 64) {
        const size_t end = std::min(at + 64, tris.size());
        const std::vector<DepthTriangle> chunk(tris.begin() + long(at), tris.begin() + long(end));
        bin_triangles(chunk.size(), kH, [&](size_t i) -> const TriangleSetup& { return chunk[i].setup; }, reused);
        DrawOptions o;
        o.clear = false;
        draw_bins(reused, DepthShader{chunk}, chunked, o);
    }
    z.push_back(zbuffer(chunked));
    v.push_back(chunked.samples.pixels);
    for (size_t k = 1; k < z.size(); ++k) {
        EXPECT_EQ(z[k], z[0]) << k;
        EXPECT_EQ(v[k], v[0]) << k;
    }
}

// band_done reports every band once, with its rows and its own counts.
TEST(Draw, EveryBandIsReportedOnce) {
    const int h = 3 * kBandRows + 5;  // a short last band
    std::vector<int> rows(size_t(h), 0);
    long long fragments = 0;
    std::mutex m;
    DrawOptions o;
    o.band_done = [&](int y0, int y1, const FragmentCounts& c) {
        std::lock_guard<std::mutex> lock(m);
        for (int y = y0; y <= y1; ++y)
            ++rows[size_t(y)];
        fragments += c.fragments;
    };
    SampleBuffer buf(kW, h, Aov::Depth, Imath::V3f(0, 0, 0));
    std::vector<DepthTriangle> tall(1);
    tall[0].setup = setup_triangle({0, 0, 0.5}, {40, 0, 0.5}, {0, 80, 0.5}, kW, h);
    const FragmentCounts c = draw_bins(bins_of(tall, h), DepthShader{tall}, buf, o);
    for (int y = 0; y < h; ++y)
        EXPECT_EQ(rows[size_t(y)], 1) << y;
    EXPECT_EQ(fragments, c.fragments);
    EXPECT_EQ(c.fragments, (long long)covered(tall[0].setup).size());
}
