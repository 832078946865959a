// The assets stage of the rendering pipeline: every texture, normal map,
// slope texture, environment and shadow map that a scene names, each read
// once, before any geometry. A file that fails to read is an Error naming
// the scene and the JSON path that named the file, for example
//   scene.json: objects[1].material: bricks.tx: not a MIP texture ...
#pragma once

#include "texkit/io/assetkind.h"

#include "texkit/imaging/color.h"
#include "texkit/env/envsample.h"
#include "texkit/env/prefilter.h"
#include "texkit/io/imageio.h"
#include "texkit/imaging/mipmap.h"
#include "texkit/imaging/sampler.h"
#include "texkit/scene/scene.h"
#include "texkit/shadow/shadowmap.h"
#include "texkit/imaging/wrap.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace texkit {

// A MIP texture (every level of mipgen's file, linear), its wrap modes and
// its file's header (what it records: its kind, a shadow texture's light).
// A UDIM set (io/udim.h) holds its tiles' pyramids instead, and its first
// tile's header.
struct Texture {
    Pyramid levels;      // one file's (empty for a UDIM set)
    UdimPyramids udim;   // a UDIM set's tiles (empty for one file)
    WrapModes wrap;
    ImageSpec header;
    const Image& base() const { return udim.empty() ? levels[0] : udim.first()[0]; }
    size_t nlevels() const { return udim.empty() ? levels.size() : udim.first().size(); }
    // sampler.h's lookup of the file or of the set.
    float sample(float s, float t, const Footprint& fp, const SampleOptions& o, float* out) const {
        return udim.empty() ? texkit::sample(levels, s, t, fp, o, out) : texkit::sample(udim, s, t, fp, o, out);
    }
};

// An environment map and how it is looked up: a sphere map with eye-space
// directions (as GL_SPHERE_MAP), cube and lat-long maps with world ones.
struct Environment {
    std::unique_ptr<EnvironmentMap> map;
    bool eye_space = false;
    // A GGX chain's (spheremap --prefilter ggx): the roughness of each of
    // map's levels, which are the file's; empty for a mirror map, whose
    // levels are box-filtered here.
    std::vector<double> roughness;
};

// What one object's material reads (null: none).
struct MaterialAssets {
    const Texture* texture = nullptr;
    const Texture* bump = nullptr;  // normal map or slopes, read as data
    const Environment* environment = nullptr;
    const Texture* shadow_texture = nullptr;  // one channel of data
    // A physical material's diffuse light (scene.h): an irradiance map, or
    // spherical harmonics (prefilter.h).
    const Environment* irradiance = nullptr;
    const SphericalHarmonics9* sh = nullptr;
};

struct AssetOptions {
    int threads = 0;
    Limits limits;
    SampleMode sampling = SampleMode::Trilinear;  // how moment maps are filtered
};

class SceneAssets {
public:
    // Reads what every object and light of the scene names.
    SceneAssets(const Scene& scene, const ColorConfig& config, const AssetOptions& opts);

    // The assets of scene.objects[i].
    const MaterialAssets& material(size_t object) const { return materials_[object]; }
    // The shadow map of scene.lights[i] (null: none), and whether any has one.
    const std::vector<const ShadowMap*>& shadows() const { return shadow_ptrs_; }
    bool any_shadow() const { return !shadow_maps_.empty(); }
    bool any_moments() const { return any_moments_; }
    // One line each: a texture used without MIP levels, a file whose
    // recorded kind is not its use (assetkind.h), a guessed environment
    // form, a sphere map made for another view, a shadow texture baked for
    // another light or object.
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    const Texture* texture(const std::string& path, AssetKind use);
    void check_kind(const std::string& path, AssetKind use, const Texture& t);
    void read_udim_set(const std::string& pattern, const ReadOptions& ro, Texture& t);
    void check_sphere_view(const std::string& path, const std::string& view);
    void warn(const std::string& line);
    const Environment* environment(const std::string& path);
    // ibl_assets.cpp: a GGX chain with its levels, an irradiance map or SH file.
    const Environment* chain(const std::string& path);
    void irradiance(const std::string& path, MaterialAssets& a);
    const SphericalHarmonics9* sh_file(const std::string& path);
    const Texture* shadow_texture(const SceneObject& o);
    std::string json_path(const std::string& file) const;

    const Scene& scene_;
    const ColorConfig& config_;
    AssetOptions opts_;
    std::map<std::string, std::unique_ptr<Texture>> textures_;
    std::map<std::string, std::unique_ptr<Environment>> environments_, chains_;
    std::map<std::string, std::unique_ptr<SphericalHarmonics9>> sh_;
    std::vector<std::unique_ptr<ShadowMap>> shadow_maps_;
    std::vector<const ShadowMap*> shadow_ptrs_;
    std::vector<MaterialAssets> materials_;
    std::vector<std::string> warnings_;
    bool any_moments_ = false;
};

}  // namespace texkit
