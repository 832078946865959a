#include "texkit/assets.h"

#include "texkit/envinput.h"
#include "texkit/error.h"

#include <algorithm>

namespace texkit {

SceneAssets::SceneAssets(const Scene& scene, const ColorConfig& config, const AssetOptions& opts)
    : scene_(scene), config_(config), opts_(opts) {
    // (Shadow maps first, then each object's in scene order: the first bad
    // file is the one reported.)
    shadow_ptrs_.assign(scene.lights.size(), nullptr);
    for (size_t li = 0; li < scene.lights.size(); ++li) {
        const std::string& path = scene.lights[li].shadow;
        if (path.empty())
            continue;
        ReadOptions ro;
        ro.threads = opts.threads;
        ro.limits = opts.limits;
        try {
            shadow_maps_.push_back(std::make_unique<ShadowMap>(read_shadow_map(path, config, ro)));
        } catch (const Error& e) {
            throw Error(scene.path, "lights[" + std::to_string(li) + "].shadow: " + e.message());
        }
        shadow_maps_.back()->sampling = opts.sampling;
        any_moments_ = any_moments_ || shadow_maps_.back()->moments;
        shadow_ptrs_[li] = shadow_maps_.back().get();
    }
    for (const SceneObject& o : scene.objects) {
        const SceneMaterial& m = o.material;
        MaterialAssets a;
        a.texture = texture(m.texture, false);
        a.bump = texture(!m.normal_map.empty() ? m.normal_map : m.bump_slopes, true);
        a.environment = environment(m.environment);
        a.shadow_texture = shadow_texture(o);
        materials_.push_back(a);
    }
}

// A material's shadow texture: one channel of visibility, not a depth map;
// a warning when it was baked for another light or object.
const Texture* SceneAssets::shadow_texture(const SceneObject& o) {
    const SceneMaterial& m = o.material;
    if (m.shadow_texture.empty())
        return nullptr;
    const Texture* t = texture(m.shadow_texture, true);
    const OIIO::ImageSpec spec = read_spec(m.shadow_texture);
    if (spec.get_string_attribute("textureformat") == "Shadow" || t->levels[0].nchannels != 1)
        throw Error(scene_.path, m.shadow_texture_path + ": '" + m.shadow_texture +
                                     "' is not a shadow texture (one channel of the light's fraction, from "
                                     "shadowbake --bake-object): a depth map is a light's \"shadow\"");
    const SceneLight& l = scene_.lights[size_t(m.shadow_light)];
    const std::string made_for = spec.get_string_attribute("texkit:light");
    const std::string label = l.name.empty() ? std::to_string(m.shadow_light) : l.name;
    if (!made_for.empty() && made_for != label)
        warnings_.push_back(m.shadow_texture + ": baked for light '" + made_for + "', used for '" + label + "'");
    const std::string object = spec.get_string_attribute("texkit:object");
    if (!object.empty() && !o.name.empty() && object != o.name)
        warnings_.push_back(m.shadow_texture + ": baked for object '" + object + "', used on '" + o.name + "'");
    return t;
}

// Where the scene names an asset (for messages): the JSON path.
std::string SceneAssets::json_path(const std::string& file) const {
    for (const SceneObject& o : scene_.objects) {
        const SceneMaterial& m = o.material;
        for (const std::string* f : {&m.texture, &m.normal_map, &m.bump_slopes, &m.environment, &m.shadow_texture})
            if (*f == file)
                return m.json_path.empty() ? file : m.json_path;
    }
    return file;
}

const Texture* SceneAssets::texture(const std::string& path, bool data) {
    if (path.empty())
        return nullptr;
    const std::string key = (data ? "data:" : "colour:") + path;
    auto it = textures_.find(key);
    if (it != textures_.end())
        return it->second.get();
    auto t = std::make_unique<Texture>();
    ReadOptions ro;
    ro.threads = opts_.threads;
    ro.data = data;
    ro.limits = opts_.limits;
    try {
        t->levels = read_pyramid(path, config_, ro);
    } catch (const Error& e) {
        throw Error(scene_.path, json_path(path) + ": " + e.message());
    }
    const std::string wm = read_spec(path).get_string_attribute("wrapmodes", "periodic,periodic");
    try {
        t->wrap = parse_wrapmodes(wm);
    } catch (const std::exception&) {
        t->wrap = {Wrap::Periodic, Wrap::Periodic};
    }
    const std::string warning = path + ": has no MIP levels, used at level 0 (make them with mipgen)";
    if (t->levels.size() == 1 && t->levels[0].width * t->levels[0].height > 1 &&
        std::find(warnings_.begin(), warnings_.end(), warning) == warnings_.end())
        warnings_.push_back(warning);
    return (textures_[key] = std::move(t)).get();
}

const Environment* SceneAssets::environment(const std::string& path) {
    if (path.empty())
        return nullptr;
    auto it = environments_.find(path);
    if (it != environments_.end())
        return it->second.get();
    ReadOptions ro;
    ro.threads = opts_.threads;
    ro.limits = opts_.limits;
    EnvironmentInput in;
    try {
        in = read_environment(path, "", false, config_, ro);
    } catch (const Error& e) {
        throw Error(scene_.path, json_path(path) + ": " + e.message());
    }
    auto e = std::make_unique<Environment>();
    MipOptions mo;
    mo.filter = FilterKind::Box;
    mo.threads = opts_.threads;
    e->map = std::make_unique<EnvironmentMap>(in.image, in.layout, mo);  // alpha dropped
    e->eye_space = in.layout == EnvLayout::Sphere;
    return (environments_[path] = std::move(e)).get();
}

}  // namespace texkit
