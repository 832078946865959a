#include "helpers.h"
#include "texkit/core/error.h"
#include "texkit/io/imageio.h"

#include <OpenImageIO/imageio.h>
#include "texkit/io/oiioconvert.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace texkit;

namespace {

void write_png8(const std::string& path, int w, int h, int c, const std::vector<uint8_t>& px) {
    auto out = OIIO::ImageOutput::create(path);
    texkit::ImageSpec spec(w, h, c, texkit::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // px holds PNG's own convention
    ASSERT_TRUE(out->open(path, texkit::to_oiio(spec)));
    ASSERT_TRUE(out->write_image(texkit::to_oiio(texkit::TypeDesc::UINT8), px.data()));
    out->close();
}

// Reads one MIP level (or subimage, for TIFF) back as float.
std::vector<float> read_level(const std::string& path, int level, texkit::ImageSpec* spec_out) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in);
    EXPECT_TRUE(in->seek_subimage(0, level));  // TIFF levels read as MIP levels too
    texkit::ImageSpec spec = texkit::from_oiio(in->spec());
    std::vector<float> px(spec.image_pixels() * spec.nchannels);
    EXPECT_TRUE(in->read_image(in->current_subimage(), in->current_miplevel(), 0,
                               spec.nchannels, OIIO::TypeFloat, px.data()));
    if (spec_out)
        *spec_out = spec;
    return px;
}

}  // namespace

TEST(ImageIO, ReadsSrgbPngToLinear) {
    std::string dir = texkit_test::scratch("imageio_srgb");
    write_png8(dir + "/a.png", 2, 1, 3, {188, 188, 188, 255, 0, 0});
    ColorConfig cfg;
    SourceInfo info;
    Image img = read_image(dir + "/a.png", cfg, ReadOptions{}, &info);
    EXPECT_EQ(info.format, "png");
    EXPECT_EQ(info.colorspace, "sRGB");
    EXPECT_EQ(info.type, texkit::TypeDesc::UINT8);
    EXPECT_NEAR(img.pixels[0], 0.5, 0.003);
    EXPECT_FLOAT_EQ(img.pixels[3], 1.0f);
    ReadOptions data;
    data.data = true;
    Image raw = read_image(dir + "/a.png", cfg, data);
    EXPECT_NEAR(raw.pixels[0], 188 / 255.0, 1e-6);
}

TEST(ImageIO, AlphaIsPremultipliedAfterTheColourConversion) {
    std::string dir = texkit_test::scratch("imageio_alpha");
    write_png8(dir + "/a.png", 1, 1, 4, {255, 128, 0, 128});
    ColorConfig cfg;
    Image img = read_image(dir + "/a.png", cfg, ReadOptions{});
    const float a = 128 / 255.0f;
    EXPECT_EQ(img.alpha_channel, 3);
    EXPECT_NEAR(img.pixels[0], 1.0f * a, 1e-6);
    EXPECT_NEAR(img.pixels[1], cfg.table("sRGB", "linear", 256)[128] * a, 1e-6);
    EXPECT_NEAR(img.pixels[3], a, 1e-6);
}

// OpenImageIO 2.4's GIF reader calls channel 4 of 4 the alpha: taken as
// it is, the colour conversion divided each pixel by the next one's red.
TEST(ImageIO, AlphaOfAGifIsItsFourthChannel) {
    const std::string path = std::string(TEXKIT_SOURCE_DIR) + "/tests/cli/corrupt/corpus/gif_whole.gif";
    auto theirs = OIIO::ImageInput::open(path);
    ASSERT_TRUE(theirs);
    const OIIO::ImageSpec& spec = theirs->spec();
    ASSERT_EQ(spec.nchannels, 4);
    std::vector<uint8_t> codes(spec.image_pixels() * 4);
    ASSERT_TRUE(theirs->read_image(0, 0, 0, 4, OIIO::TypeUInt8, codes.data()));
    ColorConfig cfg;
    const Image img = read_image(path, cfg, ReadOptions{});
    EXPECT_EQ(img.alpha_channel, 3);
    const std::vector<float> linear = cfg.table("sRGB", "linear", 256);
    int wrong = 0;
    for (size_t i = 0; i < codes.size(); ++i) {
        const bool alpha = i % 4 == 3;  // the file is opaque: premultiplying changes nothing
        wrong += std::abs(img.pixels[i] - (alpha ? codes[i] / 255.0f : linear[codes[i]])) > 1e-6f;
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(texkit::from_oiio(spec).alpha_channel, 3);
}

TEST(ImageIO, LimitsAreCheckedBeforeReading) {
    std::string dir = texkit_test::scratch("imageio_limits");
    write_png8(dir + "/a.png", 40, 10, 1, std::vector<uint8_t>(400, 7));
    ColorConfig cfg;
    ReadOptions o;
    o.limits.max_side = 32;
    try {
        read_image(dir + "/a.png", cfg, o);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), dir + "/a.png");
        EXPECT_NE(std::string(e.what()).find("--max-side"), std::string::npos);
    }
    o.limits.max_side = 100;
    o.limits.max_bytes = 1000;  // 40*10*1*4 = 1600 bytes
    EXPECT_THROW(read_image(dir + "/a.png", cfg, o), Error);
    o.limits.max_bytes = 1600;
    EXPECT_NO_THROW(read_image(dir + "/a.png", cfg, o));
}

TEST(ImageIO, MissingEmptyAndTruncatedInputsNameTheFile) {
    std::string dir = texkit_test::scratch("imageio_bad");
    ColorConfig cfg;
    auto message_of = [&](const std::string& path) {
        try {
            read_image(path, cfg, ReadOptions{});
        } catch (const Error& e) {
            EXPECT_EQ(e.subject(), path);
            return std::string(e.what());
        }
        ADD_FAILURE() << path << " read without error";
        return std::string();
    };
    EXPECT_NE(message_of(dir + "/missing.png").find("No such file"), std::string::npos);
    std::ofstream(dir + "/empty.png").close();
    EXPECT_NE(message_of(dir + "/empty.png").find("empty"), std::string::npos);
    write_png8(dir + "/full.png", 64, 64, 3, std::vector<uint8_t>(64 * 64 * 3, 99));
    {
        std::ifstream in(dir + "/full.png", std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), {});
        std::ofstream(dir + "/cut.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    }
    EXPECT_FALSE(message_of(dir + "/cut.png").empty());
}

TEST(ImageIO, WritesTiledMipLevelsToExrAndTiff) {
    std::string dir = texkit_test::scratch("imageio_write");
    ColorConfig cfg;
    std::vector<Image> levels = {texkit_test::noise_image(8, 4, 3, 1),
                                 texkit_test::noise_image(4, 2, 3, 2),
                                 texkit_test::noise_image(2, 1, 3, 3),
                                 texkit_test::noise_image(1, 1, 3, 4)};
    for (const char* name : {"t.exr", "t.tx"}) {
        TextureWriteOptions o;
        o.type = texkit::TypeDesc::FLOAT;
        o.colorspace = "linear";
        o.tile_w = o.tile_h = 16;
        o.attributes.attribute("texkit:tool", "unit");
        const std::string path = dir + "/" + name;
        write_texture(path, path, levels, cfg, o);
        for (int k = 0; k < 4; ++k) {
            texkit::ImageSpec spec;
            std::vector<float> px = read_level(path, k, &spec);
            EXPECT_EQ(spec.width, levels[k].width) << name;
            EXPECT_EQ(spec.tile_width, 16) << name;
            EXPECT_EQ(px, std::vector<float>(levels[k].pixels.begin(), levels[k].pixels.end()))
                << name << " level " << k;
        }
        EXPECT_EQ(read_spec(path).get_string_attribute("texkit:tool"), "unit") << name;
    }
}

TEST(ImageIO, EightBitSrgbOutputRoundTripsTheInputBytes) {
    std::string dir = texkit_test::scratch("imageio_roundtrip");
    std::vector<uint8_t> px(256 * 3);
    for (int i = 0; i < 256 * 3; ++i)
        px[i] = uint8_t(i / 3);
    write_png8(dir + "/ramp.png", 256, 1, 3, px);
    ColorConfig cfg;
    Image img = read_image(dir + "/ramp.png", cfg, ReadOptions{});
    TextureWriteOptions o;
    o.colorspace = "sRGB";
    write_texture(dir + "/ramp.tx", dir + "/ramp.tx", {img}, cfg, o);
    auto in = OIIO::ImageInput::open(dir + "/ramp.tx");
    std::vector<uint8_t> back(256 * 3);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, texkit::to_oiio(texkit::TypeDesc::UINT8), back.data()));
    EXPECT_EQ(back, px);
}

TEST(ImageIO, UsageErrors) {
    EXPECT_THROW(texture_format_for("a.png"), UsageError);
    EXPECT_EQ(texture_format_for("a.EXR"), "openexr");
    EXPECT_EQ(texture_format_for("dir.v2/a.tx"), "tiff");
    EXPECT_THROW(parse_datatype("int8"), UsageError);
    EXPECT_EQ(to_string(parse_datatype("half")), "half");
    ColorConfig cfg;
    TextureWriteOptions o;  // uint8 into EXR
    EXPECT_THROW(write_texture("/tmp/x.exr", "/tmp/x.exr", {Image(1, 1, 1)}, cfg, o), UsageError);
}

TEST(ImageIO, DataIsNeverPremultiplied) {
    std::string dir = texkit_test::scratch("imageio_data_alpha");
    write_png8(dir + "/n.png", 1, 1, 4, {128, 128, 255, 128});
    ColorConfig cfg;
    ReadOptions o;
    o.data = true;
    Image img = read_image(dir + "/n.png", cfg, o);
    EXPECT_EQ(img.alpha_channel, -1);
    EXPECT_NEAR(img.pixels[0], 128 / 255.0, 1e-6);
    EXPECT_NEAR(img.pixels[2], 1.0, 1e-6);
}

TEST(ImageIO, ColourSpaceSurvivesInEveryTextureFormat) {
    std::string dir = texkit_test::scratch("imageio_colorspace");
    ColorConfig cfg;
    for (const char* name : {"t.exr", "t.tx"}) {
        TextureWriteOptions o;
        o.type = texkit::TypeDesc::HALF;
        o.colorspace = "sRGB";
        o.attributes.attribute("texkit:colorspace", "sRGB");
        const std::string path = dir + "/" + name;
        write_texture(path, path, {Image(2, 2, 3)}, cfg, o);
        EXPECT_EQ(file_colorspace(read_spec(path), cfg), "sRGB") << name;
    }
}

TEST(ImageIO, SixteenBitAlphaRoundTripsWithoutOverflow) {
    // Opaque white at 16 bits: 65535 * 65535 * 2 overflows 32 bits.
    std::string dir = texkit_test::scratch("imageio_alpha16");
    {
        auto out = OIIO::ImageOutput::create(dir + "/w.png");
        texkit::ImageSpec spec(4, 4, 4, texkit::TypeDesc::UINT16);
        spec.attribute("oiio:UnassociatedAlpha", 1);
        ASSERT_TRUE(out->open(dir + "/w.png", texkit::to_oiio(spec)));
        std::vector<uint16_t> px(4 * 4 * 4, 65535);
        ASSERT_TRUE(out->write_image(texkit::to_oiio(texkit::TypeDesc::UINT16), px.data()));
        out->close();
    }
    ColorConfig cfg;
    auto codes = SourceCodes::read(dir + "/w.png", cfg, ReadOptions{}, nullptr);
    ASSERT_TRUE(codes);
    std::vector<uint16_t> back(4 * 4);
    ASSERT_TRUE(codes->codes(0, 1, texkit::TypeDesc::UINT16, "sRGB", false, back.data()));
    for (uint16_t v : back)
        EXPECT_EQ(v, 65535);
}

TEST(ImageIO, ChannelsAfterRgbAreDataBothWays) {
    // RGBA + Z: Z is neither decoded on read nor encoded on write.
    std::string dir = texkit_test::scratch("imageio_five");
    {
        auto out = OIIO::ImageOutput::create(dir + "/f.tif");
        texkit::ImageSpec spec(2, 2, 5, texkit::TypeDesc::UINT8);
        spec.channelnames = {"R", "G", "B", "A", "Z"};
        spec.alpha_channel = 3;
        ASSERT_TRUE(out->open(dir + "/f.tif", texkit::to_oiio(spec)));
        std::vector<uint8_t> px(2 * 2 * 5);
        for (int i = 0; i < 4; ++i) {
            px[5 * i + 0] = px[5 * i + 1] = px[5 * i + 2] = 128;
            px[5 * i + 3] = 255;
            px[5 * i + 4] = 51;
        }
        ASSERT_TRUE(out->write_image(texkit::to_oiio(texkit::TypeDesc::UINT8), px.data()));
        out->close();
    }
    ColorConfig cfg;
    Image img = read_image(dir + "/f.tif", cfg, ReadOptions{});
    EXPECT_NEAR(img.pixels[4], 0.2f, 1e-6);  // Z as data
    TextureWriteOptions o;
    o.colorspace = "sRGB";
    write_texture(dir + "/f.tx", dir + "/f.tx", {img}, cfg, o);
    auto in = OIIO::ImageInput::open(dir + "/f.tx");
    std::vector<uint8_t> back(2 * 2 * 5);
    ASSERT_TRUE(in->read_image(0, 0, 0, 5, texkit::to_oiio(texkit::TypeDesc::UINT8), back.data()));
    EXPECT_EQ(back[4], 51);
    EXPECT_EQ(back[0], 128);
}

TEST(ImageIO, ColourIsConvertedOnlyBetweenLinearAndAColourSpace) {
    ColorConfig cfg;
    EXPECT_TRUE(converts_colour(cfg, "sRGB", false));
    EXPECT_FALSE(converts_colour(cfg, "sRGB", true));  // data: never
    EXPECT_FALSE(converts_colour(cfg, "", false));
    EXPECT_FALSE(converts_colour(cfg, cfg.linear(), false));
    EXPECT_FALSE(converts_colour(cfg, "raw", false));  // a data space
}

// The decision is the writers' one: a flat PNG, a TIFF texture, and what
// each stores of linear 0.5 in sRGB (188), as data or in linear (128).
TEST(ImageIO, EveryWriterConvertsColourTheSameWay) {
    const std::string dir = texkit_test::scratch("imageio_converts");
    ColorConfig cfg;
    Image half(1, 1, 3);
    std::fill(half.pixels.begin(), half.pixels.end(), 0.5f);
    auto stored = [&](const std::string& path) {
        auto in = OIIO::ImageInput::open(path);
        uint8_t px[3] = {};
        EXPECT_TRUE(in && in->read_image(0, 0, 0, 3, texkit::to_oiio(texkit::TypeDesc::UINT8), px));
        return int(px[0]);
    };
    struct Case {
        std::string colorspace;
        bool data;
        int code;
    };
    for (const Case& c : {Case{"sRGB", false, 188}, Case{"sRGB", true, 128}, Case{cfg.linear(), false, 128}}) {
        const std::string flat = dir + "/f.png", tex = dir + "/t.tx";
        write_flat(flat, flat, half, cfg, texkit::TypeDesc::UINT8, c.colorspace, c.data);
        TextureWriteOptions o;
        o.colorspace = c.colorspace;
        o.data = c.data;
        write_texture(tex, tex, {half}, cfg, o);
        EXPECT_EQ(stored(flat), c.code) << c.colorspace << " data=" << c.data;
        EXPECT_EQ(stored(tex), c.code) << c.colorspace << " data=" << c.data;
    }
}

TEST(ImageIO, ATextureLayoutIsCheckedAndFillsTheWritersOptions) {
    EXPECT_NO_THROW(check_texture_layout({"tiff", 64, 32, "lzw"}));
    EXPECT_NO_THROW(check_texture_layout({"openexr", 8, 8, "piz"}));  // OpenEXR's tiles are any size
    auto refusal = [](const TextureLayout& l) {
        try {
            check_texture_layout(l);
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("none");
    };
    EXPECT_NE(refusal({"tiff", 24, 24, "zip"}).find("TIFF tiles must be multiples of 16, not 24x24"),
              std::string::npos);
    EXPECT_NE(refusal({"openexr", 0, 64, "zip"}).find("between 1 and 4096, not 0x64"), std::string::npos);
    EXPECT_NE(refusal({"tiff", 64, 64, "piz"}).find("'piz' is not a TIFF compression"), std::string::npos);

    const TextureWriteOptions wo =
        texture_write_options({"tiff", 32, 16, "lzw"}, texkit::TypeDesc::UINT16, "sRGB", false, 3);
    EXPECT_EQ(wo.format, "tiff");
    EXPECT_EQ(wo.tile_w, 32);
    EXPECT_EQ(wo.tile_h, 16);
    EXPECT_EQ(wo.compression, "lzw");
    EXPECT_EQ(wo.type, texkit::TypeDesc::UINT16);
    EXPECT_EQ(wo.colorspace, "sRGB");
    EXPECT_FALSE(wo.data);
    EXPECT_EQ(wo.threads, 3);
    EXPECT_EQ(wo.attributes.size(), 0u);
    // The defaults are TextureWriteOptions' own.
    const TextureWriteOptions d = texture_write_options({"openexr"}, texkit::TypeDesc::HALF, "", true, 0);
    const TextureWriteOptions plain;
    EXPECT_EQ(d.tile_w, plain.tile_w);
    EXPECT_EQ(d.tile_h, plain.tile_h);
    EXPECT_EQ(d.compression, plain.compression);
    EXPECT_TRUE(d.data);
}
