#include "texkit/ops/shadowbake.h"

#include "texkit/render/geometry.h"
#include "texkit/render/raster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace texkit;
using Imath::V3d;
using Imath::V4d;

namespace {

// Exercise 12.2's scene: a unit cube centred at (2, 2, 1), a sphere of
// radius 1 at (4, 0, 1), a spot light at (0, 4, 1) aimed at the cube.
Scene exercise_12_2() {
    Scene s;
    SceneObject cube;
    cube.kind = SceneObject::Kind::Cube;
    cube.transform.setTranslation(V3d(2, 2, 1));
    SceneObject sphere;
    sphere.kind = SceneObject::Kind::Sphere;
    sphere.segments = 64;
    sphere.transform.setScale(V3d(2, 2, 2));  // radius 0.5 -> 1
    sphere.transform *= Imath::M44d().setTranslation(V3d(4, 0, 1));
    s.objects = {cube, sphere};
    SceneLight spot;
    spot.kind = SceneLight::Kind::Spot;
    spot.position = {0, 4, 1};
    spot.direction = V3d(2, 2, 1) - spot.position;
    spot.cone = 30;
    s.lights = {spot};
    return s;
}

Imath::M44d row_matrix(const texkit::ParamValueList& attrs, const char* name) {
    const float* m = static_cast<const float*>(attrs.find(name)->data());
    Imath::M44d r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            r[i][j] = m[i * 4 + j];
    return r;
}

}  // namespace

// Exercise 12.7: the viewer at (2, 2, 5) looks at the sphere's centre. The
// composed matrix (the viewer's screen back to world, then the light's
// worldtoscreen and worldtocamera) takes the pixel at the image centre,
// whose ray is the viewing axis and meets the sphere at
//   P = C + (E - C) / |E - C| = (4, 0, 1) + (-2, 2, 4) / sqrt(24)
//     = (3.591752, 0.408248, 1.816497),
// to the shadow map's (s, t) and depth that a hand computation gives. The
// light looks along a = (1, -1, 0) / sqrt(2), up (0, 1, 0): its eye axes are
// x = (0, 0, 1), y = (1, 1, 0) / sqrt(2), z = -a, so P - L = (3.591752,
// -3.591752, 0.816497) is (0.816497, 0, -5.079504) in its eye space: depth
// 7.183503 / sqrt(2) = 5.079504. A 60-degree map (cone 30) gives x_ndc =
// cot(30) 0.816497 / 5.079504 = 0.278416, y_ndc = 0, and the chapter's
// Eq. 12.2, s = (x + 1)/2, t = (y + 1)/2: (0.639208, 0.5).
TEST(Shadowbake, Exercise12_7PixelToShadowMap) {
    const Scene s = exercise_12_2();
    const std::vector<SceneCamera> light = light_cameras(s.lights[0], caster_bounds(s), 512);
    ASSERT_EQ(light.size(), 1u);
    EXPECT_NEAR(light[0].fov, 60, 1e-12);
    texkit::ParamValueList la;
    add_camera_attributes(light[0], 512, 512, la);
    SceneCamera viewer;
    viewer.position = {2, 2, 5};
    viewer.look_at = {4, 0, 1};
    viewer.fov = 40;
    const int w = 101, h = 101;  // pixel (50, 50) is the image centre
    texkit::ParamValueList va;
    add_camera_attributes(viewer, w, h, va);
    // The pixel's centre in the viewer's NDC, at the window depth of P.
    const double eye_depth = std::sqrt(24.0) - 1;
    const Imath::M44d P = projection_matrix(viewer, double(w) / h);
    const double zc = P[2][2] * -eye_depth + P[2][3], wc = eye_depth;
    const double u = 50.5, v = 50.5;
    const V4d ndc((u / w) * 2 - 1, 1 - (v / h) * 2, zc / wc, 1);
    const V4d world_h = row_times(ndc * wc, row_matrix(va, "worldtoscreen").inverse());
    const V3d world(world_h.x / world_h.w, world_h.y / world_h.w, world_h.z / world_h.w);
    EXPECT_NEAR(world.x, 3.591752, 1e-5);
    EXPECT_NEAR(world.y, 0.408248, 1e-5);
    EXPECT_NEAR(world.z, 1.816497, 1e-5);
    const V4d ls = row_times(V4d(world.x, world.y, world.z, 1), row_matrix(la, "worldtoscreen"));
    const V4d lc = row_times(V4d(world.x, world.y, world.z, 1), row_matrix(la, "worldtocamera"));
    EXPECT_NEAR((ls.x / ls.w + 1) / 2, 0.639208, 1e-5);
    EXPECT_NEAR((ls.y / ls.w + 1) / 2, 0.5, 1e-5);
    EXPECT_NEAR(-lc.z / lc.w, 5.079504, 1e-5);
}

// Near and far hold every caster (a perspective map over the cone) and are
// fitted to them: far within 0.2% of the farthest corner.
TEST(Shadowbake, NearAndFarFitTheCasters) {
    const Scene s = exercise_12_2();
    const Imath::Box3d b = caster_bounds(s);
    const SceneCamera c = light_cameras(s.lights[0], b, 256)[0];
    const V3d a = s.lights[0].direction.normalized();
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i < 8; ++i) {
        const V3d p(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z);
        lo = std::min(lo, (p - s.lights[0].position).dot(a));
        hi = std::max(hi, (p - s.lights[0].position).dot(a));
    }
    EXPECT_LE(c.near, lo);
    EXPECT_GE(c.near, lo * 0.99);
    EXPECT_GE(c.far, hi);
    EXPECT_LE(c.far, hi * 1.002);
}

// A directional light's orthographic map holds every corner of the casters
// inside its screen, less than a texel from its edge.
TEST(Shadowbake, DirectionalMapFitsTheBounds) {
    Scene s = exercise_12_2();
    s.lights[0].kind = SceneLight::Kind::Directional;
    s.lights[0].direction = {-1, -2, -0.5};
    const Imath::Box3d b = caster_bounds(s);
    const int n = 256;
    const SceneCamera c = light_cameras(s.lights[0], b, n)[0];
    EXPECT_TRUE(c.orthographic);
    texkit::ParamValueList a;
    add_camera_attributes(c, n, n, a);
    const Imath::M44d ws = row_matrix(a, "worldtoscreen");
    double extent = 0;
    for (int i = 0; i < 8; ++i) {
        const V3d p(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z);
        const V4d q = row_times(V4d(p.x, p.y, p.z, 1), ws);
        EXPECT_LT(std::abs(q.x / q.w), 1.0);
        EXPECT_LT(std::abs(q.y / q.w), 1.0);
        EXPECT_GT(q.z / q.w, -1.0);
        EXPECT_LT(q.z / q.w, 1.0);
        extent = std::max({extent, std::abs(q.x / q.w), std::abs(q.y / q.w)});
    }
    EXPECT_GT(extent, 1 - 2.5 / n);  // fitted: within about a texel of the edge
}

// A point light gets six views that together see every direction.
TEST(Shadowbake, PointLightSixViewsCoverTheSphere) {
    Scene s = exercise_12_2();
    s.lights[0].kind = SceneLight::Kind::Point;
    s.lights[0].position = {2, 2, 3};
    const std::vector<SceneCamera> cams = light_cameras(s.lights[0], caster_bounds(s), 64);
    ASSERT_EQ(cams.size(), 6u);
    std::vector<Imath::M44d> screens;
    for (const SceneCamera& c : cams) {
        texkit::ParamValueList a;
        add_camera_attributes(c, 64, 64, a);
        screens.push_back(row_matrix(a, "worldtoscreen"));
    }
    for (int i = 0; i < 500; ++i) {
        // Directions spread over the sphere (a Fibonacci lattice).
        const double z = 1 - 2 * (i + 0.5) / 500, r = std::sqrt(1 - z * z), phi = i * 2.399963;
        const V3d p = s.lights[0].position + V3d(r * std::cos(phi), r * std::sin(phi), z) * 2.0;
        int seen = 0;
        for (const Imath::M44d& m : screens) {
            const V4d q = row_times(V4d(p.x, p.y, p.z, 1), m);
            seen += q.w > 0 && std::abs(q.x / q.w) <= 1 && std::abs(q.y / q.w) <= 1;
        }
        EXPECT_GE(seen, 1) << "direction " << i;
    }
}

// EVSM: a receiver in front of every caster is lit; one behind is dark.
// Two overlapping casters at very different depths (a filtered texel that
// is half the near caster, half the far one) do not let light through to a
// receiver behind both: the exponential warps with Lauritzen's reduction
// keep it dark, where plain variance shadow maps (one linear moment) leak.
TEST(Shadowbake, EvsmOverlappingCastersDoNotLeak) {
    EvsmParams p;
    p.near = 1, p.far = 11;
    float a[4], b[4], m[4];
    evsm_moments(2, p, a);
    evsm_moments(6, p, b);
    EXPECT_NEAR(evsm_visibility(a, 1.5, p), 1, 1e-9);
    EXPECT_NEAR(evsm_visibility(a, 2.5, p), 0, 1e-9);
    for (int k = 0; k < 4; ++k)
        m[k] = 0.5f * (a[k] + b[k]);
    EXPECT_NEAR(evsm_visibility(m, 10, p), 0, 1e-6);
    EXPECT_NEAR(evsm_visibility(m, 6.5, p), 0, 1e-6);
    // A receiver between the casters is half lit in the filtered texel: the
    // near caster covers half of it.
    EXPECT_GT(evsm_visibility(m, 4, p), 0.2);
    // Plain VSM on the same texel, through the same code: exponents so
    // small that the warps are all but linear (exp(0.05 x), x in [-1, 1])
    // and no bleeding reduction. Mean 4, variance 4 in depth: Chebyshev's
    // bound for the receiver at 6.5 is 4 / (4 + 2.5^2) = 0.39 of light
    // through both casters, where EVSM's warps and reduction gave 0.
    EvsmParams v = p;
    v.cpos = v.cneg = 0.05;
    v.bleed = 0;
    float va[4], vb[4], vm[4];
    evsm_moments(2, v, va);
    evsm_moments(6, v, vb);
    for (int k = 0; k < 4; ++k)
        vm[k] = 0.5f * (va[k] + vb[k]);
    EXPECT_NEAR(evsm_visibility(vm, 6.5, v), 4 / (4 + 2.5 * 2.5), 0.03);
    EXPECT_NEAR(evsm_visibility(vm, 10, v), 4 / (4 + 6.0 * 6.0), 0.03);  // still leaks, far behind
    // Either half of EVSM alone: the warps without the reduction leak less
    // than plain VSM's 0.39 but do leak; the reduction makes it shadow.
    EvsmParams warps = p;
    warps.bleed = 0;
    const double leak = evsm_visibility(m, 6.5, warps);
    EXPECT_LT(leak, 0.35);
    EXPECT_GT(leak, 0.0);
}

TEST(Shadowbake, EvsmParamsRoundTrip) {
    EvsmParams p;
    p.near = 0.25, p.far = 37.5;
    const EvsmParams q = EvsmParams::parse(p.canonical());
    EXPECT_EQ(q.canonical(), p.canonical());
    EXPECT_THROW(EvsmParams::parse("evsm near=1"), std::invalid_argument);
    EXPECT_THROW(EvsmParams::parse("vsm near=1 far=2 cpos=40 cneg=5 bleed=0.25"), std::invalid_argument);
}

// Conservative coverage: a sliver thinner than a texel, between texel
// centres, still covers the texels it crosses, each with a point inside it
// (distance at most half a diagonal); texels it misses are not visited.
// Issue 21 (12b): the options and the EVSM parameters print each number as
// the shortest decimal that reads back as it.
TEST(Shadowbake, OptionsPrintShortestNumbers) {
    ShadowbakeOptions o;
    o.softness = 0.1;
    o.light_radius = 0.3;
    o.bias = 0.02;
    const std::string s = o.canonical();
    EXPECT_NE(s.find(" softness=0.1 radius=0.3 "), std::string::npos) << s;
    EXPECT_NE(s.find(" bias=0.02 "), std::string::npos) << s;
    EvsmParams p;
    p.near = 0.1, p.far = 1.0 / 3.0;
    EXPECT_EQ(p.canonical().substr(0, 15), "evsm near=0.1 f") << p.canonical();
    EXPECT_EQ(EvsmParams::parse(p.canonical()).far, 1.0 / 3.0);
}

TEST(Shadowbake, ConservativeCoverageOfASliver) {
    const double x[3] = {0.2, 7.8, 7.8}, y[3] = {3.9, 3.9, 4.1};
    int visited = 0;
    rasterize_conservative(x, y, 8, 8, [&](int i, int j, const TexelHit& h) {
        ++visited;
        EXPECT_TRUE(j == 3 || j == 4) << i << "," << j;
        EXPECT_LE(h.distance, 0.7072);
        EXPECT_NEAR(h.l[0] + h.l[1] + h.l[2], 1, 1e-12);
        for (double l : h.l)
            EXPECT_GE(l, -1e-12);
        EXPECT_FALSE(h.interior);  // no centre is inside
    });
    EXPECT_GE(visited, 8);  // every column of row 3, and some of row 4
    int none = 0;
    const double dx[3] = {0, 1, 2}, dy[3] = {0, 1, 2};  // degenerate
    rasterize_conservative(dx, dy, 8, 8, [&](int, int, const TexelHit&) { ++none; });
    EXPECT_EQ(none, 0);
}

// A texel whose centre is inside takes the centre's own barycentrics.
TEST(Shadowbake, CoverageInsideIsTheCentre) {
    const double x[3] = {0, 8, 0}, y[3] = {0, 0, 8};
    bool found = false;
    rasterize_conservative(x, y, 8, 8, [&](int i, int j, const TexelHit& h) {
        if (i == 1 && j == 2) {
            found = true;
            EXPECT_EQ(h.distance, 0);
            EXPECT_TRUE(h.interior);
            EXPECT_NEAR(h.l[1], 1.5 / 8, 1e-12);
            EXPECT_NEAR(h.l[2], 2.5 / 8, 1e-12);
        }
    });
    EXPECT_TRUE(found);
}

namespace {

// What area_light_points' n offsets (2D, in units of the radius: positions
// on the disc, or a directional light's tangents over the cone's) must be:
// distinct, all on the disc, spread over it (mean at the centre, the outer
// ones near the rim, half of them inside 1/sqrt(2) of it as the area goes,
// and every quadrant holding its share).
void expect_spread_over_the_disc(const std::vector<Imath::V2d>& d) {
    const size_t n = d.size();
    Imath::V2d mean(0, 0);
    double max_r = 0, mean_r2 = 0, min_gap = 1e30;
    int inner = 0, quadrant[4] = {0, 0, 0, 0};
    for (size_t i = 0; i < n; ++i) {
        const double r = d[i].length();
        EXPECT_LE(r, 1 + 1e-9) << "point " << i << " is off the disc";
        mean += d[i] / double(n);
        max_r = std::max(max_r, r);
        mean_r2 += r * r / double(n);
        inner += r < std::sqrt(0.5);
        ++quadrant[(d[i].x >= 0 ? 0 : 1) + (d[i].y >= 0 ? 0 : 2)];
        for (size_t j = 0; j < i; ++j)
            min_gap = std::min(min_gap, (d[i] - d[j]).length());
    }
    // n points evenly over the unit disc are about sqrt(pi / n) apart.
    EXPECT_GT(min_gap, 0.5 * std::sqrt(M_PI / double(n))) << "two points (nearly) coincide";
    EXPECT_LT(mean.length(), 0.05) << "the points' mean is off the centre";
    EXPECT_GT(max_r, 0.9) << "no point near the rim";
    EXPECT_NEAR(mean_r2, 0.5, 0.05) << "not spread as the area is";  // a uniform disc's mean r^2
    EXPECT_NEAR(double(inner), double(n) / 2, double(n) / 8);
    for (int q : quadrant)
        EXPECT_GE(q, int(n) / 8) << "a quadrant of the disc holds too few points";
}

}  // namespace

TEST(Shadowbake, AreaLightPointsLieOnTheDisc) {
    SceneLight l;
    l.kind = SceneLight::Kind::Spot;
    l.position = {0, 5, 0};
    l.direction = {0, -1, 0};
    const double radius = 0.5;
    const auto pts = area_light_points(l, radius, 16, V3d(0, 0, 0));
    ASSERT_EQ(pts.size(), 16u);
    std::vector<Imath::V2d> d;
    for (const SceneLight& p : pts) {
        EXPECT_NEAR(p.position.y, 5, 1e-12);  // in the plane facing the axis
        EXPECT_EQ(p.direction, l.direction);
        d.emplace_back((p.position.x - l.position.x) / radius, (p.position.z - l.position.z) / radius);
    }
    expect_spread_over_the_disc(d);
    EXPECT_EQ(area_light_points(l, 0, 16, V3d(0, 0, 0)).size(), 1u);
    EXPECT_EQ(area_light_points(l, radius, 1, V3d(0, 0, 0)).size(), 1u);
}

// A point light's disc faces the target: it is across the light-to-target
// axis, whichever way that is.
TEST(Shadowbake, AreaLightPointsOfAPointLightFaceTheTarget) {
    SceneLight l;
    l.kind = SceneLight::Kind::Point;
    l.position = {1, 2, 3};
    const V3d target(4, -2, 3), axis = (target - l.position).normalized();
    const double radius = 0.25;
    const auto pts = area_light_points(l, radius, 32, target);
    ASSERT_EQ(pts.size(), 32u);
    const V3d u = axis.cross(V3d(0, 0, 1)).normalized(), w = axis.cross(u);
    std::vector<Imath::V2d> d;
    for (const SceneLight& p : pts) {
        const V3d off = p.position - l.position;
        EXPECT_NEAR(off.dot(axis), 0, 1e-12);  // in the plane across the axis
        d.emplace_back(off.dot(u) / radius, off.dot(w) / radius);
    }
    expect_spread_over_the_disc(d);
}

// A directional light of angular radius a: the points are directions,
// spread over the cone of half-angle a about the light's (its position
// unchanged), their tangents over the disc of radius tan a.
TEST(Shadowbake, AreaLightPointsOfADirectionalLightFillTheCone) {
    SceneLight l;
    l.kind = SceneLight::Kind::Directional;
    l.direction = V3d(1, -2, 0.5);
    const V3d axis = l.direction.normalized();
    const double degrees = 3, t = std::tan(degrees * M_PI / 180);
    const auto pts = area_light_points(l, degrees, 16, V3d(0, 0, 0));
    ASSERT_EQ(pts.size(), 16u);
    const V3d u = axis.cross(V3d(0, 1, 0)).normalized(), w = axis.cross(u);
    std::vector<Imath::V2d> d;
    double max_angle = 0;
    for (const SceneLight& p : pts) {
        EXPECT_EQ(p.position, l.position);
        EXPECT_NEAR(p.direction.length(), 1, 1e-12);
        const V3d dir = p.direction.normalized();
        const double c = dir.dot(axis);
        ASSERT_GT(c, 0);
        max_angle = std::max(max_angle, std::acos(std::min(1.0, c)) * 180 / M_PI);
        d.emplace_back(dir.dot(u) / c / t, dir.dot(w) / c / t);  // the tangent plane, in units of tan a
    }
    EXPECT_LE(max_angle, degrees + 1e-9);
    EXPECT_GT(max_angle, 0.9 * degrees);
    expect_spread_over_the_disc(d);
    EXPECT_EQ(area_light_points(l, 0, 16, V3d(0, 0, 0)).size(), 1u);
}

namespace {

// A 1.5 cube standing on a 4 x 4 floor under a spot light 5 above it (cone
// 25), of radius 0.5 (bench/shadow_penumbra.sh's scene, closer): the
// floor's shadow texture from n points of the light.
struct PenumbraScene {
    Scene scene;
    PenumbraScene() {
        SceneObject floor;
        floor.kind = SceneObject::Kind::Plane;
        floor.transform.setScale(V3d(4, 1, 4));
        SceneObject box;
        box.kind = SceneObject::Kind::Cube;
        box.transform.setScale(V3d(1.5, 1.5, 1.5));
        box.transform *= Imath::M44d().setTranslation(V3d(0, 0.75, 0));
        scene.objects = {floor, box};
        SceneLight spot;
        spot.kind = SceneLight::Kind::Spot;
        spot.position = {0.3, 5, 0.2};
        spot.direction = {-0.06, -1, -0.04};
        spot.cone = 25;
        scene.lights = {spot};
    }
    // filtered: each map's filter sized to the penumbra (false: the plain
    // mean of the maps, a point light's filter each).
    Image bake(int samples, int threads, bool filtered = true) const {
        const double radius = 0.5;
        const SceneLight& light = scene.lights[0];
        std::vector<ShadowMap> maps;
        RenderOptions ro;
        ro.threads = threads;
        for (const SceneLight& p : area_light_points(light, radius, samples, V3d(0, 0, 0)))
            maps.push_back(render_shadow_map(scene, light_cameras(p, caster_bounds(scene), 512), 512, ro));
        build_min_depths(maps[0]);
        BakeOptions bo;
        bo.width = bo.height = 256;
        bo.bias = 0.01;
        bo.threads = threads;
        bo.light_radius = filtered ? radius : 0;
        return bake_shadow_texture(scene, {0}, light, maps, bo).visibility;
    }
};

// PSNR of test against ref over the penumbra: the texels ref holds
// strictly between 0.02 and 0.98.
double penumbra_psnr(const Image& ref, const Image& test, size_t* texels) {
    double sum = 0;
    size_t n = 0;
    for (size_t i = 0; i < ref.pixels.size(); ++i)
        if (ref.pixels[i] > 0.02f && ref.pixels[i] < 0.98f) {
            const double d = double(ref.pixels[i]) - double(test.pixels[i]);
            sum += d * d, ++n;
        }
    *texels = n;
    return 10 * std::log10(double(n) / sum);
}

}  // namespace

// Issue 21, item 6: the default 16 points of an area light gave 16
// overlapping hard edges in the penumbra (29.8 dB from a 256-point bake).
// Each map's filter is now sized to the share of the light its point stands
// for, projected through the blockers: the default is within 30 dB of 256
// points over the penumbra.
TEST(Shadowbake, AreaLightPenumbraIsSmoothAtTheDefaultSamples) {
    const PenumbraScene s;
    // 256 points: about the light's integral (the plain mean of their maps
    // gives the same PSNRs to 0.01 dB, in three times the time).
    const Image ref = s.bake(256, 0);
    size_t texels = 0;
    const double psnr = penumbra_psnr(ref, s.bake(16, 0), &texels);
    EXPECT_GT(texels, 1000u);
    // The issue asks for 30 dB with 2048^2 maps, where the plain mean of 16
    // maps gives 29.8 (bench/README.md); with these 512^2 maps, whose
    // filter is wider on the floor, it gives 30.4, and the sized filters
    // 34.0: the bar here is 33.
    EXPECT_GE(psnr, 33.0) << "16 points against 256, over " << texels << " penumbra texels";
    std::printf("16 points against 256: %.2f dB over %zu penumbra texels\n", psnr, texels);
}

// The same bytes whatever the thread count (nothing depends on which
// thread bakes a texel).
TEST(Shadowbake, AreaLightBakeIsTheSameWhateverTheThreads) {
    const PenumbraScene s;
    const Image one = s.bake(16, 1), two = s.bake(16, 2), three = s.bake(16, 3);
    EXPECT_EQ(one.pixels, two.pixels);
    EXPECT_EQ(one.pixels, three.pixels);
}
