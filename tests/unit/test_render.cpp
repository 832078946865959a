#include "texkit/render/render.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace texkit;

namespace {

Scene receding_plane() {
    Scene s;
    s.camera.position = {0, 1, 0};
    s.camera.look_at = {0, 0.2, -1};
    s.camera.fov = 60;
    s.image.width = 96;
    s.image.height = 64;
    SceneObject plane;
    plane.kind = SceneObject::Kind::Plane;
    plane.transform.setScale(Imath::V3d(40, 1, 40));
    s.objects.push_back(plane);
    return s;
}

}  // namespace

// Perspective correctness: on a plane that recedes from the camera, the
// interpolated (s, t) at pixel centres match the analytic intersection of
// the pixel's ray with the plane (affine interpolation in screen space is
// off by whole texels there).
TEST(Render, PerspectiveCorrectTextureCoordinates) {
    const Scene s = receding_plane();
    RenderOptions o;
    o.aov = Aov::Uv;
    const Image uv = render_scene(s, ColorConfig(""), o);
    const Imath::V3d pos = s.camera.position;
    const Imath::V3d z = (pos - s.camera.look_at).normalized();
    const Imath::V3d x = s.camera.up.cross(z).normalized();
    const Imath::V3d y = z.cross(x);
    const double th = std::tan(s.camera.fov * M_PI / 360.0), aspect = 96.0 / 64.0;
    int checked = 0;
    for (int py = 0; py < 64; py += 3)
        for (int px = 0; px < 96; px += 5) {
            const double xn = (px + 0.5) / 96 * 2 - 1, yn = 1 - (py + 0.5) / 64 * 2;
            const Imath::V3d d = x * (xn * th * aspect) + y * (yn * th) - z;
            if (d.y >= -1e-3)
                continue;  // above the horizon
            const Imath::V3d hit = pos + d * (-pos.y / d.y);
            if (std::abs(hit.x) > 19 || std::abs(hit.z) > 19)
                continue;
            const double es = hit.x / 40 + 0.5, et = 0.5 - hit.z / 40;
            ASSERT_NEAR(uv.at(px, py)[0], es, 2e-5) << px << "," << py;
            ASSERT_NEAR(uv.at(px, py)[1], et, 2e-5) << px << "," << py;
            ++checked;
        }
    EXPECT_GT(checked, 100);
}

TEST(Render, SameImageWhateverTheThreadCount) {
    Scene s = receding_plane();
    s.image.samples = 2;
    SceneLight l;
    s.lights.push_back(l);
    RenderOptions a, b;
    a.threads = 1;
    b.threads = 3;
    EXPECT_EQ(render_scene(s, ColorConfig(""), a).pixels, render_scene(s, ColorConfig(""), b).pixels);
}

// Orthographic, face-on, a unit plane filling a 32x32 image: depth is the
// distance along the view axis, and every pixel is covered exactly once.
TEST(Render, DepthAndCoverage) {
    Scene s;
    s.camera.position = {0, 3, 0};
    s.camera.look_at = {0, 0, 0};
    s.camera.up = {0, 0, -1};
    s.camera.orthographic = true;
    s.camera.height = 1;
    s.image.width = s.image.height = 32;
    SceneObject plane;
    s.objects.push_back(plane);
    RenderOptions o;
    o.aov = Aov::Depth;
    const Image d = render_scene(s, ColorConfig(""), o);
    for (size_t i = 0; i < d.npixels(); ++i)
        ASSERT_NEAR(d.pixels[i], 3.0f, 1e-6);
}

// Watertight: from inside a closed sphere every pixel sees the sphere, for
// views in many directions (shared edges leave no cracks, whatever the
// clipping and the fill rule make of them).
TEST(Render, ClosedMeshesHaveNoCracks) {
    Scene s;
    s.image.width = s.image.height = 33;
    s.camera.position = {0, 0, 0};
    s.camera.fov = 90;
    SceneObject sphere;
    sphere.kind = SceneObject::Kind::Sphere;
    sphere.transform.setScale(Imath::V3d(0.5, 0.5, 0.5));
    sphere.material.diffuse = {0.5f, 0.5f, 0.5f};
    s.objects.push_back(sphere);
    RenderOptions o;
    const Imath::V3d dirs[] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {1, 2, 3}, {-2, 1, 0.5}, {0.3, -1, 0.1}};
    for (const auto& d : dirs) {
        s.camera.look_at = d;
        s.camera.up = std::abs(d.y) > 0.9 * d.length() ? Imath::V3d(1, 0, 0) : Imath::V3d(0, 1, 0);
        const Image img = render_scene(s, ColorConfig(""), o);
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x)
                ASSERT_EQ(img.at(x, y)[0], 0.5f) << "looking along " << d << ": a crack at " << x << "," << y;
    }
}

// The z-buffer keeps the nearer surface even against a large triangle whose
// vertices lie at very different depths: a ball resting on a big floor, seen
// from above and in front, shows the ball where it is nearer (the floor's
// window depth is affine on the screen; interpolating it with perspective
// weights put the floor in front of the ball's lower half).
TEST(Render, NearerSurfacesWin) {
    Scene s;
    s.camera.position = {0, 1.5, 4};
    s.camera.look_at = {0, 0.5, 0};
    s.camera.fov = 40;
    s.camera.near = 0.1;
    s.camera.far = 100;
    s.image.width = s.image.height = 64;
    SceneObject floor;
    floor.transform.setScale(Imath::V3d(10, 1, 10));
    floor.material.diffuse = {0.2f, 0.2f, 0.2f};
    SceneObject ball;
    ball.kind = SceneObject::Kind::Sphere;
    Imath::M44d t;
    t.setTranslation(Imath::V3d(0, 0.5, 0));
    ball.transform = t;
    ball.material.diffuse = {0.9f, 0.1f, 0.1f};
    s.objects = {floor, ball};
    RenderOptions o;
    const Image img = render_scene(s, ColorConfig(""), o);
    o.aov = Aov::Depth;
    const Image depth = render_scene(s, ColorConfig(""), o);
    // Every pixel shows the floor's or the ball's colour, and where the
    // ball's colour shows, its depth is the nearer one: compare with the
    // floor alone.
    Scene f = s;
    f.objects = {floor};
    const Image floor_depth = render_scene(f, ColorConfig(""), o);
    int ball_pixels = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const bool red = img.at(x, y)[0] > 0.5f;
            ball_pixels += red;
            if (red)
                ASSERT_LE(depth.at(x, y)[0], floor_depth.at(x, y)[0]) << x << "," << y;
            else
                ASSERT_FLOAT_EQ(depth.at(x, y)[0], floor_depth.at(x, y)[0]) << x << "," << y;
        }
    // The ball's lower half is in front of the floor too: the pixel just
    // above the ball's bottom, in the middle column, is red.
    EXPECT_GT(ball_pixels, 300);
    int lowest = -1;
    for (int y = 0; y < 64; ++y)
        if (img.at(32, y)[0] > 0.5f)
            lowest = y;
    EXPECT_GT(lowest, 40);  // the ball reaches well down, not cut at its middle
}

// A mirroring transform turns a triangle's winding but not its normals:
// flat shading follows the normals, so a cube mirrored in x (symmetric
// under that mirror) renders exactly as the cube itself.
TEST(Render, MirroredObjectsShadeAsTheirNormalsSay) {
    Scene s;
    s.camera.position = {0, 0, 4};
    s.image.width = s.image.height = 48;
    SceneLight l;
    l.direction = {0, 0, -1};
    s.lights.push_back(l);
    SceneObject cube;
    cube.kind = SceneObject::Kind::Cube;
    cube.material.shading = Shading::Flat;
    s.objects = {cube};
    RenderOptions o;
    const Image plain = render_scene(s, ColorConfig(""), o);
    s.objects[0].transform.setScale(Imath::V3d(-1, 1, 1));
    const Image mirrored = render_scene(s, ColorConfig(""), o);
    EXPECT_GT(plain.at(24, 24)[0], 0.5f);  // the face toward the light is lit
    for (size_t i = 0; i < plain.pixels.size(); ++i)
        ASSERT_NEAR(mirrored.pixels[i], plain.pixels[i], 1e-6) << i;
}

// Extreme geometry: a huge, off-centre floor running from behind a camera
// with a near plane of 1e-7 (near-clipped vertices land billions of pixels
// away, where the guard planes cut them) covers exactly the rows below the
// horizon.
TEST(Render, GuardBandKeepsSilhouettes) {
    Scene s;
    s.camera.position = {0, 1, 0};
    s.camera.look_at = {0, 1, -1};
    s.camera.fov = 45;
    s.camera.near = 1e-7;
    s.camera.far = 5000;
    s.image.width = 1000;
    s.image.height = 100;
    SceneObject floor;
    Imath::M44d scale, move;
    scale.setScale(Imath::V3d(100000, 1, 1000));
    move.setTranslation(Imath::V3d(30000, 0, 0));  // off-centre: its far corners clamp unevenly
    floor.transform = scale * move;
    s.objects = {floor};
    RenderOptions o;
    o.aov = Aov::Depth;
    const Image d = render_scene(s, ColorConfig(""), o);
    // The far edge (z = -500) is 1/500 below the horizon: 0.24 rows below
    // the middle; every row from 51 down is floor, every row to 49 is sky.
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 1000; x += 37) {
            const bool floor_here = std::isfinite(d.at(x, y)[0]);
            if (y <= 49) {
                ASSERT_FALSE(floor_here) << x << "," << y;
            } else if (y >= 51) {
                ASSERT_TRUE(floor_here) << x << "," << y;
            }
        }
}

// The depth pass (render_depth: DepthShader, positions only, drawn a chunk
// at a time) and the colour pass's depth AOV (render_scene: the
// FragmentShader, every attribute) are the one draw loop over the same
// geometry: the same depths to the bit and the same counts, for a sphere
// of 65536 triangles filling the view (pieces enough for two of the depth
// pass's chunks) on a floor, a box in front, at 1 and 3 threads; and
// leaving an object out of the depth pass gives what the scene without it
// gives.
TEST(Render, DepthPassIsTheColourPassesDepth) {
    Scene s;
    s.camera.position = {0.3, 0.9, 1.8};
    s.camera.look_at = {0, 0.5, 0};
    s.image.width = 200;
    s.image.height = 150;
    SceneObject floor;
    floor.transform.setScale(Imath::V3d(10, 1, 10));
    SceneObject ball;
    ball.kind = SceneObject::Kind::Sphere;
    ball.segments = 256;
    ball.transform.setTranslation(Imath::V3d(0, 0.5, 0));
    SceneObject box;
    box.kind = SceneObject::Kind::Cube;
    box.transform.setScale(Imath::V3d(0.2, 0.2, 0.2));
    box.transform *= Imath::M44d().setTranslation(Imath::V3d(0.15, 0.45, 0.9));
    box.casts_shadows = false;
    s.objects = {floor, ball, box};
    RenderOptions o;
    o.aov = Aov::Depth;
    for (int threads : {1, 3}) {
        o.threads = threads;
        RenderStats colour_stats, depth_stats;
        o.stats = &colour_stats;
        const Image colour = render_scene(s, ColorConfig(""), o);
        o.stats = &depth_stats;
        const Image depth = render_depth(s, s.camera, 200, 150, nullptr, o);
        ASSERT_EQ(depth.pixels.size(), colour.pixels.size());
        EXPECT_EQ(depth.pixels, colour.pixels) << threads << " threads";
        EXPECT_EQ(depth_stats.fragments, colour_stats.fragments);
        EXPECT_EQ(depth_stats.triangles, colour_stats.triangles);
        EXPECT_GT(depth_stats.triangles, 16384);  // more than one of the depth pass's chunks
        int box_pixels = 0;
        auto casts = [](const SceneObject& ob) { return ob.casts_shadows; };
        const Image casters = render_depth(s, s.camera, 200, 150, casts, o);
        Scene without = s;
        without.objects.pop_back();
        o.stats = nullptr;
        EXPECT_EQ(casters.pixels, render_scene(without, ColorConfig(""), o).pixels);
        for (size_t i = 0; i < depth.pixels.size(); ++i)
            box_pixels += depth.pixels[i] < casters.pixels[i];
        EXPECT_GT(box_pixels, 100);  // the box was in front of something
    }
}
