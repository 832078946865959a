// Reading a scene (scene.h): the JSON read strictly (scene_json.h), then its
// camera, image and lights (scene_lights.cpp) and its objects
// (scene_objects.cpp), in that order: the objects may name the lights.
#include "texkit/scene/scene.h"

#include "scene_json.h"

#include "texkit/sys/files.h"

namespace texkit {

namespace {

using scene_detail::json;
using scene_detail::Node;

// The scene's text as its JSON object: UTF-8 without a byte-order mark,
// without duplicate keys, nested no deeper than max_depth.
json read_root(const std::string& text, const std::string& file, int64_t max_depth) {
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
        throw Error(file, "starts with a byte-order mark, which JSON (RFC 8259) does not allow: save it as UTF-8 "
                          "without a BOM");
    json root = scene_detail::parse_strict(text, file, max_depth);
    if (!root.is_object())
        throw Error(file, "the scene must be a JSON object");
    return root;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& file, const SceneReadOptions& opts) {
    const json root = read_root(text, file, opts.limits.max_json_depth);
    Scene sc;
    sc.path = file;
    const std::string dir = folder_prefix(file);
    Node n(root, "", file);
    if (n.has("camera"))
        sc.camera = scene_detail::read_camera(Node(n.at("camera"), "camera", file));
    if (n.has("image"))
        sc.image = scene_detail::read_image(Node(n.at("image"), "image", file));
    sc.ambient = n.color("ambient", sc.ambient);
    sc.lights = scene_detail::read_lights(n, dir, file, opts.require_assets);
    scene_detail::read_objects(n, dir, file, opts, sc);
    n.check_done();
    return sc;
}

Scene load_scene(const std::string& path, const SceneReadOptions& opts) {
    return parse_scene(read_bounded(path, uint64_t(opts.limits.max_scene_bytes), "scene-mib"), path, opts);
}

}  // namespace texkit
