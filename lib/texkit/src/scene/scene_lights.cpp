// A scene's camera, image and lights (scene.h), and the light a name names.
#include "scene_json.h"

#include "texkit/env/envmap.h"  // files_of_name
#include "texkit/sys/files.h"

#include <cstdlib>

namespace texkit {

namespace scene_detail {

namespace {

const std::pair<SceneLight::Kind, const char*> kLights[] = {{SceneLight::Kind::Point, "point"},
                                                             {SceneLight::Kind::Directional, "directional"},
                                                             {SceneLight::Kind::Spot, "spot"}};
const std::pair<bool, const char*> kProjections[] = {{false, "perspective"}, {true, "orthographic"}};

// One light; before: the lights read before it (a name is unique).
SceneLight read_light(Node l, const std::string& dir, bool require_assets, const std::vector<SceneLight>& before) {
    SceneLight L;
    if (!l.has("type"))
        l.missing("type", "missing (required): point, directional or spot");
    L.kind = l.word("type", L.kind, kLights);
    L.position = l.vec3("position", L.position);
    L.direction = l.vec3("direction", L.direction);
    if (L.kind != SceneLight::Kind::Point && L.direction.length() == 0)
        l.fail("must not be zero", "direction");
    L.color = l.color("color", L.color);
    L.intensity = l.number("intensity", L.intensity, 0, 1e12);
    L.cone = l.number("cone", L.cone, 0, 90);
    L.falloff = l.number("falloff", L.falloff, 0, 1e4);
    const std::string sh = l.string("shadow", "");
    if (!sh.empty()) {
        L.shadow = sh[0] == '/' ? sh : dir + sh;
        // A point light's map may be six files named by a %.
        const std::vector<std::string> files =
            files_of_name(L.shadow);
        for (const std::string& f : files)
            if (require_assets && !named_file_problem(f).empty())
                l.fail(named_file_problem(f) + (f == L.shadow ? "" : " (a face of '" + L.shadow + "')"),
                       "shadow");
    }
    L.shadow_bias = l.number("shadow_bias", L.shadow_bias, 0, 1e12);
    L.shadow_softness = l.number("shadow_softness", L.shadow_softness, 0, 64);
    L.name = l.string("name", "");
    for (const SceneLight& other : before)
        if (!L.name.empty() && other.name == L.name)
            l.fail("'" + L.name + "' names another light too", "name");
    l.check_done();
    return L;
}

}  // namespace

SceneCamera read_camera(Node c) {
    SceneCamera camera;
    camera.position = c.vec3("position", camera.position);
    camera.look_at = c.vec3("look_at", camera.look_at);
    camera.up = c.vec3("up", camera.up);
    camera.orthographic = c.word("projection", false, kProjections);
    camera.fov = c.number("fov", camera.fov, 0.01, 179.9);
    camera.height = c.number("height", camera.height, 1e-9, 1e12);
    camera.near = c.number("near", camera.near, 1e-9, 1e12);
    camera.far = c.number("far", camera.far, 1e-9, 1e15);
    if (camera.far <= camera.near)
        c.fail("must be greater than near", "far");
    const Imath::V3d view = camera.look_at - camera.position;
    if (!std::isfinite(view.length()) || !std::isfinite(view.cross(camera.up).length()))
        c.fail("is too far from the camera's position (the view direction overflows)", "look_at");
    if (view.length() == 0)
        c.fail("is the camera's position", "look_at");
    if ((camera.look_at - camera.position).cross(camera.up).length() < 1e-12)
        c.fail("is parallel to the viewing direction", "up");
    c.check_done();
    return camera;
}

SceneImage read_image(Node i) {
    SceneImage image;
    image.width = i.integer("width", image.width, 1, 65536);
    image.height = i.integer("height", image.height, 1, 65536);
    image.has_background = i.has("background");
    image.background = i.color("background", image.background);
    image.samples = i.integer("samples", image.samples, 1, 16);
    i.check_done();
    return image;
}

std::vector<SceneLight> read_lights(Node& n, const std::string& dir, const std::string& file,
                                    bool require_assets) {
    std::vector<SceneLight> lights;
    if (!n.has("lights"))
        return lights;
    const json& ls = n.at("lights");
    if (!ls.is_array())
        n.fail("must be an array", "lights");
    for (size_t k = 0; k < ls.size(); ++k)
        lights.push_back(read_light(Node(ls[k], "lights[" + std::to_string(k) + "]", file), dir, require_assets,
                                    lights));
    return lights;
}

}  // namespace scene_detail

int find_light(const std::vector<SceneLight>& lights, const std::string& name) {
    for (size_t i = 0; i < lights.size(); ++i)
        if (lights[i].name == name)
            return int(i);
    char* end = nullptr;
    const long k = std::strtol(name.c_str(), &end, 10);
    if (!name.empty() && *end == 0 && k >= 0 && size_t(k) < lights.size())
        return int(k);
    return -1;
}

}  // namespace texkit
