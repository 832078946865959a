// The hashes of what a run reads of a scene (scene/scenehash.h): each
// changes with what decides the output, and with nothing else.
#include "texkit/scene/scenehash.h"

#include <gtest/gtest.h>

#include <string>

using namespace texkit;

namespace {

// A scene of two lights and two objects, each key given, with one key's
// value replaced: before the replacement, after it.
std::string scene_text(const std::string& from = "", const std::string& to = "") {
    std::string s = R"({
  "camera": {"position": [0, 2, 6], "look_at": [0, 0, 0], "fov": 40, "near": 0.5, "far": 50},
  "image": {"width": 64, "height": 48, "samples": 2, "background": [0.1, 0.2, 0.3]},
  "ambient": 0.2,
  "lights": [{"name": "key", "type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "cone": 30,
              "intensity": 2, "color": [1, 1, 1], "shadow_bias": 0.05},
             {"name": "fill", "type": "directional", "direction": [1, -1, 0], "intensity": 0.5}],
  "objects": [{"name": "floor", "type": "plane", "scale": [4, 1, 4],
               "material": {"diffuse": [0.8, 0.8, 0.8], "shininess": 10}},
              {"name": "ball", "type": "sphere", "translate": [0, 1, 0], "segments": 16,
               "material": {"diffuse": [1, 0, 0]}}]
})";
    if (!from.empty()) {
        const size_t at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos)
            s.replace(at, from.size(), to);
    }
    return s;
}

Scene scene_of(const std::string& text) {
    SceneReadOptions opts;
    opts.require_assets = false;
    return parse_scene(text, "scene.json", opts);
}

std::string shadow_hash(const std::string& text, size_t light = 0, const std::vector<size_t>& baked = {}) {
    return shadow_inputs_hash(scene_of(text), light, baked);
}

std::string render_hash(const std::string& text, const SceneReads& reads = {}) {
    return render_inputs_hash(scene_of(text), reads);
}

}  // namespace

TEST(SceneHash, TheSameSceneHashesAlikeWhateverItsSpacingAndKeyOrder) {
    const std::string a = scene_text();
    EXPECT_EQ(shadow_hash(a), shadow_hash(a));
    EXPECT_EQ(render_hash(a), render_hash(a));
    const std::string b = scene_text(R"("fov": 40, "near": 0.5)", R"("near":0.5,   "fov":40)");
    EXPECT_EQ(render_hash(a), render_hash(b));
    EXPECT_EQ(shadow_hash(a), shadow_hash(b));
    EXPECT_EQ(shadow_hash(a).size(), render_hash(a).size());
    EXPECT_FALSE(shadow_hash(a).empty());
}

// shadowbake: the light and the casters' geometry, not the camera, the
// image, the ambient, the other lights or any material.
TEST(SceneHash, AShadowReadsTheLightAndTheCastersOnly) {
    const std::string a = shadow_hash(scene_text());
    EXPECT_NE(shadow_hash(scene_text("\"position\": [0, 5, 0]", "\"position\": [0, 6, 0]")), a);
    EXPECT_NE(shadow_hash(scene_text("\"cone\": 30", "\"cone\": 31")), a);
    EXPECT_NE(shadow_hash(scene_text("\"shadow_bias\": 0.05", "\"shadow_bias\": 0.06")), a);
    EXPECT_NE(shadow_hash(scene_text("\"name\": \"key\"", "\"name\": \"sun\"")), a);
    EXPECT_NE(shadow_hash(scene_text("\"translate\": [0, 1, 0]", "\"translate\": [0, 1.5, 0]")), a);
    EXPECT_NE(shadow_hash(scene_text("\"segments\": 16", "\"segments\": 17")), a);
    EXPECT_NE(shadow_hash(scene_text("\"type\": \"sphere\"", "\"type\": \"cube\"")), a);
    // A caster that casts none is no caster.
    EXPECT_NE(shadow_hash(scene_text("\"segments\": 16", "\"segments\": 16, \"casts_shadows\": false")), a);

    EXPECT_EQ(shadow_hash(scene_text("\"fov\": 40", "\"fov\": 60")), a);
    EXPECT_EQ(shadow_hash(scene_text("\"width\": 64", "\"width\": 128")), a);
    EXPECT_EQ(shadow_hash(scene_text("\"ambient\": 0.2", "\"ambient\": 0.3")), a);
    EXPECT_EQ(shadow_hash(scene_text("\"intensity\": 2", "\"intensity\": 3")), a);  // not the shading
    EXPECT_EQ(shadow_hash(scene_text("\"intensity\": 0.5", "\"intensity\": 0.7")), a);  // another light
    EXPECT_EQ(shadow_hash(scene_text("\"diffuse\": [1, 0, 0]", "\"diffuse\": [0, 1, 0]")), a);
    EXPECT_EQ(shadow_hash(scene_text("\"name\": \"ball\"", "\"name\": \"orb\"")), a);
    // Another light's map is another hash.
    EXPECT_NE(shadow_hash(scene_text(), 1), a);
}

// --bake-object: the baked objects' geometry too, as what is baked.
TEST(SceneHash, ABakeReadsTheBakedObjects) {
    const std::string map = shadow_hash(scene_text());
    const std::string floor = shadow_hash(scene_text(), 0, {0});
    EXPECT_NE(floor, map);
    EXPECT_NE(shadow_hash(scene_text(), 0, {1}), floor);
    EXPECT_EQ(shadow_hash(scene_text(), 0, {0}), floor);
    // The floor casts no shadow but is baked: its geometry still counts.
    const std::string no_cast = R"("name": "floor", "casts_shadows": false)";
    const std::string moved = R"("name": "floor", "casts_shadows": false, "translate": [0, -1, 0])";
    EXPECT_NE(shadow_hash(scene_text("\"name\": \"floor\"", no_cast), 0, {0}),
              shadow_hash(scene_text("\"name\": \"floor\"", moved), 0, {0}));
    EXPECT_EQ(shadow_hash(scene_text("\"name\": \"floor\"", no_cast)),
              shadow_hash(scene_text("\"name\": \"floor\"", moved)));
}

// texrender: the whole scene but names and casts_shadows.
TEST(SceneHash, ARenderReadsTheWholeSceneButItsNames) {
    const std::string a = render_hash(scene_text());
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"\"fov\": 40", "\"fov\": 41"},
             {"\"position\": [0, 2, 6]", "\"position\": [0, 2, 7]"},
             {"\"width\": 64", "\"width\": 65"},
             {"\"samples\": 2", "\"samples\": 3"},
             {"\"background\": [0.1, 0.2, 0.3]", "\"background\": [0.1, 0.2, 0.4]"},
             {"\"ambient\": 0.2", "\"ambient\": 0.25"},
             {"\"intensity\": 0.5", "\"intensity\": 0.6"},
             {"\"shininess\": 10", "\"shininess\": 11"},
             {"\"diffuse\": [1, 0, 0]", "\"diffuse\": [1, 0, 0.5]"},
             {"\"scale\": [4, 1, 4]", "\"scale\": [4, 1, 5]"}})
        EXPECT_NE(render_hash(scene_text(from, to)), a) << from << " -> " << to;
    EXPECT_EQ(render_hash(scene_text("\"name\": \"ball\"", "\"name\": \"orb\"")), a);
    EXPECT_EQ(render_hash(scene_text("\"name\": \"key\"", "\"name\": \"sun\"")), a);
    EXPECT_EQ(render_hash(scene_text("\"segments\": 16", "\"segments\": 16, \"casts_shadows\": false")), a);
}

// A cube's views read only near and far of the camera (and its frame when
// they are turned by it); views of their own size not the image's; the
// depth, normal and uv AOVs no material, light nor ambient.
TEST(SceneHash, WhatARenderDoesNotReadDoesNotCount) {
    SceneReads range;
    range.camera = SceneReads::Camera::DepthRange;
    const std::string r = render_hash(scene_text(), range);
    EXPECT_EQ(render_hash(scene_text("\"fov\": 40", "\"fov\": 60"), range), r);
    EXPECT_EQ(render_hash(scene_text("\"look_at\": [0, 0, 0]", "\"look_at\": [1, 0, 0]"), range), r);
    EXPECT_NE(render_hash(scene_text("\"near\": 0.5", "\"near\": 0.6"), range), r);
    EXPECT_NE(render_hash(scene_text("\"far\": 50", "\"far\": 60"), range), r);

    SceneReads frame;
    frame.camera = SceneReads::Camera::DepthRangeAndFrame;
    const std::string f = render_hash(scene_text(), frame);
    EXPECT_EQ(render_hash(scene_text("\"fov\": 40", "\"fov\": 60"), frame), f);
    EXPECT_NE(render_hash(scene_text("\"look_at\": [0, 0, 0]", "\"look_at\": [1, 0, 0]"), frame), f);
    EXPECT_NE(f, r);

    SceneReads sized;
    sized.image_size = false;
    const std::string s = render_hash(scene_text(), sized);
    EXPECT_EQ(render_hash(scene_text("\"width\": 64", "\"width\": 128"), sized), s);
    EXPECT_NE(render_hash(scene_text("\"samples\": 2", "\"samples\": 3"), sized), s);

    SceneReads plain;
    plain.shading = false;
    const std::string p = render_hash(scene_text(), plain);
    EXPECT_EQ(render_hash(scene_text("\"diffuse\": [1, 0, 0]", "\"diffuse\": [0, 1, 0]"), plain), p);
    EXPECT_EQ(render_hash(scene_text("\"ambient\": 0.2", "\"ambient\": 0.3"), plain), p);
    EXPECT_EQ(render_hash(scene_text("\"intensity\": 0.5", "\"intensity\": 0.6"), plain), p);
    EXPECT_NE(render_hash(scene_text("\"translate\": [0, 1, 0]", "\"translate\": [0, 2, 0]"), plain), p);
}
