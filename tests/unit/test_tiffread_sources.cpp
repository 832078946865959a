// texkit's TIFF reader against OpenImageIO's (tiffread_oracle.h), on the
// files the pipeline meets: OpenImageIO's writer (types, channels,
// compressions, tiles, MIP levels, subimages, texture and shadow metadata),
// texkit's own writers (TiledTiffWriter's .tx, flat TIFF, shadow subimages),
// every TIFF under tests/; and pixel data that does not decode fails the read.
#include "helpers.h"
#include "tiffread_oracle.h"

#include "texkit/io/imageio.h"

#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace texkit;
using tiffread_oracle::check_file;
using tiffread_oracle::Expect;
using tiffread_oracle::RawTiff;

namespace {

// Writes the subimages (each with its MIP levels, halved) through
// OpenImageIO's TIFF writer, from random floats.
std::string oiio_file(const std::string& dir, const std::string& name, const std::vector<OIIO::ImageSpec>& subimages,
                      int levels = 1) {
    const std::string path = dir + "/" + name + (levels > 1 ? ".tx" : ".tif");
    auto out = OIIO::ImageOutput::create("tiff");
    EXPECT_TRUE(out);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    bool ok = out && (subimages.size() == 1 ? out->open(path, subimages[0])
                                            : out->open(path, int(subimages.size()), subimages.data()));
    for (size_t s = 0; s < subimages.size() && ok; ++s) {
        OIIO::ImageSpec spec = subimages[s];
        for (int m = 0; m < levels && ok; ++m) {
            if (s > 0 || m > 0)  // (a TIFF's MIP levels are its directories, as maketx writes them)
                ok = out->open(path, spec, OIIO::ImageOutput::AppendSubimage);
            std::vector<float> px(spec.image_pixels() * size_t(spec.nchannels));
            for (float& v : px)
                v = u(rng);
            ok = ok && out->write_image(OIIO::TypeFloat, px.data());
            spec.width = spec.full_width = std::max(1, spec.width / 2);
            spec.height = spec.full_height = std::max(1, spec.height / 2);
        }
    }
    ok = ok && out->close();
    EXPECT_TRUE(ok) << path << ": " << (out ? out->geterror() : OIIO::geterror());
    return path;
}

OIIO::ImageSpec oiio_spec(int nch, OIIO::TypeDesc type, const char* compression, int tile) {
    OIIO::ImageSpec spec(45, 27, nch, type == OIIO::TypeHalf ? OIIO::TypeHalf : type);
    if (type == OIIO::TypeHalf)
        spec.attribute("tiff:half", 1);
    spec.attribute("compression", compression);
    spec.attribute("DateTime", "2026:12:24 10:00:00");
    spec.tile_width = spec.tile_height = tile;
    return spec;
}

}  // namespace

TEST(TiffReadSources, OpenImageIOWriterTypesAndCompressions) {
    const std::string dir = texkit_test::scratch("tiffread_oiio_types");
    for (OIIO::TypeDesc type : {OIIO::TypeUInt8, OIIO::TypeUInt16, OIIO::TypeUInt32, OIIO::TypeHalf, OIIO::TypeFloat})
        for (int nch : {1, 2, 3, 4})
            for (const char* comp : {"none", "zip", "lzw", "packbits"})
                for (int tile : {0, 16}) {
                    const std::string name = std::string(type.c_str()) + "_" + std::to_string(nch) + "_" + comp +
                                             "_" + std::to_string(tile);
                    check_file(oiio_file(dir, name, {oiio_spec(nch, type, comp, tile)}), Expect::Native);
                }
}

TEST(TiffReadSources, OpenImageIOWriterMetadataLevelsAndSubimages) {
    const std::string dir = texkit_test::scratch("tiffread_oiio_meta");
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5f, 0.25f, 2, 1};
    OIIO::ImageSpec tex = oiio_spec(4, OIIO::TypeUInt8, "zip", 16);
    tex.attribute("textureformat", "Plain Texture");
    tex.attribute("wrapmodes", "periodic,clamp");
    tex.attribute("oiio:ColorSpace", "sRGB");
    tex.attribute("Software", "OpenImageIO 2.4.7 : maketx");
    tex.attribute("ImageDescription", "a texture oiio:SHA-1=0123456789 oiio:ConstantColor=[0.5,0.5,0.5,1]");
    tex.attribute("Orientation", 3);
    tex.attribute("XResolution", 300.0f);
    tex.attribute("YResolution", 150.0f);
    tex.attribute("ResolutionUnit", "cm");
    tex.attribute("Artist", "artist");
    tex.attribute("Copyright", "copyright");
    tex.attribute("DocumentName", "document");
    tex.attribute("fovcot", 1.25f);
    tex.attribute("worldtocamera", OIIO::TypeMatrix, m);
    tex.attribute("worldtoscreen", OIIO::TypeMatrix, m);
    check_file(oiio_file(dir, "texture", {tex}, 6), Expect::Native);
    OIIO::ImageSpec shadow = oiio_spec(1, OIIO::TypeFloat, "zip", 32);
    shadow.attribute("textureformat", "Shadow");
    shadow.attribute("worldtocamera", OIIO::TypeMatrix, m);
    check_file(oiio_file(dir, "shadow", {shadow}, 4), Expect::Native);
    OIIO::ImageSpec unassoc = oiio_spec(4, OIIO::TypeUInt16, "lzw", 0);
    unassoc.attribute("oiio:UnassociatedAlpha", 1);
    unassoc.attribute("tiff:RowsPerStrip", 3);
    check_file(oiio_file(dir, "unassociated", {unassoc}), Expect::Native);
    OIIO::ImageSpec big = oiio_spec(3, OIIO::TypeHalf, "zip", 16);
    big.attribute("tiff:bigtiff", 1);
    big.attribute("oiio:ColorSpace", "Linear");
    big.full_width = 90;
    big.full_height = 60;
    check_file(oiio_file(dir, "bigtiff_fullwindow", {big}), Expect::Native);
    std::vector<OIIO::ImageSpec> pages;
    for (int i = 0; i < 3; ++i) {
        OIIO::ImageSpec p = oiio_spec(3, i == 1 ? OIIO::TypeFloat : OIIO::TypeUInt8, i ? "zip" : "none", i ? 16 : 0);
        p.width = p.full_width = 40 - 10 * i;
        p.attribute("ImageDescription", "page " + std::to_string(i));
        pages.push_back(p);
    }
    check_file(oiio_file(dir, "pages", pages), Expect::Native);
    OIIO::ImageSpec offset = oiio_spec(3, OIIO::TypeUInt8, "zip", 0);
    offset.x = 5;
    offset.y = 7;
    check_file(oiio_file(dir, "offset", {offset}), Expect::Declined);
    OIIO::ImageSpec exif = oiio_spec(3, OIIO::TypeUInt8, "zip", 0);
    exif.attribute("ExposureTime", 0.01f);  // (OpenImageIO's name of the EXIF tag)
    check_file(oiio_file(dir, "exif_exposure", {exif}), Expect::Declined);
}

// What texkit itself writes: mipgen's .tx (TiledTiffWriter, and
// OpenImageIO's writer through the plugin), flat TIFF, shadow subimages.
TEST(TiffReadSources, TexkitWriters) {
    const std::string dir = texkit_test::scratch("tiffread_texkit");
    ColorConfig cfg;
    struct Case {
        const char* name;
        int nch;
        TypeDesc type;
        const char* colorspace;
        const char* compression;
    };
    const Case cases[] = {{"rgba8_srgb", 4, TypeUInt8, "sRGB", "zip"},
                          {"ya16_data", 2, TypeUInt16, "", "zip"},
                          {"y_float", 1, TypeFloat, "", "none"},
                          {"rgb_half", 3, TypeHalf, "", "zip"}};
    for (const Case& c : cases)
        for (const char* writer : {"texkit", "oiio"}) {
            Image img = texkit_test::noise_image(70, 45, c.nch, 3);
            if (c.nch == 2 || c.nch == 4)
                img.alpha_channel = c.nch - 1;
            Pyramid levels = {img};
            while (levels.back().width > 1 || levels.back().height > 1)
                levels.push_back(texkit_test::noise_image(std::max(1, levels.back().width / 2),
                                                          std::max(1, levels.back().height / 2), c.nch, 4));
            TextureWriteOptions o;
            o.type = c.type;
            o.colorspace = c.colorspace;
            o.data = std::string(c.colorspace).empty();
            o.compression = c.compression;
            o.tile_w = o.tile_h = 32;
            o.attributes.attribute("textureformat", "Plain Texture");
            o.attributes.attribute("wrapmodes", "periodic,periodic");
            o.attributes.attribute("DateTime", "2026:12:24 10:00:00");
            o.attributes.attribute("texkit:tool", "test_tiffread");
            if (!o.data)
                o.attributes.attribute("oiio:ColorSpace", c.colorspace);
            if (std::string(writer) == "oiio")
                setenv("TEXKIT_TIFF_WRITER", "oiio", 1);
            const std::string path = dir + "/" + c.name + "_" + writer + ".tx";
            write_texture(path, path, levels, cfg, o);
            unsetenv("TEXKIT_TIFF_WRITER");
            check_file(path, Expect::Native);
            const std::string flat = dir + "/" + c.name + "_" + writer + ".tif";
            write_flat(flat, flat, img, cfg, c.type == TypeHalf ? TypeFloat : c.type, c.colorspace, o.data);
            check_file(flat, Expect::Native);
        }
    std::vector<Image> faces;
    std::vector<const Image*> ptrs;
    std::vector<ParamValueList> attrs(6);
    for (int f = 0; f < 6; ++f) {
        faces.push_back(texkit_test::noise_image(16, 16, 1, unsigned(f)));
        const float m[16] = {float(f), 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        attrs[size_t(f)].attribute("textureformat", "Shadow");
        attrs[size_t(f)].attribute("worldtocamera", TypeMatrix, m);
        attrs[size_t(f)].attribute("worldtoscreen", TypeMatrix, m);
    }
    for (const Image& f : faces)
        ptrs.push_back(&f);
    write_data_subimages(dir + "/point.tif", dir + "/point.tif", ptrs, attrs, TypeFloat);
    check_file(dir + "/point.tif", Expect::Native);
}

// Every TIFF in the source tree's tests/ (goldens, the damaged corpus).
TEST(TiffReadSources, EveryTiffUnderTests) {
    int files = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(TEXKIT_SOURCE_DIR "/tests")) {
        const std::string ext = e.path().extension().string();
        if (!e.is_regular_file() || (ext != ".tif" && ext != ".tiff" && ext != ".tx"))
            continue;
        const bool golden = e.path().string().find("/golden/") != std::string::npos;
        check_file(e.path().string(), golden ? Expect::Native : Expect::Either);
        ++files;
    }
    EXPECT_GE(files, 8);
}

namespace {

// The data of block `index` of directory 0, as (offset, bytes).
std::pair<uint64_t, uint64_t> block_extent(const std::string& path, uint32_t index) {
    TIFF* t = TIFFOpen(path.c_str(), "r");
    std::pair<uint64_t, uint64_t> r{TIFFGetStrileOffset(t, index), TIFFGetStrileByteCount(t, index)};
    TIFFClose(t);
    return r;
}

void overwrite(const std::string& path, uint64_t at, const std::string& bytes) {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(at));
    f.write(bytes.data(), std::streamsize(bytes.size()));
}

}  // namespace

// Data that libtiff cannot decode fails the read (false, and why), with
// every directory and offset in place: a damaged deflate stream, LZW and
// PackBits data cut short. (An uncompressed strip whose byte count is too
// small is read whole from the file by libtiff, for both readers alike.)
TEST(TiffReadSources, DamagedPixelDataFailsTheRead) {
    const std::string dir = texkit_test::scratch("tiffread_damaged");
    struct Case {
        const char* name;
        int compression, tile;
        bool cut;  // the strip's byte count halved, else its middle overwritten
    };
    const Case cases[] = {{"zip_tile", COMPRESSION_ADOBE_DEFLATE, 16, false},
                          {"zip_strip", COMPRESSION_ADOBE_DEFLATE, 0, false},
                          {"lzw_cut", COMPRESSION_LZW, 0, true},
                          {"packbits_cut", COMPRESSION_PACKBITS, 16, true}};
    for (const Case& c : cases) {
        RawTiff r;
        r.width = 64;
        r.height = 64;
        r.compression = c.compression;
        r.tile_w = r.tile_h = c.tile;
        r.rows_per_strip = 16;
        const std::string path = tiffread_oracle::raw_file(dir, c.name, r);
        const auto [offset, bytes] = block_extent(path, 1);
        if (c.cut) {  // halve block 1's byte count in place (the directory's last entries)
            TIFF* t = TIFFOpen(path.c_str(), "r+");
            TIFFGetStrileByteCount(t, 1);
            uint64_t* counts = nullptr;
            TIFFGetField(t, c.tile ? TIFFTAG_TILEBYTECOUNTS : TIFFTAG_STRIPBYTECOUNTS, &counts);
            counts[1] = bytes / 2;
            TIFFRewriteDirectory(t);
            TIFFClose(t);
        } else {
            overwrite(path, offset + bytes / 2, std::string(8, '\xff'));
        }
        EXPECT_NO_THROW(check_tiff_structure(path)) << c.name;
        auto in = open_tiff_input(path, false);
        ASSERT_TRUE(in) << c.name;
        std::vector<float> px(64 * 64 * 3);
        EXPECT_FALSE(in->read_image(0, 0, 0, 3, TypeFloat, px.data())) << c.name;
        const std::string e = in->geterror();
        EXPECT_NE(e.find("does not decode"), std::string::npos) << c.name << ": " << e;
        ColorConfig cfg;
        EXPECT_THROW(read_image(path, cfg, ReadOptions{}), Error) << c.name;
    }
}
