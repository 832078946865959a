#include "mipgen_kind.h"

#include "texkit/io/assetkind.h"
#include "texkit/core/error.h"
#include "texkit/io/imageio.h"
#include "texkit/core/strutil.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>

namespace texkit {

namespace {

// A cube's layout: one W x 6W image, faces +X, -X, +Y, -Y, +Z, -Z from the
// top (OpenEXR's, spheremap's and exrenvmap's), or one face of six.
bool is_cube_strip(int w, int h) { return w > 0 && int64_t(h) == 6 * int64_t(w); }

// The layout an environment records: textureformat (OpenEXR's envmap
// attribute reads as it), else texkit:envmap. "" for none.
std::string recorded_env(const ImageSpec& spec) {
    const std::string tf = spec.get_string_attribute("textureformat");
    if (tf == "LatLong Environment")
        return "latlong";
    if (tf == "CubeFace Environment")
        return "cube";
    const std::string e = spec.get_string_attribute("texkit:envmap");
    return e == "latlong" || e == "cube" || e == "sphere" ? e : "";
}

// A depth shadow map's texels are depths (and its empty ones infinitely
// far, by design): averaged they mean nothing, and no --fixnan repairs
// them.
void refuse_shadow_map(const MipgenOptions& o, const RunInput& in) {
    const RecordedKind& k = in.kind();
    if (k.kind != AssetKind::ShadowMap)
        return;
    throw Error(o.input, "is a depth shadow map (" + k.evidence +
                             "), not a texture to MIP-map: its levels would average depths, and its "
                             "empty texels are infinitely far by design, not values to --fixnan; "
                             "texrender reads it as it is, and shadowbake --kind moments bakes a "
                             "shadow map that filters");
}

}  // namespace

void settle_input_kind(MipgenOptions& o, const RunInput& in, const Log& log) {
    const ImageSpec& spec = in.spec();
    refuse_shadow_map(o, in);
    const std::string recorded = recorded_env(spec);
    if (o.env.empty())
        o.env = recorded;
    else if (!recorded.empty() && recorded != o.env)
        log.warn(o.input + ": records an environment of layout " + recorded + ", made as " + o.env +
                 " (--env" + (o.env == "cube" ? "cube" : "latl") + ")");
    if (o.env == "cube" && spec.width != spec.height && !is_cube_strip(spec.width, spec.height))
        throw Error(o.input, "is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                                 ": a cube map is one W x 6W image, faces +X, -X, +Y, -Y, +Z, -Z "
                                 "from the top (spheremap --layout cube), or one face of six");
    if (o.env == "cube" && o.resize != ResizeMode::None)
        throw UsageError("--resize", "would stretch a cube map's strip of six faces; size its faces "
                                     "with spheremap --size");
    if (o.env == "latlong" && int64_t(spec.width) != 2 * int64_t(spec.height))
        log.warn(o.input + ": is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                 ", not the 2:1 of a lat-long map");
    // Longitude goes round; latitude stops at the poles; faces meet at
    // edges a texel-wise filter cannot follow (as maketx --envlatl writes);
    // a sphere map's disc ends at its rim (as spheremap writes it).
    if (!o.wrap_given && o.env == "latlong")
        o.mip.wrap = {Wrap::Periodic, Wrap::Clamp};
    else if (!o.wrap_given && (o.env == "cube" || o.env == "sphere"))
        o.mip.wrap = {Wrap::Clamp, Wrap::Clamp};
}

void add_kind_attributes(const MipgenOptions& o, const ImageSpec& in, ParamValueList& attrs) {
    const bool strip = is_cube_strip(in.width, in.height);
    attrs.attribute("textureformat", o.env == "latlong"          ? "LatLong Environment"
                                     : o.env == "cube" && strip ? "CubeFace Environment"
                                                                : "Plain Texture");
    attrs.attribute("wrapmodes", to_string(o.mip.wrap));
    if (o.env.empty())
        return;
    attrs.attribute("texkit:envmap", o.env);
    // A sphere map's view, a face file's face, travel with it.
    for (const char* name : {"texkit:view", "texkit:face"})
        if (const ParamValue* p = in.find_attribute(name))
            attrs.attribute(name, p->type(), p->data());
}

void check_normal_map(const MipgenOptions& o, const RunInput& in, const Image& level0, const Log& log) {
    if (!o.mip.normal_map)
        return;
    const std::string contradiction = in.contradiction(AssetKind::NormalMap);
    if (!contradiction.empty()) {
        log.warn(contradiction + " (--normal-map)");
        return;
    }
    if (in.kind().kind == AssetKind::NormalMap)
        return;
    const double score = normal_map_score(level0);
    if (score < 0.75)
        log.warn(o.input + ": does not look like a normal map (" + std::to_string(int(score * 100 + 0.5)) +
                 "% of its texels are unit normals facing out), yet --normal-map renormalises every "
                 "level as normals: a colour texture? (bumpnormal makes normal maps)");
}

namespace {

// Rows [y0, y0 + h) of a source, as a source of their own.
class RowBand final : public RowSource {
public:
    RowBand(const RowSource& src, int y0, int h) : src_(src), y0_(y0), h_(h) {}
    int width() const override { return src_.width(); }
    int height() const override { return h_; }
    int nchannels() const override { return src_.nchannels(); }
    int alpha_channel() const override { return src_.alpha_channel(); }
    const std::vector<std::string>& channelnames() const override { return src_.channelnames(); }
    const float* row(int y, std::vector<float>& scratch) const override { return src_.row(y0_ + y, scratch); }

private:
    const RowSource& src_;
    int y0_, h_;
};

}  // namespace

Image next_level(const RowSource& src, LevelSize size, const MipgenOptions& o) {
    const WrapModes wrap = filter_wrap(o.mip.wrap);
    const int threads = o.common.threads;
    if (o.env != "cube" || !is_cube_strip(src.width(), src.height()) ||
        !is_cube_strip(size.width, size.height))
        return resample(src, size.width, size.height, o.mip.filter, wrap, threads);
    const int n = src.width(), m = size.width;
    Image out = Image::uninitialized(m, 6 * m, src.nchannels());
    out.channelnames = src.channelnames();
    out.alpha_channel = src.alpha_channel();
    for (int f = 0; f < 6; ++f) {
        const Image face = resample(RowBand(src, f * n, n), m, m, o.mip.filter, wrap, threads);
        std::copy(face.pixels.begin(), face.pixels.end(), out.row(f * m));
    }
    return out;
}

bool cascade_fits_kind(const MipgenOptions& o) { return o.env != "cube"; }

// What levels (and a resized level 0) are clamped to where the filter has
// negative lobes, which ring outside the source's range next to bright
// texels (an HDR sun's halo, to -28 beside it): a float source's own range,
// channel by channel (a little noise below zero is no licence to ring);
// an 8/16-bit source's codes, zero and up (the cascade streams them, and an
// OCIO transform may take them above one). Normal maps are renormalised
// instead. Recorded as texkit:clamp (clamp_words).
bool clamps(const MipgenOptions& o) { return has_negative_lobes(o.mip.filter) && !o.mip.normal_map; }

ChannelRange zero_and_up(int nchannels) {
    ChannelRange r;
    r.lo.assign(size_t(nchannels), 0.0f);
    r.hi.assign(size_t(nchannels), std::numeric_limits<float>::infinity());
    return r;
}

std::string clamp_words(const ChannelRange& r) {
    if (std::all_of(r.lo.begin(), r.lo.end(), [](float v) { return v == 0.0f; }) &&
        std::all_of(r.hi.begin(), r.hi.end(), [](float v) { return std::isinf(v); }))
        return "zero";
    auto list = [](const std::vector<float>& v) {
        std::string s;
        for (float x : v)
            s += (s.empty() ? "" : ",") + shortest(x);
        return s;
    };
    return "range min=" + list(r.lo) + " max=" + list(r.hi);
}

std::vector<Image> environment_pyramid(Image level0, EnvLayout layout, int threads, ParamValueList& attrs) {
    MipgenOptions o;
    o.env = word_of(kEnvLayoutWords, layout);
    o.mip.wrap = layout == EnvLayout::LatLong ? WrapModes{Wrap::Periodic, Wrap::Clamp} : WrapModes{Wrap::Clamp, Wrap::Clamp};
    o.common.threads = threads;
    const ChannelRange clamp = clamps(o) ? channel_range(level0) : ChannelRange{};
    attrs.attribute("texkit:filter", to_string(o.mip.filter));
    attrs.attribute("texkit:mipsource", to_string(o.mip.source));
    if (!clamp.empty())
        attrs.attribute("texkit:clamp", clamp_words(clamp));
    const std::vector<LevelSize> sizes = level_sizes(level0.width, level0.height);
    std::vector<Image> levels;
    levels.reserve(sizes.size());
    levels.push_back(std::move(level0));
    for (size_t k = 1; k < sizes.size(); ++k) {
        Image next = next_level(ImageRows(levels.back()), sizes[k], o);
        clamp_to_range(next, clamp);
        levels.push_back(std::move(next));
    }
    return levels;
}

}  // namespace texkit
