#include "texkit/io/pngread.h"

#include "pngfast.h"

#include "texkit/core/error.h"
#include "texkit/sys/files.h"

#include "texkit/core/strutil.h"

#include <spng.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace texkit {

namespace {

// What spng decodes to, and how many channels of what type that gives, for
// OpenImageIO's expansion of the stored pixels (png_set_expand: palette to
// RGB, grey below 8 bits to 8, tRNS to alpha).
struct Target {
    int fmt = SPNG_FMT_PNG;
    int flags = 0;
    int nchannels = 1;
    TypeDesc type = TypeDesc::UINT8;
};

Target target_for(const spng_ihdr& h, bool trns) {
    Target t;
    const bool deep = h.bit_depth == 16;
    t.type = deep ? TypeDesc::UINT16 : TypeDesc::UINT8;
    switch (h.color_type) {
    case SPNG_COLOR_TYPE_GRAYSCALE:
        t.nchannels = trns ? 2 : 1;
        t.fmt = trns ? (deep ? SPNG_FMT_GA16 : SPNG_FMT_GA8) : (deep ? SPNG_FMT_PNG : SPNG_FMT_G8);
        break;
    case SPNG_COLOR_TYPE_TRUECOLOR:
        t.nchannels = trns ? 4 : 3;
        t.fmt = trns ? (deep ? SPNG_FMT_RGBA16 : SPNG_FMT_RGBA8) : SPNG_FMT_PNG;
        break;
    case SPNG_COLOR_TYPE_INDEXED:
        t.type = TypeDesc::UINT8;
        t.nchannels = trns ? 4 : 3;
        t.fmt = trns ? SPNG_FMT_RGBA8 : SPNG_FMT_RGB8;
        break;
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA: t.nchannels = 2; break;
    default: t.nchannels = 4; break;  // RGBA
    }
    if (trns)
        t.flags |= SPNG_DECODE_TRNS;
    return t;
}

// OpenImageIO's names: Y (and A) for grey, R G B (A) for colour.
void name_channels(ImageSpec& spec) {
    spec.default_channel_names();
    if (spec.nchannels <= 2) {
        spec.channelnames[0] = "Y";
        if (spec.nchannels == 2)
            spec.channelnames[1] = "A";
    }
    spec.alpha_channel = spec.nchannels == 2 || spec.nchannels == 4 ? spec.nchannels - 1 : -1;
}

// The text chunks under OpenImageIO's attribute names.
void add_texts(spng_ctx* ctx, ImageSpec& spec) {
    uint32_t n = 0;
    if (spng_get_text(ctx, nullptr, &n) != 0 || n == 0)
        return;
    std::vector<spng_text> texts(n);
    if (spng_get_text(ctx, texts.data(), &n) != 0)
        return;
    for (const spng_text& t : texts) {
        std::string key = t.keyword;
        if (iequals(key, "Description"))
            key = "ImageDescription";
        else if (iequals(key, "Author"))
            key = "Artist";
        else if (iequals(key, "Title"))
            key = "DocumentName";
        spec.attribute(key, std::string(t.text, t.length));
    }
}

// Colour facts and the attributes OpenImageIO derives from them.
void read_colour(spng_ctx* ctx, PngHeader& h, ImageSpec& spec) {
    uint8_t intent = 0;
    h.has_srgb = spng_get_srgb(ctx, &intent) == 0;
    h.has_gama = spng_get_gama(ctx, &h.gama) == 0;
    spng_iccp iccp;
    h.has_iccp = spng_get_iccp(ctx, &iccp) == 0;
    if (h.has_srgb) {
        spec.attribute("oiio:ColorSpace", "sRGB");
    } else if (h.has_gama && h.gama > 0) {
        // OpenImageIO rounds the gamma to hundredths (2.2, not 2.19998).
        const float g = std::round(100.0f * float(1.0 / h.gama)) / 100.0f;
        spec.attribute("oiio:Gamma", g);
        spec.attribute("oiio:ColorSpace", g == 1.0f ? std::string("linear")
                                                    : format_string("Gamma%.2g", g));
    } else {
        spec.attribute("oiio:ColorSpace", "sRGB");  // OpenImageIO's default for PNG
    }
    if (h.has_iccp && iccp.profile_len)
        spec.attribute("ICCProfile", TypeDesc(TypeDesc::UINT8, int(iccp.profile_len)),
                       iccp.profile);
}

void add_time(spng_ctx* ctx, ImageSpec& spec) {
    spng_time t;
    if (spng_get_time(ctx, &t) == 0)
        spec.attribute("DateTime", format_string("%4d:%02d:%02d %02d:%02d:%02d", t.year,
                                                          t.month, t.day, t.hour, t.minute, t.second));
}

}  // namespace

struct PngRowReader::Impl {
    std::string path;
    FILE* file = nullptr;
    spng_ctx* ctx = nullptr;
    PngHeader header;
    ImageSpec spec;
    Target target;
    size_t row_bytes = 0;
    int next_row = 0;
    std::vector<unsigned char> whole;  // an interlaced image, decoded at once
    std::unique_ptr<PngFastRows> fast;  // the plain layouts' rows (pngfast.h)

    ~Impl() {
        if (ctx)
            spng_ctx_free(ctx);
        if (file)
            std::fclose(file);
    }
    [[noreturn]] void fail(const char* what, int rc) const {
        throw Error(path, std::string(what) + ": " + spng_strerror(rc));
    }
    void start_decoding();
};

PngRowReader::PngRowReader() : impl_(new Impl) {}
PngRowReader::~PngRowReader() = default;

std::unique_ptr<PngRowReader> PngRowReader::open(const std::string& path) {
    std::unique_ptr<PngRowReader> r(new PngRowReader);
    Impl& m = *r->impl_;
    m.path = path;
    check_regular_file(path);
    m.file = std::fopen(path.c_str(), "rb");
    if (!m.file)
        throw Error(path, std::string("cannot open: ") + std::strerror(errno));
    m.ctx = spng_ctx_new(0);
    if (!m.ctx)
        throw Error(path, "cannot start a PNG decoder");
    spng_set_png_file(m.ctx, m.file);
    spng_ihdr ihdr;
    if (const int rc = spng_get_ihdr(m.ctx, &ihdr))
        m.fail("not a readable PNG file", rc);
    spng_trns trns;
    m.header.bit_depth = ihdr.bit_depth;
    m.header.color_type = ihdr.color_type;
    m.header.interlaced = ihdr.interlace_method != 0;
    m.header.has_trns = spng_get_trns(m.ctx, &trns) == 0;
    m.target = target_for(ihdr, m.header.has_trns);
    m.spec = ImageSpec(int(ihdr.width), int(ihdr.height), m.target.nchannels, m.target.type);
    name_channels(m.spec);
    read_colour(m.ctx, m.header, m.spec);
    add_time(m.ctx, m.spec);
    add_texts(m.ctx, m.spec);
    m.row_bytes = m.spec.scanline_bytes();
    return r;
}

// Starts the decoder on the first read: row by row, or an interlaced
// image whole (its passes interleave the rows).
void PngRowReader::Impl::start_decoding() {
    if (PngFastRows::takes(header)) {
        fast = std::make_unique<PngFastRows>(path, spec.width, spec.height, spec.nchannels, header.bit_depth);
        return;
    }
    if (header.interlaced) {
        whole.resize(row_bytes * size_t(spec.height));
        if (const int rc = spng_decode_image(ctx, whole.data(), whole.size(), target.fmt, target.flags))
            fail("truncated or corrupt", rc);
        return;
    }
    if (const int rc = spng_decode_image(ctx, nullptr, 0, target.fmt,
                                         target.flags | SPNG_DECODE_PROGRESSIVE))
        fail("truncated or corrupt", rc);
}

void PngRowReader::read_rows(int y0, int y1, void* dst) {
    Impl& m = *impl_;
    if (y0 != m.next_row || y1 < y0 || y1 > m.spec.height)
        throw Error(m.path, "PNG rows are read in order: asked for rows " + std::to_string(y0) +
                                "-" + std::to_string(y1) + " after row " + std::to_string(m.next_row));
    if (y0 == 0 && y1 > 0)
        m.start_decoding();
    auto* out = static_cast<unsigned char*>(dst);
    for (int y = y0; y < y1; ++y, out += m.row_bytes) {
        if (m.fast) {
            m.fast->read_row(out);
            continue;
        }
        if (m.header.interlaced) {
            std::memcpy(out, m.whole.data() + size_t(y) * m.row_bytes, m.row_bytes);
            continue;
        }
        const int rc = spng_decode_row(m.ctx, out, m.row_bytes);
        if (rc != 0 && !(rc == SPNG_EOI && y == m.spec.height - 1))
            m.fail("truncated or corrupt", rc);
    }
    m.next_row = y1;
    // The rest of the file after the last row: the image data's CRC
    // (unchecked until the stream ends) and the chunks up to IEND.
    if (y1 == m.spec.height && y1 > y0) {
        if (m.fast)
            m.fast->finish();
        else if (const int rc = spng_decode_chunks(m.ctx))
            m.fail("truncated or corrupt", rc);
    }
}

int PngRowReader::width() const { return impl_->spec.width; }
int PngRowReader::height() const { return impl_->spec.height; }
int PngRowReader::nchannels() const { return impl_->spec.nchannels; }
TypeDesc PngRowReader::type() const { return impl_->spec.format; }
const PngHeader& PngRowReader::header() const { return impl_->header; }
const ImageSpec& PngRowReader::spec() const { return impl_->spec; }

}  // namespace texkit
