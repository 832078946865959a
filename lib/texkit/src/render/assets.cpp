#include "texkit/render/assets.h"

#include "texkit/io/assetkind.h"
#include "texkit/io/inputs.h"
#include "texkit/io/udim.h"
#include "texkit/env/envconvert.h"

#include "texkit/env/envinput.h"
#include "texkit/core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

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
        a.texture = texture(m.texture, AssetKind::Colour);
        a.bump = !m.normal_map.empty() ? texture(m.normal_map, AssetKind::NormalMap)
                                       : texture(m.bump_slopes, AssetKind::BumpSlopes);
        a.environment = m.physical && m.roughness > 0 ? chain(m.environment) : environment(m.environment);
        if (m.physical)
            irradiance(m.irradiance, a);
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
    const Texture* t = texture(m.shadow_texture, AssetKind::ShadowTexture);
    const ImageSpec& spec = t->header;
    if (spec.get_string_attribute("textureformat") == "Shadow" || t->base().nchannels != 1)
        throw Error(scene_.path, m.shadow_texture_path + ": '" + m.shadow_texture +
                                     "' is not a shadow texture (one channel of the light's fraction, from "
                                     "shadowbake --bake-object): a depth map is a light's \"shadow\"");
    const SceneLight& l = scene_.lights[size_t(m.shadow_light)];
    const std::string made_for = spec.get_string_attribute("texkit:light");
    const std::string label = l.name.empty() ? std::to_string(m.shadow_light) : l.name;
    if (!made_for.empty() && made_for != label)
        warn(m.shadow_texture + ": baked for light '" + made_for + "', used for '" + label + "'");
    const std::string object = spec.get_string_attribute("texkit:object");
    if (!object.empty() && !o.name.empty() && object != o.name)
        warn(m.shadow_texture + ": baked for object '" + object + "', used on '" + o.name + "'");
    return t;
}

// Where the scene names an asset (for messages): the JSON path.
std::string SceneAssets::json_path(const std::string& file) const {
    for (const SceneObject& o : scene_.objects) {
        const SceneMaterial& m = o.material;
        for (const std::string* f :
             {&m.texture, &m.normal_map, &m.bump_slopes, &m.environment, &m.shadow_texture, &m.irradiance})
            if (*f == file)
                return m.json_path.empty() ? file : m.json_path;
    }
    return file;
}

void SceneAssets::warn(const std::string& line) {
    if (std::find(warnings_.begin(), warnings_.end(), line) == warnings_.end())
        warnings_.push_back(line);
}

const Texture* SceneAssets::texture(const std::string& path, AssetKind use) {
    if (path.empty())
        return nullptr;
    const bool data = use != AssetKind::Colour;
    const std::string key = (data ? "data:" : "colour:") + path;
    auto it = textures_.find(key);
    if (it != textures_.end()) {
        check_kind(path, use, *it->second);
        return it->second.get();
    }
    auto t = std::make_unique<Texture>();
    ReadOptions ro;
    ro.threads = opts_.threads;
    ro.data = data;
    ro.limits = opts_.limits;
    try {
        if (is_udim_pattern(path)) {
            read_udim_set(path, ro, *t);
        } else {
            const RunInput file(path, ro);
            t->levels = file.pyramid(config_);
            t->header = file.spec();
        }
    } catch (const Error& e) {
        throw Error(scene_.path, json_path(path) + ": " + e.message());
    }
    const std::string wm = t->header.get_string_attribute("wrapmodes", "periodic,periodic");
    try {
        t->wrap = parse_wrapmodes(wm);
    } catch (const std::exception&) {
        t->wrap = {Wrap::Periodic, Wrap::Periodic};
    }
    if (t->nlevels() == 1 && t->base().width * t->base().height > 1)
        warn(path + ": has no MIP levels, used at level 0 (make them with mipgen)");
    check_kind(path, use, *t);
    return (textures_[key] = std::move(t)).get();
}

// A UDIM set's tiles, each a MIP texture of the first one's size, channels
// and levels; the header is the first tile's.
void SceneAssets::read_udim_set(const std::string& pattern, const ReadOptions& ro, Texture& t) {
    for (const UdimTile& tile : find_udim_tiles(pattern)) {
        const RunInput file(tile.path, ro);
        Pyramid levels = file.pyramid(config_);
        if (!t.udim.empty() && (levels.size() != t.nlevels() || levels[0].width != t.base().width ||
                                levels[0].height != t.base().height || levels[0].nchannels != t.base().nchannels))
            throw Error(tile.path, "is " + std::to_string(levels[0].width) + "x" + std::to_string(levels[0].height) +
                                       " with " + std::to_string(levels[0].nchannels) + " channel(s) and " +
                                       std::to_string(levels.size()) + " level(s), unlike the set's first tile (" +
                                       std::to_string(t.base().width) + "x" + std::to_string(t.base().height) +
                                       ", " + std::to_string(t.base().nchannels) + ", " +
                                       std::to_string(t.nlevels()) + "): make the set with one mipgen run");
        if (t.udim.empty())
            t.header = file.spec();
        t.udim.add(tile.u, tile.v, std::move(levels));
    }
}

// A warning where the file records another kind than its use, or, for a
// normal map that records nothing, where its texels are not normals.
void SceneAssets::check_kind(const std::string& path, AssetKind use, const Texture& t) {
    const ImageSpec& spec = t.header;
    const std::string contradiction = kind_contradiction(path, spec, use);
    if (!contradiction.empty()) {
        warn(contradiction);
        return;
    }
    if (use == AssetKind::NormalMap && recorded_kind(spec).kind == AssetKind::Unknown) {
        const double score = normal_map_score(t.base());
        if (score < 0.75)
            warn(path + ": does not look like a normal map (" + std::to_string(int(score * 100 + 0.5)) +
                 "% of its texels are unit normals facing out): a colour texture? (bumpnormal makes normal maps)");
    }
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
        in = read_environment(path, "", false, config_, ro,
                              "spheremap --input-layout FORM makes a map of it that says");
    } catch (const Error& e) {
        throw Error(scene_.path, json_path(path) + ": " + e.message());
    }
    for (const std::string& w : in.warnings)
        warn(w);
    if (in.layout == EnvLayout::Sphere && in.warnings.empty())  // (one warning a file)
        check_sphere_view(path, in.view);
    auto e = std::make_unique<Environment>();
    MipOptions mo;
    mo.filter = FilterKind::Box;
    mo.threads = opts_.threads;
    e->map = std::make_unique<EnvironmentMap>(in.image, in.layout, mo);  // alpha dropped
    e->eye_space = in.layout == EnvLayout::Sphere;
    return (environments_[path] = std::move(e)).get();
}

// A sphere map holds the environment as seen along one view (its
// texkit:view): used by a camera looking another way, its reflections are
// those of the wrong directions.
void SceneAssets::check_sphere_view(const std::string& path, const std::string& view) {
    ViewFrame made;
    try {
        made = parse_view(view);
    } catch (const Error&) {
        throw Error(scene_.path, json_path(path) + ": '" + path + "' has a texkit:view that is not a view ('" +
                                     view + "')");
    }
    const SceneCamera& c = scene_.camera;
    ViewFrame cam;
    cam.look = c.look_at - c.position;
    cam.up = c.up;
    const double close = std::cos(M_PI / 180);  // a degree
    try {
        const Imath::V3d z0 = made.to_world({0, 0, 1}), z1 = cam.to_world({0, 0, 1});
        const Imath::V3d y0 = made.to_world({0, 1, 0}), y1 = cam.to_world({0, 1, 0});
        if (z0.dot(z1) >= close && y0.dot(y1) >= close)
            return;
    } catch (const Error&) {
        return;  // a degenerate camera is the scene reader's to report
    }
    auto words = [](const Imath::V3d& v) {
        char b[96];
        std::snprintf(b, sizeof b, "%.3g,%.3g,%.3g", v.x, v.y, v.z);
        return std::string(b);
    };
    const Imath::V3d look = cam.look.normalized();
    warn(path + ": a sphere map made for the view " + (view.empty() ? "0,0,-1:0,1,0" : view) +
         ", seen by a camera looking along " + words(look) + ": its reflections will be wrong (make one for "
         "this camera with spheremap --view " + words(look) + ":" + words(cam.up) + ", or --scene)");
}

}  // namespace texkit
