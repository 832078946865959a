#include "helpers.h"
#include "texkit/imaging/bump.h"
#include "texkit/core/error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace texkit;
using Imath::V2d;
using Imath::V3d;

namespace {

// A height field h(s, t) sampled at texel centres (t up: memory row 0 is the top).
template <typename F>
Image field(int w, int h, F f) {
    Image img(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.at(x, y)[0] = float(f((x + 0.5) / w, 1.0 - (y + 0.5) / h));
    return img;
}

void expect_near(const V3d& a, const V3d& b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

}  // namespace

TEST(Bump, FlatHeightGivesTheUpNormalEverywhere) {
    Image flat(16, 8, 1);
    std::fill(flat.pixels.begin(), flat.pixels.end(), 0.3f);
    for (DerivKernel k : {DerivKernel::Forward, DerivKernel::Central, DerivKernel::Sobel,
                          DerivKernel::Scharr}) {
        SlopeOptions o;
        o.kernel = k;
        Image n = normals_from_derivatives(height_derivatives(flat, o));
        for (size_t i = 0; i < n.npixels(); ++i) {
            ASSERT_FLOAT_EQ(n.pixels[3 * i], 0.5f);
            ASSERT_FLOAT_EQ(n.pixels[3 * i + 1], 0.5f);
            ASSERT_FLOAT_EQ(n.pixels[3 * i + 2], 1.0f);
        }
    }
}

TEST(Bump, RampGivesAConstantNormalTiltedAwayFromTheRise) {
    for (int w : {16, 256}) {  // per texture unit: the same at every resolution
        Image ramp = field(w, 8, [](double s, double) { return s; });
        SlopeOptions o;
        o.scale = 0.5f;
        Image d = height_derivatives(ramp, o);
        Image n = normals_from_derivatives(d);
        for (int y = 0; y < 8; ++y)
            for (int x = 1; x < w - 1; ++x) {  // the clamped edge columns differ
                ASSERT_NEAR(d.at(x, y)[0], 0.5, 1e-4) << w;
                ASSERT_NEAR(d.at(x, y)[1], 0.0, 1e-6);
                const float* p = n.at(x, y);
                const double nx = 2 * p[0] - 1, nz = 2 * p[2] - 1;
                // Tilted by atan(slope) toward -s, away from the rise.
                EXPECT_NEAR(std::atan2(-nx, nz), std::atan(0.5), 1e-5);
                EXPECT_NEAR(p[1], 0.5, 1e-6);
            }
    }
}

TEST(Bump, TRisesUpward) {
    Image ramp = field(8, 32, [](double, double t) { return 2 * t; });
    Image d = height_derivatives(ramp, SlopeOptions{});
    EXPECT_NEAR(d.at(3, 10)[1], 2.0, 1e-4);
    EXPECT_NEAR(d.at(3, 10)[0], 0.0, 1e-6);
    SlopeOptions inv;
    inv.invert = true;
    EXPECT_NEAR(height_derivatives(ramp, inv).at(3, 10)[1], -2.0, 1e-4);
}

TEST(Bump, KernelsOnAQuadratic) {
    // h = s^2: h' = 2s. Central (and sobel, scharr: no change across rows) is
    // exact at the texel centre; forward is centred half a texel to the right.
    const int w = 32;
    Image q = field(w, 4, [](double s, double) { return s * s; });
    for (DerivKernel k : {DerivKernel::Central, DerivKernel::Sobel, DerivKernel::Scharr}) {
        SlopeOptions o;
        o.kernel = k;
        Image d = height_derivatives(q, o);
        EXPECT_NEAR(d.at(10, 1)[0], 2 * (10.5 / w), 1e-4);
    }
    SlopeOptions f;
    f.kernel = DerivKernel::Forward;
    EXPECT_NEAR(height_derivatives(q, f).at(10, 1)[0], 2 * (11.0 / w), 1e-4);
}

TEST(Bump, PeriodicHeightGivesTileableDerivatives) {
    const double pi = 3.14159265358979;
    Image h = field(64, 16, [pi](double s, double t) { return std::sin(2 * pi * s) + std::cos(4 * pi * t); });
    SlopeOptions o;
    o.wrap = {Wrap::Periodic, Wrap::Periodic};
    Image d = height_derivatives(h, o);
    // The first column's slope continues the last one's: both match the
    // analytic derivative 2 pi cos(2 pi s), to the central difference's error.
    for (int x : {0, 63}) {
        const double s = (x + 0.5) / 64;
        const double exact = 2 * pi * std::cos(2 * pi * s) * std::sin(2 * pi / 64) / (2 * pi / 64);
        EXPECT_NEAR(d.at(x, 5)[0], exact, 1e-4);
    }
    SlopeOptions c;  // clamp: the edge columns are one-sided, and differ
    EXPECT_GT(std::abs(height_derivatives(h, c).at(0, 5)[0] - d.at(0, 5)[0]), 1.0);
}

TEST(Bump, Exercise12_3) {
    // r(u, v) = u (1,0,0) + v (1,1,1), b(s, t) = sin(5 s) / 5, and r(1, 1)
    // maps to the texture point (s, t) = (2, 1): take s = u + 1, t = v.
    const V3d r_u(1, 0, 0), r_v(1, 1, 1);
    const V3d P = 1.0 * r_u + 1.0 * r_v;  // (2, 1, 1)
    const V3d N = r_u.cross(r_v);         // (0, -1, 1), |N| = sqrt 2
    expect_near(N, V3d(0, -1, 1), 1e-12);
    const double b = std::sin(10.0) / 5, b_s = std::cos(10.0), b_t = 0.0;
    // By hand: P_n = P + b N/|N| = (2, 1 - b/sqrt2, 1 + b/sqrt2).
    const double r2 = std::sqrt(2.0);
    expect_near(displaced_point(P, N, b), V3d(2, 1 - b / r2, 1 + b / r2), 1e-12);
    expect_near(displaced_point(P, N, b), V3d(2, 1.0769365, 0.9230635), 1e-6);
    // Blinn: N x r_v = (-2, 1, 1), so N_n = N + b_s (-2, 1, 1)/sqrt2.
    const V3d blinn = blinn_normal(r_u, r_v, b_s, b_t);
    expect_near(blinn, V3d(-2 * b_s / r2, -1 + b_s / r2, 1 + b_s / r2), 1e-12);
    expect_near(blinn, V3d(1.1866263, -1.5933132, 0.4066868), 1e-6);  // cos 10 = -0.8390715
    // The chapter's printing: N x r_u = (0, 1, 1), N_n = N + b_s (0, 1, 1)/sqrt2.
    const V3d chapter = N + (b_s * N.cross(r_u) - b_t * N.cross(r_v)) / N.length();
    expect_near(chapter, V3d(0, -1 + b_s / r2, 1 + b_s / r2), 1e-12);
    // Which is the displaced surface's normal? Q(u, v) = r + b(u + 1) N/|N|;
    // its normal Q_u x Q_v from finite differences is Blinn's (exact on a
    // plane), not the chapter's.
    auto Q = [&](double u, double v) {
        return u * r_u + v * r_v + (std::sin(5 * (u + 1)) / 5) * N / N.length();
    };
    const double e = 1e-6;
    const V3d Qu = (Q(1 + e, 1) - Q(1 - e, 1)) / (2 * e);
    const V3d Qv = (Q(1, 1 + e) - Q(1, 1 - e)) / (2 * e);
    const V3d truth = Qu.cross(Qv);
    expect_near(blinn, truth, 1e-6);
    EXPECT_GT((chapter - truth).length(), 1.0);
}

TEST(Bump, BlinnOnTheTexturePlaneIsTheNormalMapFormula) {
    const V3d n = blinn_normal(V3d(1, 0, 0), V3d(0, 1, 0), 0.3, -0.7);
    expect_near(n, V3d(-0.3, 0.7, 1), 1e-12);
}

TEST(Bump, DirectXFlipsGreen) {
    Image d(1, 1, 2);
    d.pixels = {0.0f, 1.0f};  // rises in t
    Image gl = normals_from_derivatives(d), dx = normals_from_derivatives(d, true);
    EXPECT_LT(gl.pixels[1], 0.5f);
    EXPECT_NEAR(dx.pixels[1], 1.0f - gl.pixels[1], 1e-6);
}

TEST(Bump, SlopesLayoutIsMaketxs) {
    Image h = field(8, 8, [](double s, double t) { return s + 3 * t; });
    SlopeOptions o;
    Image d = height_derivatives(h, o);
    Image b = bump_slopes(h, d, o);
    EXPECT_EQ(b.channelnames, (std::vector<std::string>{"b0_h", "b1_dhds", "b2_dhdt", "b3_dhds2",
                                                        "b4_dhdt2", "b5_dh2dsdt"}));
    const float* p = b.at(4, 4);
    EXPECT_NEAR(p[1], 1.0f, 1e-4);
    EXPECT_NEAR(p[2], 3.0f, 1e-4);
    EXPECT_NEAR(p[3], p[1] * p[1], 1e-6);
    EXPECT_NEAR(p[4], p[2] * p[2], 1e-6);
    EXPECT_NEAR(p[5], p[1] * p[2], 1e-6);
    EXPECT_FLOAT_EQ(p[0], h.at(4, 4)[0]);
}

TEST(Bump, DerivativesAreTheSameWhateverTheThreadCount) {
    Image h = texkit_test::noise_image(97, 41, 1, 3);
    SlopeOptions a, b;
    a.kernel = b.kernel = DerivKernel::Scharr;
    a.threads = 1;
    b.threads = 2;
    EXPECT_TRUE(height_derivatives(h, a).pixels == height_derivatives(h, b).pixels);
    Image rgb(2, 2, 3);
    EXPECT_THROW(height_derivatives(rgb, a), Error);
}

TEST(Bump, TangentFrameOfAUnitQuad) {
    TangentFrame f = tangent_frame(V3d(0, 0, 0), V3d(2, 0, 0), V3d(0, 3, 0), V2d(0, 0), V2d(1, 0),
                                   V2d(0, 1));
    expect_near(f.tangent, V3d(2, 0, 0), 1e-12);
    expect_near(f.bitangent, V3d(0, 3, 0), 1e-12);
    expect_near(f.normal.normalized(), V3d(0, 0, 1), 1e-12);
    expect_near(tangent_to_surface(f, V3d(0, 0, 1)), V3d(0, 0, 1), 1e-12);
    EXPECT_THROW(tangent_frame(V3d(0, 0, 0), V3d(1, 0, 0), V3d(0, 1, 0), V2d(0, 0), V2d(1, 1),
                               V2d(2, 2)),
                 Error);
}

TEST(Bump, FusedNormalsEqualTheTwoStepOnes) {
    Image h = texkit_test::noise_image(53, 37, 1, 8);
    for (DerivKernel k : {DerivKernel::Forward, DerivKernel::Central, DerivKernel::Sobel,
                          DerivKernel::Scharr}) {
        SlopeOptions o;
        o.kernel = k;
        o.wrap = {Wrap::Periodic, Wrap::Mirror};
        o.scale = 0.3f;
        EXPECT_TRUE(normals_from_height(h, o, true).pixels ==
                    normals_from_derivatives(height_derivatives(h, o), true).pixels);
    }
}

// bumpnormal writes slopes (and their first MIP level) from SlopeRows: they
// must be bump_slopes()' image, value for value, whatever the options.
TEST(Bump, SlopeRowsAreTheSlopeImagesRows) {
    Image h = texkit_test::noise_image(31, 17, 1, 4);
    for (DerivKernel k : {DerivKernel::Forward, DerivKernel::Central, DerivKernel::Scharr})
        for (bool invert : {false, true}) {
            SlopeOptions o;
            o.kernel = k;
            o.invert = invert;
            o.scale = 0.37f;
            o.wrap = {Wrap::Periodic, Wrap::Black};
            const Image b = bump_slopes(h, height_derivatives(h, o), o);
            const SlopeRows rows(h, o);
            EXPECT_EQ(rows.channelnames(), b.channelnames);
            std::vector<float> scratch;
            for (int y = 0; y < h.height; ++y) {
                const float* r = rows.row(y, scratch);
                for (int i = 0; i < h.width * 6; ++i)
                    ASSERT_EQ(r[i], b.row(y)[i]) << "row " << y << ", value " << i;
            }
        }
}

TEST(Bump, NormalRowsAreTheNormalImagesRows) {
    Image h = texkit_test::noise_image(31, 17, 1, 2);
    SlopeOptions o;
    o.kernel = DerivKernel::Sobel;
    o.wrap = {Wrap::Mirror, Wrap::Periodic};
    Image n = normals_from_height(h, o);
    NormalRows rows(h, o, false);
    std::vector<float> scratch;
    for (int y = 0; y < h.height; ++y) {
        const float* r = rows.row(y, scratch);
        for (int i = 0; i < h.width * 3; ++i)
            ASSERT_EQ(r[i], n.row(y)[i]);
    }
}
