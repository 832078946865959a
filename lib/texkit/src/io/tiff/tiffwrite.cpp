#include "texkit/io/tiffwrite.h"
#include "tifferrors.h"
#include "texkit/io/deflate.h"
#include "texkit/core/parallel.h"

#include "texkit/core/error.h"

#include "texkit/core/strutil.h"
#include <libdeflate.h>
#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstring>
#include <vector>

namespace texkit {

namespace {

// The libdeflate level whose output is byte for byte what libtiff writes
// when OpenImageIO asks for "zip" (Debian's libtiff deflates through
// libdeflate): the same tiles, so the same file sizes.
constexpr int kZipLevel = 7;

bool is_zip(const std::string& c) { return c == "zip" || c == "deflate"; }

// The attributes a TIFF directory carries, as OpenImageIO's writer maps
// them; "texkit:" ones travel in ImageDescription (imageio.cpp).
bool known_attribute(const std::string& name) {
    static const char* known[] = {"compression", "textureformat", "wrapmodes",   "DateTime",
                                  "ImageDescription", "oiio:ColorSpace", "worldtocamera",
                                  "worldtoscreen", "tiff:bigtiff"};
    for (const char* k : known)
        if (name == k)
            return true;
    return starts_with(name, "texkit:");
}

bool supported_type(TypeDesc t) {
    return t == TypeDesc::UINT8 || t == TypeDesc::UINT16 ||
           t == TypeDesc::FLOAT;
}

// TIFF's horizontal differencing (Predictor 2) on one tile row of n
// samples, stride = samples per pixel, as libtiff's horDiff8/16.
template <class T>
void horizontal_difference(T* row, size_t n, size_t stride) {
    for (size_t i = n; i-- > stride;)
        row[i] = T(row[i] - row[i - stride]);
}

// TIFF's floating-point predictor (Predictor 3, libtiff's fpDiff): the
// row's bytes regrouped most significant byte first, then differenced.
void float_difference(unsigned char* row, size_t bytes, size_t stride, std::vector<unsigned char>& tmp) {
    const size_t n = bytes / 4;
    tmp.assign(row, row + bytes);
    for (size_t i = 0; i < n; ++i)
        for (size_t b = 0; b < 4; ++b)
            row[(3 - b) * n + i] = tmp[4 * i + b];  // little-endian host
    horizontal_difference(row, bytes, stride);
}

void apply_predictor(unsigned char* tile, int tw, int th, int nc, TypeDesc type) {
    const size_t samples = size_t(tw) * size_t(nc);
    const size_t row_bytes = samples * type.size();
    std::vector<unsigned char> tmp;
    for (int y = 0; y < th; ++y) {
        unsigned char* row = tile + size_t(y) * row_bytes;
        if (type == TypeDesc::UINT8)
            horizontal_difference(row, samples, size_t(nc));
        else if (type == TypeDesc::UINT16)
            horizontal_difference(reinterpret_cast<uint16_t*>(row), samples, size_t(nc));
        else
            float_difference(row, row_bytes, size_t(nc), tmp);
    }
}

}  // namespace

bool tiled_tiff_supports(const ImageSpec& spec) {
    if (!supported_type(spec.format) || !spec.channelformats.empty() || spec.tile_width <= 0 ||
        spec.tile_height <= 0 || spec.tile_depth > 1 || spec.depth > 1)
        return false;
    const std::string c = spec.get_string_attribute("compression", "none");
    if (!is_zip(c) && c != "none")
        return false;
    for (const auto& p : spec.extra_attribs)
        if (!known_attribute(p.name()))
            return false;
    return true;
}

struct TiledTiffWriter::Impl {
    std::string path, final_path;
    int threads = 0;
    std::string error;  // libtiff's first error message
    TIFF* tif = nullptr;
    ImageSpec spec;
    bool zip = false;
    int next_row = 0;
    int levels = 0;

    [[noreturn]] void fail(const std::string& what) const {
        throw Error(final_path, what + (error.empty() ? std::string() : ": " + error));
    }
    void open(bool bigtiff);
    void set_tags();
    void set_text_tags();
    void write_exif_colorspace();
};

TiledTiffWriter::TiledTiffWriter(const std::string& path, const std::string& final_path, int threads)
    : impl_(std::make_unique<Impl>()) {
    impl_->path = path;
    impl_->final_path = final_path;
    impl_->threads = threads;
}

TiledTiffWriter::~TiledTiffWriter() {
    if (impl_->tif)
        TIFFClose(impl_->tif);  // the caller's AtomicFile removes what is left
}

void TiledTiffWriter::Impl::open(bool bigtiff) {
    tif = open_tiff_quietly(path, bigtiff ? "w8" : "w", &error);
    if (!tif)
        fail("cannot write");
}

// OpenImageIO stores an sRGB colour space as EXIF ColorSpace 1, in an EXIF
// directory that the first image directory points to. The EXIF directory is
// written first so that the image directories can follow one another.
void TiledTiffWriter::Impl::write_exif_colorspace() {
    uint64_t offset = 0;
    if (TIFFCreateEXIFDirectory(tif) != 0 || !TIFFSetField(tif, EXIFTAG_COLORSPACE, uint16_t(1)) ||
        !TIFFWriteCustomDirectory(tif, &offset) || TIFFCreateDirectory(tif) != 0)
        fail("cannot write the EXIF colour space");
    TIFFSetField(tif, TIFFTAG_EXIFIFD, offset);
}

void TiledTiffWriter::Impl::set_tags() {
    const int nc = spec.nchannels;
    const bool rgb = nc >= 3;
    TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, uint32_t(spec.width));
    TIFFSetField(tif, TIFFTAG_IMAGELENGTH, uint32_t(spec.height));
    TIFFSetField(tif, TIFFTAG_TILEWIDTH, uint32_t(spec.tile_width));
    TIFFSetField(tif, TIFFTAG_TILELENGTH, uint32_t(spec.tile_height));
    TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, uint16_t(nc));
    TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, uint16_t(spec.format.size() * 8));
    TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT,
                 uint16_t(spec.format == TypeDesc::FLOAT ? SAMPLEFORMAT_IEEEFP : SAMPLEFORMAT_UINT));
    TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, uint16_t(rgb ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK));
    TIFFSetField(tif, TIFFTAG_PLANARCONFIG, uint16_t(PLANARCONFIG_CONTIG));
    TIFFSetField(tif, TIFFTAG_ORIENTATION, uint16_t(ORIENTATION_TOPLEFT));
    const int ncolor = rgb ? 3 : 1;
    if (nc > ncolor) {
        std::vector<uint16_t> extra(size_t(nc - ncolor), EXTRASAMPLE_UNSPECIFIED);
        if (spec.alpha_channel >= ncolor && spec.alpha_channel < nc)
            extra[size_t(spec.alpha_channel - ncolor)] = EXTRASAMPLE_ASSOCALPHA;
        TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, uint16_t(extra.size()), extra.data());
    }
    TIFFSetField(tif, TIFFTAG_COMPRESSION, uint16_t(zip ? COMPRESSION_ADOBE_DEFLATE : COMPRESSION_NONE));
    if (zip)
        TIFFSetField(tif, TIFFTAG_PREDICTOR,
                     uint16_t(spec.format == TypeDesc::FLOAT ? PREDICTOR_FLOATINGPOINT
                                                                   : PREDICTOR_HORIZONTAL));
    set_text_tags();
}

void TiledTiffWriter::Impl::set_text_tags() {
    auto text = [&](const char* name, uint32_t tag) {
        const std::string v = spec.get_string_attribute(name);
        if (!v.empty())
            TIFFSetField(tif, tag, v.c_str());
    };
    text("ImageDescription", TIFFTAG_IMAGEDESCRIPTION);
    text("DateTime", TIFFTAG_DATETIME);
    text("textureformat", TIFFTAG_PIXAR_TEXTUREFORMAT);
    text("wrapmodes", TIFFTAG_PIXAR_WRAPMODES);
    auto matrix = [&](const char* name, uint32_t tag) {
        const ParamValue* p = spec.find_attribute(name, TypeMatrix);
        if (p)
            TIFFSetField(tif, tag, static_cast<const float*>(p->data()));
    };
    matrix("worldtocamera", TIFFTAG_PIXAR_MATRIX_WORLDTOCAMERA);
    matrix("worldtoscreen", TIFFTAG_PIXAR_MATRIX_WORLDTOSCREEN);
}

void TiledTiffWriter::begin_level(const ImageSpec& spec) {
    Impl& m = *impl_;
    TEXKIT_CHECK(tiled_tiff_supports(spec));
    TEXKIT_CHECK(!m.tif || m.next_row < 0);
    if (!m.tif)
        m.open(spec.get_int_attribute("tiff:bigtiff") != 0);
    m.spec = spec;
    m.zip = is_zip(spec.get_string_attribute("compression", "none"));
    m.next_row = 0;
    if (m.levels == 0 && iequals(spec.get_string_attribute("oiio:ColorSpace"), "sRGB"))
        m.write_exif_colorspace();
    m.set_tags();
}

// One tile of the band, zero-padded past the image's edge (so the file is
// the same bytes from run to run), predicted and deflated.
static std::vector<unsigned char> tile_bytes(const ImageSpec& spec, bool zip, int tx, int ty,
                                             int y0, int y1, const unsigned char* band) {
    const int tw = spec.tile_width, th = spec.tile_height, nc = spec.nchannels;
    const size_t px = spec.format.size() * size_t(nc);
    const size_t band_row = px * size_t(spec.width);
    const int w = std::min(tw, spec.width - tx), h = std::min(th, y1 - ty);
    std::vector<unsigned char> tile(px * size_t(tw) * size_t(th), 0);
    for (int y = 0; y < h; ++y)
        std::memcpy(tile.data() + size_t(y) * tw * px,
                    band + size_t(ty - y0 + y) * band_row + size_t(tx) * px, size_t(w) * px);
    if (!zip)
        return tile;
    apply_predictor(tile.data(), tw, th, nc, spec.format);
    libdeflate_compressor* c = thread_deflater(kZipLevel);
    std::vector<unsigned char> out(libdeflate_zlib_compress_bound(c, tile.size()));
    out.resize(libdeflate_zlib_compress(c, tile.data(), tile.size(), out.data(), out.size()));
    return out;
}

TiledTiffWriter::Tiles TiledTiffWriter::compress_band(const ImageSpec& spec, int y0, int y1,
                                                      const void* pixels) const {
    const int tw = spec.tile_width, th = spec.tile_height;
    TEXKIT_CHECK(y0 % th == 0 && y1 > y0 && y1 <= spec.height);
    TEXKIT_CHECK(y1 % th == 0 || y1 == spec.height);
    const int ntx = (spec.width + tw - 1) / tw;
    const int nty = (y1 - y0 + th - 1) / th;
    const auto* band = static_cast<const unsigned char*>(pixels);
    const bool zip = is_zip(spec.get_string_attribute("compression", "none"));
    Tiles tiles(size_t(ntx) * size_t(nty));
    texkit::parallel_for(
        int64_t(0), int64_t(tiles.size()),
        [&](int64_t i) {
            const int tx = int(i % ntx) * tw, ty = y0 + int(i / ntx) * th;
            tiles[size_t(i)] = tile_bytes(spec, zip, tx, ty, y0, y1, band);
        },
        parallel_options(impl_->threads));
    return tiles;
}

void TiledTiffWriter::write_tiles(int y0, int y1, const Tiles& tiles) {
    Impl& m = *impl_;
    const int tw = m.spec.tile_width, th = m.spec.tile_height;
    const int ntx = (m.spec.width + tw - 1) / tw;
    TEXKIT_CHECK(y0 == m.next_row && y1 <= m.spec.height);
    TEXKIT_CHECK(tiles.size() == size_t(ntx) * size_t((y1 - y0 + th - 1) / th));
    for (size_t i = 0; i < tiles.size(); ++i) {
        const uint32_t index = TIFFComputeTile(m.tif, uint32_t(int(i % ntx) * tw),
                                               uint32_t(y0 + int(i / ntx) * th), 0, 0);
        if (TIFFWriteRawTile(m.tif, index, const_cast<unsigned char*>(tiles[i].data()),
                             tmsize_t(tiles[i].size())) < 0)
            m.fail("cannot write");
    }
    m.next_row = y1;
}

void TiledTiffWriter::write_band(int y0, int y1, const void* pixels) {
    write_tiles(y0, y1, compress_band(impl_->spec, y0, y1, pixels));
}

void TiledTiffWriter::update_tags(const ImageSpec& spec) {
    TEXKIT_CHECK(spec.width == impl_->spec.width && spec.height == impl_->spec.height);
    impl_->spec = spec;
    impl_->set_text_tags();
}

void TiledTiffWriter::end_level() {
    Impl& m = *impl_;
    TEXKIT_CHECK(m.next_row == m.spec.height);
    if (!TIFFWriteDirectory(m.tif))
        m.fail("cannot write");
    m.next_row = -1;  // between levels
    ++m.levels;
}

void TiledTiffWriter::close() {
    Impl& m = *impl_;
    if (!m.tif)
        throw Error(m.final_path, "nothing to write");
    const bool flushed = TIFFFlush(m.tif) != 0;
    TIFFClose(m.tif);
    m.tif = nullptr;
    if (!flushed)
        m.fail("cannot finish writing");
}

}  // namespace texkit
