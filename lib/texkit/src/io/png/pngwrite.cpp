#include "texkit/io/pngwrite.h"

#include "texkit/io/deflate.h"
#include "texkit/core/error.h"
#include "texkit/core/parallel.h"

#include "texkit/core/strutil.h"

#include <libdeflate.h>
#include <zlib.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace texkit {

namespace {

using Bytes = std::vector<unsigned char>;

constexpr size_t kBandBytes = 256 * 1024;  // filtered bytes a band, about

// ---------------------------------------------------------------- chunks

void put_u32(Bytes& b, uint32_t v) {
    const unsigned char x[4] = {(unsigned char)(v >> 24), (unsigned char)(v >> 16),
                                (unsigned char)(v >> 8), (unsigned char)v};
    b.insert(b.end(), x, x + 4);
}

void put_u16(Bytes& b, unsigned v) {
    b.push_back((unsigned char)(v >> 8));
    b.push_back((unsigned char)v);
}

// A chunk: length, type, data, CRC of type and data.
void append_chunk(Bytes& out, const char* type, const Bytes& data) {
    put_u32(out, uint32_t(data.size()));
    const size_t at = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put_u32(out, uint32_t(crc32(0L, out.data() + at, uInt(out.size() - at))));
}

int png_color_type(int nchannels) {
    static const int kTypes[4] = {0, 4, 2, 6};  // grey, grey+alpha, RGB, RGBA
    return kTypes[nchannels - 1];
}

void append_ihdr(Bytes& out, const ImageSpec& spec) {
    Bytes d;
    put_u32(d, uint32_t(spec.width));
    put_u32(d, uint32_t(spec.height));
    d.push_back(spec.format == TypeDesc::UINT16 ? 16 : 8);
    d.push_back((unsigned char)png_color_type(spec.nchannels));
    d.push_back(0);  // deflate
    d.push_back(0);  // adaptive filtering
    d.push_back(0);  // not interlaced
    append_chunk(out, "IHDR", d);
}

void append_gama(Bytes& out, float file_gamma) {
    Bytes d;
    put_u32(d, uint32_t(std::floor(100000.0 * double(file_gamma) + 0.5)));  // libpng's png_fixed
    append_chunk(out, "gAMA", d);
}

// The gamma OpenImageIO 2.4 writes for "GammaCorrected<g>" or "Gamma<g>":
// g when it is sane, else the spec's oiio:Gamma.
float named_gamma(const ImageSpec& spec, const std::string& cs) {
    const size_t skip = istarts_with(cs, "GammaCorrected") ? 14 : 5;
    const float g = std::strtof(cs.c_str() + skip, nullptr);
    if (g >= 0.01f && g <= 10.0f)
        return g;
    return spec.get_float_attribute("oiio:Gamma", 1.0f);
}

// gAMA, sRGB and cHRM as OpenImageIO 2.4 derives them from oiio:ColorSpace
// (libpng writes them in that order).
void append_colour_chunks(Bytes& out, const ImageSpec& spec) {
    const std::string cs = spec.get_string_attribute("oiio:ColorSpace");
    if (iequals(cs, "Linear")) {
        append_gama(out, 1.0f);
    } else if (istarts_with(cs, "Gamma")) {
        append_gama(out, 1.0f / named_gamma(spec, cs));
    } else if (iequals(cs, "sRGB")) {
        // png_set_sRGB_gAMA_and_cHRM(..., PNG_sRGB_INTENT_ABSOLUTE)
        append_gama(out, 0.45455f);
        append_chunk(out, "sRGB", Bytes{3});
        Bytes d;
        for (uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u})
            put_u32(d, v);
        append_chunk(out, "cHRM", d);
    }
}

void append_offs(Bytes& out, const ImageSpec& spec) {
    Bytes d;
    put_u32(d, uint32_t(int32_t(spec.x)));
    put_u32(d, uint32_t(int32_t(spec.y)));
    d.push_back(0);  // in pixels
    append_chunk(out, "oFFs", d);
}

// DateTime "YYYY:MM:DD hh:mm:ss" as tIME; libpng ignores an invalid time.
void append_time(Bytes& out, const std::string& s) {
    int y, mo, d, h, mi, sec;
    if (std::sscanf(s.c_str(), "%4d:%02d:%02d %02d:%02d:%02d", &y, &mo, &d, &h, &mi, &sec) != 6)
        return;
    if (mo < 1 || mo > 12 || d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59 || sec < 0 ||
        sec > 60)
        return;
    Bytes b;
    put_u16(b, unsigned(y));
    for (int v : {mo, d, h, mi, sec})
        b.push_back((unsigned char)v);
    append_chunk(out, "tIME", b);
}

// libpng's png_check_keyword: printable Latin-1 kept, runs of anything else
// one space, no leading or trailing space, at most 79 bytes.
std::string png_keyword(const std::string& key) {
    std::string k;
    bool space = true;  // drops leading spaces
    for (unsigned char ch : key) {
        if (ch == 0 || k.size() >= 79)
            break;
        if ((ch > 32 && ch <= 126) || ch >= 161) {
            k += char(ch);
            space = false;
        } else if (!space) {
            k += ' ';
            space = true;
        }
    }
    if (!k.empty() && space)
        k.pop_back();
    return k;
}

// String attributes that OpenImageIO 2.4 writes as no tEXt (DateTime is tIME).
bool no_text(const std::string& name) {

    return iequals(name, "planarconfig") || iequals(name, "compression") ||
           iequals(name, "ResolutionUnit") || iequals(name, "DateTime");
}

// The tEXt keyword OpenImageIO 2.4 gives a string attribute.
std::string text_keyword(const std::string& name) {

    if (iequals(name, "Artist"))
        return "Author";
    if (iequals(name, "name") || iequals(name, "DocumentName"))
        return "Title";
    if (iequals(name, "description") || iequals(name, "ImageDescription"))
        return "Description";
    return png_keyword(name);
}

void append_texts(Bytes& out, const ImageSpec& spec) {
    for (const auto& p : spec.extra_attribs) {
        if (p.type() != TypeDesc::STRING)
            continue;
        if (no_text(p.name()))
            continue;
        const std::string key = text_keyword(p.name());
        const char* text = *static_cast<const char* const*>(p.data());
        Bytes d(key.begin(), key.end());
        d.push_back(0);
        if (text)
            d.insert(d.end(), text, text + std::strlen(text));
        append_chunk(out, "tEXt", d);
    }
}

// Signature and every chunk before IDAT, in libpng's order.
Bytes header_bytes(const ImageSpec& spec) {
    Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    append_ihdr(out, spec);
    append_colour_chunks(out, spec);
    append_offs(out, spec);
    // (The epoch is output_datetime()'s "no date known": PNG needs no
    // stand-in against a clock, and pngcheck refuses a tIME of 1970.)
    const std::string dt = spec.get_string_attribute("DateTime");
    if (!dt.empty() && dt != "1970:01:01 00:00:00")
        append_time(out, dt);
    append_texts(out, spec);
    return out;
}

// ---------------------------------------------------------------- filters

inline unsigned cost(unsigned char v) { return v < 128 ? v : 256u - v; }

inline unsigned char paeth(int a, int b, int c) {
    const int p = a + b - c;
    const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return (unsigned char)((pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c));
}

// The byte that filter T stores for x, from a (left), b (up), c (up-left).
template <int T>
inline unsigned char filtered(int x, int a, int b, int c) {
    if (T == 1)
        return (unsigned char)(x - a);
    if (T == 2)
        return (unsigned char)(x - b);
    if (T == 3)
        return (unsigned char)(x - ((a + b) >> 1));
    if (T == 4)
        return (unsigned char)(x - paeth(a, b, c));
    return (unsigned char)x;
}

// Filters one row with filter type T into dst (n bytes, no type byte);
// prev is the row above (zeros above the first). Returns the heuristic's
// sum, stopping early once it passes limit (the row is then not chosen).
// The limit is checked a block at a time so that the loops vectorise.
template <int T>
size_t apply_filter(const unsigned char* cur, const unsigned char* prev, size_t n, size_t bpp,
                    unsigned char* dst, size_t limit) {
    size_t sum = 0;
    const size_t head = std::min(bpp, n);
    for (size_t i = 0; i < head; ++i) {  // no pixel on the left
        dst[i] = filtered<T>(cur[i], 0, prev[i], 0);
        sum += cost(dst[i]);
    }
    constexpr size_t kBlock = 512;
    for (size_t i0 = head; i0 < n; i0 += kBlock) {
        const size_t i1 = std::min(n, i0 + kBlock);
        unsigned block = 0;
        for (size_t i = i0; i < i1; ++i) {
            dst[i] = filtered<T>(cur[i], cur[i - bpp], prev[i], prev[i - bpp]);
            block += cost(dst[i]);
        }
        sum += block;
        if (sum > limit)
            return sum;
    }
    return sum;
}

using FilterFn = size_t (*)(const unsigned char*, const unsigned char*, size_t, size_t,
                            unsigned char*, size_t);
constexpr FilterFn kFilters[5] = {apply_filter<0>, apply_filter<1>, apply_filter<2>,
                                  apply_filter<3>, apply_filter<4>};

// Which filters libpng tries: all of them, except those that a one-row or
// one-column image cannot use (png_write_start_row).
unsigned allowed_filters(int width, int height) {
    unsigned f = 0x1f;  // bit t: filter type t
    if (height == 1)
        f &= ~((1u << 2) | (1u << 3) | (1u << 4));
    if (width == 1)
        f &= ~((1u << 1) | (1u << 3) | (1u << 4));
    return f;
}

// One row as libpng's default heuristic filters it: out gets the type byte
// and n filtered bytes; try_ is scratch of n bytes.
void filter_row(const unsigned char* cur, const unsigned char* prev, size_t n, size_t bpp,
                unsigned filters, unsigned char* out, Bytes& try_) {
    size_t best = kFilters[0](cur, prev, n, bpp, out + 1, SIZE_MAX);
    out[0] = 0;
    for (int t = 1; t <= 4; ++t) {
        if (!(filters & (1u << t)))
            continue;
        const size_t sum = kFilters[t](cur, prev, n, bpp, try_.data(), best);
        if (sum < best) {
            best = sum;
            out[0] = (unsigned char)t;
            std::memcpy(out + 1, try_.data(), n);
        }
    }
}

// ---------------------------------------------------------------- bands

struct Band {
    Bytes chunk;         // the IDAT chunk, whole (the last band's lacks adler32)
    uint32_t adler = 1;  // of the band's filtered bytes
    size_t length = 0;   // filtered bytes
    uint32_t crc = 0;    // running CRC of type and data (the last band's, unfinished)
};

// What every band needs to know about the image.
struct Layout {
    int width = 0, height = 0;
    size_t row_bytes = 0;  // unfiltered, in file order
    size_t bpp = 0;        // bytes a pixel
    unsigned filters = 0x1f;
    int level = 6;
};

unsigned char zlib_flevel(int level) { return level < 2 ? 0 : level < 6 ? 1 : level == 6 ? 2 : 3; }

Bytes zlib_header(int level) {
    unsigned h = (0x78u << 8) | (unsigned(zlib_flevel(level)) << 6);
    h += 31 - h % 31;
    return {(unsigned char)(h >> 8), (unsigned char)h};
}

// Rows [y0, y1) of the image, whose codes (file byte order) start at row
// codes_y0 in codes (which holds row y0 - 1 too, for the filters), filtered
// and deflated into one IDAT chunk.
Band encode_band(const Layout& L, const unsigned char* codes, int codes_y0, int y0, int y1) {
    const size_t stride = L.row_bytes + 1;
    thread_local Bytes filtered, try_, zeros;
    filtered.resize(size_t(y1 - y0) * stride);
    try_.resize(L.row_bytes);
    zeros.assign(L.row_bytes, 0);
    for (int y = y0; y < y1; ++y) {
        const unsigned char* cur = codes + size_t(y - codes_y0) * L.row_bytes;
        const unsigned char* prev = y > 0 ? cur - L.row_bytes : zeros.data();
        filter_row(cur, prev, L.row_bytes, L.bpp, L.filters, filtered.data() + size_t(y - y0) * stride,
                   try_);
    }
    Band b;
    b.length = filtered.size();
    b.adler = libdeflate_adler32(1, filtered.data(), b.length);
    // Room for the worst case at once: no reallocation as the band is deflated.
    b.chunk.reserve(8 + 2 + libdeflate_deflate_compress_bound(nullptr, b.length) + 8);
    b.chunk.resize(8);  // length and type, filled below
    if (y0 == 0) {
        const Bytes h = zlib_header(L.level);
        b.chunk.insert(b.chunk.end(), h.begin(), h.end());
    }
    deflate_band(filtered.data(), b.length, L.level, y1 == L.height, b.chunk);
    std::memcpy(b.chunk.data() + 4, "IDAT", 4);
    b.crc = libdeflate_crc32(0, b.chunk.data() + 4, b.chunk.size() - 4);
    return b;
}

// Closes a chunk whose bytes after the length are all in place: length, CRC.
void seal_chunk(Band& b) {
    const uint32_t n = uint32_t(b.chunk.size() - 8);
    for (int i = 0; i < 4; ++i)
        b.chunk[size_t(i)] = (unsigned char)(n >> (24 - 8 * i));
    put_u32(b.chunk, b.crc);
}

bool type_supported(TypeDesc t) {
    return t == TypeDesc::UINT8 || t == TypeDesc::UINT16;
}

}  // namespace

bool png_spec_supported(const ImageSpec& spec) {
    if (spec.nchannels < 1 || spec.nchannels > 4 || !type_supported(spec.format) ||
        spec.width < 1 || spec.height < 1 || spec.depth > 1)
        return false;
    for (const char* name : {"ICCProfile", "XResolution", "YResolution", "PixelAspectRatio"})
        if (spec.extra_attribs.contains(name))
            return false;
    // libpng refuses a keyword that its rules leave empty.
    for (const auto& p : spec.extra_attribs)
        if (p.type() == TypeDesc::STRING && !no_text(p.name()) &&
            text_keyword(p.name()).empty())
            return false;
    return true;
}

int default_png_band_rows(int width, int nchannels, TypeDesc type) {
    const size_t stride = size_t(width) * size_t(nchannels) * type.size() + 1;
    return int(std::max<size_t>(1, (kBandBytes + stride / 2) / stride));
}

// ---------------------------------------------------------------- writer

struct PngWriter::Impl {
    std::string path, final_path;
    FILE* file = nullptr;
    Layout layout;
    bool swap16 = false;  // 16-bit codes to big-endian
    int band_rows = 1, batch_bands = 1, threads = 0;
    Bytes pending;        // codes of rows [pending_y0, next_y), file byte order
    int pending_y0 = 0, next_y = 0, band_y = 0;
    uint32_t adler = 1;
    bool finished = false;

    ~Impl() {
        if (file)
            std::fclose(file);
    }
    void write_bytes(const unsigned char* p, size_t n) {
        if (n && std::fwrite(p, 1, n, file) != n)
            throw Error(final_path, std::string("cannot write: ") + std::strerror(errno));
    }
    void append_codes(int nrows, const void* codes);
    void compress(int nbands);
    void drop_rows_before(int y);
    void close_file();
};

void PngWriter::Impl::append_codes(int nrows, const void* codes) {
    const size_t n = size_t(nrows) * layout.row_bytes;
    const size_t at = pending.size();
    pending.resize(at + n);
    std::memcpy(pending.data() + at, codes, n);
    if (swap16)
        for (size_t i = at; i + 1 < at + n; i += 2)
            std::swap(pending[i], pending[i + 1]);
    next_y += nrows;
}

// Compresses the next nbands bands in parallel and writes them in order.
void PngWriter::Impl::compress(int nbands) {
    std::vector<Band> bands(static_cast<size_t>(nbands));
    const int y_start = band_y;
    try {  // parallel_for rethrows a band's exception here (parallel.h)
        texkit::parallel_for_chunked(
            0, nbands, 1,
            [&](int64_t b0, int64_t b1) {
                for (int64_t i = b0; i < b1; ++i) {
                    const int y0 = y_start + int(i) * band_rows;
                    const int y1 = std::min(y0 + band_rows, layout.height);
                    bands[size_t(i)] = encode_band(layout, pending.data(), pending_y0, y0, y1);
                }
            },
            parallel_options(threads));
    } catch (const std::exception& e) {
        throw Error(final_path, std::string("cannot write: ") + e.what());
    }
    for (Band& b : bands) {
        adler = uint32_t(adler32_combine(adler, b.adler, z_off_t(b.length)));
        const bool last = &b == &bands.back() && band_y + band_rows * nbands >= layout.height;
        if (last) {  // the stream's adler32 closes the last chunk
            const size_t at = b.chunk.size();
            put_u32(b.chunk, adler);
            b.crc = uint32_t(crc32(b.crc, b.chunk.data() + at, 4));
        }
        seal_chunk(b);
        write_bytes(b.chunk.data(), b.chunk.size());
        Bytes().swap(b.chunk);
    }
    band_y = std::min(layout.height, band_y + band_rows * nbands);
    drop_rows_before(band_y - 1);
}

// Keeps only the rows from y on: the row above the next band, for its filters.
void PngWriter::Impl::drop_rows_before(int y) {
    if (y <= pending_y0)
        return;
    const size_t n = size_t(y - pending_y0) * layout.row_bytes;
    pending.erase(pending.begin(), pending.begin() + std::ptrdiff_t(n));
    pending_y0 = y;
}

// Every byte on the disk, or an Error: a full disk shows at fflush (or at
// fsync on file systems that allocate late). A file that cannot be synced
// (EINVAL: a pipe or a device) has nothing more to check.
void PngWriter::Impl::close_file() {
    FILE* f = file;
    file = nullptr;
    int err = 0;
    if (std::fflush(f) != 0)
        err = errno;
    else if (::fsync(fileno(f)) != 0 && errno != EINVAL)
        err = errno;
    if (std::fclose(f) != 0 && err == 0)
        err = errno;
    if (err != 0)
        throw Error(final_path, std::string("cannot write: ") + std::strerror(err));
}

PngWriter::PngWriter(const std::string& path, const std::string& final_path,
                     const ImageSpec& spec, const PngWriteOptions& opts)
    : impl_(new Impl) {
    Impl& m = *impl_;
    m.path = path;
    m.final_path = final_path;
    if (!png_spec_supported(spec))
        throw Error(final_path, "PNG writer: unsupported image (" + std::to_string(spec.nchannels) +
                                    " channels of " + spec.format.c_str() + ")");
    Layout& L = m.layout;
    L.width = spec.width;
    L.height = spec.height;
    L.bpp = size_t(spec.nchannels) * spec.format.size();
    L.row_bytes = size_t(spec.width) * L.bpp;
    L.filters = allowed_filters(spec.width, spec.height);
    L.level = std::clamp(opts.level, 0, 9);
    m.swap16 = spec.format == TypeDesc::UINT16;
    m.band_rows = opts.band_rows > 0 ? opts.band_rows
                                     : default_png_band_rows(spec.width, spec.nchannels, spec.format);
    m.threads = opts.threads;
    const int nthreads = opts.threads > 0 ? opts.threads : hardware_threads();
    m.batch_bands = std::max(8, 4 * nthreads);
    m.file = std::fopen(path.c_str(), "wb");
    if (!m.file)
        throw Error(final_path, std::string("cannot create: ") + std::strerror(errno));
    const Bytes head = header_bytes(spec);
    m.write_bytes(head.data(), head.size());
}

PngWriter::~PngWriter() = default;

int PngWriter::band_rows() const { return impl_->band_rows; }

int PngWriter::rows_per_call() const { return impl_->band_rows * impl_->batch_bands; }

void PngWriter::write_rows(int nrows, const void* codes) {
    Impl& m = *impl_;
    if (m.finished || nrows < 0 || m.next_y + nrows > m.layout.height)
        throw Error(m.final_path, "PNG writer: more rows than the image holds");
    m.append_codes(nrows, codes);
    // Compress whole batches of bands, never the last band of the image
    // before finish() (it ends the stream).
    for (;;) {
        const int ready = (m.next_y - m.band_y) / m.band_rows;
        const bool holds_last = m.band_y + m.batch_bands * m.band_rows >= m.layout.height;
        if (ready < m.batch_bands || holds_last)
            break;
        m.compress(m.batch_bands);
    }
}

void PngWriter::finish() {
    Impl& m = *impl_;
    if (m.next_y != m.layout.height)
        throw Error(m.final_path, "PNG writer: " + std::to_string(m.next_y) + " of " +
                                      std::to_string(m.layout.height) + " rows given");
    const int left = (m.layout.height - m.band_y + m.band_rows - 1) / m.band_rows;
    m.compress(left);
    Bytes iend;
    append_chunk(iend, "IEND", Bytes());
    m.write_bytes(iend.data(), iend.size());
    m.finished = true;
    m.close_file();
}

void write_png(const std::string& path, const std::string& final_path, const ImageSpec& spec,
               const void* codes, const PngWriteOptions& opts) {
    PngWriter w(path, final_path, spec, opts);
    w.write_rows(spec.height, codes);
    w.finish();
}

}  // namespace texkit
