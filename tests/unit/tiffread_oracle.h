// The differential oracle of test_tiffread.cpp: a file read through
// texkit's TIFF reader (tiffread.h) and through OpenImageIO's ImageInput,
// subimage by subimage and level by level: the same spec (every field,
// every attribute with its name, type, values and place) and the same pixels
// to the bit, in the file's type and as float, whole and in bands; or both
// refuse. Plus a libtiff writer for the variants OpenImageIO's writer does
// not make (predictors, byte orders, strips, ExtraSamples, tags).
#pragma once

#include "texkit/io/codec.h"
#include "texkit/io/codecs.h"
#include "texkit/core/error.h"
#include "texkit/io/imageio.h"
#include "texkit/io/tiffread.h"
#include "texkit/io/oiioconvert.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <tiffio.h>

#include <cstring>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace tiffread_oracle {

inline std::string describe(const texkit::ImageSpec& s) {
    std::ostringstream o;
    o << s.width << "x" << s.height << "x" << s.depth << "+" << s.x << "+" << s.y << "+" << s.z << " full "
      << s.full_width << "x" << s.full_height << "x" << s.full_depth << "+" << s.full_x << "+" << s.full_y << "+"
      << s.full_z << " tile " << s.tile_width << "x" << s.tile_height << "x" << s.tile_depth << " "
      << s.nchannels << " x " << s.format.c_str() << " (" << s.channelformats.size() << ") alpha "
      << s.alpha_channel << " z " << s.z_channel << (s.deep ? " deep" : "") << " channels";
    for (const auto& n : s.channelnames)
        o << " " << n;
    o << "\n";
    for (const auto& p : s.extra_attribs) {
        o << "  " << p.name() << " " << p.type().c_str() << "[" << p.nvalues() << "] = ";
        if (p.type().basetype == texkit::TypeDesc::STRING) {
            o << "\"" << p.get_string() << "\"";
        } else {
            const auto* b = static_cast<const unsigned char*>(p.data());
            o << p.get_string(16) << " (bytes";
            for (size_t i = 0; i < std::min<size_t>(p.datasize(), 16); ++i)
                o << " " << int(b[i]);
            o << ")";
        }
        o << "\n";
    }
    return o.str();
}

inline bool same_attribute(const texkit::ParamValue& a, const texkit::ParamValue& b) {
    if (a.name() != b.name() || a.type() != b.type() || a.nvalues() != b.nvalues())
        return false;
    if (a.type().basetype == texkit::TypeDesc::STRING) {
        for (int i = 0; i < a.nvalues(); ++i)
            if (a.get_ustring(i) != b.get_ustring(i))
                return false;
        return true;
    }
    return std::memcmp(a.data(), b.data(), a.datasize()) == 0;
}

inline bool same_spec(const texkit::ImageSpec& a, const texkit::ImageSpec& b) {
    if (a.x != b.x || a.y != b.y || a.z != b.z || a.width != b.width || a.height != b.height ||
        a.depth != b.depth || a.full_x != b.full_x || a.full_y != b.full_y || a.full_z != b.full_z ||
        a.full_width != b.full_width || a.full_height != b.full_height || a.full_depth != b.full_depth ||
        a.tile_width != b.tile_width || a.tile_height != b.tile_height || a.tile_depth != b.tile_depth ||
        a.nchannels != b.nchannels || a.format != b.format || a.channelformats != b.channelformats ||
        a.channelnames != b.channelnames || a.alpha_channel != b.alpha_channel || a.z_channel != b.z_channel ||
        a.deep != b.deep || a.extra_attribs.size() != b.extra_attribs.size())
        return false;
    for (size_t i = 0; i < a.extra_attribs.size(); ++i)
        if (!same_attribute(a.extra_attribs[i], b.extra_attribs[i]))
            return false;
    return true;
}

// A read through both: the bytes each gave, or that it refused. The
// buffers start out different, so a value one leaves unwritten shows.
template <class Ours, class Theirs>
void expect_same_read(const std::string& what, size_t bytes, Ours&& ours, Theirs&& theirs) {
    std::vector<unsigned char> a(bytes, 0xab), b(bytes, 0xcd);
    const bool ra = ours(a.data()), rb = theirs(b.data());
    EXPECT_EQ(ra, rb) << what << ": texkit " << (ra ? "reads" : "refuses") << ", OpenImageIO "
                      << (rb ? "reads" : "refuses");
    if (ra && rb) {
        EXPECT_TRUE(a == b) << what << ": the pixels differ";
    }
}

// The current subimage and level read both ways: whole in the file's type
// and as float, as bands of rows of 1, 7 and 64 (a scanline file), and
// channel ranges. A band of texkit's is the same rows of OpenImageIO's
// whole read, or else what OpenImageIO reads of the band (a damaged strip:
// both must refuse the same bands).
// (OpenImageIO's TIFF reader decodes a strip for each call of
// read_scanlines, the whole image in a file of one strip, and under
// AddressSanitizer maps and poisons a buffer of it anew: its rows one at a
// time took 265 s a test there.)
inline void compare_pixels(texkit::ImageInput& ours, OIIO::ImageInput& theirs, int s, int m,
                           const std::string& what, bool native) {
    const texkit::ImageSpec spec = ours.spec();
    const int nch = spec.nchannels;
    std::vector<std::vector<unsigned char>> whole;  // OpenImageIO's, for each type; empty when it refused
    const texkit::TypeDesc types[2] = {spec.format, texkit::TypeFloat};
    for (texkit::TypeDesc t : types) {
        const size_t bytes = spec.image_pixels() * size_t(nch) * t.size();
        std::vector<unsigned char> a(bytes, 0xab), b(bytes, 0xcd);
        const bool ra = ours.read_image(s, m, 0, nch, t, a.data());
        const bool rb = theirs.read_image(s, m, 0, nch, texkit::to_oiio(t), b.data());
        EXPECT_EQ(ra, rb) << what << " read_image as " << t.c_str() << ": texkit " << (ra ? "reads" : "refuses")
                          << ", OpenImageIO " << (rb ? "reads" : "refuses");
        if (ra && rb) {
            EXPECT_TRUE(a == b) << what << " read_image as " << t.c_str() << ": the pixels differ";
        }
        whole.push_back(rb ? std::move(b) : std::vector<unsigned char>());
    }
    // Channels 1..: when they hold an alpha to premultiply, OpenImageIO
    // premultiplies them with the whole pixel's layout, past the end of the
    // caller's buffer, and texkit refuses; when texkit reads them, both must
    // agree (OpenImageIO's buffer is whole pixels, in case).
    const bool plugin_premultiplies = !native && spec.get_int_attribute("tiff:UnassociatedAlpha") &&
                                      !spec.get_int_attribute("oiio:UnassociatedAlpha");
    if (nch > 1 && !plugin_premultiplies) {
        const size_t bytes = spec.image_pixels() * size_t(nch - 1) * 4;
        std::vector<unsigned char> a(bytes, 0xab), b(bytes + spec.image_pixels() * 4, 0xcd);
        if (ours.read_image(s, m, 1, nch, texkit::TypeFloat, a.data())) {
            EXPECT_TRUE(theirs.read_image(s, m, 1, nch, OIIO::TypeFloat, b.data())) << what;
            b.resize(bytes);
            EXPECT_TRUE(a == b) << what << " channels 1..: the pixels differ";
        } else {
            EXPECT_TRUE(spec.get_int_attribute("tiff:UnassociatedAlpha") && spec.alpha_channel >= 1) << what;
            EXPECT_NE(ours.geterror(), "") << what;
        }
    }
    if (spec.tile_width)
        return;
    // (Through the plugin texkit's band is OpenImageIO's own read: bands of
    // 7 and 64 rows check that it is passed through.)
    for (int band : {1, 7, 64}) {
        if (band == 1 && !native)
            continue;
        for (int y = 0; y < spec.height; y += band) {
            const int ye = std::min(spec.height, y + band);
            for (size_t k = 0; k < 2; ++k) {
                const texkit::TypeDesc t = types[k];
                const size_t row = size_t(spec.width) * size_t(nch) * t.size(), bytes = size_t(ye - y) * row;
                const std::string where = what + " rows " + std::to_string(y) + " as " + t.c_str();
                auto ours_band = [&](void* d) { return ours.read_scanlines(s, m, y, ye, 0, nch, t, d); };
                if (!whole[k].empty()) {
                    std::vector<unsigned char> a(bytes, 0xab);
                    if (ours_band(a.data()) && std::memcmp(a.data(), whole[k].data() + size_t(y) * row, bytes) == 0)
                        continue;
                }
                // Else as OpenImageIO reads the band: its bands of a float64
                // file (through the plugin) are not the rows of its whole read.
                expect_same_read(where, bytes, ours_band, [&](void* d) {
                    return theirs.read_scanlines(s, m, y, ye, 0, 0, nch, texkit::to_oiio(t), d);
                });
            }
        }
    }
}

inline void expect_same_spec(texkit::ImageInput& ours, OIIO::ImageInput& theirs, const std::string& what) {
    const texkit::ImageSpec a = ours.spec(), b = texkit::from_oiio(theirs.spec());
    EXPECT_TRUE(same_spec(a, b)) << what << "\ntexkit:\n" << describe(a) << "OpenImageIO:\n" << describe(b);
}

// Every subimage and level, in order, then level 1 again after a failed
// seek (OpenImageIO then reads its metadata anew). Returns the images seen.
// native: ours is texkit's reader (else the plugin's OpenImageIO).
inline int compare_inputs(texkit::ImageInput& ours, OIIO::ImageInput& theirs, const std::string& what,
                          bool native = true) {
    expect_same_spec(ours, theirs, what + " on open");
    int images = 0, levels0 = 0;
    for (int s = 0;; ++s) {
        const bool a = ours.seek_subimage(s, 0), b = theirs.seek_subimage(s, 0);
        EXPECT_EQ(a, b) << what << " subimage " << s;
        if (!a || !b)
            break;
        for (int m = 0;; ++m) {
            const std::string at = what + " subimage " + std::to_string(s) + " level " + std::to_string(m);
            const bool la = ours.seek_subimage(s, m), lb = theirs.seek_subimage(s, m);
            EXPECT_EQ(la, lb) << at;
            if (!la || !lb)
                break;
            levels0 += s == 0;
            ++images;
            expect_same_spec(ours, theirs, at);
            compare_pixels(ours, theirs, s, m, at, native);
        }
    }
    if (levels0 > 1) {
        EXPECT_EQ(ours.seek_subimage(0, 99), theirs.seek_subimage(0, 99));
        EXPECT_EQ(ours.seek_subimage(0, 1), theirs.seek_subimage(0, 1));
        expect_same_spec(ours, theirs, what + " level 1 after a failed seek");
    }
    return images;
}

// A TIFF written by libtiff itself: every directory (level d is the first
// halved d times) filled with random codes or bits.
struct RawTiff {
    int width = 37, height = 29, nchannels = 3, bits = 8;
    int sampleformat = SAMPLEFORMAT_UINT, compression = COMPRESSION_NONE, predictor = 0;
    int tile_w = 0, tile_h = 0, rows_per_strip = 5;
    const char* mode = "w";  // "wb": big-endian; "w8": BigTIFF
    std::vector<uint16_t> extra;  // ExtraSamples
    int photometric = -1;         // -1: grey for 1 or 2 channels, else RGB
    int planar = PLANARCONFIG_CONTIG;
    int directories = 1;
    std::function<void(TIFF*, int)> tags;  // more tags, per directory
    int exif_colorspace = -1;              // an EXIF directory with this ColorSpace
    bool exif_exposure = false;            // and an ExposureTime
};

inline bool write_raw(const std::string& path, const RawTiff& r, unsigned seed = 1) {
    TIFF* tif = TIFFOpen(path.c_str(), r.mode);
    if (!tif)
        return false;
    std::mt19937 rng(seed);
    bool ok = true;
    uint64_t exif_offset = 0;
    for (int d = 0; d < r.directories && ok; ++d) {
        const uint32_t w = uint32_t(std::max(1, r.width >> d)), h = uint32_t(std::max(1, r.height >> d));
        if (r.exif_colorspace >= 0 && d == 0) {  // first, as OpenImageIO writes it
            toff_t offset = 0;
            TIFFCreateEXIFDirectory(tif);
            TIFFSetField(tif, EXIFTAG_COLORSPACE, uint16_t(r.exif_colorspace));
            if (r.exif_exposure)
                TIFFSetField(tif, EXIFTAG_EXPOSURETIME, 0.01);
            ok = TIFFWriteCustomDirectory(tif, &offset) && TIFFCreateDirectory(tif) == 0;
            exif_offset = offset;
        }
        TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, w);
        TIFFSetField(tif, TIFFTAG_IMAGELENGTH, h);
        TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, uint16_t(r.nchannels));
        TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, uint16_t(r.bits));
        TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, uint16_t(r.sampleformat));
        const int photometric = r.photometric >= 0 ? r.photometric
                                : r.nchannels < 3   ? PHOTOMETRIC_MINISBLACK
                                                    : PHOTOMETRIC_RGB;
        TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, uint16_t(photometric));
        TIFFSetField(tif, TIFFTAG_PLANARCONFIG, uint16_t(r.planar));
        TIFFSetField(tif, TIFFTAG_COMPRESSION, uint16_t(r.compression));
        if (r.predictor)
            TIFFSetField(tif, TIFFTAG_PREDICTOR, uint16_t(r.predictor));
        if (!r.extra.empty())
            TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, uint16_t(r.extra.size()), r.extra.data());
        if (r.tile_w) {
            TIFFSetField(tif, TIFFTAG_TILEWIDTH, uint32_t(r.tile_w));
            TIFFSetField(tif, TIFFTAG_TILELENGTH, uint32_t(r.tile_h));
        } else {
            TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, uint32_t(r.rows_per_strip));
        }
        if (exif_offset && d == 0)
            TIFFSetField(tif, TIFFTAG_EXIFIFD, exif_offset);
        if (r.tags)
            r.tags(tif, d);
        const bool tiled = r.tile_w != 0;
        const uint32_t blocks = tiled ? TIFFNumberOfTiles(tif) : TIFFNumberOfStrips(tif);
        uint32_t rows = 0;
        TIFFGetFieldDefaulted(tif, TIFFTAG_ROWSPERSTRIP, &rows);
        rows = std::min(rows, h);
        for (uint32_t b = 0; b < blocks && ok; ++b) {
            const tmsize_t size = tiled ? TIFFTileSize(tif)
                                        : TIFFScanlineSize(tif) * tmsize_t(std::min(rows, h - b * rows));
            std::vector<unsigned char> buf{};
            buf.resize(size_t(size));
            for (auto& v : buf)
                v = (unsigned char)(rng() >> 24);
            if (r.bits == 16 && r.sampleformat == SAMPLEFORMAT_IEEEFP)  // fewer NaNs: clear some exponent bits
                for (size_t i = 1; i < buf.size(); i += 2 * 3)
                    buf[i] &= 0xbf;
            ok = (tiled ? TIFFWriteEncodedTile(tif, b, buf.data(), size)
                        : TIFFWriteEncodedStrip(tif, b, buf.data(), size)) >= 0;
        }
        ok = ok && TIFFWriteDirectory(tif);
    }
    TIFFClose(tif);
    return ok;
}

enum class Expect { Native, Declined, Either };

// One file, without and with the unassociated-alpha hint: texkit's reader
// (Native), the plugin (Declined) or either against OpenImageIO.
inline void check_file(const std::string& path, Expect expect) {
    for (bool hint : {false, true}) {
        const std::string what = path + (hint ? " (unassociated)" : "");
        try {
            texkit::check_tiff_structure(path);
        } catch (const texkit::Error& e) {
            EXPECT_NE(expect, Expect::Native) << what << ": " << e.what();
            continue;  // refused before any codec opens it, whichever
        }
        std::unique_ptr<texkit::ImageInput> ours = texkit::open_tiff_input(path, hint);
        OIIO::ImageSpec config;
        if (hint)
            config.attribute("oiio:UnassociatedAlpha", 1);
        auto theirs = OIIO::ImageInput::open(path, &config);
        if (expect != Expect::Either) {
            EXPECT_EQ(bool(ours), expect == Expect::Native) << what;
        }
        if (!ours) {
            if (!theirs)
                continue;  // both refuse
            std::unique_ptr<texkit::ImageInput> plugin = texkit::open_image_input(path, hint);
            compare_inputs(*plugin, *theirs, what + " through the plugin", false);
            continue;
        }
        ASSERT_TRUE(theirs) << what << ": texkit opens what OpenImageIO refuses";
        EXPECT_STREQ(ours->format_name(), "tiff");
        compare_inputs(*ours, *theirs, what);
    }
}

inline std::string raw_file(const std::string& dir, const std::string& name, const RawTiff& r, unsigned seed = 1) {
    const std::string path = dir + "/" + name + ".tif";
    EXPECT_TRUE(write_raw(path, r, seed)) << path;
    return path;
}

}  // namespace tiffread_oracle
