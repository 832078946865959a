#include "helpers.h"
#include "texkit/env/envsample.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace texkit;
using Imath::V2d;
using Imath::V3d;

namespace {

float smooth(const V3d& d) { return texkit_test::smooth_env(d); }

std::vector<V3d> directions(int n) {
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    std::vector<V3d> d;
    while (int(d.size()) < n) {
        V3d v(g(rng), g(rng), g(rng));
        if (v.length() > 1e-3)
            d.push_back(v.normalized());
    }
    // The hard places: poles, the lat-long seam, cube edges and corners.
    for (V3d v : {V3d(0, 1, 0), V3d(0, -1, 0), V3d(0, 0, -1), V3d(1e-9, 0, -1), V3d(-1e-9, 0, -1),
                  V3d(1, 1, 0), V3d(1, 1, 1), V3d(-1, 1, -1), V3d(1, -0.999, 0.3)})
        d.push_back(v.normalized());
    return d;
}

}  // namespace

TEST(EnvSample, AConstantEnvironmentStaysConstantEverywhere) {
    Image ll(64, 32, 3);
    std::fill(ll.pixels.begin(), ll.pixels.end(), 2.5f);  // HDR: above 1
    Image cube(16, 96, 3);
    std::fill(cube.pixels.begin(), cube.pixels.end(), 2.5f);
    for (const EnvironmentMap& env : {EnvironmentMap(ll, EnvLayout::LatLong),
                                      EnvironmentMap(cube, EnvLayout::Cube)})
        for (const V3d& d : directions(300))
            for (double fp : {0.0, 0.01, 0.2, 1.0, 4.0}) {
                float v[3];
                env.lookup(d, fp, v);
                for (float c : v)
                    ASSERT_NEAR(c, 2.5f, 1e-5) << d << " fp " << fp;
            }
}

TEST(EnvSample, SmallFootprintsFollowTheEnvironmentAcrossSeamsAndFaces) {
    const EnvironmentMap ll(texkit_test::smooth_latlong(256, 128), EnvLayout::LatLong);
    const EnvironmentMap cube(texkit_test::smooth_cube(64), EnvLayout::Cube);
    for (const V3d& d : directions(2000)) {
        float v;
        ll.lookup(d, 0.0, &v);
        ASSERT_NEAR(v, smooth(d), 0.01) << "lat-long " << d;
        cube.lookup(d, 0.0, &v);
        ASSERT_NEAR(v, smooth(d), 0.01) << "cube " << d;
    }
}

TEST(EnvSample, HdrValuesSurvive) {
    Image ll(64, 32, 1);
    ll.at(20, 10)[0] = 5000.0f;  // a sun
    const EnvironmentMap env(ll, EnvLayout::LatLong);
    float v;
    env.lookup(latlong_direction(V2d(20, 10), 64, 32), 0.0, &v);
    EXPECT_FLOAT_EQ(v, 5000.0f);
    // Wide footprints spread it, never clip it.
    env.lookup(latlong_direction(V2d(20, 10), 64, 32), 0.5, &v);
    EXPECT_GT(v, 1.0f);
    EXPECT_LT(v, 5000.0f);
}

// texel_change is the derivative of the map's own level-0 position (in
// texels) along a change of direction: a sphere map's s, t times its size,
// a cube face's position; a lat-long map counts the angle in latitude
// texels. Checked against central differences of envmap.h's mappings, away
// from cube edges and the sphere map's rim. The length is what picks the
// level; a sphere map's rim texels span far more angle than its centre's.
TEST(EnvSample, TexelChangeIsTheDerivativeOfTheMapPosition) {
    const EnvironmentMap sphere(Image(256, 256, 1), EnvLayout::Sphere);
    const EnvironmentMap cube(Image(64, 384, 1), EnvLayout::Cube);
    const EnvironmentMap ll(Image(256, 128, 1), EnvLayout::LatLong);
    std::mt19937 rng(5);
    std::normal_distribution<double> g;
    int checked_sphere = 0, checked_cube = 0;
    for (const V3d& dir : directions(500)) {
        const V3d d = V3d(g(rng), g(rng), g(rng)) * 0.01;
        const double h = 1e-4;
        // Sphere map: (s, t) x 256, where the map is not near its rim.
        if (dir.z > -0.9) {
            const V2d sd = (sphere_st(dir + d * h) - sphere_st(dir - d * h)) * (256 / (2 * h));
            const V2d got = sphere.texel_change(dir, d);
            ASSERT_NEAR(std::hypot(got.x, got.y), std::hypot(sd.x, sd.y), 1e-5 + 1e-5 * std::hypot(sd.x, sd.y))
                << "sphere " << dir;
            ++checked_sphere;
        }
        // Cube: the face position, where both points are on dir's face.
        CubeFace f0, f1, f2;
        V2d p0, p1, p2;
        cube_face_position(dir, 64, f0, p0);
        cube_face_position(dir + d * h, 64, f1, p1);
        cube_face_position(dir - d * h, 64, f2, p2);
        if (f0 == f1 && f0 == f2) {
            const V2d cd = (p1 - p2) / (2 * h);
            const V2d got = cube.texel_change(dir, d);
            ASSERT_NEAR(std::hypot(got.x, got.y), std::hypot(cd.x, cd.y), 1e-5 + 1e-5 * std::hypot(cd.x, cd.y))
                << "cube " << dir;
            ++checked_cube;
        }
        // Lat-long: the angle turned over the angle of one latitude texel.
        const V3d u = dir.normalized(), w = (dir + d * h).normalized(), v = (dir - d * h).normalized();
        const double angle = std::atan2(w.cross(v).length(), w.dot(v)) / (2 * h);
        const V2d got = ll.texel_change(dir, d);
        ASSERT_NEAR(std::hypot(got.x, got.y), angle / ll.texel_angle(), 1e-6) << "lat-long " << u;
    }
    EXPECT_GT(checked_sphere, 400);
    EXPECT_GT(checked_cube, 400);
    // The same small turn is about three texels at a 256 map's centre (4/256
    // rad a texel: a turn of 0.05 rad) and fewer toward the rim, where
    // the map's texels are wider: at 150 degrees from +z, cos 75 = 0.26 times.
    const double turn = 0.05;
    const V2d centre = sphere.texel_change(V3d(0, 0, 1), V3d(turn, 0, 0));
    EXPECT_NEAR(centre.length(), turn / (4.0 / 256), 1e-9);
    const double th = 150 * M_PI / 180;
    const V3d rim_dir(std::sin(th), 0, std::cos(th)), radial(std::cos(th), 0, -std::sin(th));
    EXPECT_NEAR(sphere.texel_change(rim_dir, radial * turn).length(),
                turn / (4.0 / 256) * std::cos(th / 2), 1e-9);
}

TEST(EnvSample, ACoarserMapLooksUpAsTheLevelsItTook) {
    for (EnvLayout layout : {EnvLayout::LatLong, EnvLayout::Cube}) {
        const Image img =
            layout == EnvLayout::Cube ? texkit_test::smooth_cube(64) : texkit_test::smooth_latlong(256, 128);
        EnvironmentMap env(img, layout);
        const EnvironmentMap whole(img, layout);
        const EnvironmentMap coarse = std::move(env).coarser(2);
        // Level 2's own texels: 4 of level 0's, or a little more ((w - 1) / (w/4 - 1)).
        EXPECT_GE(coarse.texel_angle(), whole.texel_angle() * 4);
        EXPECT_LT(coarse.texel_angle(), whole.texel_angle() * 4.3);
        for (const V3d& d : directions(500))
            for (double lod : {0.0, 0.5, 1.75}) {
                float a, b;
                whole.lookup_lod(d, lod + 2, &a);
                coarse.lookup_lod(d, lod, &b);
                ASSERT_NEAR(a, b, 1e-6) << d << " lod " << lod;
            }
    }
    EnvironmentMap env(texkit_test::smooth_latlong(16, 8), EnvLayout::LatLong);
    EXPECT_THROW((void)std::move(env).coarser(9), Error);
}
