// texrender's scene (issue 5): the JSON file, read strictly. Every error
// names the file and the JSON path of what is wrong, for example
//   scene.json: objects[2].material.texture: no such file 'bricks.tx'
// for a missing key, a wrong type, an unknown key (probably a typo), a
// duplicate key or a missing asset. Asset paths are relative to the scene
// file. man/texrender.5 documents the format with a complete example.
// OBJ files are read by obj.h, leniently: what it forgives is in
// Scene::warnings.
#pragma once

#include "texkit/core/limits.h"
#include "texkit/imaging/sampler.h"

#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>

#include <optional>
#include <string>
#include <vector>

namespace texkit {

class Progress;

struct SceneCamera {
    Imath::V3d position{0, 0, 5}, look_at{0, 0, 0}, up{0, 1, 0};
    bool orthographic = false;
    double fov = 45;     // vertical field of view, degrees (perspective)
    double height = 2;   // world units the image spans vertically (orthographic)
    double near = 0.1, far = 1000;
};

struct SceneImage {
    int width = 640, height = 480;
    Imath::V3f background{0, 0, 0};
    bool has_background = false;  // given: an opaque plate (alpha 1); else nothing (alpha 0)
    int samples = 1;              // n: n x n samples per pixel
};

enum class TextureMode { Modulate, Decal, Replace, Blend };
enum class Shading { Flat, Gouraud, Phong };

struct SceneMaterial {
    Imath::V3f diffuse{0.8f, 0.8f, 0.8f};
    Imath::V3f specular{0, 0, 0};
    double shininess = 32;
    std::string texture;  // resolved path, "" = none
    std::string texture_path;  // the JSON path, for messages
    std::string json_path;     // the material's ("objects[2].material", or the OBJ's file)
    TextureMode mode = TextureMode::Modulate;
    // Alpha testing (OpenGL's GL_ALPHA_TEST, GL_GREATER): a fragment whose
    // texture alpha is not above this is not drawn at all (no colour, no
    // depth), as foliage and fences are cut out; < 0: none.
    double alpha_test = -1;
    // The filter of this material's textures (colour, bump, shadow
    // texture), over texrender's --sampling: "ewa" for a floor seen at a
    // grazing angle, "nearest" for pixel art. None: --sampling's.
    std::optional<SampleMode> sampling;
    Imath::V3f blend_color{1, 1, 1};
    Shading shading = Shading::Gouraud;
    // Environment reflection (12.1.1, 12.1.4-5): a sphere map (looked up in
    // eye space, as GL_SPHERE_MAP) or a cube or lat-long map (world space),
    // composited by weight: C = (1 - r) C + r E.
    std::string environment;
    double reflectivity = 0;
    // Rough materials lit by their environment (issue 23, the split sum):
    // the reflection is the environment's GGX chain (spheremap --prefilter
    // ggx) at this perceptual roughness, or the footprint's level if that
    // is coarser, weighted by F0 A + B (the DFG table); diffuse light is the
    // albedo times the irradiance of an irradiance map or SH file
    // (spheremap --prefilter lambert, --sh). physical: any of roughness,
    // specular_color and irradiance given (then no reflectivity).
    bool physical = false;
    double roughness = 0;
    Imath::V3f specular_color{0.04f, 0.04f, 0.04f};  // F0
    std::string irradiance;
    // Bump mapping (12.1.3): a tangent-space normal map, or bumpnormal's
    // slopes (b_s, b_t), with a scale.
    std::string normal_map;
    std::string bump_slopes;
    double bump_scale = 1;
    // A shadow texture (12.1.2, shadowbake --bake-object): the fraction of
    // lights[shadow_light] that reaches each texel's surface point; it
    // modulates that light's diffuse and specular light, not the ambient.
    std::string shadow_texture;
    std::string shadow_texture_path;  // the JSON path, for messages
    int shadow_light = -1;
};

struct SceneLight {
    std::string name;  // optional, unique (shadowbake --light, shadow_light)
    enum class Kind { Point, Directional, Spot } kind = Kind::Directional;
    Imath::V3d position{0, 10, 0};
    Imath::V3d direction{0, -1, 0};  // toward which the light shines
    Imath::V3f color{1, 1, 1};
    double intensity = 1;
    double cone = 30;     // spot: half-angle, degrees
    double falloff = 0;   // spot: exponent of cos toward the edge
    // A shadow map (textureformat "Shadow": depth along the light's view
    // axis, worldtocamera and worldtoscreen), "" for none.
    std::string shadow;
    double shadow_bias = 0.02;
    // The radius of the percentage-closer filter, in shadow-map texels: 0
    // is the 2x2 bilinear PCF; r > 0 averages it over a square of 2r
    // texels a side (soft edges, as shadowbake --softness).
    double shadow_softness = 0;
};

struct SceneObject {
    std::string name;
    // (An "obj" object is read into one Triangles object per MTL material.)
    enum class Kind { Plane, Cube, Sphere, Triangles, Obj } kind = Kind::Plane;
    Imath::M44d transform;  // object -> world
    SceneMaterial material;
    Imath::V2d repeat{1, 1};  // texture coordinates scale
    int segments = 32;        // sphere tessellation
    bool casts_shadows = true;  // drawn into shadow maps (shadowbake)
    // Triangles: three positions a triangle, and optional (s, t, q) each.
    std::vector<Imath::V3d> positions;
    std::vector<Imath::V3d> stq;
    std::vector<Imath::V3d> normals;  // optional, one per position (OBJ)
    // Optional, one per position: the diffuse colour at each corner, in
    // place of the material's (an OBJ's vertex colours).
    std::vector<Imath::V3f> colors;
    // While reading: an "obj" object's file, its JSON path, and whether the
    // scene gave a material (then the MTL's are not used) with a diffuse
    // colour (then neither are vertex colours).
    std::string obj_file, obj_json_path;
    bool obj_keep_material = false, obj_keep_diffuse = false;
    // Its "maps": a map name of its MTL, and the file (from the scene's
    // folder) used in its place (ObjOptions::maps).
    std::vector<std::pair<std::string, std::string>> obj_maps;
};

struct Scene {
    std::string path;
    SceneCamera camera;
    SceneImage image;
    Imath::V3f ambient{0.1f, 0.1f, 0.1f};
    std::vector<SceneLight> lights;
    std::vector<SceneObject> objects;
    std::vector<std::string> mtl_files;  // the OBJs' material libraries that were read
    // What was read leniently, one line each ("FILE: what"): an OBJ's
    // missing MTL or material, maps found elsewhere or nowhere, skipped lines
    // and points (obj.h). The renderer passes them on as warnings.
    std::vector<std::string> warnings;
};

// Every file a scene reads: the scene itself, then its textures, normal
// maps, slopes, environments, shadow maps and OBJ files (for depfiles).
std::vector<std::string> scene_files(const Scene& scene);

// The light that name names, by its name or its index in lights (-1: none).
int find_light(const std::vector<SceneLight>& lights, const std::string& name);

// What a light or an object of the scene can be called, for the messages
// about a name that is none (did_you_mean()): each light's name (its index
// when it has none), each object's name once, in the scene's order.
std::vector<std::string> light_names(const std::vector<SceneLight>& lights);
std::vector<std::string> object_names(const Scene& scene);
// "no object is named 'flor' in scene.json (did you mean 'floor'?)", or
// with the names it has when none is near.
std::string no_object_named(const Scene& scene, const std::string& name);

// The files a scene's geometry reads: the scene and its OBJ files (what
// shadowbake depends on: textures and shadow maps do not change a shadow).
std::vector<std::string> scene_geometry_files(const Scene& scene);

struct SceneReadOptions {
    // Whether every asset the scene names (textures, maps, shadow maps) must
    // exist; shadowbake reads only geometry, and makes the maps a scene names.
    bool require_assets = true;
    // Reports the reading of big OBJ files (null: nothing).
    Progress* progress = nullptr;
    // Scene size and depth, OBJ faces and lines (the image limits are the
    // asset readers').
    Limits limits;
    // The OBJ reader's threads (--threads; 0: every core).
    int threads = 0;
};

// Reads and checks a scene file. Throws Error(path, "JSONPATH: what").
Scene load_scene(const std::string& path, const SceneReadOptions& opts = {});
// The same from text (path names it in messages and anchors assets).
Scene parse_scene(const std::string& text, const std::string& path, const SceneReadOptions& opts = {});

}  // namespace texkit
