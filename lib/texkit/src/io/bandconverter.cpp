// The band converter (linear premultiplied rows to a file's codes or
// floats) and what every writer does with a spec: TIFF's texkit attributes
// in its ImageDescription, OpenEXR levels in bands of whole chunks.
#include "bandconverter.h"

#include "texkit/core/parallel.h"
#include "texkit/core/strutil.h"

#include <cstdint>

namespace texkit::imageio {

const void* BandConverter::band(const RowSource& img, int y0, int y1) {
    const void* r = convert_band(img, y0, y1);
    img.done_before(y1, RowSource::kWriter);
    return r;
}

const void* BandConverter::convert_band(const RowSource& img, int y0, int y1) {
    const int w = img.width(), nc = img.nchannels(), a = img.alpha_channel();
    const size_t row_values = size_t(w) * nc;
    const size_t n = size_t(y1 - y0) * row_values;
    if (is_integer_type(type_)) {
        const bool u16 = type_.basetype == TypeDesc::UINT16;
        codes_.resize(n * (u16 ? 2 : 1));
        if (img.codes(y0, y1, type_, convert_ ? to_ : std::string(), unassociated_,
                      codes_.data()))
            return codes_.data();
        img.prepare(y0, y1);
        texkit::parallel_for_chunked(
            y0, y1, 0,
            [&](int64_t b0, int64_t b1) {
                std::vector<float> scratch;
                for (int64_t y = b0; y < b1; ++y) {
                    const size_t off = size_t(y - y0) * row_values;
                    const float* src = img.row(int(y), scratch);
                    if (u16)
                        encoder_.to_codes(src, reinterpret_cast<uint16_t*>(codes_.data()) + off,
                                          size_t(w), nc, a, unassociated_, 65535.0f);
                    else
                        encoder_.to_codes(src, codes_.data() + off, size_t(w), nc, a,
                                          unassociated_, 255.0f);
                }
            },
            parallel_options(threads_));
        return codes_.data();
    }
    const bool plain = !convert_ && !(unassociated_ && a >= 0);
    if (plain && img.contiguous())
        return img.contiguous() + size_t(y0) * row_values;
    Image tmp(w, y1 - y0, nc);
    tmp.alpha_channel = a;
    std::vector<float> scratch;
    for (int y = y0; y < y1; ++y) {
        const float* r = img.row(y, scratch);
        std::copy(r, r + row_values, tmp.row(y - y0));
    }
    if (unassociated_)
        unpremultiply(tmp);
    if (convert_)
        config_.convert(tmp, config_.linear(), to_, !unassociated_, threads_);
    floats_.swap(tmp.pixels);
    return floats_.data();
}

void pack_description(ImageSpec& spec, const ParamValueList& attributes) {
    std::string desc;
    for (const auto& p : attributes)
        if (starts_with(p.name(), "texkit:"))
            desc += p.name() + "=" + p.get_string() + "\n";
    if (!desc.empty())
        spec.attribute("ImageDescription", desc);
}

ImageSpec make_spec(const RowSource& img, TypeDesc type) {
    ImageSpec spec(img.width(), img.height(), img.nchannels(), type);
    spec.channelnames = img.channelnames();
    spec.alpha_channel = img.alpha_channel();
    return spec;
}

void write_exr_bands(ExrChunkWriter& exr, int part, int level, const RowSource& img,
                     BandConverter& conv) {
    write_exr_bands(exr, part, level, img.height(), size_t(img.width()) * size_t(img.nchannels()), [&](int y0, int y1) {
        return static_cast<const float*>(conv.band(img, y0, y1));
    });
}

}  // namespace texkit::imageio
