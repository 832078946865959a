#include "helpers.h"
#include "texkit/envsample.h"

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
