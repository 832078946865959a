#include "texkit/io/assetkind.h"

#include <algorithm>
#include <cmath>

namespace texkit {

RecordedKind recorded_kind(const ImageSpec& spec) {
    auto attr = [&](const char* name) { return std::string(spec.get_string_attribute(name)); };
    const std::string tf = attr("textureformat"), kind = attr("texkit:kind"), env = attr("texkit:envmap");
    if (tf == "Shadow")
        return {AssetKind::ShadowMap, "textureformat=Shadow"};
    if (!env.empty())
        return {AssetKind::Environment, "texkit:envmap=" + env};
    if (tf == "LatLong Environment" || tf == "CubeFace Environment")
        return {AssetKind::Environment, "textureformat=" + tf};
    if (kind == "normal" || attr("texkit:normalmap") == "1")
        return {AssetKind::NormalMap, kind.empty() ? "texkit:normalmap=1" : "texkit:kind=normal"};
    if (kind == "slopes")
        return {AssetKind::BumpSlopes, "texkit:kind=slopes"};
    if (kind == "height")
        return {AssetKind::Height, "texkit:kind=height"};
    if (!attr("texkit:light").empty() && spec.nchannels == 1)
        return {AssetKind::ShadowTexture, "texkit:light=" + attr("texkit:light")};
    return {};
}

std::string kind_words(AssetKind kind) {
    switch (kind) {
    case AssetKind::Unknown: return "a file of no recorded kind";
    case AssetKind::Colour: return "a colour texture";
    case AssetKind::NormalMap: return "a normal map";
    case AssetKind::BumpSlopes: return "a slope texture";
    case AssetKind::Height: return "a height field";
    case AssetKind::Environment: return "an environment map";
    case AssetKind::ShadowMap: return "a shadow map";
    case AssetKind::ShadowTexture: return "a shadow texture";
    }
    return "";
}

std::string kind_contradiction(const std::string& path, const ImageSpec& spec, AssetKind use) {
    const RecordedKind k = recorded_kind(spec);
    if (k.kind == AssetKind::Unknown || k.kind == use)
        return "";
    return path + ": is " + kind_words(k.kind) + " (" + k.evidence + "), used as " + kind_words(use);
}

double normal_map_score(const Image& level) {
    if (level.nchannels < 3 || level.width < 1 || level.height < 1)
        return 0;
    const int nx = std::min(level.width, 32), ny = std::min(level.height, 32);
    int good = 0;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int x = int((int64_t(i) * 2 + 1) * level.width / (2 * nx));
            const int y = int((int64_t(j) * 2 + 1) * level.height / (2 * ny));
            const float* p = level.at(x, y);
            const double a = 2.0 * p[0] - 1, b = 2.0 * p[1] - 1, c = 2.0 * p[2] - 1;
            const double len = std::sqrt(a * a + b * b + c * c);
            good += c > 0 && std::abs(len - 1) < 0.25;
        }
    return double(good) / (nx * ny);
}

}  // namespace texkit
