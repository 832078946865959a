#include "texkit/io/codecs.h"
#include "texkit/core/magic.h"

#include "texkit/core/error.h"
#include "texkit/io/exrread.h"
#include "texkit/io/gputexture.h"
#include "texkit/io/hdr.h"
#include "texkit/io/jpegread.h"
#include "texkit/io/oiioplugin.h"
#include "texkit/io/pngread.h"
#include "texkit/core/strutil.h"
#include "texkit/io/tiffread.h"

#include <Imath/half.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace texkit {

namespace {

// A PNG through libspng (pngread.h), rows in order; a read that starts
// before the rows already given reopens the file.
class PngInput final : public SingleImageInput {
public:
    PngInput(const std::string& path, bool unassociated) : path_(path) {
        reopen();
        spec_ = png_->spec();
        if (unassociated)  // (OpenImageIO says so whenever it is asked)
            spec_.attribute("oiio:UnassociatedAlpha", 1);
    }
    const char* format_name() const override { return "png"; }
    const ImageSpec& spec() const override { return spec_; }
    bool read_scanlines(int subimage, int miplevel, int ybegin, int yend, int chbegin, int chend,
                        TypeDesc format, void* data) override {
        if (subimage != 0 || miplevel != 0 || ybegin < 0 || yend > spec_.height || ybegin > yend)
            return fail("no such scanlines");
        try {
            if (ybegin < next_)
                reopen();
            if (ybegin > next_)
                skip_to(ybegin);
            const TypeDesc native = spec_.format;
            const size_t row = spec_.scanline_bytes();
            const bool direct = native == format && chbegin == 0 && chend == spec_.nchannels;
            std::vector<unsigned char> buf(direct ? 0 : row * size_t(yend - ybegin));
            png_->read_rows(ybegin, yend, direct ? data : buf.data());
            next_ = yend;
            if (!direct && !convert_pixels(native, buf.data(), spec_.nchannels, chbegin, chend, format, data,
                                           size_t(spec_.width) * size_t(yend - ybegin)))
                return fail(std::string("cannot convert ") + native.c_str() + " to " + format.c_str());
            return true;
        } catch (const Error& e) {
            return fail(e.what());
        }
    }

private:
    void reopen() {
        png_ = PngRowReader::open(path_);
        next_ = 0;
    }
    void skip_to(int y) {
        std::vector<unsigned char> row(png_->spec().scanline_bytes());
        for (; next_ < y; ++next_)
            png_->read_rows(next_, next_ + 1, row.data());
    }
    std::string path_;
    std::unique_ptr<PngRowReader> png_;
    ImageSpec spec_;
    int next_ = 0;
};


}  // namespace

std::string native_codecs() {
    return "png (read: libspng; write: texkit's parallel encoder), jpeg (read: libjpeg-turbo), "
           "hdr (read and write: texkit's RGBE codec), "
           "tiff (read: texkit's libtiff reader, the plugin for the variants it declines; "
           "write: tiled, texkit's libtiff writer), "
           "openexr (read: texkit's chunk reader on OpenEXRCore; write: texkit's chunk writer on OpenEXRCore), "
           "ktx2 and dds (read and write: texkit's containers; BC1-BC7 and BC6H blocks texkit's own, ASTC "
           "libastcenc; DDS of other formats: the plugin)";
}

std::unique_ptr<ImageInput> open_image_input(const std::string& path, bool unassociated) {
    const std::string format = file_format(path);
    if (format == "png")
        return std::make_unique<PngInput>(path, unassociated);
    if (auto in = open_tiff_input(path, unassociated))  // null: not a TIFF, or a variant it declines
        return in;
    std::string declined;  // why texkit's OpenEXR reader left it to the plugin
    if (format == "exr")
        if (auto in = open_exr_input(path, unassociated, &declined))
            return in;
    if (auto in = open_jpeg_input(path))
        return in;
    if (auto in = open_hdr_input(path))
        return in;
    if (format == "ktx2" || format == "dds")
        if (auto in = open_gpu_input(path))
            return in;
    const OiioPlugin& plugin = require_oiio_plugin(
        path, declined.empty() ? "in a format (or a variant) texkit does not read itself"
                               : "an OpenEXR file that texkit's own reader leaves to OpenImageIO (" + declined + ")");
    ImageSpec hints;
    if (unassociated)
        hints.attribute("oiio:UnassociatedAlpha", 1);
    std::string error;
    auto in = plugin.open_input(path, unassociated ? &hints : nullptr, error);
    if (!in)
        throw Error(path, "cannot read: " + first_line(error));
    return in;
}

std::unique_ptr<ImageOutput> create_image_output(const std::string& name, const std::string& final_path) {
    const OiioPlugin& plugin = require_oiio_plugin(final_path, "to be written in a format texkit does not write itself");
    std::string error;
    auto out = plugin.create_output(name, error);
    if (!out)
        throw UsageError(final_path, "no OpenImageIO writer for this file name: " + first_line(error));
    return out;
}

std::string format_for_name(const std::string& name) {
    static const std::pair<const char*, const char*> kExtensions[] = {
        {"png", "png"}, {"exr", "openexr"}, {"sxr", "openexr"}, {"mxr", "openexr"}, {"tif", "tiff"},
        {"tiff", "tiff"}, {"tx", "tiff"}, {"tex", "tiff"}, {"env", "tiff"}, {"sm", "tiff"}, {"vsm", "tiff"},
        {"jpg", "jpeg"}, {"jpeg", "jpeg"}, {"jpe", "jpeg"}, {"jfif", "jpeg"}, {"jif", "jpeg"},
        {"hdr", "hdr"}, {"rgbe", "hdr"}, {"tga", "targa"}, {"tpic", "targa"}, {"bmp", "bmp"},
        {"gif", "gif"}, {"webp", "webp"}, {"psd", "psd"}, {"dds", "dds"}, {"jp2", "jpeg2000"},
        {"j2k", "jpeg2000"}, {"heic", "heif"}, {"avif", "heif"}, {"dpx", "dpx"}, {"ppm", "pnm"},
        {"pgm", "pnm"}, {"pbm", "pnm"}, {"pnm", "pnm"}, {"sgi", "sgi"}, {"rgb", "sgi"}, {"iff", "iff"},
        {"ico", "ico"}, {"fits", "fits"}, {"cin", "cineon"}};
    const size_t dot = name.rfind('.');
    const size_t slash = name.rfind('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return {};
    const std::string ext = name.substr(dot + 1);
    for (const auto& [e, format] : kExtensions)
        if (iequals(ext, e))
            return format;
    return {};
}

namespace {

template <class S>
void to_float(const S* s, float* d, size_t n, float scale) {
    for (size_t i = 0; i < n; ++i)
        d[i] = float(s[i]) * scale;
}

}  // namespace

bool convert_values(TypeDesc from, const void* src, TypeDesc to, void* dst, size_t n) {
    if (from == to) {
        std::memcpy(dst, src, n * from.size());
        return true;
    }
    if (to != TypeFloat)
        return false;
    float* d = static_cast<float*>(dst);
    switch (from.basetype) {
    case TypeDesc::UINT8: to_float(static_cast<const uint8_t*>(src), d, n, 1.0f / 255.0f); return true;
    case TypeDesc::UINT16: to_float(static_cast<const uint16_t*>(src), d, n, 1.0f / 65535.0f); return true;
    case TypeDesc::UINT32: to_float(static_cast<const uint32_t*>(src), d, n, 1.0f / 4294967295.0f); return true;
    case TypeDesc::HALF: {
        // Exactly, NaN payloads too: no arithmetic (x * 1.0f quiets a
        // signalling NaN where a compiler does not fold it away).
        const Imath::half* h = static_cast<const Imath::half*>(src);
        for (size_t i = 0; i < n; ++i)
            d[i] = float(h[i]);
        return true;
    }
    default: return false;
    }
}

bool convert_pixels(TypeDesc from, const void* src, int nchannels, int chbegin, int chend, TypeDesc to,
                    void* dst, size_t npixels) {
    if (chbegin == 0 && chend == nchannels)
        return convert_values(from, src, to, dst, npixels * size_t(nchannels));
    const size_t fs = from.size(), ts = to.size(), nc = size_t(chend - chbegin);
    const auto* s = static_cast<const unsigned char*>(src) + fs * size_t(chbegin);
    auto* d = static_cast<unsigned char*>(dst);
    for (size_t p = 0; p < npixels; ++p, s += fs * size_t(nchannels), d += ts * nc)
        if (!convert_values(from, s, to, d, nc))
            return false;
    return true;
}

}  // namespace texkit
