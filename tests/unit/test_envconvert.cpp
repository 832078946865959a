#include "helpers.h"
#include "texkit/env/envconvert.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace texkit;
using Imath::V2d;
using Imath::V3d;

namespace {
using texkit_test::smooth_env;
float smooth(const V3d& d) { return smooth_env(d); }
Image latlong_of(int w, int h) { return texkit_test::smooth_latlong(w, h); }
Image cube_of(int n) { return texkit_test::smooth_cube(n); }
}  // namespace

TEST(EnvConvert, AConstantEnvironmentGivesAConstantDisc) {
    Image ll(64, 32, 3);
    std::fill(ll.pixels.begin(), ll.pixels.end(), 0.75f);
    EnvConvertOptions o;
    o.size = 32;
    Image sph = render_environment(EnvironmentMap(ll, EnvLayout::LatLong), o);
    ASSERT_EQ(sph.nchannels, 4);
    int inside = 0, outside = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const float* p = sph.at(x, y);
            if (p[3] == 1.0f) {
                ++inside;
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(p[c], 0.75f, 1e-5);
            } else if (p[3] == 0.0f) {
                ++outside;
                for (int c = 0; c < 3; ++c)
                    ASSERT_EQ(p[c], 0.0f);
            } else {  // on the rim: colour premultiplied by coverage
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(p[c], 0.75f * p[3], 1e-5);
            }
        }
    EXPECT_GT(inside, 600);   // pi 16^2 = 804 texels in all
    EXPECT_GT(outside, 150);  // 1024 - 804
}

TEST(EnvConvert, CentreShowsPlusZAndTheRightTexelShowsPlusX) {
    EnvConvertOptions o;
    o.size = 64;
    o.samples = 2;
    Image sph = render_environment(EnvironmentMap(latlong_of(256, 128), EnvLayout::LatLong), o);
    // Texels around the centre (s, t) = (1/2, 1/2): rows/columns 31 and 32.
    float centre = 0.25f * (sph.at(31, 31)[0] + sph.at(32, 31)[0] + sph.at(31, 32)[0] + sph.at(32, 32)[0]);
    EXPECT_NEAR(centre, smooth(V3d(0, 0, 1)), 0.01);
    // s = 1/(2 sqrt 2) + 1/2 = 0.8536 -> x = 0.8536 * 64 - 0.5 = 54.1; t = 1/2.
    const float px = 0.5f * (sph.at(54, 31)[0] + sph.at(54, 32)[0]);
    EXPECT_NEAR(px, smooth(V3d(1, 0, 0)), 0.02);
}

TEST(EnvConvert, TheViewFrameTurnsTheMap) {
    EnvConvertOptions o;
    o.size = 32;
    o.samples = 2;
    o.view.look = V3d(1, 0, 0);  // looking along +x: the centre shows -x
    Image sph = render_environment(EnvironmentMap(latlong_of(256, 128), EnvLayout::LatLong), o);
    const float centre = 0.25f * (sph.at(15, 15)[0] + sph.at(16, 15)[0] + sph.at(15, 16)[0] + sph.at(16, 16)[0]);
    EXPECT_NEAR(centre, smooth(V3d(-1, 0, 0)), 0.01);
    ViewFrame bad;
    bad.look = V3d(0, 1, 0);
    EXPECT_THROW(bad.to_world(V3d(0, 0, 1)), Error);
}

TEST(EnvConvert, CubeAndLatLongSourcesAgree) {
    EnvConvertOptions o;
    o.size = 48;
    o.samples = 3;
    const Image a = render_environment(EnvironmentMap(latlong_of(256, 128), EnvLayout::LatLong), o);
    const Image b = render_environment(EnvironmentMap(cube_of(64), EnvLayout::Cube), o);
    // Everywhere on the disc but near its rim, where the map is singular
    // (directions near -z, each texel spanning a wide cone that the two
    // sources blur differently). Disc radius r < 0.8 is every reflected
    // direction more than 74 degrees from -z (the normal's angle asin(r),
    // doubled); measured, the two agree to 0.006 there, to 0.011 out to
    // r = 0.9 and to 0.055 beyond.
    int compared = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            const double sx = (x + 0.5) / 24 - 1, sy = (y + 0.5) / 24 - 1;
            if (std::sqrt(sx * sx + sy * sy) > 0.8)
                continue;
            ASSERT_NEAR(a.at(x, y)[0], b.at(x, y)[0], 0.01) << x << "," << y;
            ++compared;
        }
    EXPECT_GT(compared, 1100);  // pi 0.8^2 24^2 = 1158
}

TEST(EnvConvert, LayoutsRoundTrip) {
    // lat-long -> cube -> lat-long gives the function back.
    EnvConvertOptions oc;
    oc.layout = EnvLayout::Cube;
    oc.size = 48;
    const Image cube = render_environment(EnvironmentMap(latlong_of(256, 128), EnvLayout::LatLong), oc);
    ASSERT_EQ(cube.height, 6 * 48);
    EnvConvertOptions ol;
    ol.layout = EnvLayout::LatLong;
    ol.size = 32;
    const Image ll = render_environment(EnvironmentMap(cube, EnvLayout::Cube), ol);
    ASSERT_EQ(ll.width, 64);
    // Every texel integrates its footprint, so the pole rows hold the mean
    // over a polar cap of latitude pi/31, not the pole's value: looser there.
    for (int y = 0; y < ll.height; ++y)
        for (int x = 0; x < ll.width; ++x) {
            const double tol = (y == 0 || y == ll.height - 1) ? 0.05 : 0.02;
            ASSERT_NEAR(ll.at(x, y)[0], smooth(latlong_direction(V2d(x, y), 64, 32)), tol)
                << x << "," << y;
        }
}

TEST(EnvConvert, SameValuesWhateverTheThreadCount) {
    EnvConvertOptions a, b;
    a.size = b.size = 24;
    a.threads = 1;
    b.threads = 2;
    const EnvironmentMap env(latlong_of(64, 32), EnvLayout::LatLong);
    EXPECT_TRUE(render_environment(env, a).pixels == render_environment(env, b).pixels);
}

TEST(EnvConvert, SphereMapBackToLatLongMatchesButBehind) {
    // lat-long -> sphere -> lat-long matches the original everywhere except
    // around -z, straight behind the sphere, where the sphere map is
    // singular. Measured here (sphere 128, lat-long 64 x 32): within 0.02
    // for every direction more than 20 degrees from -z; 10 degrees from -z
    // it is off by 0.037. So the region is a cone of about 20 degrees around
    // -z: (1 - cos 20)/2 = 3% of all directions.
    EnvConvertOptions os;
    os.size = 128;
    os.samples = 4;
    const Image sph = render_environment(EnvironmentMap(latlong_of(256, 128), EnvLayout::LatLong), os);
    Image rgb(sph.width, sph.height, 1);  // drop alpha: the colour is what is read
    for (size_t i = 0; i < rgb.npixels(); ++i)
        rgb.pixels[i] = sph.pixels[2 * i + 1] > 0 ? sph.pixels[2 * i] / sph.pixels[2 * i + 1] : 0.0f;
    EnvConvertOptions ol;
    ol.layout = EnvLayout::LatLong;
    ol.size = 32;
    ol.samples = 4;
    const Image back = render_environment(EnvironmentMap(rgb, EnvLayout::Sphere), ol);
    int compared = 0;
    for (int y = 1; y < back.height - 1; ++y)
        for (int x = 0; x < back.width; ++x) {
            const V3d d = latlong_direction(V2d(x, y), back.width, back.height);
            if (d.z < -std::cos(20.0 * 3.14159265358979 / 180.0))
                continue;  // within 20 degrees of -z
            ASSERT_NEAR(back.at(x, y)[0], smooth(d), 0.02) << x << "," << y;
            ++compared;
        }
    EXPECT_GT(compared, 1500);
}

// A sphere map's alpha is the fraction of each texel inside the unit disc:
// summed, the disc's area pi r^2 (r = half the size, in texels).
TEST(EnvConvert, RimAlphaIsTheCoveredFraction) {
    EnvConvertOptions o;
    o.size = 64;
    o.samples = 2;
    const Image sph = render_environment(EnvironmentMap(latlong_of(64, 32), EnvLayout::LatLong), o);
    double area = 0;
    for (size_t i = 0; i < sph.npixels(); ++i)
        area += sph.pixels[2 * i + 1];
    EXPECT_NEAR(area, 3.14159265358979 * 32 * 32, 1.0);
}
