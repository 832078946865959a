// Environment mappings: known answers from the chapter, and OpenEXR's own
// ImfEnvmap functions as the reference for lat-long and cube maps.
#include "texkit/env/envmap.h"

#include <OpenEXR/ImfEnvmap.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace texkit;
using Imath::V2d;
using Imath::V3d;

namespace {
std::vector<V3d> random_directions(int n) {
    std::mt19937 rng(5);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<V3d> d;
    while (int(d.size()) < n) {
        V3d v(g(rng), g(rng), g(rng));
        if (v.length() > 1e-3)
            d.push_back(v.normalized());
    }
    return d;
}
}  // namespace

TEST(Envmap, SphereMapKnownAnswers) {
    // The centre shows the direction toward the viewer, +z.
    V3d d;
    ASSERT_TRUE(sphere_direction(0.5, 0.5, d));
    EXPECT_NEAR((d - V3d(0, 0, 1)).length(), 0.0, 1e-12);
    V2d st = sphere_st(V3d(0, 0, 1));
    EXPECT_NEAR(st.x, 0.5, 1e-12);
    EXPECT_NEAR(st.y, 0.5, 1e-12);
    // s = 1/(2 sqrt 2) + 1/2, t = 1/2 shows +x.
    const double s = 1.0 / (2.0 * std::sqrt(2.0)) + 0.5;
    ASSERT_TRUE(sphere_direction(s, 0.5, d));
    EXPECT_NEAR((d - V3d(1, 0, 0)).length(), 0.0, 1e-12);
    st = sphere_st(V3d(1, 0, 0));
    EXPECT_NEAR(st.x, s, 1e-12);
    EXPECT_NEAR(st.y, 0.5, 1e-12);
    // Outside the disc: undefined.
    EXPECT_FALSE(sphere_direction(0.0, 0.0, d));
}

TEST(Envmap, SphereMapRoundTrips) {
    for (const V3d& d : random_directions(2000)) {
        if (d.z < -0.999)
            continue;  // the singular direction straight behind
        V3d back;
        const V2d st = sphere_st(d);
        ASSERT_TRUE(sphere_direction(st.x, st.y, back));
        ASSERT_NEAR((back - d).length(), 0.0, 1e-9) << d;
    }
}

TEST(Envmap, Exercise12_9) {
    // A unit cube centred at z = -5, seen from the origin along the z axis:
    // its vertices' directions d = P/|P| on the sphere map, by the formula
    // worked out by hand: s = dx/m + 1/2, m = 2 sqrt(dx^2 + dy^2 + (dz+1)^2).
    //   near face z = -4.5: |P| = sqrt(20.75), s, t = 0.5 +- 0.3524803
    //   far face  z = -5.5: |P| = sqrt(30.75), s, t = 0.5 +- 0.3528311
    // Both close to the rim: the cube lies nearly straight behind the ball.
    for (double sx : {-0.5, 0.5})
        for (double sy : {-0.5, 0.5})
            for (auto [z, off] : {std::pair{-4.5, 0.3524803487}, std::pair{-5.5, 0.3528311032}}) {
                const V2d st = sphere_st(V3d(sx, sy, z));
                EXPECT_NEAR(st.x, 0.5 + (sx > 0 ? off : -off), 1e-9);
                EXPECT_NEAR(st.y, 0.5 + (sy > 0 ? off : -off), 1e-9);
            }
}

TEST(Envmap, FastAtan2IsWithin2e8Radians) {
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const double a = -3.2 + 6.4 * i / 199999.0;
        for (const double r : {1e-3, 1.0, 7.0}) {
            const double y = r * std::sin(a), x = r * std::cos(a);
            worst = std::max(worst, std::abs(fast_atan2(y, x) - std::atan2(y, x)));
        }
    }
    EXPECT_LT(worst, 2.5e-8);
    EXPECT_EQ(fast_atan2(0.0, 0.0), 0.0);
    EXPECT_NEAR(fast_atan2(0.0, -1.0), 3.14159265358979, 1e-12);
    EXPECT_NEAR(fast_atan2(-1.0, 0.0), -3.14159265358979 / 2, 1e-12);
}

TEST(Envmap, LatLongMatchesOpenEXR) {
    const int w = 64, h = 32;
    const Imath::Box2i dw(Imath::V2i(0, 0), Imath::V2i(w - 1, h - 1));
    for (const V3d& d : random_directions(500)) {
        const V2d ours = latlong_pixel(d, w, h);
        const Imath::V2f theirs = Imf::LatLongMap::pixelPosition(dw, Imath::V3f(d));
        ASSERT_NEAR(ours.x, theirs.x, 2e-4);
        ASSERT_NEAR(ours.y, theirs.y, 2e-4);
        const V3d back = latlong_direction(ours, w, h);
        const Imath::V3f ref = Imf::LatLongMap::direction(dw, Imath::V2f(float(ours.x), float(ours.y)));
        ASSERT_NEAR((back - V3d(ref)).length(), 0.0, 1e-4);
        // latlong_pixel's angles are good to 2e-8 radians (fast_atan2).
        ASSERT_NEAR((back - d).length(), 0.0, 4e-8);
    }
    // +z is the centre column, +y the top row.
    EXPECT_NEAR(latlong_pixel(V3d(0, 0, 1), w, h).x, (w - 1) / 2.0, 1e-9);
    EXPECT_NEAR(latlong_pixel(V3d(0, 1, 0), w, h).y, 0.0, 1e-9);
}

TEST(Envmap, CubeMatchesOpenEXR) {
    const int n = 16;
    const Imath::Box2i dw(Imath::V2i(0, 0), Imath::V2i(n - 1, 6 * n - 1));
    for (const V3d& d : random_directions(500)) {
        CubeFace face;
        V2d pos;
        cube_face_position(d, n, face, pos);
        Imf::CubeMapFace tf;
        Imath::V2f tpos;
        Imf::CubeMap::faceAndPixelPosition(Imath::V3f(d), dw, tf, tpos);
        ASSERT_EQ(int(face), int(tf));
        ASSERT_NEAR(pos.x, tpos.x, 1e-4);
        ASSERT_NEAR(pos.y, tpos.y, 1e-4);
        const V2d px = cube_pixel(face, pos, n);
        const Imath::V2f tpx = Imf::CubeMap::pixelPosition(tf, dw, tpos);
        ASSERT_NEAR(px.x, tpx.x, 1e-4);
        ASSERT_NEAR(px.y, tpx.y, 1e-4);
        const V3d dir = cube_direction(face, pos, n);
        const Imath::V3f tdir = Imf::CubeMap::direction(tf, dw, tpos);
        ASSERT_NEAR((dir - V3d(tdir)).length(), 0.0, 1e-4);
        ASSERT_NEAR((dir.normalized() - d).length(), 0.0, 1e-9);
        CubeFace f2;
        V2d p2;
        cube_face_of_pixel(px, n, f2, p2);
        ASSERT_EQ(int(f2), int(face));
        ASSERT_NEAR((p2 - pos).length(), 0.0, 1e-9);
    }
    EXPECT_STREQ(word_of(kCubeFaceWords, CubeFace::NegY), "-Y");
}
