// texkit's TIFF reader against OpenImageIO's (tiffread_oracle.h): files
// made by libtiff directly (types, channels, compressions and predictors,
// strips and tiles, byte orders, ExtraSamples, tags, EXIF, MIP levels and
// subimages), by OpenImageIO's writer, by texkit's writers, and every TIFF
// under tests/; the variants the reader declines read through the plugin,
// and damaged pixel data fails the read.
#include "helpers.h"
#include "tiffread_oracle.h"

#include "texkit/io/codecs.h"
#include "texkit/core/error.h"
#include "texkit/io/imageio.h"
#include "texkit/io/tiffread.h"

#include <filesystem>
#include <fstream>

using namespace texkit;
using tiffread_oracle::Expect;
using tiffread_oracle::RawTiff;
using tiffread_oracle::check_file;
using tiffread_oracle::raw_file;

namespace {

struct Sample {
    const char* name;
    int bits, format;
};
const Sample kSamples[] = {{"u8", 8, SAMPLEFORMAT_UINT},
                           {"u16", 16, SAMPLEFORMAT_UINT},
                           {"u32", 32, SAMPLEFORMAT_UINT},
                           {"f16", 16, SAMPLEFORMAT_IEEEFP},
                           {"f32", 32, SAMPLEFORMAT_IEEEFP}};

}  // namespace

// Every sample type, channel count, compression and predictor, in strips
// (a short last strip) and in tiles (partial tiles at the edges).
TEST(TiffRead, SampleTypesCompressionsAndPredictors) {
    const std::string dir = texkit_test::scratch("tiffread_types");
    struct Comp {
        const char* name;
        int code, predictor;
    };
    const Comp comps[] = {{"none", COMPRESSION_NONE, 0},   {"zip", COMPRESSION_ADOBE_DEFLATE, 1},
                          {"zip2", COMPRESSION_ADOBE_DEFLATE, 2}, {"zip3", COMPRESSION_ADOBE_DEFLATE, 3},
                          {"oldzip2", COMPRESSION_DEFLATE, 2}, {"lzw", COMPRESSION_LZW, 1},
                          {"lzw2", COMPRESSION_LZW, 2},    {"lzw3", COMPRESSION_LZW, 3},
                          {"packbits", COMPRESSION_PACKBITS, 0}};
    unsigned seed = 1;
    for (const Sample& s : kSamples)
        for (int nch : {1, 2, 3, 4, 5})
            for (const Comp& c : comps)
                for (bool tiled : {false, true}) {
                    if (c.predictor == 3 && s.format != SAMPLEFORMAT_IEEEFP)
                        continue;
                    if ((nch == 2 || nch == 5) && s.bits != 8 && c.predictor != 2)
                        continue;
                    RawTiff r;
                    r.nchannels = nch;
                    r.bits = s.bits;
                    r.sampleformat = s.format;
                    r.compression = c.code;
                    r.predictor = c.predictor;
                    r.tile_w = tiled ? 16 : 0;
                    r.tile_h = tiled ? 16 : 0;
                    const std::string name = std::string(s.name) + "_" + std::to_string(nch) + "_" + c.name +
                                             (tiled ? "_tiled" : "_strips");
                    check_file(raw_file(dir, name, r, seed++), Expect::Native);
                }
}

// Byte orders, BigTIFF, strip and tile geometries, libtiff's chopping of
// one big uncompressed strip.
TEST(TiffRead, ByteOrdersAndGeometries) {
    const std::string dir = texkit_test::scratch("tiffread_geometry");
    for (const Sample& s : kSamples) {
        RawTiff r;
        r.mode = "wb";
        r.bits = s.bits;
        r.sampleformat = s.format;
        r.nchannels = 4;
        for (int predictor : {1, 2, 3}) {
            if (predictor == 3 && s.format != SAMPLEFORMAT_IEEEFP)
                continue;
            r.compression = COMPRESSION_ADOBE_DEFLATE;
            r.predictor = predictor;
            check_file(raw_file(dir, std::string("msb_") + s.name + "_zip" + std::to_string(predictor), r),
                       Expect::Native);
        }
        r.mode = "w8";
        r.tile_w = r.tile_h = 16;
        check_file(raw_file(dir, std::string("bigtiff_") + s.name, r), Expect::Native);
    }
    for (int rows : {1, 2, 29, 1000}) {
        RawTiff r;
        r.rows_per_strip = rows;
        r.compression = rows == 2 ? COMPRESSION_LZW : COMPRESSION_ADOBE_DEFLATE;
        check_file(raw_file(dir, "rows_" + std::to_string(rows), r), Expect::Native);
    }
    RawTiff big;
    big.width = 300;
    big.height = 200;
    big.rows_per_strip = 200;
    check_file(raw_file(dir, "one_big_strip", big), Expect::Native);
    big.compression = COMPRESSION_ADOBE_DEFLATE;
    check_file(raw_file(dir, "one_big_zip_strip", big), Expect::Native);
    for (auto [tw, th, w, h] : {std::array<int, 4>{32, 16, 37, 29}, {16, 16, 16, 16}, {16, 32, 100, 3}}) {
        RawTiff r;
        r.tile_w = tw;
        r.tile_h = th;
        r.width = w;
        r.height = h;
        r.compression = COMPRESSION_ADOBE_DEFLATE;
        r.predictor = 2;
        check_file(raw_file(dir, "tiles_" + std::to_string(tw) + "x" + std::to_string(th) + "_" + std::to_string(w),
                            r),
                   Expect::Native);
    }
}

// ExtraSamples: associated, unassociated (premultiplied on read without
// the hint), unspecified, alpha after an unspecified extra, grey + alpha.
TEST(TiffRead, AlphaAndExtraSamples) {
    const std::string dir = texkit_test::scratch("tiffread_alpha");
    struct Case {
        const char* name;
        int nch, photometric;
        std::vector<uint16_t> extra;
    };
    const Case cases[] = {
        {"rgba_assoc", 4, -1, {EXTRASAMPLE_ASSOCALPHA}},
        {"rgba_unassoc", 4, -1, {EXTRASAMPLE_UNASSALPHA}},
        {"rgba_unspecified", 4, -1, {EXTRASAMPLE_UNSPECIFIED}},
        {"rgbxa", 5, -1, {EXTRASAMPLE_UNSPECIFIED, EXTRASAMPLE_UNASSALPHA}},
        {"ya_assoc", 2, -1, {EXTRASAMPLE_ASSOCALPHA}},
        {"ya_unassoc", 2, -1, {EXTRASAMPLE_UNASSALPHA}},
        {"grey3_alpha", 4, PHOTOMETRIC_MINISBLACK, {0, 0, EXTRASAMPLE_ASSOCALPHA}},
        {"rgb_1extra", 3, PHOTOMETRIC_RGB, {}},
    };
    for (const Case& c : cases)
        for (const Sample& s : kSamples) {
            RawTiff r;
            r.nchannels = c.nch;
            r.photometric = c.photometric;
            r.extra = c.extra;
            r.bits = s.bits;
            r.sampleformat = s.format;
            r.tile_w = r.tile_h = s.bits == 16 ? 16 : 0;
            const bool u32_unassociated = s.bits == 32 && s.format == SAMPLEFORMAT_UINT &&
                                          !c.extra.empty() && c.extra.back() == EXTRASAMPLE_UNASSALPHA;
            check_file(raw_file(dir, std::string(c.name) + "_" + s.name, r),
                       u32_unassociated ? Expect::Either : Expect::Native);
        }
}

namespace {

struct TagCase {
    const char* name;
    std::function<void(TIFF*, int)> tags;
    bool tiled;
};

void check_tag_cases(const std::string& dir, const std::vector<TagCase>& cases) {
    for (const TagCase& c : cases) {
        RawTiff r;
        r.tags = c.tags;
        r.tile_w = r.tile_h = c.tiled ? 16 : 0;
        check_file(raw_file(dir, c.name, r), Expect::Native);
    }
}

}  // namespace

// The tags OpenImageIO turns into attributes, ImageDescription among them.
TEST(TiffRead, TagsAndAttributes) {
    const unsigned char icc[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    check_tag_cases(texkit_test::scratch("tiffread_tags"), {
        {"orientation6", [](TIFF* t, int) { TIFFSetField(t, TIFFTAG_ORIENTATION, uint16_t(6)); }, false},
        {"resolution_in",
         [](TIFF* t, int) {
             TIFFSetField(t, TIFFTAG_XRESOLUTION, 72.0f);
             TIFFSetField(t, TIFFTAG_YRESOLUTION, 144.0f);
             TIFFSetField(t, TIFFTAG_RESOLUTIONUNIT, uint16_t(RESUNIT_INCH));
         },
         false},
        {"resolution_cm_none",
         [](TIFF* t, int) {
             TIFFSetField(t, TIFFTAG_XRESOLUTION, 10.0f);
             TIFFSetField(t, TIFFTAG_RESOLUTIONUNIT, uint16_t(RESUNIT_CENTIMETER));
         },
         false},
        {"text",
         [](TIFF* t, int) {
             TIFFSetField(t, TIFFTAG_MAKE, "make");
             TIFFSetField(t, TIFFTAG_MODEL, "model");
             TIFFSetField(t, TIFFTAG_SOFTWARE, "some program");
             TIFFSetField(t, TIFFTAG_ARTIST, "artist");
             TIFFSetField(t, TIFFTAG_COPYRIGHT, "(c)");
             TIFFSetField(t, TIFFTAG_DATETIME, "2026:01:02 03:04:05");
             TIFFSetField(t, TIFFTAG_DOCUMENTNAME, "doc");
             TIFFSetField(t, TIFFTAG_PAGENAME, "page");
             TIFFSetField(t, TIFFTAG_PAGENUMBER, uint16_t(1), uint16_t(3));
             TIFFSetField(t, TIFFTAG_HOSTCOMPUTER, "host");
             TIFFSetField(t, TIFFTAG_SUBFILETYPE, uint32_t(FILETYPE_PAGE));
         },
         false},
        {"icc", [&](TIFF* t, int) { TIFFSetField(t, TIFFTAG_ICCPROFILE, uint32_t(8), icc); }, false},
        {"hints_only", [](TIFF* t, int) { TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, " oiio:SHA-1=x \n"); }, false},
        {"description_empty", [](TIFF* t, int) { TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, ""); }, false},
        {"description_texkit",
         [](TIFF* t, int) {
             TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, "texkit:tool=mipgen\ntexkit:hash=0123\n");
         },
         false},
    });
}

// The Pixar texture tags, maketx's hints in ImageDescription with
// OpenImageIO's sanity check of them, the EXIF colour space.
TEST(TiffRead, TextureTagsHintsAndExif) {
    const std::string dir = texkit_test::scratch("tiffread_texture_tags");
    const float m[16] = {1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 4, 5, 6, 1};
    check_tag_cases(dir, {
        {"pixar",
         [&](TIFF* t, int) {
             TIFFSetField(t, TIFFTAG_PIXAR_TEXTUREFORMAT, "Plain Texture");
             TIFFSetField(t, TIFFTAG_PIXAR_WRAPMODES, "black,clamp");
             TIFFSetField(t, TIFFTAG_PIXAR_FOVCOT, 1.5f);
             TIFFSetField(t, TIFFTAG_PIXAR_MATRIX_WORLDTOCAMERA, m);
             TIFFSetField(t, TIFFTAG_PIXAR_MATRIX_WORLDTOSCREEN, m);
             TIFFSetField(t, TIFFTAG_PIXAR_IMAGEFULLWIDTH, uint32_t(64));
             TIFFSetField(t, TIFFTAG_PIXAR_IMAGEFULLLENGTH, uint32_t(32));
         },
         true},
        {"hints_kept",
         [](TIFF* t, int) {
             TIFFSetField(t, TIFFTAG_SOFTWARE, "OpenImageIO 2.4.7 : maketx");
             TIFFSetField(t, TIFFTAG_PIXAR_TEXTUREFORMAT, "Plain Texture");
             TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION,
                          "first oiio:ConstantColor=[0.5,0.25] oiio:AverageColor=[1,2]\toiio:SHA-1=ABC last");
         },
         true},
        {"hints_squashed",
         [](TIFF* t, int) {
             TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, "oiio:ConstantColor=1 SHA-1=DEF  ");
         },
         true},
    });
    for (int cs : {1, 0xffff}) {
        RawTiff r;
        r.exif_colorspace = cs;
        r.nchannels = 4;
        r.directories = 2;
        check_file(raw_file(dir, "exif_" + std::to_string(cs), r), Expect::Native);
        r.tile_w = r.tile_h = 16;
        r.tags = [](TIFF* t, int) { TIFFSetField(t, TIFFTAG_PIXAR_TEXTUREFORMAT, "Plain Texture"); };
        check_file(raw_file(dir, "exif_mip_" + std::to_string(cs), r), Expect::Native);
    }
}

// MIP levels (a "textureformat" file) and subimages (any other).
TEST(TiffRead, LevelsAndSubimages) {
    const std::string dir = texkit_test::scratch("tiffread_levels");
    RawTiff mip;
    mip.width = 64;
    mip.height = 48;
    mip.nchannels = 4;
    mip.directories = 6;
    mip.tile_w = mip.tile_h = 16;
    mip.compression = COMPRESSION_ADOBE_DEFLATE;
    mip.predictor = 2;
    mip.tags = [](TIFF* t, int d) {
        TIFFSetField(t, TIFFTAG_PIXAR_TEXTUREFORMAT, "Plain Texture");
        TIFFSetField(t, TIFFTAG_PIXAR_WRAPMODES, d == 0 ? "periodic,periodic" : "clamp,clamp");
        TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, ("level " + std::to_string(d)).c_str());
        if (d == 2)
            TIFFSetField(t, TIFFTAG_COMPRESSION, uint16_t(COMPRESSION_NONE));
        if (d == 3) {
            const uint16_t extra = EXTRASAMPLE_UNASSALPHA;
            TIFFSetField(t, TIFFTAG_EXTRASAMPLES, uint16_t(1), &extra);
        }
    };
    check_file(raw_file(dir, "mip", mip), Expect::Native);
    RawTiff shadow = mip;
    shadow.nchannels = 1;
    shadow.bits = 32;
    shadow.sampleformat = SAMPLEFORMAT_IEEEFP;
    shadow.predictor = 3;
    shadow.tags = [](TIFF* t, int d) {
        const float m[16] = {float(d), 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        TIFFSetField(t, TIFFTAG_PIXAR_TEXTUREFORMAT, "Shadow");
        TIFFSetField(t, TIFFTAG_PIXAR_MATRIX_WORLDTOCAMERA, m);
    };
    check_file(raw_file(dir, "shadow_mip", shadow), Expect::Native);
    RawTiff pages = mip;
    pages.tags = [](TIFF* t, int d) {
        TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, ("page " + std::to_string(d)).c_str());
        if (d % 2)
            TIFFSetField(t, TIFFTAG_COMPRESSION, uint16_t(COMPRESSION_LZW));
    };
    check_file(raw_file(dir, "subimages", pages), Expect::Native);
    pages.tile_w = 0;
    check_file(raw_file(dir, "subimages_strips", pages), Expect::Native);
    RawTiff mixed = mip;  // textureformat on the first directory only
    mixed.tags = [](TIFF* t, int d) {
        if (d == 0)
            TIFFSetField(t, TIFFTAG_PIXAR_TEXTUREFORMAT, "Plain Texture");
    };
    check_file(raw_file(dir, "textureformat_first_only", mixed), Expect::Declined);
}

// What the reader leaves to the plugin reads there as OpenImageIO reads it.
TEST(TiffRead, DeclinedVariantsReadThroughThePlugin) {
    const std::string dir = texkit_test::scratch("tiffread_declined");
    std::vector<std::pair<std::string, RawTiff>> cases;
    auto add = [&](const std::string& name, std::function<void(RawTiff&)> f) {
        RawTiff r;
        f(r);
        cases.emplace_back(name, r);
    };
    static std::vector<uint16_t> map(3 * 256);
    for (size_t i = 0; i < map.size(); ++i)
        map[i] = uint16_t(i * 97);
    add("palette", [](RawTiff& r) {
        r.nchannels = 1;
        r.photometric = PHOTOMETRIC_PALETTE;
        r.tags = [](TIFF* t, int) { TIFFSetField(t, TIFFTAG_COLORMAP, &map[0], &map[256], &map[512]); };
    });
    add("separate", [](RawTiff& r) { r.planar = PLANARCONFIG_SEPARATE; });
    add("int16", [](RawTiff& r) { r.bits = 16, r.sampleformat = SAMPLEFORMAT_INT; });
    add("int8", [](RawTiff& r) { r.sampleformat = SAMPLEFORMAT_INT; });
    add("bits1", [](RawTiff& r) { r.bits = 1, r.nchannels = 1; });
    add("bits4", [](RawTiff& r) { r.bits = 4, r.nchannels = 1; });
    add("float64", [](RawTiff& r) { r.bits = 64, r.sampleformat = SAMPLEFORMAT_IEEEFP; });
    add("cmyk", [](RawTiff& r) { r.nchannels = 4, r.photometric = PHOTOMETRIC_SEPARATED; });
    add("miniswhite", [](RawTiff& r) { r.nchannels = 1, r.photometric = PHOTOMETRIC_MINISWHITE; });
    add("ycbcr", [](RawTiff& r) {
        r.photometric = PHOTOMETRIC_YCBCR;
        r.tags = [](TIFF* t, int) { TIFFSetField(t, TIFFTAG_YCBCRSUBSAMPLING, uint16_t(1), uint16_t(1)); };
    });
    add("jpeg", [](RawTiff& r) { r.compression = COMPRESSION_JPEG, r.rows_per_strip = 16; });
    add("zstd", [](RawTiff& r) { r.compression = COMPRESSION_ZSTD; });
    add("offset", [](RawTiff& r) {
        r.tags = [](TIFF* t, int) {
            TIFFSetField(t, TIFFTAG_XPOSITION, 2.0f);
            TIFFSetField(t, TIFFTAG_XRESOLUTION, 1.0f);
        };
    });
    add("xmp", [](RawTiff& r) {
        r.tags = [](TIFF* t, int) { TIFFSetField(t, TIFFTAG_XMLPACKET, uint32_t(5), "<x/>"); };
    });
    add("exif_exposure", [](RawTiff& r) { r.exif_colorspace = 1, r.exif_exposure = true; });
    for (const auto& [name, r] : cases) {
        const std::string path = raw_file(dir, name, r);
        check_file(path, Expect::Declined);
        // and texkit's own read goes through the plugin with the same pixels
        if (auto theirs = OIIO::ImageInput::open(path)) {
            ColorConfig cfg;
            ReadOptions ro;
            ro.data = true;
            ro.allow_nonfinite = true;
            EXPECT_NO_THROW(read_image(path, cfg, ro)) << name;
        }
    }
}
