// A physical material's environment assets (assets.h, issue 23): a GGX
// chain read with its own levels, and an irradiance map or SH file.
#include "texkit/render/assets.h"

#include "texkit/core/error.h"
#include "texkit/env/envmap.h"
#include "texkit/sys/files.h"

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace texkit {

namespace {

// "0, 0.25, 0.5" (how a float array reads, and how a TIFF's description
// carries it) -> the numbers; empty when there are none.
std::vector<double> numbers_of(const std::string& text) {
    std::vector<double> v;
    const char* p = text.c_str();
    while (*p) {
        char* end = nullptr;
        const double x = std::strtod(p, &end);
        if (end == p) {
            ++p;
            continue;
        }
        v.push_back(x);
        p = end;
    }
    return v;
}

EnvLayout chain_layout(const ImageSpec& spec, bool six) {
    if (six)
        return EnvLayout::Cube;
    const std::string e = spec.get_string_attribute("texkit:envmap");
    if (e == "cube" || spec.get_string_attribute("textureformat") == "CubeFace Environment")
        return EnvLayout::Cube;
    if (e == "sphere")
        return EnvLayout::Sphere;
    return EnvLayout::LatLong;
}

// Six face pyramids as the levels of one cube strip each.
Pyramid stacked_faces(const std::vector<Pyramid>& faces, size_t levels) {
    Pyramid out;
    for (size_t k = 0; k < levels; ++k) {
        const Image& f0 = faces[0][k];
        Image strip = Image::uninitialized(f0.width, 6 * f0.height, f0.nchannels);
        strip.channelnames = f0.channelnames;
        for (int f = 0; f < 6; ++f) {
            const Image& face = faces[size_t(f)][k];
            if (face.width != f0.width || face.height != f0.height || face.nchannels != f0.nchannels ||
                face.width != face.height)
                throw Error("", "its six faces are not square levels of one size and channel count");
            std::copy(face.pixels.begin(), face.pixels.end(), strip.row(f * f0.height));
        }
        out.push_back(std::move(strip));
    }
    return out;
}

}  // namespace

const Environment* SceneAssets::chain(const std::string& path) {
    if (path.empty())
        return nullptr;
    auto it = chains_.find(path);
    if (it != chains_.end())
        return it->second.get();
    const std::vector<std::string> files = files_of_name(path);
    auto e = std::make_unique<Environment>();
    ReadOptions ro;
    ro.threads = opts_.threads;
    ro.limits = opts_.limits;
    std::vector<Pyramid> pyramids;
    ImageSpec spec;
    try {
        spec = read_spec(files[0]);
        for (const std::string& f : files)
            pyramids.push_back(read_pyramid(f, config_, ro));
    } catch (const Error& err) {
        throw Error(scene_.path, json_path(path) + ": " + err.message());
    }
    const ParamValue* r = spec.find_attribute("texkit:roughness");
    e->roughness = r ? numbers_of(r->get_string(4096)) : std::vector<double>();
    for (const Pyramid& p : pyramids)
        if (e->roughness.empty() || e->roughness[0] != 0 || p.size() < e->roughness.size())
            throw Error(scene_.path, json_path(path) + ": '" + path +
                                         "' is not a GGX chain (no texkit:roughness for its levels): make one "
                                         "with spheremap --prefilter ggx, or give the material roughness 0");
    const bool six = files.size() == 6;
    const EnvLayout layout = chain_layout(spec, six);
    try {
        Pyramid levels = six ? stacked_faces(pyramids, e->roughness.size()) : std::move(pyramids[0]);
        levels.resize(e->roughness.size());  // (a strip's box means past its 1x6 level are not the chain's)
        e->map = std::make_unique<EnvironmentMap>(EnvironmentMap::with_levels(std::move(levels), layout));
    } catch (const Error& err) {
        throw Error(scene_.path, json_path(path) + ": '" + path + "': " + err.message());
    }
    e->eye_space = layout == EnvLayout::Sphere;
    return (chains_[path] = std::move(e)).get();
}

void SceneAssets::irradiance(const std::string& path, MaterialAssets& a) {
    if (path.empty())
        return;
    if (extension_of(path) == "json")
        a.sh = sh_file(path);
    else
        a.irradiance = environment(path);
}

// spheremap --sh's JSON: its "channels" and the 9 rows of "coefficients".
const SphericalHarmonics9* SceneAssets::sh_file(const std::string& path) {
    auto it = sh_.find(path);
    if (it != sh_.end())
        return it->second.get();
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    std::unique_ptr<SphericalHarmonics9> sh;
    try {
        sh = std::make_unique<SphericalHarmonics9>(parse_sh9_json(text));
    } catch (const Error& e) {
        throw Error(scene_.path, json_path(path) + ": '" + path + "' is " + e.message());
    }
    return (sh_[path] = std::move(sh)).get();
}

}  // namespace texkit
