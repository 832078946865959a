// Prefiltered environments (env/prefilter.h) against their known answers
// and against brute-force truths (prefilter_truth.h).
#include "texkit/env/envconvert.h"
#include "texkit/env/prefilter.h"

#include "prefilter_truth.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace texkit;
using namespace texkit_test;

namespace {

constexpr double kPi = 3.14159265358979323846;

EnvironmentMap latlong_map(const Image& img) {
    MipOptions mo;
    mo.filter = FilterKind::Box;
    return EnvironmentMap(img, EnvLayout::LatLong, mo);
}

Image constant_latlong(int h, float r, float g, float b) {
    Image img(2 * h, h, 3);
    for (size_t i = 0; i < img.pixels.size(); i += 3)
        img.pixels[i] = r, img.pixels[i + 1] = g, img.pixels[i + 2] = b;
    return img;
}

Imath::V3d value_of(const DirectionFilter& f, const Imath::V3d& d) {
    float v[3];
    f.value(d, v);
    return {v[0], v[1], v[2]};
}

TEST(Prefilter, ChainRoughnessRunsFromTheMirrorToOne) {
    // 256 down to 1: nine levels, six of them of 8 texels or more.
    EXPECT_EQ(ggx_chain_levels(256), 9);
    EXPECT_EQ(ggx_chain_spread(256), 6);
    EXPECT_EQ(ggx_chain_spread(4), 2);
    const std::vector<double> r = ggx_chain_roughness(9, 6);
    ASSERT_EQ(r.size(), 9u);
    EXPECT_EQ(r[0], 0.0);
    EXPECT_DOUBLE_EQ(r[1], 0.2);
    EXPECT_DOUBLE_EQ(r[5], 1.0);
    EXPECT_DOUBLE_EQ(r[8], 1.0);
}

TEST(Prefilter, GgxDistributionIntegratesToOneOverTheHemisphere) {
    // Int D(h) (n.h) dw_h = 1 for every alpha (the GGX normalisation).
    for (double alpha : {0.05, 0.3, 1.0}) {
        double sum = 0;
        const int n = 200000;
        for (int i = 0; i < n; ++i) {
            const double t = (i + 0.5) / n * kPi / 2;
            sum += ggx_d(std::cos(t), alpha) * std::cos(t) * std::sin(t) * (kPi / 2 / n) * 2 * kPi;
        }
        EXPECT_NEAR(sum, 1.0, 1e-3) << alpha;
    }
}

TEST(Prefilter, AConstantEnvironmentPrefiltersToItself) {
    const EnvironmentMap env = latlong_map(constant_latlong(64, 0.25f, 0.5f, 2.0f));
    const SphereCells cells(env, sphere_cell_rows(env));
    for (const Imath::V3d& d : fibonacci_directions(40)) {
        for (double rough : {0.1, 0.5, 1.0}) {
            const Imath::V3d v = value_of(ZonalFilter(cells, ZonalLobe::Ggx, rough), d);
            EXPECT_NEAR(v.x, 0.25, 1e-5);
            EXPECT_NEAR(v.y, 0.5, 1e-5);
            EXPECT_NEAR(v.z, 2.0, 1e-5);
        }
        const Imath::V3d e = value_of(ZonalFilter(cells, ZonalLobe::Lambert), d);
        EXPECT_NEAR(e.z, 2.0, 1e-5);
    }
    // Its harmonics are the constant's single term: L00 = c sqrt(4 pi).
    const SphericalHarmonics9 sh = project_sh9(cells);
    EXPECT_NEAR(sh.coefficients[0], 0.25 * std::sqrt(4 * kPi), 1e-4);
    EXPECT_NEAR(sh.coefficients[9 * 2], 2.0 * std::sqrt(4 * kPi), 1e-3);
    for (int k = 1; k < 9; ++k)
        EXPECT_NEAR(sh.coefficients[size_t(9 * 2 + k)], 0.0, 1e-4) << k;
    float e[3];
    sh9_irradiance(sh, Imath::V3d(0.3, 0.9, -0.2), e);
    EXPECT_NEAR(e[2], 2.0, 1e-3);
}

// One bright texel: the response is the lobe itself, D(h) (n.l) around the
// texel's direction, at three roughnesses.
TEST(Prefilter, OneBrightTexelGivesTheGgxLobe) {
    const int h = 128;
    Image img = constant_latlong(h, 0, 0, 0);
    const int bx = 2 * h / 2, by = h / 2;  // the equator, +z
    for (int c = 0; c < 3; ++c)
        img.row(by)[3 * bx + c] = 1000;
    const EnvironmentMap env = latlong_map(img);
    const SphereCells cells(env, sphere_cell_rows(env));
    const Imath::V3d light = latlong_direction(Imath::V2d(bx, by), 2 * h, h);
    for (double rough : {0.4, 0.6, 0.9}) {
        const ZonalFilter f(cells, ZonalLobe::Ggx, rough);
        const double alpha = rough * rough;
        // The response at r, over the response at the light, against the
        // lobe's own ratio; r a step away from the light along the equator.
        const double peak = value_of(f, light).x;
        ASSERT_GT(peak, 0);
        for (double angle : {0.1, 0.25, 0.5, 0.8}) {
            const Imath::V3d r(std::sin(angle), 0, std::cos(angle));
            auto lobe = [&](const Imath::V3d& at) {
                const Imath::V3d hv = (light + at).normalized();
                return ggx_d(hv.dot(at), alpha) * std::max(0.0, light.dot(at));
            };
            // T(r) = L w K(r) / norm(r); the norm Int K is the same for every r.
            const double expected = lobe(r) / lobe(light);
            EXPECT_NEAR(value_of(f, r).x / peak, expected, 0.02 * expected + 1e-4) << rough << " " << angle;
        }
    }
}

// Every level of a 7-level chain, on a small copy of the samples' sky with
// its sun, against the sum over every texel (each split into 2 x 2
// bilinear sub-points): relative RMS <= 1%, and <= 2% at the worst of 150
// directions (issue 23's goal).
TEST(Prefilter, GgxLevelsMatchTheBruteForceTruth) {
    const Image sky = sky_latlong(128);
    const SubPoints sp = sub_points(sky, 2);
    const EnvironmentMap env = latlong_map(sky);
    const SphereCells cells(env, sphere_cell_rows(env));
    const std::vector<Imath::V3d> dirs = fibonacci_directions(150);
    const std::vector<double> rough = ggx_chain_roughness(7, 7);
    for (size_t k = 1; k < rough.size(); ++k) {
        const ZonalFilter f(cells, ZonalLobe::Ggx, rough[k]);
        std::vector<Imath::V3d> e, t;
        for (const auto& d : dirs) {
            e.push_back(value_of(f, d));
            t.push_back(truth_ggx(sp, d, rough[k]));
        }
        const RelativeError r = relative_error(e, t);
        EXPECT_LE(r.rms, 0.01) << "roughness " << rough[k];
        EXPECT_LE(r.worst, 0.02) << "roughness " << rough[k];
    }
}

// A tile of directions (render_environment's 4 x 4) gets the values each
// direction gets alone, to the filter's tolerance.
TEST(Prefilter, ATileAgreesWithItsDirectionsAlone) {
    const EnvironmentMap env = latlong_map(sky_latlong(128));
    const SphereCells cells(env, sphere_cell_rows(env));
    const ZonalFilter f(cells, ZonalLobe::Ggx, 0.3);
    std::vector<Imath::V3d> tile;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            tile.emplace_back(0.3 + 0.01 * i, 0.2 + 0.01 * j, 1);
    std::vector<float> together(tile.size() * 3);
    f.values(tile.data(), int(tile.size()), together.data());
    for (size_t i = 0; i < tile.size(); ++i) {
        const Imath::V3d alone = value_of(f, tile[i]);
        EXPECT_NEAR(together[3 * i], alone.x, 0.005 * alone.x) << i;
    }
}

TEST(Prefilter, IrradianceMatchesTheBruteForceTruth) {
    const Image sky = sky_latlong(128);
    const SubPoints sp = sub_points(sky, 2);
    const EnvironmentMap env = latlong_map(sky);
    const SphereCells cells(env, sphere_cell_rows(env));
    const ZonalFilter f(cells, ZonalLobe::Lambert);
    const SphericalHarmonics9 sh = project_sh9(cells);
    std::vector<Imath::V3d> e, t, s;
    for (const auto& d : fibonacci_directions(150)) {
        e.push_back(value_of(f, d));
        t.push_back(truth_irradiance(sp, d));
        float v[3];
        sh9_irradiance(sh, d, v);
        s.emplace_back(v[0], v[1], v[2]);
    }
    const RelativeError exact = relative_error(e, t);
    EXPECT_LE(exact.rms, 0.005);
    EXPECT_LE(exact.worst, 0.01);
    // Nine coefficients: about 1% in Ramamoorthi and Hanrahan; the mean
    // relative error here must stay within 3%.
    double mean = 0;
    for (size_t i = 0; i < s.size(); ++i)
        mean += (s[i] - t[i]).length() / t[i].length();
    EXPECT_LE(mean / double(s.size()), 0.03);
}

// The DFG table against a direct integration over the hemisphere of l
// (midpoint rule, fine in theta_l and phi), and its known limits.
TEST(Prefilter, DfgMatchesADirectIntegration) {
    for (double rough : {0.35, 0.6, 0.9})
        for (double nov : {0.2, 0.5, 0.95}) {
            const double alpha = rough * rough, a2 = alpha * alpha;
            const Imath::V3d v(std::sqrt(1 - nov * nov), 0, nov);
            double a = 0, b = 0;
            const int nt = 1000, np = 400;
            for (int i = 0; i < nt; ++i)
                for (int j = 0; j < np; ++j) {
                    const double t = (i + 0.5) / nt * kPi / 2, p = (j + 0.5) / np * 2 * kPi;
                    const Imath::V3d l(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
                    const Imath::V3d hv = (l + v).normalized();
                    const double nol = l.z, voh = v.dot(hv);
                    const double vis = 0.5 / (nol * std::sqrt(nov * nov * (1 - a2) + a2) +
                                              nov * std::sqrt(nol * nol * (1 - a2) + a2));
                    const double f = ggx_d(hv.z, alpha) * vis * nol * std::sin(t) * (kPi / 2 / nt) * (2 * kPi / np);
                    const double fc = std::pow(1 - voh, 5);
                    a += (1 - fc) * f, b += fc * f;
                }
            const Imath::V2d ab = dfg_value(nov, rough, 16384);
            EXPECT_NEAR(ab.x, a, 1e-3) << rough << " " << nov;
            EXPECT_NEAR(ab.y, b, 1e-3) << rough << " " << nov;
        }
    // A mirror seen head on reflects everything: A + B -> 1.
    const Imath::V2d mirror = dfg_value(1.0, 0.0, 16384);
    EXPECT_NEAR(mirror.x + mirror.y, 1.0, 1e-6);
    const Imath::V2d smooth = dfg_value(1.0, 0.05, 16384);
    EXPECT_NEAR(smooth.x + smooth.y, 1.0, 1e-2);
    // The table's texels are those values at their centres.
    const Image table = dfg_table(8, 256);
    const Imath::V2d t21 = dfg_value(1.5 / 8, 2.5 / 8, 256);
    EXPECT_FLOAT_EQ(table.row(2)[2 * 1], float(t21.x));
    EXPECT_FLOAT_EQ(table.row(2)[2 * 1 + 1], float(t21.y));
}

}  // namespace

namespace {

// The texel across the edge of face f from border texel (x, y), one texel
// further out: found through its direction (envmap.h).
float across_edge(const Image& cube, int f, int x, int y, int dx, int dy, double step = 1) {
    const int n = cube.width;
    const Imath::V3d d = cube_direction(CubeFace(f), Imath::V2d(x + dx * step, y + dy * step), n);
    CubeFace g;
    Imath::V2d p;
    cube_face_position(d, n, g, p);
    const int gx = std::clamp(int(std::lround(p.x)), 0, n - 1), gy = std::clamp(int(std::lround(p.y)), 0, n - 1);
    const Imath::V2d px = cube_pixel(g, Imath::V2d(gx, gy), n);
    return cube.row(int(px.y))[3 * int(px.x)];
}

// Issue 23's seam measure: mean |difference| of the texel pairs that meet
// across face edges, over the mean |difference| of neighbours inside faces.
// With local = true: the texels on an edge against their twins on the
// neighbouring face (the same direction), over their steps inward.
double seam_ratio(const Image& cube, bool local = false) {
    const int n = cube.width;
    double across = 0, inside = 0;
    long na = 0, ni = 0;
    for (int f = 0; f < 6; ++f)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const Imath::V2d px = cube_pixel(CubeFace(f), Imath::V2d(x, y), n);
                const float v = cube.row(int(px.y))[3 * int(px.x)];
                if (local) {
                    for (const auto& [dx, dy] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}})
                        if (x + dx < 0 || x + dx >= n || y + dy < 0 || y + dy >= n) {
                            const Imath::V2d q = cube_pixel(CubeFace(f), Imath::V2d(x - dx, y - dy), n);
                            // (The neighbour face's texel on the same edge: OpenEXR's
                            // faces put texel centres on their edges.)
                            across += std::abs(v - across_edge(cube, f, x, y, dx, dy, 1e-6)), ++na;
                            inside += std::abs(v - cube.row(int(q.y))[3 * int(q.x)]), ++ni;
                        }
                    continue;
                }
                if (x + 1 < n) {
                    const Imath::V2d q = cube_pixel(CubeFace(f), Imath::V2d(x + 1, y), n);
                    inside += std::abs(v - cube.row(int(q.y))[3 * int(q.x)]), ++ni;
                }
                if (y + 1 < n) {
                    const Imath::V2d q = cube_pixel(CubeFace(f), Imath::V2d(x, y + 1), n);
                    inside += std::abs(v - cube.row(int(q.y))[3 * int(q.x)]), ++ni;
                }
                for (const auto& [dx, dy] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}})
                    if (x + dx < 0 || x + dx >= n || y + dy < 0 || y + dy >= n)
                        across += std::abs(v - across_edge(cube, f, x, y, dx, dy)), ++na;
            }
    return (across / double(na)) / (inside / double(ni));
}

TEST(Prefilter, ACubeChainHasNoSeams) {
    const EnvironmentMap env = latlong_map(sky_latlong(128));
    const SphereCells cells(env, sphere_cell_rows(env));
    const std::vector<double> rough = ggx_chain_roughness(6, 6);  // 32, 16, 8, 4, 2, 1
    for (size_t k = 1; k + 2 < rough.size(); ++k) {  // (faces of 4 texels and more)
        const ZonalFilter f(cells, ZonalLobe::Ggx, rough[k]);
        EnvConvertOptions co;
        co.layout = EnvLayout::Cube;
        co.size = 32 >> k;
        co.filter = &f;
        Image level = render_environment(env, co);
        EXPECT_LE(seam_ratio(level), 1.1) << "level " << k;
        // A texel on an edge and its twin on the neighbouring face differ
        // by far less than a step inward.
        EXPECT_LE(seam_ratio(level, true), 0.01) << "level " << k;
        // That measure sees a seam: face +X 1% brighter fails it.
        for (int y = 0; y < co.size; ++y)
            for (int x = 0; x < 3 * co.size; ++x)
                level.row(y)[x] *= 1.01f;
        EXPECT_GT(seam_ratio(level, true), 0.01) << "level " << k;
    }
}

}  // namespace

namespace {

// The SH file round-trips, whatever the source's name holds (a quote, a
// backslash), and anything else is refused.
TEST(Prefilter, ShJsonRoundTrips) {
    SphericalHarmonics9 sh;
    sh.nchannels = 3;
    for (int i = 0; i < 27; ++i)
        sh.coefficients.push_back(0.125 * i - 1);
    const SphericalHarmonics9 back = parse_sh9_json(sh9_json(sh, "a \"sky\"\\b.exr"));
    EXPECT_EQ(back.nchannels, 3);
    EXPECT_EQ(back.coefficients, sh.coefficients);
    EXPECT_THROW(parse_sh9_json("{\"channels\": 3}"), Error);
    EXPECT_THROW(parse_sh9_json("not json"), Error);
}

}  // namespace
