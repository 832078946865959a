// KTX2 and DDS files as an ImageInput (gputexture.h).
#include "texkit/core/error.h"
#include "texkit/core/magic.h"
#include "texkit/gpu/blocks.h"
#include "texkit/io/codecs.h"
#include "texkit/io/gputexture.h"

#include "gpubytes.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace texkit {

namespace {

class GpuInput final : public CodecInput {
public:
    // The file's bytes are read once: the header now, the levels from the
    // same bytes on the first decode.
    GpuInput(gpubytes::Reader bytes, GpuTexture t)
        : path_(bytes.path()), bytes_(std::move(bytes)), tex_(std::move(t)) {
        // (mipgen records texkit:normalmap 1, bumpnormal opengl or directx.)
        const std::string normal = tex_.attributes.get_string("texkit:normalmap");
        normal_ = tex_.format.codec == BlockCodec::Bc5 && !normal.empty() && normal != "0";
        decoded_.resize(tex_.levels.size());
        seek_subimage(0, 0);
    }
    const char* format_name() const override { return "gputexture"; }
    const ImageSpec& spec() const override { return spec_; }
    bool seek_subimage(int subimage, int miplevel) override;
    bool read_scanlines(int subimage, int miplevel, int ybegin, int yend, int chbegin, int chend, TypeDesc format,
                        void* data) override;
    bool read_image(int subimage, int miplevel, int chbegin, int chend, TypeDesc format, void* data) override {
        return read_scanlines(subimage, miplevel, 0, spec_.height, chbegin, chend, format, data);
    }

private:
    std::string path_;
    gpubytes::Reader bytes_;
    GpuTexture tex_;
    ImageSpec spec_;
    int level_ = 0;
    bool normal_ = false;
    bool loaded_ = false;  // tex_.levels hold the level data (else only their count)
    std::vector<std::vector<float>> decoded_;  // by level, spec_'s channels, as float codes/255 or values
    int out_channels() const;
    const std::vector<float>& decoded(int l);
};

int GpuInput::out_channels() const {
    switch (tex_.format.codec) {
    case BlockCodec::Bc4: return 1;
    case BlockCodec::Bc5: return normal_ ? 3 : 2;
    case BlockCodec::Bc1:
    case BlockCodec::Bc6h: return 3;
    default: return tex_.attributes.get_string("texkit:channels") == "3" ? 3 : 4;  // an RGB source's
    }
}

bool GpuInput::seek_subimage(int subimage, int miplevel) {
    if (subimage != 0 || miplevel < 0 || miplevel >= int(tex_.levels.size()))
        return false;
    level_ = miplevel;
    const int w = tex_.level_width(miplevel), h = tex_.level_height(miplevel) * tex_.faces;
    const BlockFormat& f = tex_.format;
    spec_ = ImageSpec(w, h, out_channels(), f.holds_halves() ? TypeHalf : TypeUInt8);
    if (out_channels() == 1)
        spec_.channelnames = {"Y"};
    if (spec_.nchannels == 4) {
        spec_.alpha_channel = 3;
        if (!tex_.premultiplied)  // straight codes (texkit writes them so): premultiplied after reading
            spec_.attribute("oiio:UnassociatedAlpha", 1);
    }
    for (const auto& p : tex_.attributes)
        spec_.attribute(p.name(), p.type(), p.data());
    std::string cs = f.srgb ? "sRGB" : tex_.attributes.get_string("texkit:colorspace");
    spec_.attribute("oiio:ColorSpace", cs.empty() ? std::string("linear") : cs);
    spec_.attribute("compression", f.word());
    spec_.attribute("textureformat", tex_.faces == 6 ? "CubeFace Environment" : "Plain Texture");
    if (tex_.faces == 6)
        spec_.attribute("envmap", "cube");
    return true;
}

const std::vector<float>& GpuInput::decoded(int l) {
    std::vector<float>& out = decoded_[size_t(l)];
    if (!out.empty())
        return out;
    // The level data is read on the first decode, after the reader has held
    // the header's sizes to its limits: a header that claims a huge texture
    // allocates nothing before that.
    if (!loaded_) {
        GpuTexture full = gpubytes::read_texture(bytes_, false);
        tex_.levels = std::move(full.levels);
        loaded_ = true;
    }
    const BlockFormat& f = tex_.format;
    const int w = tex_.level_width(l), h = tex_.level_height(l), nc = out_channels(), dn = decoded_channels(f);
    const size_t face_texels = size_t(w) * size_t(h);
    out.resize(face_texels * size_t(tex_.faces) * size_t(nc));
    for (int face = 0; face < tex_.faces; ++face) {
        BlockLevel level{w, h, {}};
        const size_t n = tex_.face_bytes(l);
        level.bytes.assign(tex_.levels[size_t(l)].begin() + std::ptrdiff_t(n * size_t(face)),
                           tex_.levels[size_t(l)].begin() + std::ptrdiff_t(n * size_t(face + 1)));
        float* dst = out.data() + face_texels * size_t(face) * size_t(nc);
        if (f.holds_halves()) {
            const std::vector<float> v = decode_level_floats(f, level, 0);
            for (size_t i = 0; i < face_texels; ++i)
                for (int c = 0; c < nc; ++c)
                    dst[i * size_t(nc) + size_t(c)] = v[i * size_t(dn) + size_t(c)];
            continue;
        }
        const std::vector<uint8_t> v = decode_level_codes(f, level, 0);
        for (size_t i = 0; i < face_texels; ++i) {
            for (int c = 0; c < std::min(nc, dn); ++c)
                dst[i * size_t(nc) + size_t(c)] = v[i * size_t(dn) + size_t(c)] / 255.0f;
            if (normal_) {  // z from x and y, encoded as the other two
                const float x = 2 * dst[i * 3] - 1, y = 2 * dst[i * 3 + 1] - 1;
                dst[i * 3 + 2] = 0.5f * std::sqrt(std::max(0.0f, 1 - x * x - y * y)) + 0.5f;
            }
        }
    }
    return out;
}

bool GpuInput::read_scanlines(int subimage, int miplevel, int ybegin, int yend, int chbegin, int chend,
                              TypeDesc format, void* data) {
    if (!seek_subimage(subimage, miplevel) || ybegin < 0 || yend > spec_.height || ybegin > yend || chbegin < 0 ||
        chend > spec_.nchannels || chbegin >= chend)
        return fail("no such scanlines");
    const std::vector<float>& v = decoded(miplevel);
    const int nc = spec_.nchannels;
    // 8-bit formats: the codes, exactly (float codes/255 back to uint8 round exactly).
    TypeDesc from = TypeFloat;
    std::vector<uint8_t> codes;
    const void* src = v.data() + size_t(ybegin) * size_t(spec_.width) * size_t(nc);
    const size_t n = size_t(yend - ybegin) * size_t(spec_.width);
    if (spec_.format == TypeUInt8 && format == TypeUInt8) {
        codes.resize(n * size_t(nc));
        const float* f = static_cast<const float*>(src);
        for (size_t i = 0; i < codes.size(); ++i)
            codes[i] = uint8_t(std::lround(f[i] * 255.0f));
        src = codes.data(), from = TypeUInt8;
    }
    if (!convert_pixels(from, src, nc, chbegin, chend, format, data, n))
        return fail(std::string("cannot convert to ") + format.c_str());
    return true;
}

}  // namespace

std::unique_ptr<ImageInput> open_gpu_input(const std::string& path) {
    const std::string format = file_format(path);
    if (format != "ktx2" && format != "dds")
        return nullptr;
    const bool ktx2 = format == "ktx2";
    gpubytes::Reader bytes(path, gpubytes::read_bytes(path));
    // A DDS file of a format texkit does not decode (uncompressed, legacy
    // formats, a volume) is OpenImageIO's; one cut short or of impossible
    // sizes is an error here.
    try {
        GpuTexture header = gpubytes::read_texture(bytes, true);
        return std::make_unique<GpuInput>(std::move(bytes), std::move(header));
    } catch (const UnsupportedGpuFormat&) {
        if (ktx2)
            throw;
        return nullptr;
    }
}

}  // namespace texkit
