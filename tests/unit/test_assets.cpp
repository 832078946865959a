// The assets stage (render/assets.h): what a scene names, each file read
// once, with its warnings and the JSON path of a file that fails.
#include "helpers.h"
#include "texkit/core/error.h"
#include "texkit/io/imageio.h"
#include "texkit/render/assets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace texkit;

namespace {

// A linear float MIP texture of n levels (8 x 8 and down) with wrap modes
// wrap, recording texkit:kind=kind unless kind is "".
std::string write_levels(const std::string& path, int n, const std::string& wrap, const std::string& kind = "") {
    std::vector<Image> levels;
    for (int k = 0, s = 8; k < n; ++k, s /= 2)
        levels.push_back(texkit_test::noise_image(s, s, 3, unsigned(k + 1)));
    TextureWriteOptions o;
    o.type = TypeDesc::FLOAT;
    o.colorspace = "linear";
    o.tile_w = o.tile_h = 16;
    o.attributes.attribute("wrapmodes", wrap);
    if (!kind.empty())
        o.attributes.attribute("texkit:kind", kind);
    write_texture(path, path, levels, ColorConfig(""), o);
    return path;
}

SceneObject textured(const std::string& path, int index) {
    SceneObject o;
    o.material.texture = path;
    o.material.json_path = "objects[" + std::to_string(index) + "].material";
    return o;
}

int count_containing(const std::vector<std::string>& lines, const std::string& part) {
    return int(std::count_if(lines.begin(), lines.end(),
                             [&](const std::string& l) { return l.find(part) != std::string::npos; }));
}

}  // namespace

// A scene that names no file reads none: every material's assets null,
// one null shadow map a light, no warnings.
TEST(Assets, NothingNamedNothingRead) {
    Scene s;
    s.objects.resize(3);
    s.lights.resize(2);
    const SceneAssets a(s, ColorConfig(""), AssetOptions{});
    for (size_t i = 0; i < 3; ++i) {
        const MaterialAssets& m = a.material(i);
        EXPECT_EQ(m.texture, nullptr);
        EXPECT_EQ(m.bump, nullptr);
        EXPECT_EQ(m.environment, nullptr);
        EXPECT_EQ(m.shadow_texture, nullptr);
    }
    ASSERT_EQ(a.shadows().size(), 2u);
    EXPECT_EQ(a.shadows()[0], nullptr);
    EXPECT_FALSE(a.any_shadow());
    EXPECT_FALSE(a.any_moments());
    EXPECT_TRUE(a.warnings().empty());
}

// A file named by two materials is read once (one Texture for both), with
// all its levels and the wrap modes it records; read as data (a normal map)
// it is another Texture.
TEST(Assets, EachFileIsReadOnce) {
    const std::string dir = texkit_test::scratch("assets_once");
    const std::string tex = write_levels(dir + "/t.exr", 4, "clamp,periodic");
    Scene s;
    s.path = dir + "/scene.json";
    s.objects = {textured(tex, 0), textured(tex, 1), SceneObject{}};
    s.objects[2].material.normal_map = tex;
    const SceneAssets a(s, ColorConfig(""), AssetOptions{});
    const Texture* t = a.material(0).texture;
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(a.material(1).texture, t);
    EXPECT_EQ(t->levels.size(), 4u);
    EXPECT_EQ(t->levels[0].width, 8);
    EXPECT_EQ(t->levels[3].width, 1);
    EXPECT_EQ(t->wrap, (WrapModes{Wrap::Clamp, Wrap::Periodic}));
    ASSERT_NE(a.material(2).bump, nullptr);
    EXPECT_NE(a.material(2).bump, t);
    EXPECT_EQ(a.material(2).texture, nullptr);
    EXPECT_EQ(count_containing(a.warnings(), "no MIP levels"), 0);
}

// A texture without levels (a flat image) is used at level 0, with one
// warning however many materials use it.
TEST(Assets, OneLevelTextureWarnsOnce) {
    const std::string dir = texkit_test::scratch("assets_flat");
    const std::string flat = dir + "/flat.exr";
    write_flat(flat, flat, texkit_test::noise_image(8, 8, 3), ColorConfig(""), TypeDesc::FLOAT, "linear", false);
    Scene s;
    s.objects = {textured(flat, 0), textured(flat, 1)};
    const SceneAssets a(s, ColorConfig(""), AssetOptions{});
    ASSERT_NE(a.material(0).texture, nullptr);
    EXPECT_EQ(a.material(0).texture->levels.size(), 1u);
    EXPECT_EQ(count_containing(a.warnings(), flat + ": has no MIP levels"), 1) << a.warnings().size();
}

// A file that fails to read is an Error about the scene, naming the JSON
// path that named the file.
TEST(Assets, AFileThatFailsNamesItsJsonPath) {
    const std::string dir = texkit_test::scratch("assets_missing");
    const std::string tex = write_levels(dir + "/t.exr", 4, "periodic");
    Scene s;
    s.path = dir + "/scene.json";
    s.objects = {textured(tex, 0), textured(dir + "/missing.exr", 1)};
    try {
        const SceneAssets a(s, ColorConfig(""), AssetOptions{});
        FAIL() << "no error for a missing texture";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), s.path);
        EXPECT_EQ(std::string(e.what()).rfind("objects[1].material: ", 0), 0u) << e.what();
    }
}

// Each texture's header, read once with its levels, says what it records
// (a warning for each use it does not fit, none for the one it does), and
// its limits are checked before its pixels.
TEST(Assets, TheHeaderGivesTheKindAndTheLimitsComeFirst) {
    const std::string dir = texkit_test::scratch("assets_header");
    const std::string tex = write_levels(dir + "/n.exr", 2, "periodic", "normal");
    Scene s;
    s.path = dir + "/scene.json";
    s.objects = {textured(tex, 0), SceneObject{}};
    s.objects[1].material.normal_map = tex;
    const SceneAssets a(s, ColorConfig(""), AssetOptions{});
    ASSERT_NE(a.material(0).texture, nullptr);
    EXPECT_EQ(a.material(0).texture->header.get_string_attribute("texkit:kind"), "normal");
    EXPECT_EQ(a.material(0).texture->header.width, 8);
    EXPECT_EQ(count_containing(a.warnings(), tex + ": is a normal map (texkit:kind=normal), used as a colour texture"),
              1);
    EXPECT_EQ(count_containing(a.warnings(), "used as a normal map"), 0);

    AssetOptions small;
    small.limits.max_side = 4;
    try {
        const SceneAssets b(s, ColorConfig(""), small);
        FAIL() << "no error for a texture over the limits";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), s.path);
        EXPECT_EQ(std::string(e.what()).rfind("objects[0].material: " + tex + ": is 8x8, over the limit of 4", 0), 0u)
            << e.what();
    }
}
