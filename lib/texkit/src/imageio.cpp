#include "texkit/imageio.h"

#include "texkit/error.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/parallel.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace texkit {

namespace {

std::string lower(std::string s) {
    for (auto& ch : s)
        ch = char(std::tolower((unsigned char)ch));
    return s;
}

std::string extension(const std::string& path) {
    auto slash = path.find_last_of('/');
    auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return "";
    return lower(path.substr(dot + 1));
}

// Stat-level checks first, so the messages are plain.
void check_input_file(const std::string& path) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0)
        throw Error(path, std::string("cannot open: ") + std::strerror(errno));
    if (S_ISDIR(st.st_mode))
        throw Error(path, "is a folder, not an image");
    if (st.st_size == 0)
        throw Error(path, "is empty (0 bytes)");
}

// Some codecs (libpng) print their own complaints on stderr before
// OpenImageIO reports the same error to us; texkit says it in one line.
// This keeps stderr closed while a file is opened and decoded.
class QuietStderr {
public:
    QuietStderr() {
        std::fflush(stderr);
        saved_ = ::dup(2);
        int devnull = ::open("/dev/null", O_WRONLY);
        if (saved_ >= 0 && devnull >= 0)
            ::dup2(devnull, 2);
        if (devnull >= 0)
            ::close(devnull);
    }
    ~QuietStderr() {
        if (saved_ >= 0) {
            ::dup2(saved_, 2);
            ::close(saved_);
        }
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

private:
    int saved_ = -1;
};

bool starts_with(const std::string& s, const char* prefix) {
    return s.compare(0, std::strlen(prefix), prefix) == 0;
}

std::string first_line(std::string s) {
    auto nl = s.find('\n');
    if (nl != std::string::npos)
        s.resize(nl);
    return s.empty() ? std::string("unknown error") : s;
}

void check_limits(const std::string& path, const OIIO::ImageSpec& spec, const Limits& lim) {
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw Error(path, "has no pixels");
    if (spec.width > lim.max_side || spec.height > lim.max_side)
        throw Error(path, "is " + std::to_string(spec.width) + "x" +
                              std::to_string(spec.height) + ", over the limit of " +
                              std::to_string(lim.max_side) +
                              " pixels per side (raise it with --max-side)");
    const double bytes = double(spec.width) * spec.height * spec.nchannels * 4.0;
    if (bytes > double(lim.max_bytes))
        throw Error(path, "needs " + std::to_string(int64_t(std::ceil(bytes / (1 << 20)))) +
                              " MiB as float pixels, over the limit of " +
                              std::to_string(lim.max_bytes >> 20) +
                              " MiB (raise it with --max-gib)");
    if (spec.depth > 1)
        throw Error(path, "is a volume (depth > 1); only 2-D images are textures");
    if (spec.deep)
        throw Error(path, "holds deep pixels; only flat images are textures");
}

bool is_unsigned_int(OIIO::TypeDesc t) {
    return t.basetype == OIIO::TypeDesc::UINT8 || t.basetype == OIIO::TypeDesc::UINT16;
}

// Converts one band of integer samples to float through per-channel tables.
template <typename T>
void map_band(const T* src, float* dst, size_t npix, int nc,
              const std::vector<const float*>& tables) {
    for (size_t i = 0; i < npix; ++i)
        for (int c = 0; c < nc; ++c)
            dst[i * nc + c] = tables[c][src[i * nc + c]];
}

}  // namespace

std::string file_colorspace(const OIIO::ImageSpec& spec, const ColorConfig& config) {
    std::string cs = spec.get_string_attribute("oiio:ColorSpace");
    if (!cs.empty()) {
        std::string r = config.resolve(cs);
        return r.empty() ? cs : r;  // unresolved names are reported by the caller
    }
    if (spec.format.is_floating_point())
        return config.linear();
    return config.resolve("sRGB");
}

OIIO::ImageSpec read_spec(const std::string& path) {
    check_input_file(path);
    QuietStderr quiet;
    auto in = OIIO::ImageInput::open(path);
    if (!in)
        throw Error(path, "cannot read: " + first_line(OIIO::geterror()));
    OIIO::ImageSpec spec = in->spec();
    // texkit attributes that a TIFF carries in its ImageDescription.
    const std::string desc = spec.get_string_attribute("ImageDescription");
    size_t pos = 0;
    while (pos < desc.size()) {
        size_t end = desc.find('\n', pos);
        if (end == std::string::npos)
            end = desc.size();
        const std::string line = desc.substr(pos, end - pos);
        const size_t eq = line.find('=');
        if (starts_with(line, "texkit:") && eq != std::string::npos &&
            !spec.extra_attribs.contains(line.substr(0, eq)))
            spec.attribute(line.substr(0, eq), line.substr(eq + 1));
        pos = end + 1;
    }
    return spec;
}

Image read_image(const std::string& path, const ColorConfig& config,
                 const ReadOptions& opts, SourceInfo* info) {
    check_input_file(path);
    QuietStderr quiet;
    OIIO::ImageSpec hints;
    hints.attribute("oiio:UnassociatedAlpha", 1);  // convert colour before premultiplying
    auto in = OIIO::ImageInput::open(path, &hints);
    if (!in)
        throw Error(path, "cannot read: " + first_line(OIIO::geterror()));
    const OIIO::ImageSpec spec = in->spec();
    check_limits(path, spec, opts.limits);

    // Colour space of the file, and whether a conversion is needed.
    std::string from;
    bool convert = false;
    if (!opts.data) {
        if (!opts.colorspace.empty()) {
            from = config.resolve(opts.colorspace);
            if (from.empty())
                throw UsageError("--colorspace", "'" + opts.colorspace +
                                                     "' is not a colour space of the OCIO config (" +
                                                     config.source() + ")");
        } else {
            from = file_colorspace(spec, config);
            if (config.resolve(from).empty())
                throw Error(path, "its colour space '" + from +
                                      "' is not in the OCIO config; say what it is with "
                                      "--colorspace NAME, or use --data");
        }
        convert = !config.is_data(from) && from != config.linear();
    }
    const bool unassociated = spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;

    Image img(spec.width, spec.height, spec.nchannels);
    img.channelnames = spec.channelnames;
    img.alpha_channel = spec.alpha_channel;
    const int nc = spec.nchannels;
    const int a = spec.alpha_channel;

    if (is_unsigned_int(spec.format) && spec.tile_width == 0 &&
        (unassociated || a < 0 || !convert)) {
        // Fast exact path: integer samples through OCIO-built tables, in bands.
        const bool u16 = spec.format.basetype == OIIO::TypeDesc::UINT16;
        const int n = u16 ? 65536 : 256;
        std::vector<float> ident = config.table(config.linear(), config.linear(), n);
        std::vector<float> colour = convert ? config.table(from, config.linear(), n) : ident;
        std::vector<const float*> tables(size_t(nc), ident.data());
        for (int c = 0; c < std::min(nc, 3); ++c)
            if (c != a)
                tables[c] = colour.data();
        if (nc == 2 && a == 1)
            tables[0] = colour.data();
        const int band = 64;
        std::vector<unsigned char> buf(size_t(band) * spec.width * nc * (u16 ? 2 : 1));
        for (int y0 = 0; y0 < spec.height; y0 += band) {
            int y1 = std::min(spec.height, y0 + band);
            if (!in->read_scanlines(0, 0, y0 + spec.y, y1 + spec.y, 0, 0, nc, spec.format,
                                    buf.data()))
                throw Error(path, "cannot read pixels (truncated or corrupt?): " +
                                      first_line(in->geterror()));
            size_t npix = size_t(y1 - y0) * spec.width;
            float* dst = img.row(y0);
            if (u16)
                map_band(reinterpret_cast<const uint16_t*>(buf.data()), dst, npix, nc, tables);
            else
                map_band(buf.data(), dst, npix, nc, tables);
        }
    } else {
        if (!in->read_image(0, 0, 0, nc, OIIO::TypeFloat, img.pixels.data()))
            throw Error(path, "cannot read pixels (truncated or corrupt?): " +
                                  first_line(in->geterror()));
        if (convert)
            config.convert(img, from, config.linear(), !unassociated, opts.threads);
    }
    if (unassociated || a < 0)
        premultiply(img);

    if (info) {
        info->format = in->format_name();
        info->type = spec.format;
        info->colorspace = opts.data ? std::string() : from;
        info->width = spec.width;
        info->height = spec.height;
        info->nchannels = nc;
        int levels = 1;
        while (in->seek_subimage(0, levels))
            ++levels;
        info->nlevels = levels;
    }
    in->close();
    return img;
}

OIIO::TypeDesc parse_datatype(const std::string& word) {
    if (word == "uint8")
        return OIIO::TypeDesc::UINT8;
    if (word == "uint16")
        return OIIO::TypeDesc::UINT16;
    if (word == "half")
        return OIIO::TypeDesc::HALF;
    if (word == "float")
        return OIIO::TypeDesc::FLOAT;
    throw UsageError("-d", "unknown data type '" + word + "' (use uint8, uint16, half or float)");
}

std::string to_string(OIIO::TypeDesc t) {
    switch (t.basetype) {
    case OIIO::TypeDesc::UINT8: return "uint8";
    case OIIO::TypeDesc::UINT16: return "uint16";
    case OIIO::TypeDesc::HALF: return "half";
    case OIIO::TypeDesc::FLOAT: return "float";
    default: return t.c_str();
    }
}

std::string texture_format_for(const std::string& path) {
    std::string ext = extension(path);
    if (ext == "exr")
        return "openexr";
    if (ext == "tif" || ext == "tiff" || ext == "tx")
        return "tiff";
    throw UsageError(path, "cannot tell the texture format from the name; use .exr, .tif or .tx");
}

namespace {

bool is_int_type(OIIO::TypeDesc t) {
    return t.basetype == OIIO::TypeDesc::UINT8 || t.basetype == OIIO::TypeDesc::UINT16;
}

// Turns rows [y0, y1) of a linear, premultiplied image into what the file
// stores: integer codes through an Encoder, or floats (converted by OCIO when
// the file's space is not linear). Returns a pointer to the band, which may
// be the image's own memory when nothing needs converting.
class BandConverter {
public:
    BandConverter(const ColorConfig& config, const std::string& to, bool convert,
                  OIIO::TypeDesc type, bool unassociated, int threads)
        : config_(config), to_(to), convert_(convert), type_(type),
          unassociated_(unassociated), threads_(threads),
          encoder_(config, convert ? to : std::string()) {}

    const void* band(const Image& img, int y0, int y1) {
        const size_t row_values = size_t(img.width) * img.nchannels;
        const size_t n = size_t(y1 - y0) * row_values;
        if (is_int_type(type_)) {
            const bool u16 = type_.basetype == OIIO::TypeDesc::UINT16;
            codes_.resize(n * (u16 ? 2 : 1));
            OIIO::parallel_for_chunked(
                y0, y1, 0,
                [&](int64_t a, int64_t b) {
                    for (int64_t y = a; y < b; ++y) {
                        const size_t off = size_t(y - y0) * row_values;
                        if (u16)
                            encoder_.to_codes(img.row(int(y)),
                                              reinterpret_cast<uint16_t*>(codes_.data()) + off,
                                              size_t(img.width), img.nchannels,
                                              img.alpha_channel, unassociated_, 65535.0f);
                        else
                            encoder_.to_codes(img.row(int(y)), codes_.data() + off,
                                              size_t(img.width), img.nchannels,
                                              img.alpha_channel, unassociated_, 255.0f);
                    }
                },
                OIIO::paropt(threads_));
            return codes_.data();
        }
        if (!convert_ && !(unassociated_ && img.alpha_channel >= 0))
            return img.row(y0);
        Image tmp;
        tmp.width = img.width;
        tmp.height = y1 - y0;
        tmp.nchannels = img.nchannels;
        tmp.alpha_channel = img.alpha_channel;
        tmp.pixels.assign(img.row(y0), img.row(y0) + n);
        if (unassociated_)
            unpremultiply(tmp);
        if (convert_)
            config_.convert(tmp, config_.linear(), to_, !unassociated_, threads_);
        floats_.swap(tmp.pixels);
        return floats_.data();
    }

    OIIO::TypeDesc buffer_type() const { return is_int_type(type_) ? type_ : OIIO::TypeFloat; }

private:
    const ColorConfig& config_;
    std::string to_;
    bool convert_;
    OIIO::TypeDesc type_;
    bool unassociated_;
    int threads_;
    Encoder encoder_;
    std::vector<unsigned char> codes_;
    std::vector<float> floats_;
};

// TIFF stores whole tiles, and OpenImageIO pads the edge tiles of a level
// with whatever its scratch memory holds. Handing it zero-padded tiles one by
// one keeps the file the same bytes from run to run.
bool write_padded_tiles(OIIO::ImageOutput& out, const Image& img, int y0, int y1,
                        const void* band, OIIO::TypeDesc type) {
    const OIIO::ImageSpec& spec = out.spec();
    const int tw = spec.tile_width, th = spec.tile_height, nc = img.nchannels;
    const size_t px = type.size() * size_t(nc);
    const size_t band_row = px * size_t(img.width);
    std::vector<unsigned char> tile(px * size_t(tw) * size_t(th));
    const auto* src = static_cast<const unsigned char*>(band);
    for (int ty = y0; ty < y1; ty += th) {
        const int h = std::min(th, y1 - ty);
        for (int tx = 0; tx < img.width; tx += tw) {
            const int w = std::min(tw, img.width - tx);
            if (w < tw || h < th)
                std::fill(tile.begin(), tile.end(), 0);
            for (int y = 0; y < h; ++y)
                std::memcpy(tile.data() + size_t(y) * tw * px,
                            src + size_t(ty - y0 + y) * band_row + size_t(tx) * px, size_t(w) * px);
            if (!out.write_tile(tx, ty, 0, type, tile.data()))
                return false;
        }
    }
    return true;
}

OIIO::ImageSpec make_spec(const Image& img, OIIO::TypeDesc type) {
    OIIO::ImageSpec spec(img.width, img.height, img.nchannels, type);
    spec.channelnames = img.channelnames;
    spec.alpha_channel = img.alpha_channel;
    return spec;
}

}  // namespace

void write_texture(const std::string& path, const std::string& final_path,
                   const std::vector<Image>& levels, const ColorConfig& config,
                   const TextureWriteOptions& opts) {
    if (levels.empty())
        throw Error(final_path, "nothing to write");
    const std::string format = opts.format.empty() ? texture_format_for(final_path) : opts.format;
    auto out = OIIO::ImageOutput::create(format);
    if (!out)
        throw Error(final_path, "no OpenImageIO writer for '" + format + "'");
    if (format == "openexr" && (opts.type.basetype == OIIO::TypeDesc::UINT8 ||
                                opts.type.basetype == OIIO::TypeDesc::UINT16))
        throw UsageError(final_path, "OpenEXR holds half or float, not " + to_string(opts.type) +
                                   "; use -d half|float or a .tif/.tx output");
    const bool convert = !opts.data && !opts.colorspace.empty() &&
                         !config.is_data(opts.colorspace) && opts.colorspace != config.linear();
    BandConverter conv(config, opts.colorspace, convert, opts.type, false, opts.threads);
    for (size_t k = 0; k < levels.size(); ++k) {
        const Image& img = levels[k];
        OIIO::ImageSpec spec = make_spec(img, opts.type);
        spec.tile_width = opts.tile_w;
        spec.tile_height = opts.tile_h;
        spec.tile_depth = 1;
        spec.attribute("compression", opts.compression);
        // OpenImageIO's writers store levels only for a texture.
        spec.attribute("textureformat", "Plain Texture");
        if (format == "openexr") {
            spec.attribute("openexr:levelmode", 1);      // MIPMAP_LEVELS
            spec.attribute("openexr:roundingmode", 0);   // ROUND_DOWN
        }
        for (const auto& p : opts.attributes)
            spec.attribute(p.name().string(), p.type(), p.data());
        if (format == "tiff") {
            // TIFF has no free-form attributes: carry texkit's in the
            // ImageDescription, one "name=value" a line (maketx does the same
            // with its oiio:SHA-1); read_spec() turns them back.
            std::string desc;
            for (const auto& p : opts.attributes)
                if (starts_with(p.name().string(), "texkit:"))
                    desc += p.name().string() + "=" + p.get_string() + "\n";
            if (!desc.empty())
                spec.attribute("ImageDescription", desc);
        }
        // OpenEXR stores levels as MIP levels; TIFF as a chain of subimages
        // that readers treat as levels of a "textureformat" file (as maketx).
        auto mode = k == 0 ? OIIO::ImageOutput::Create
                           : (out->supports("mipmap") ? OIIO::ImageOutput::AppendMIPLevel
                                                      : OIIO::ImageOutput::AppendSubimage);
        if (!out->open(path, spec, mode))
            throw Error(final_path, "cannot write: " + first_line(out->geterror()));
        // A band of whole tile rows at a time keeps memory small, and is
        // large enough for OIIO to compress its tiles in parallel.
        const int band = std::max(opts.tile_h, 256 / opts.tile_h * opts.tile_h);
        for (int y0 = 0; y0 < img.height; y0 += band) {
            int y1 = std::min(img.height, y0 + band);
            const void* buf = conv.band(img, y0, y1);
            if (format == "tiff") {
                if (!write_padded_tiles(*out, img, y0, y1, buf, conv.buffer_type()))
                    throw Error(final_path, "cannot write: " + first_line(out->geterror()));
            } else if (!out->write_tiles(0, img.width, y0, y1, 0, 1, conv.buffer_type(), buf)) {
                throw Error(final_path, "cannot write: " + first_line(out->geterror()));
            }
        }
    }
    if (!out->close())
        throw Error(final_path, "cannot finish writing: " + first_line(out->geterror()));
}

void write_flat(const std::string& path, const std::string& final_path, const Image& img,
                const ColorConfig& config, OIIO::TypeDesc type,
                const std::string& colorspace, bool data) {
    auto out = OIIO::ImageOutput::create(final_path);
    if (!out)
        throw UsageError(final_path, "no OpenImageIO writer for this file name: " +
                                         first_line(OIIO::geterror()));
    OIIO::ImageSpec spec = make_spec(img, type);
    // Formats that store unassociated alpha get it directly from us.
    const std::string fmt = out->format_name();
    const bool unassociated = img.alpha_channel >= 0 &&
                              (fmt == "png" || fmt == "targa" || fmt == "webp" || fmt == "gif");
    if (unassociated)
        spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!data && !colorspace.empty())
        spec.attribute("oiio:ColorSpace", colorspace);
    const bool convert = !data && !colorspace.empty() && !config.is_data(colorspace) &&
                         colorspace != config.linear();
    BandConverter conv(config, colorspace, convert, type, unassociated, 0);
    const void* buf = conv.band(img, 0, img.height);
    if (!out->open(path, spec) || !out->write_image(conv.buffer_type(), buf) || !out->close())
        throw Error(final_path, "cannot write: " + first_line(out->geterror()));
}

}  // namespace texkit
