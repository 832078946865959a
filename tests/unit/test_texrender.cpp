// run_texrender (ops/texrender.h), the whole operation on tiny scenes: the
// pixels it writes against values worked by hand, the depth AOV as a shadow
// map, -u leaving an up-to-date output alone, and the checks of the options.
//
// The scenes look straight down at the unit plane (facing +y) from
// (0, 3, 0), orthographic, 2 world units high, 8 x 8 pixels: a pixel is
// 0.25 units, screen right is +x and screen up is -z, so the plane covers
// the pixels [2, 6) x [2, 6).
#include "texkit/ops/texrender.h"

#include "texkit/core/error.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <limits>

using namespace texkit;

namespace {

const char* const kCamera =
    R"("camera": {"position": [0, 3, 0], "look_at": [0, 0, 0], "up": [0, 0, -1],)"
    R"( "projection": "orthographic", "height": 2, "near": 1, "far": 10})";

// Writes a scene of the camera, an 8 x 8 image and `rest` (objects, lights).
std::string write_scene(const std::string& dir, const std::string& rest, const std::string& image = "") {
    const std::string path = dir + "/scene.json";
    std::ofstream(path) << "{" << kCamera << R"(, "image": {"width": 8, "height": 8)" << image << "}, " << rest
                        << "}\n";
    return path;
}

struct Read {
    std::vector<float> px;
    int nchannels = 0;
    OIIO::ImageSpec spec;
    const float* at(int x, int y) const { return px.data() + (size_t(y) * 8 + size_t(x)) * size_t(nchannels); }
};

Read read_back(const std::string& path) {
    Read r;
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
    if (!in)
        return r;
    r.spec = in->spec();
    r.nchannels = r.spec.nchannels;
    r.px.resize(size_t(r.spec.width) * size_t(r.spec.height) * size_t(r.nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, -1, OIIO::TypeFloat, r.px.data()));
    return r;
}

void render(const std::string& scene, const std::string& out, const std::string& aov = "beauty",
            bool update = false) {
    TexrenderOptions o;
    o.scene = scene;
    o.output = out;
    o.aov = aov;
    o.datatype = "float";
    o.common.update = update;
    o.common.threads = 2;
    run_texrender(o, Log("texrender", true, false));
}

ino_t inode_of(const std::string& path) {
    struct stat st {};
    EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
    return st.st_ino;
}

}  // namespace

// Unlit (no lights): the plane is its diffuse colour. Moved half a pixel
// to the right and sampled 2 x 2, its edge columns 2 and 6 are half
// covered: alpha 0.5 and the colour premultiplied by it. Outside, nothing:
// 0 with alpha 0.
TEST(Texrender, UnlitPlaneIsItsDiffuseColourWithItsCoverage) {
    const std::string dir = texkit_test::scratch("texrender_unlit");
    const std::string scene = write_scene(dir,
                                          R"("objects": [{"type": "plane", "translate": [0.125, 0, 0],)"
                                          R"( "material": {"diffuse": [0.25, 0.5, 0.75]}}])",
                                          R"(, "samples": 2)");
    render(scene, dir + "/out.exr");
    const Read r = read_back(dir + "/out.exr");
    ASSERT_EQ(r.nchannels, 4);
    EXPECT_EQ(r.spec.get_string_attribute("texkit:aov"), "beauty");
    const float d[3] = {0.25f, 0.5f, 0.75f};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const bool row_in = y >= 2 && y < 6;
            const float cover = !row_in ? 0 : x == 2 || x == 6 ? 0.5f : x > 2 && x < 6 ? 1 : 0;
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(r.at(x, y)[c], d[c] * cover, 1e-6) << x << "," << y << " channel " << c;
            EXPECT_NEAR(r.at(x, y)[3], cover, 1e-6) << x << "," << y << " alpha";
        }
}

// Lit: ambient 0.1 times the diffuse colour, plus the diffuse colour times
// cos 45 degrees for a directional light along (1, -1, 0); with a
// background the image is opaque, and the background is where the plane
// is not.
TEST(Texrender, LitPlaneIsAmbientPlusLambert) {
    const std::string dir = texkit_test::scratch("texrender_lit");
    const std::string scene = write_scene(
        dir,
        R"("ambient": 0.1, "lights": [{"type": "directional", "direction": [1, -1, 0]}],)"
        R"( "objects": [{"type": "plane", "material": {"diffuse": [0.25, 0.5, 0.75]}}])",
        R"(, "background": [0.2, 0.3, 0.4])");
    render(scene, dir + "/out.exr");
    const Read r = read_back(dir + "/out.exr");
    ASSERT_EQ(r.nchannels, 4);
    const double k = 0.1 + std::sqrt(0.5);
    const float d[3] = {0.25f, 0.5f, 0.75f}, bg[3] = {0.2f, 0.3f, 0.4f};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const bool in = x >= 2 && x < 6 && y >= 2 && y < 6;
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(r.at(x, y)[c], in ? d[c] * k : bg[c], 1e-5) << x << "," << y << " channel " << c;
            EXPECT_EQ(r.at(x, y)[3], 1.0f) << x << "," << y;
        }
}

// The depth AOV: one channel of the distance along the view axis (3 to the
// plane), +Inf where nothing is, written as a shadow map with the camera's
// matrices.
TEST(Texrender, DepthAovIsAShadowMap) {
    const std::string dir = texkit_test::scratch("texrender_depth");
    const std::string scene = write_scene(dir, R"("objects": [{"type": "plane"}])");
    render(scene, dir + "/depth.exr", "depth");
    const Read r = read_back(dir + "/depth.exr");
    ASSERT_EQ(r.nchannels, 1);
    EXPECT_EQ(r.spec.get_string_attribute("textureformat"), "Shadow");
    EXPECT_NE(r.spec.find_attribute("worldtocamera", OIIO::TypeMatrix), nullptr);
    EXPECT_NE(r.spec.find_attribute("worldtoscreen", OIIO::TypeMatrix), nullptr);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const bool in = x >= 2 && x < 6 && y >= 2 && y < 6;
            if (in)
                EXPECT_NEAR(r.at(x, y)[0], 3.0f, 1e-5) << x << "," << y;
            else
                EXPECT_EQ(r.at(x, y)[0], std::numeric_limits<float>::infinity()) << x << "," << y;
        }
}

// -u: an output made from the same scene and options is left in place (the
// same file); without -u, or after the scene changed, it is made again (a
// new file renamed over it).
TEST(Texrender, UpdateLeavesAnUpToDateOutput) {
    const std::string dir = texkit_test::scratch("texrender_update");
    const std::string out = dir + "/out.exr";
    std::string scene = write_scene(dir, R"("objects": [{"type": "plane"}])");
    render(scene, out);
    const ino_t first = inode_of(out);
    render(scene, out, "beauty", true);
    EXPECT_EQ(inode_of(out), first) << "-u made an up-to-date output again";
    render(scene, out);
    const ino_t second = inode_of(out);
    EXPECT_NE(second, first) << "without -u the output was not made again";
    scene = write_scene(dir, R"("objects": [{"type": "plane", "material": {"diffuse": 0.3}}])");
    render(scene, out, "beauty", true);
    EXPECT_NE(inode_of(out), second) << "-u kept an output of another scene";
    EXPECT_NEAR(read_back(out).at(3, 3)[0], 0.3f, 1e-6);
}

// The options are checked before the scene is read (the scene here does
// not exist): each refusal names its option.
TEST(Texrender, OptionsAreCheckedFirst) {
    auto refused = [](TexrenderOptions o, const char* subject) {
        o.scene = "no/such/scene.json";
        try {
            check_texrender_options(o);
            ADD_FAILURE() << "not refused: " << subject;
        } catch (const UsageError& e) {
            EXPECT_EQ(e.subject(), std::string(subject));
        }
    };
    TexrenderOptions o;
    o.output = "face_%.exr";
    refused(o, "-o");  // six faces without --cubemap-at
    o.output = "out.png";
    o.aov = "depth";
    refused(o, "--aov");  // depth clipped to 8 bits
    o.aov = "colour";
    refused(o, "--aov");
    o.aov = "beauty";
    o.exclude = {"ball"};
    refused(o, "--exclude");  // goes with --cubemap-at
    o.exclude.clear();
    o.cubemap_at = "1,2";
    refused(o, "--cubemap-at");
    o.cubemap_at.clear();
    EXPECT_NO_THROW(check_texrender_options(o));
    o.scene = "no/such/scene.json";
    EXPECT_THROW(run_texrender(o, Log("texrender", true, false)), Error);
}
