#include "helpers.h"

#include "texkit/core/error.h"
#include "texkit/scene/scene.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace texkit;

namespace {

// The message parse_scene throws for text, or "" when it does not throw.
std::string error_of(const std::string& text) {
    try {
        parse_scene(text, "s.json");
    } catch (const Error& e) {
        return e.message();
    }
    return "";
}

}  // namespace

TEST(Scene, ReadsAWholeScene) {
    const Scene s = parse_scene(R"({
      "camera": {"position": [0, 1, 5], "look_at": [0, 0, 0], "fov": 60},
      "image": {"width": 32, "height": 16, "samples": 2, "background": [0.1, 0.2, 0.3]},
      "ambient": 0.25,
      "lights": [{"type": "point", "position": [1, 2, 3], "intensity": 2}],
      "objects": [{"type": "plane", "name": "floor", "scale": [4, 1, 4],
                   "material": {"diffuse": [1, 0.5, 0.25], "mode": "decal"}},
                  {"type": "triangles", "positions": [[0,0,0],[1,0,0],[1,1,0]],
                   "stq": [[0,0,1],[1,0,1],[1,1,1]]}]})",
                                "dir/s.json");
    EXPECT_EQ(s.image.width, 32);
    EXPECT_EQ(s.image.samples, 2);
    EXPECT_DOUBLE_EQ(s.camera.fov, 60);
    EXPECT_FLOAT_EQ(s.ambient.y, 0.25f);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].kind, SceneLight::Kind::Point);
    ASSERT_EQ(s.objects.size(), 2u);
    EXPECT_EQ(s.objects[0].name, "floor");
    EXPECT_EQ(s.objects[0].material.mode, TextureMode::Decal);
    EXPECT_EQ(s.objects[1].positions.size(), 3u);
    // scale applies to object points: (0.5, 0, 0) -> (2, 0, 0).
    Imath::V3d p;
    s.objects[0].transform.multVecMatrix(Imath::V3d(0.5, 0, 0), p);
    EXPECT_NEAR(p.x, 2.0, 1e-12);
}

TEST(Scene, ErrorsNameTheJsonPath) {
    EXPECT_EQ(error_of(R"({"objects": [{"type": "plane"}, {"type": "plane", "material": {"textur": "a.tx"}}]})"),
              "s.json: objects[1].material.textur: unknown key (did you mean 'texture'?)");
    EXPECT_EQ(error_of(R"({"objects": [{"type": "plane", "material": {"texture": "nosuch.tx"}}]})"),
              "s.json: objects[0].material.texture: no such file 'nosuch.tx'");
    EXPECT_EQ(error_of(R"({"objects": [{"type": "plane", "scale": "big"}]})"),
              "s.json: objects[0].scale: must be an array of 3 numbers");
    EXPECT_EQ(error_of(R"({"image": {"width": "wide"}, "objects": []})"),
              "s.json: image.width: must be an integer, not string");
    EXPECT_EQ(error_of(R"({"camera": {"fov": 30, "fov": 40}, "objects": []})"),
              "s.json: camera.fov: duplicate key");
    EXPECT_EQ(error_of(R"({"objects": [{"type": "plane"}, {"type": "cone"}]})"),
              "s.json: objects[1].type: 'cone' is not one of plane, cube, sphere, triangles, obj");
    EXPECT_EQ(error_of(R"({"objects": [{"name": "x"}]})"),
              "s.json: objects[0].type: missing (required): plane, cube, sphere, triangles or obj");
    EXPECT_EQ(error_of(R"({"camera": {}})"), "s.json: objects: missing (required)");
    EXPECT_EQ(error_of(R"({"lights": [{"type": "spot", "direction": [0, 0, 0]}], "objects": []})"),
              "s.json: lights[0].direction: must not be zero");
    EXPECT_NE(error_of("{\"objects\": [}").find("s.json: not JSON"), std::string::npos);
    EXPECT_EQ(error_of(R"({"objects": [], "extra": 1})"), "s.json: extra: unknown key (a typo? the keys here: ambient, camera, image, lights, objects)");
    EXPECT_EQ(error_of(R"({"objects": [{"type": "obj", "file": "/"}]})"),
              "s.json: objects[0].file: '/' is a folder, not a file");
}

// JSON has one number type: a number without a fractional part is an
// integer wherever one is wanted (issue 11).
TEST(Scene, IntegersMayBeWrittenAsWholeNumbers) {
    const Scene s = parse_scene(R"({"image": {"width": 800.0, "height": 6e2, "samples": 2.0},
      "lights": [{"type": "point"}, {"type": "point"}],
      "objects": [{"type": "sphere", "segments": 12.0}]})",
                                "s.json");
    EXPECT_EQ(s.image.width, 800);
    EXPECT_EQ(s.image.height, 600);
    EXPECT_EQ(s.image.samples, 2);
    EXPECT_EQ(s.objects[0].segments, 12);
    EXPECT_EQ(error_of(R"({"image": {"width": 800.5}, "objects": []})"),
              "s.json: image.width: must be an integer, not 800.5");
    EXPECT_EQ(error_of(R"({"image": {"height": 800.0000001}, "objects": []})"),
              "s.json: image.height: must be an integer, not 800.0000001");
    EXPECT_EQ(error_of(R"({"image": {"samples": 17.0}, "objects": []})"),
              "s.json: image.samples: must be between 1 and 16, not 17");
    EXPECT_EQ(error_of(R"({"image": {"width": 1e300}, "objects": []})"),
              "s.json: image.width: must be between 1 and 65536, not 1e+300");
    EXPECT_EQ(error_of(R"({"image": {"width": true}, "objects": []})"),
              "s.json: image.width: must be an integer, not boolean");
}

TEST(Scene, ObjMapsAreFileNamesOfObjObjectsOnly) {
    EXPECT_EQ(error_of(R"({"objects": [{"type": "plane", "maps": {"a.jpg": "a.tx"}}]})"),
              "s.json: objects[0].maps: unknown key (a typo? the keys here: casts_shadows, material, matrix, name, "
              "repeat, rotate, scale, segments, translate, type)");
    const std::string d = texkit_test::scratch("scene_obj_maps") + "/";
    std::ofstream(d + "m.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n";
    std::ofstream(d + "a.tx") << "x";
    auto read = [&](const std::string& maps) {
        return parse_scene(R"({"objects": [{"type": "obj", "file": "m.obj", "maps": )" + maps + "}]}", d + "s.json");
    };
    auto error_of_maps = [&](const std::string& maps) {
        try {
            read(maps);
        } catch (const Error& e) {
            return e.message();
        }
        return std::string();
    };
    EXPECT_EQ(error_of_maps(R"(["a.tx"])"),
              d + "s.json: objects[0].maps: must be an object of file names: {\"name in the MTL\": \"file\"}");
    EXPECT_EQ(error_of_maps(R"({"a.jpg": 1})"), d + "s.json: objects[0].maps.a.jpg: must be a file name (a string)");
    EXPECT_EQ(error_of_maps(R"({"a.jpg": "gone.tx"})"),
              d + "s.json: objects[0].maps.a.jpg: no such file '" + d + "gone.tx'");
    const Scene s = read(R"({"a.jpg": "a.tx"})");  // (the mesh has no MTL: a warning, not an error)
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0], d + "m.obj: maps 'a.jpg' of the scene name no map of its MTL materials");
}
