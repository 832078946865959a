#include "texkit/imaging/color.h"
#include "texkit/core/parallel.h"

#include "texkit/core/error.h"

#include <OpenColorIO/OpenColorIO.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <type_traits>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace OCIO = OCIO_NAMESPACE;

namespace texkit {

namespace {

const char* kBundledConfig = R"ocio(ocio_profile_version: 2

environment: {}
search_path: ""
strictparsing: true
luma: [0.2126, 0.7152, 0.0722]
name: texkit-default
description: texkit's bundled config; linear Rec.709 working space

roles:
  default: raw
  reference: linear
  scene_linear: linear
  data: raw
  color_picking: sRGB
  texture_paint: sRGB
  matte_paint: sRGB
  compositing_log: linear
  color_timing: linear

file_rules:
  - !<Rule> {name: Default, colorspace: default}

displays:
  sRGB:
    - !<View> {name: Standard, colorspace: sRGB}
    - !<View> {name: Raw, colorspace: raw}

active_displays: [sRGB]
active_views: [Standard, Raw]

colorspaces:
  - !<ColorSpace>
    name: linear
    aliases: [lin_rec709, lin_srgb, "Linear Rec.709 (sRGB)", "Utility - Linear - sRGB"]
    family: Linear
    bitdepth: 32f
    description: scene-linear light, Rec.709 primaries
    isdata: false
    encoding: scene-linear

  - !<ColorSpace>
    name: sRGB
    aliases: [srgb_texture, "sRGB - Texture", "Utility - sRGB - Texture", srgb_tx]
    family: Texture
    bitdepth: 8ui
    description: the sRGB transfer function (IEC 61966-2-1), Rec.709 primaries
    isdata: false
    encoding: sdr-video
    to_scene_reference: !<ExponentWithLinearTransform> {gamma: 2.4, offset: 0.055}

  - !<ColorSpace>
    name: Rec709
    aliases: [rec709_display, "Utility - Rec.709 - Camera"]
    family: Texture
    bitdepth: 8ui
    description: the Rec. ITU-R BT.709 OETF, Rec.709 primaries
    isdata: false
    encoding: sdr-video
    to_scene_reference: !<ExponentWithLinearTransform> {gamma: 2.2222222222222222, offset: 0.099}

  - !<ColorSpace>
    name: Gamma2.2
    aliases: [GammaCorrected2.2, gamma22]
    family: Texture
    bitdepth: 8ui
    description: a pure 2.2 power, Rec.709 primaries
    isdata: false
    encoding: sdr-video
    to_scene_reference: !<ExponentTransform> {value: [2.2, 2.2, 2.2, 1]}

  - !<ColorSpace>
    name: raw
    aliases: [none, "Utility - Raw", non-color]
    family: Data
    bitdepth: 32f
    description: not colour; never converted
    isdata: true
    encoding: data
)ocio";

}  // namespace

struct ColorConfig::Impl {
    OCIO::ConstConfigRcPtr config;
    std::string source;

    OCIO::ConstCPUProcessorRcPtr cpu(const std::string& from, const std::string& to) const {
        try {
            auto proc = config->getProcessor(from.c_str(), to.c_str());
            return proc->getOptimizedCPUProcessor(OCIO::OPTIMIZATION_DEFAULT);
        } catch (const OCIO::Exception& e) {
            throw Error(source, std::string("cannot convert '") + from + "' to '" + to +
                                    "': " + e.what());
        }
    }
};

ColorConfig::ColorConfig(const std::string& path, bool use_env)
    : impl_(std::make_unique<Impl>()) {
    std::string file = path;
    if (file.empty() && use_env) {
        const char* env = std::getenv("OCIO");
        if (env && *env)
            file = env;
    }
    try {
        if (file.empty()) {
            std::istringstream text(kBundledConfig);
            impl_->config = OCIO::Config::CreateFromStream(text);
            impl_->source = "built-in";
        } else {
            impl_->config = OCIO::Config::CreateFromFile(file.c_str());
            impl_->source = file;
        }
    } catch (const OCIO::Exception& e) {
        throw Error(file.empty() ? "built-in OCIO config" : file,
                    std::string("cannot load the OCIO config: ") + e.what() +
                        " (name another with --colorconfig or $OCIO)");
    }
}

ColorConfig::~ColorConfig() = default;

const std::string& ColorConfig::source() const { return impl_->source; }

const char* ColorConfig::config_text() { return kBundledConfig; }

std::string ColorConfig::resolve(const std::string& name) const {
    if (name.empty())
        return "";
    auto cs = impl_->config->getColorSpace(name.c_str());
    return cs ? std::string(cs->getName()) : std::string();
}

std::vector<std::string> ColorConfig::names(bool aliases) const {
    std::vector<std::string> out;
    const auto& config = impl_->config;
    for (int i = 0; i < config->getNumColorSpaces(); ++i) {
        const char* name = config->getColorSpaceNameByIndex(i);
        out.push_back(name);
        if (auto cs = aliases ? config->getColorSpace(name) : nullptr)
            for (size_t k = 0; k < cs->getNumAliases(); ++k)
                out.push_back(cs->getAlias(k));
    }
    return out;
}

std::string ColorConfig::default_view_colorspace() const {
    const char* display = impl_->config->getDefaultDisplay();
    if (!display || !*display)
        return "";
    const char* view = impl_->config->getDefaultView(display);
    if (!view || !*view)
        return "";
    const char* vt = impl_->config->getDisplayViewTransformName(display, view);
    if (vt && *vt)
        return "";
    const char* cs = impl_->config->getDisplayViewColorSpaceName(display, view);
    return cs && *cs ? resolve(cs) : "";
}

std::string ColorConfig::linear() const {
    auto cs = impl_->config->getColorSpace(OCIO::ROLE_SCENE_LINEAR);
    return cs ? std::string(cs->getName()) : std::string("linear");
}

std::string ColorConfig::cache_id() const {
    return impl_->config->getCacheID();
}

bool ColorConfig::is_data(const std::string& name) const {
    auto cs = impl_->config->getColorSpace(name.c_str());
    return cs && cs->isData();
}

void ColorConfig::convert(Image& img, const std::string& from, const std::string& to,
                          bool unpremult, int threads) const {
    if (img.empty() || from == to)
        return;
    auto cpu = impl_->cpu(from, to);
    if (cpu->isNoOp())
        return;
    const int nc = img.nchannels;
    const int a = unpremult ? img.alpha_channel : -1;
    const int w = img.width;
    texkit::parallel_for_chunked(
        0, img.height, 0,
        [&](int64_t y0, int64_t y1) {
            std::vector<float> rgb;
            for (int64_t y = y0; y < y1; ++y) {
                float* row = img.row(int(y));
                if (a >= 0)
                    for (int x = 0; x < w; ++x) {
                        float* p = row + size_t(x) * nc;
                        if (p[a] != 0.0f)
                            for (int c = 0; c < nc; ++c)
                                if (c != a)
                                    p[c] /= p[a];
                    }
                if (nc >= 3) {
                    OCIO::PackedImageDesc desc(row, w, 1, 3, OCIO::BIT_DEPTH_F32,
                                               sizeof(float), ptrdiff_t(nc * sizeof(float)),
                                               ptrdiff_t(size_t(w) * nc * sizeof(float)));
                    cpu->apply(desc);
                } else {
                    rgb.resize(size_t(w) * 3);
                    for (int x = 0; x < w; ++x)
                        rgb[3 * x] = rgb[3 * x + 1] = rgb[3 * x + 2] = row[size_t(x) * nc];
                    OCIO::PackedImageDesc desc(rgb.data(), w, 1, 3);
                    cpu->apply(desc);
                    for (int x = 0; x < w; ++x)
                        row[size_t(x) * nc] = rgb[3 * x];
                }
                if (a >= 0)  // multiply back only where it was divided
                    for (int x = 0; x < w; ++x) {
                        float* p = row + size_t(x) * nc;
                        if (p[a] != 0.0f)
                            for (int c = 0; c < nc; ++c)
                                if (c != a)
                                    p[c] *= p[a];
                    }
            }
        },
        parallel_options(threads));
}

std::vector<float> ColorConfig::table(const std::string& from, const std::string& to,
                                      int n) const {
    std::vector<float> rgb(size_t(n) * 3);
    for (int k = 0; k < n; ++k)
        rgb[3 * k] = rgb[3 * k + 1] = rgb[3 * k + 2] = float(k) / float(n - 1);
    if (from != to) {
        auto cpu = impl_->cpu(from, to);
        OCIO::PackedImageDesc desc(rgb.data(), n, 1, 3);
        cpu->apply(desc);
    }
    std::vector<float> out(size_t(n), 0.0f);
    for (int k = 0; k < n; ++k)
        out[k] = rgb[3 * k];
    return out;
}

void ColorConfig::apply_rgb(const std::string& from, const std::string& to, float* rgb,
                            long n) const {
    auto cpu = impl_->cpu(from, to);
    OCIO::PackedImageDesc desc(rgb, n, 1, 3);
    cpu->apply(desc);
}

namespace {

constexpr int kEncShift = 12;                     // table step: 2^12 float ulps
constexpr uint32_t kEncTop = 0x43800000u;         // 256.0f
constexpr uint32_t kEncSize = (kEncTop >> kEncShift) + 2;

inline uint32_t float_bits(float v) {
    uint32_t b;
    std::memcpy(&b, &v, 4);
    return b;
}
inline float bits_float(uint32_t b) {
    float v;
    std::memcpy(&v, &b, 4);
    return v;
}

// A value of [0, 1] to a code 0..maxcode, rounded; NaN -> 0.
template <typename T>
inline T quantize(float e, float maxcode) {
    float q = e * maxcode + 0.5f;
    q = q >= 0.0f ? (q > maxcode ? maxcode : q) : 0.0f;
    return T(q);  // truncation of a non-negative value: floor
}

}  // namespace

// The table is 276,482 entries, one binade of 2048 a block, filled through
// OCIO the first time a value of that binade is encoded: an image's values
// span a few binades, and the whole table cost a small texture's bake more
// than its pixels did (a third of a 256x256 mipgen run).
//
// Beside it, for 8-bit files, each table step's code where the step has one
// (kMixed where a code boundary falls inside it), filled a block at a time
// as well. encode() is linear inside a step, so a code that the step's
// first and last float both give is the code of every float between: the
// table gives exactly what encode() and the rounding give, without them.
struct Encoder::Table {
    static constexpr uint32_t kBlockShift = 23 - kEncShift;  // entries a binade: 2048
    static constexpr uint32_t kBlocks = (kEncSize + (1u << kBlockShift) - 1) >> kBlockShift;
    static constexpr uint16_t kMixed = 0xffff;
    const ColorConfig& config;
    std::string to;
    std::vector<float> values;
    std::unique_ptr<std::atomic<bool>[]> ready;
    std::vector<uint16_t> codes8;  // a step's 8-bit code, or kMixed
    std::unique_ptr<std::atomic<bool>[]> codes_ready;
    std::mutex mutex;

    Table(const ColorConfig& c, std::string t)
        : config(c), to(std::move(t)), values(kEncSize), ready(new std::atomic<bool>[kBlocks]),
          codes8(kEncSize), codes_ready(new std::atomic<bool>[kBlocks]) {
        for (uint32_t k = 0; k < kBlocks; ++k) {
            ready[k].store(false, std::memory_order_relaxed);
            codes_ready[k].store(false, std::memory_order_relaxed);
        }
    }
    // Entries i and i + 1 (the interpolation's two ends), filled.
    const float* pair(uint32_t i) {
        ensure(i >> kBlockShift);
        ensure((i + 1) >> kBlockShift);
        return values.data() + i;
    }
    void ensure(uint32_t block) {
        if (block >= kBlocks || ready[block].load(std::memory_order_acquire))
            return;
        std::lock_guard<std::mutex> lock(mutex);
        if (ready[block].load(std::memory_order_relaxed))
            return;
        // A grey ramp of the block's floats (its start a multiple of 4
        // pixels, as OCIO's vector paths take them), channel 0 kept.
        const uint32_t b = block << kBlockShift, e = std::min(kEncSize, b + (1u << kBlockShift));
        std::vector<float> rgb(size_t(e - b) * 3);
        for (uint32_t i = b; i < e; ++i)
            rgb[size_t(i - b) * 3] = rgb[size_t(i - b) * 3 + 1] = rgb[size_t(i - b) * 3 + 2] =
                bits_float(i << kEncShift);
        config.apply_rgb(config.linear(), to, rgb.data(), long(e - b));
        for (uint32_t i = b; i < e; ++i)
            values[i] = rgb[size_t(i - b) * 3];
        ready[block].store(true, std::memory_order_release);
    }
    float encode(float v) {
        if (!(v > 0.0f))
            return pair(0)[0];
        uint32_t b = float_bits(v);
        if (b >= kEncTop)
            return pair(kEncTop >> kEncShift)[0];
        const uint32_t i = b >> kEncShift;
        const float lo = bits_float(i << kEncShift), hi = bits_float((i + 1) << kEncShift);
        const float f = (v - lo) / (hi - lo);
        const float* t = pair(i);
        return t[0] + f * (t[1] - t[0]);
    }
    // What to_codes() gives a colour value at maxcode 255.
    static uint8_t quant8(float e) { return quantize<uint8_t>(e, 255.0f); }
    uint8_t code8(float v) {
        const uint32_t b = float_bits(v);
        if (!(v > 0.0f) || b >= kEncTop)
            return quant8(encode(v));
        const uint32_t i = b >> kEncShift, block = i >> kBlockShift;
        if (!codes_ready[block].load(std::memory_order_acquire))
            fill_codes(block);
        const uint16_t c = codes8[i];
        return c != kMixed ? uint8_t(c) : quant8(encode(v));
    }
    void fill_codes(uint32_t block) {
        ensure(block);
        ensure(block + 1);  // (the block's last step ends in the next)
        std::lock_guard<std::mutex> lock(mutex);
        if (codes_ready[block].load(std::memory_order_relaxed))
            return;
        const uint32_t b = block << kBlockShift, e = std::min(kEncTop >> kEncShift, b + (1u << kBlockShift));
        for (uint32_t i = b; i < e; ++i) {
            const uint8_t first = quant8(encode(bits_float(i << kEncShift)));
            const uint8_t last = quant8(encode(bits_float(((i + 1) << kEncShift) - 1)));
            codes8[i] = first == last ? first : kMixed;
        }
        codes_ready[block].store(true, std::memory_order_release);
    }
};

Encoder::Encoder(const ColorConfig& config, const std::string& to) {
    identity_ = to.empty() || config.is_data(to) || to == config.linear();
    if (!identity_)
        table_ = std::make_shared<Table>(config, to);
}

Encoder::~Encoder() = default;

float Encoder::encode(float v) const { return identity_ ? v : table_->encode(v); }

template <typename T>
void Encoder::to_codes(const float* src, T* dst, size_t npixels, int nc, int a,
                       bool unassociated, float maxcode) const {
    auto quant = [maxcode](float e) { return quantize<T>(e, maxcode); };
    if (identity_ && a < 0) {  // data: a plain rounding loop the compiler vectorises
        const size_t n = npixels * size_t(nc);
        for (size_t i = 0; i < n; ++i)
            dst[i] = quantize<T>(src[i], maxcode);
        return;
    }
    // A colour value's code: through the table of codes at 8 bits.
    auto coded = [&](float v) -> T {
        if constexpr (std::is_same_v<T, uint8_t>)
            if (!identity_ && maxcode == 255.0f)
                return table_->code8(v);
        return quant(encode(v));
    };
    for (size_t i = 0; i < npixels; ++i, src += nc, dst += nc) {
        if (a < 0) {
            for (int c = 0; c < nc; ++c)
                dst[c] = is_colour_channel(c, nc, a) ? coded(src[c]) : quant(src[c]);
            continue;
        }
        // Associated codes are premultiplied by the alpha CODE, so that a
        // reader's colour / alpha gives back encode(c / a) as closely as the
        // codes allow, and an opaque white stays exactly equal to its alpha.
        const float alpha = src[a];
        const T acode = quant(alpha);
        const float afrac = float(acode) / maxcode;
        for (int c = 0; c < nc; ++c) {
            if (c == a)
                dst[c] = acode;
            else if (!is_colour_channel(c, nc, a))
                dst[c] = quant(src[c]);  // data channels: neither encoded nor premultiplied
            else if (alpha == 1.0f)
                dst[c] = coded(src[c]);
            else if (alpha > 0.0f)
                dst[c] = unassociated ? coded(src[c] / alpha) : quant(afrac * encode(src[c] / alpha));
            else
                dst[c] = T(0);
        }
    }
}

template void Encoder::to_codes<uint8_t>(const float*, uint8_t*, size_t, int, int, bool,
                                         float) const;
template void Encoder::to_codes<uint16_t>(const float*, uint16_t*, size_t, int, int, bool,
                                          float) const;

}  // namespace texkit
