// The parallel TIFF writer against OpenImageIO's own: the same tags and
// attributes, the same tile bytes, the same pixels, the same texture lookups,
// and the same file whatever the thread count.
#include "helpers.h"

#include "texkit/core/error.h"
#include "texkit/io/imageio.h"
#include "texkit/io/tiffwrite.h"

#include <OpenImageIO/texture.h>
#include "texkit/io/oiioconvert.h"

#include <gtest/gtest.h>
#include <tiffio.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

using namespace texkit;
using texkit_test::file_bytes;

namespace {

struct Case {
    const char* name;
    int width, height, nchannels;
    texkit::TypeDesc type;
    const char* colorspace;  // "" for data
    int tile_w, tile_h;
    const char* compression;
};

std::string write_case(const std::string& dir, const Case& c, const char* writer, int threads) {
    const std::string path = dir + "/" + c.name + "_" + writer + "_" + std::to_string(threads) + ".tx";
    if (std::string(writer) == "oiio")
        setenv("TEXKIT_TIFF_WRITER", "oiio", 1);
    else
        unsetenv("TEXKIT_TIFF_WRITER");
    Image img = texkit_test::noise_image(c.width, c.height, c.nchannels, 7);
    if (c.nchannels == 2 || c.nchannels == 4)
        img.alpha_channel = c.nchannels - 1;
    Pyramid levels = {img};
    while (levels.back().width > 1 || levels.back().height > 1) {
        const Image& l = levels.back();
        Image next(std::max(1, l.width / 2), std::max(1, l.height / 2), l.nchannels);
        next.alpha_channel = l.alpha_channel;
        for (int y = 0; y < next.height; ++y)
            for (int x = 0; x < next.width; ++x)
                for (int k = 0; k < l.nchannels; ++k)
                    next.at(x, y)[k] = l.at(std::min(2 * x, l.width - 1), std::min(2 * y, l.height - 1))[k];
        levels.push_back(next);
    }
    ColorConfig cfg;
    TextureWriteOptions o;
    o.type = c.type;
    o.colorspace = c.colorspace;
    o.data = std::string(c.colorspace).empty();
    o.tile_w = c.tile_w;
    o.tile_h = c.tile_h;
    o.compression = c.compression;
    o.threads = threads;
    o.attributes.attribute("textureformat", "Plain Texture");
    o.attributes.attribute("wrapmodes", "periodic,clamp");
    o.attributes.attribute("DateTime", "2026:12:16 10:00:00");
    if (!o.data)
        o.attributes.attribute("oiio:ColorSpace", c.colorspace);
    o.attributes.attribute("texkit:tool", "test_tiffwrite");
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 3, 4, 1};
    o.attributes.attribute("worldtocamera", texkit::TypeMatrix, m);
    write_texture(path, path, levels, cfg, o);
    unsetenv("TEXKIT_TIFF_WRITER");
    return path;
}

// Every subimage's and MIP level's spec, as OpenImageIO reports it, and its pixels.
void expect_same_images(const std::string& a, const std::string& b) {
    auto ia = OIIO::ImageInput::open(a), ib = OIIO::ImageInput::open(b);
    ASSERT_TRUE(ia && ib);
    int images = 0;
    for (int sub = 0; ia->seek_subimage(sub, 0); ++sub)
        for (int mip = 0; ia->seek_subimage(sub, mip); ++mip, ++images) {
            ASSERT_TRUE(ib->seek_subimage(sub, mip)) << "subimage " << sub << " level " << mip;
            const OIIO::ImageSpec &sa = ia->spec(), &sb = ib->spec();
            EXPECT_EQ(sa.serialize(OIIO::ImageSpec::SerialText, OIIO::ImageSpec::SerialDetailed),
                      sb.serialize(OIIO::ImageSpec::SerialText, OIIO::ImageSpec::SerialDetailed))
                << "subimage " << sub << " level " << mip;
            std::vector<unsigned char> pa(sa.image_bytes()), pb(sb.image_bytes());
            ASSERT_TRUE(ia->read_image(sub, mip, 0, sa.nchannels, sa.format, pa.data()));
            ASSERT_TRUE(ib->read_image(sub, mip, 0, sb.nchannels, sb.format, pb.data()));
            EXPECT_TRUE(pa == pb) << "pixels of subimage " << sub << " level " << mip;
        }
    EXPECT_GT(images, 1);
    int b_images = 0;
    for (int sub = 0; ib->seek_subimage(sub, 0); ++sub)
        for (int mip = 0; ib->seek_subimage(sub, mip); ++mip)
            ++b_images;
    EXPECT_EQ(images, b_images);
}

// The compressed bytes of every tile of every directory, read by libtiff.
std::vector<std::string> raw_tiles(const std::string& path) {
    std::vector<std::string> tiles;
    TIFF* t = TIFFOpen(path.c_str(), "r");
    EXPECT_TRUE(t);
    if (!t)
        return tiles;
    do {
        uint64_t* counts = nullptr;
        TIFFGetField(t, TIFFTAG_TILEBYTECOUNTS, &counts);
        for (uint32_t i = 0; i < TIFFNumberOfTiles(t); ++i) {
            std::string raw(size_t(counts[i]), '\0');
            TIFFReadRawTile(t, i, raw.data(), tmsize_t(raw.size()));
            tiles.push_back(raw);
        }
    } while (TIFFReadDirectory(t));
    TIFFClose(t);
    return tiles;
}

const Case kCases[] = {
    {"rgba8_srgb", 300, 200, 4, texkit::TypeDesc::UINT8, "sRGB", 64, 64, "zip"},
    {"rgb16_linear", 97, 131, 3, texkit::TypeDesc::UINT16, "linear", 32, 16, "zip"},
    {"grey_float_data", 130, 70, 1, texkit::TypeDesc::FLOAT, "", 64, 64, "zip"},
    {"ga8_data", 65, 65, 2, texkit::TypeDesc::UINT8, "", 16, 16, "zip"},
    {"rgba_float_none", 80, 33, 4, texkit::TypeDesc::FLOAT, "linear", 64, 32, "none"},
    {"five_channels16", 40, 50, 5, texkit::TypeDesc::UINT16, "", 16, 16, "zip"},
};

}  // namespace

TEST(TiffWrite, SameTagsPixelsAndTilesAsOpenImageIO) {
    const std::string dir = texkit_test::scratch("tiffwrite_vs_oiio");
    for (const Case& c : kCases) {
        SCOPED_TRACE(c.name);
        const std::string ours = write_case(dir, c, "texkit", 0);
        const std::string theirs = write_case(dir, c, "oiio", 0);
        expect_same_images(theirs, ours);
        EXPECT_EQ(raw_tiles(theirs), raw_tiles(ours));
        // The bound on file sizes. The tiles are the same bytes; only
        // the layout differs (OpenImageIO's checkpoints leave directories
        // behind, a word-alignment byte here and there).
        EXPECT_LE(double(file_bytes(ours).size()), 1.02 * double(file_bytes(theirs).size()));
    }
}

TEST(TiffWrite, SameBytesWhateverTheThreadCount) {
    const std::string dir = texkit_test::scratch("tiffwrite_threads");
    for (const Case& c : kCases) {
        SCOPED_TRACE(c.name);
        const std::string one = file_bytes(write_case(dir, c, "texkit", 1));
        EXPECT_EQ(one, file_bytes(write_case(dir, c, "texkit", 2)));
        EXPECT_EQ(one, file_bytes(write_case(dir, c, "texkit", 5)));
    }
}

TEST(TiffWrite, TextureLookupsMatchOpenImageIOsFile) {
    const std::string dir = texkit_test::scratch("tiffwrite_lookups");
    const Case& c = kCases[0];
    const std::string ours = write_case(dir, c, "texkit", 0);
    const std::string theirs = write_case(dir, c, "oiio", 0);
    OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
    OIIO::TextureOpt opt;
    opt.mipmode = OIIO::TextureOpt::MipModeTrilinear;
    int compared = 0;
    for (float d : {0.0f, 0.003f, 0.02f, 0.1f, 0.6f})
        for (float s = 0.05f; s < 1.0f; s += 0.13f)
            for (float t = 0.02f; t < 1.0f; t += 0.17f) {
                float a[4] = {}, b[4] = {};
                ASSERT_TRUE(ts->texture(OIIO::ustring(ours), opt, s, t, d, 0, 0, d, 4, a));
                ASSERT_TRUE(ts->texture(OIIO::ustring(theirs), opt, s, t, d, 0, 0, d, 4, b));
                for (int k = 0; k < 4; ++k)
                    EXPECT_EQ(a[k], b[k]) << s << " " << t << " " << d;
                ++compared;
            }
    OIIO::TextureSystem::destroy(ts);
    EXPECT_GT(compared, 100);
}

TEST(TiffWrite, BigTiffWhenAsked) {
    const std::string dir = texkit_test::scratch("tiffwrite_bigtiff");
    texkit::ImageSpec spec(70, 40, 3, texkit::TypeDesc::UINT8);
    spec.tile_width = spec.tile_height = 32;
    spec.attribute("compression", "zip");
    spec.attribute("tiff:bigtiff", 1);
    ASSERT_TRUE(tiled_tiff_supports(spec));
    std::vector<unsigned char> px(spec.image_bytes());
    for (size_t i = 0; i < px.size(); ++i)
        px[i] = (unsigned char)(i * 7 % 251);
    const std::string path = dir + "/big.tif";
    TiledTiffWriter w(path, path, 0);
    w.begin_level(spec);
    w.write_band(0, 32, px.data());
    w.write_band(32, 40, px.data() + spec.scanline_bytes() * 32);
    w.end_level();
    w.close();
    const std::string bytes = file_bytes(path);
    ASSERT_GE(bytes.size(), 4u);
    EXPECT_EQ(bytes[2], 0x2B);  // BigTIFF's version number
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in);
    std::vector<unsigned char> back(px.size());
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, texkit::to_oiio(texkit::TypeDesc::UINT8), back.data()));
    EXPECT_TRUE(back == px);
}

TEST(TiffWrite, UnknownAttributesGoThroughOpenImageIO) {
    texkit::ImageSpec spec(8, 8, 3, texkit::TypeDesc::UINT8);
    spec.tile_width = spec.tile_height = 16;
    spec.attribute("compression", "zip");
    EXPECT_TRUE(tiled_tiff_supports(spec));
    spec.attribute("Artist", "someone");
    EXPECT_FALSE(tiled_tiff_supports(spec));
    texkit::ImageSpec half(8, 8, 3, texkit::TypeDesc::HALF);
    half.tile_width = half.tile_height = 16;
    EXPECT_FALSE(tiled_tiff_supports(half));
    texkit::ImageSpec lzw(8, 8, 3, texkit::TypeDesc::UINT8);
    lzw.tile_width = lzw.tile_height = 16;
    lzw.attribute("compression", "lzw");
    EXPECT_FALSE(tiled_tiff_supports(lzw));
}

TEST(TiffWrite, AFullDiskIsAnErrorNamingTheFile) {
    texkit::ImageSpec spec(256, 256, 4, texkit::TypeDesc::UINT8);
    spec.tile_width = spec.tile_height = 64;
    spec.attribute("compression", "none");
    std::vector<unsigned char> px(spec.image_bytes(), 1);
    try {
        TiledTiffWriter w("/dev/full", "out.tx", 0);
        w.begin_level(spec);
        w.write_band(0, 256, px.data());
        w.end_level();
        w.close();
        FAIL() << "writing to /dev/full succeeded";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), "out.tx") << e.message();
    }
}
