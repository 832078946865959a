// The fragment shader's environment reflection against the supersampled
// truth (tests/reference/reflection_truth.h): a mirror sphere reflecting a
// sphere map and a cube map of a detailed environment.
#include "../reference/reflection_truth.h"
#include "helpers.h"
#include "texkit/env/envconvert.h"
#include "texkit/io/imageio.h"
#include "texkit/render/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>

using namespace texkit;
using Imath::V3d;

namespace {

// A smooth but detailed environment as a lat-long map: a soft checker of
// 24 x 12 cells in two colours over a gradient from top to bottom, all in
// [0, 1] (OpenGL's 8-bit textures would clamp more).
Image checker_latlong(int w, int h) {
    Image img(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const V3d d = latlong_direction(Imath::V2d(x, y), w, h);
            const double lon = std::atan2(d.x, d.z), lat = std::asin(std::clamp(d.y, -1.0, 1.0));
            const double c = 0.5 + 0.5 * std::tanh(4 * std::sin(12 * lon) * std::sin(12 * lat));
            const double g = 0.5 + 0.5 * d.y;
            const V3d a(0.9, 0.65, 0.2), b(0.1, 0.25, 0.1 + 0.6 * g);
            const V3d v = a * c + b * (1 - c);
            float* p = img.at(x, y);
            p[0] = float(v.x), p[1] = float(v.y), p[2] = float(v.z);
        }
    return img;
}

// The mirror sphere scene, written beside its environment so that
// tests/reference's programs can render and measure it too.
std::string mirror_scene(const std::string& dir, const std::string& env) {
    const std::string path = dir + "/mirror_" + env + ".json";
    std::ofstream(path) << R"({
  "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
  "image": {"width": 200, "height": 200},
  "objects": [{"type": "sphere", "scale": [2, 2, 2], "segments": 128,
               "material": {"environment": ")"
                        << env << R"(.exr", "shading": "phong"}}]
}
)";
    return path;
}

texkit_ref::RegionRms measure(const std::string& scene_path) {
    const Scene sc = load_scene(scene_path);
    const ColorConfig config("");
    const texkit_ref::ReflectionTruth truth = texkit_ref::reflection_truth(sc, 0, config);
    const Image img = render_scene(sc, config, RenderOptions{});
    return texkit_ref::region_rms(truth, img);
}

void expect_at_most(const std::string& name, const texkit_ref::RegionRms& m, double disc, double rim) {
    std::cout << name << ": disc RMS " << m.disc << " (" << m.disc_pixels << " pixels), rim RMS " << m.rim << " ("
              << m.rim_pixels << " pixels)\n";
    EXPECT_GT(m.disc_pixels, 20000);
    EXPECT_GT(m.rim_pixels, 1000);
    EXPECT_GT(m.disc, 0.0);  // the truth is not texrender's own image
    EXPECT_LE(m.disc, disc) << name << ": further from the truth than llvmpipe over the disc";
    EXPECT_LE(m.rim, rim) << name << ": further from the truth than llvmpipe over the rim band";
}

// The scene file of a mirror sphere reflecting the soft checker as a sphere
// map (256^2) or a cube map (128^2 faces), made by render_environment, in a
// scratch folder of the test's own (gtest_discover_tests runs each test as
// a process of its own, perhaps at the same time as the others).
std::string mirror_scene(EnvLayout layout) {
    const std::string env = std::string("env_") + word_of(kEnvLayoutWords, layout);
    const std::string dir = texkit_test::scratch("ShadingReflectionTruth/" + env);
    const ColorConfig config("");
    EnvConvertOptions o;
    o.layout = layout;
    o.size = layout == EnvLayout::Sphere ? 256 : 128;
    o.samples = 4;
    const Image img = render_environment(EnvironmentMap(checker_latlong(1024, 512), EnvLayout::LatLong), o);
    texkit::ParamValueList attrs;
    attrs.attribute("texkit:envmap", word_of(kEnvLayoutWords, layout));
    const std::string path = dir + "/" + env + ".exr";
    write_flat(path, path, img, config, texkit::TypeDesc::FLOAT, config.linear(), false, attrs);
    return mirror_scene(dir, env);
}

}  // namespace

// A mirror sphere (radius 1 at 3 units, 40 degrees, 200 x 200, 128
// segments) reflecting a sphere map (256^2) and a cube map (128^2 faces),
// both made by render_environment from the same soft-checker lat-long.
// RMS error against the truth over the disc (pixels wholly inside the
// silhouette, 29304) and over its rim band (the outer 10% of the radius,
// 5868), 16 x 16 sub-rays a pixel:
//
//                                 sphere map          cube map
//                                 disc     rim        disc     rim
//   llvmpipe                      0.00869  0.01494    0.01367  0.02221
//   texrender before (angle max)  0.03938  0.07878    0.02291  0.04152
//   texrender (texel ellipse)     0.00438  0.00635    0.00510  0.00680
//
// llvmpipe's figures: the scene files these tests leave in their scratch
// folders (build/tests/unit/tmp/ShadingReflectionTruth/env_sphere and
// env_cube), rendered by texkit_glref and measured with
// texkit_reflection_truth:
//   texkit_glref mirror_env_sphere.json gl.exr
//   texkit_reflection_truth mirror_env_sphere.json truth.exr gl.exr
// (tests/cli/texrender/reflection_truth.sh compares with llvmpipe live.)
// The thresholds are llvmpipe's figures, rounded down: texrender must come
// at least as close to the truth as OpenGL does.
TEST(ShadingReflectionTruth, SphereMapAtLeastAsCloseAsOpenGL) {
    expect_at_most("sphere map", measure(mirror_scene(EnvLayout::Sphere)), 0.0086, 0.0149);
}

TEST(ShadingReflectionTruth, CubeMapAtLeastAsCloseAsOpenGL) {
    expect_at_most("cube map", measure(mirror_scene(EnvLayout::Cube)), 0.0136, 0.0222);
}
