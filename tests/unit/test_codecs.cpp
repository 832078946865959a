// codecs.h and codec.h: which reader open_image_input() picks (texkit's own
// for PNG, TIFF, OpenEXR, JPEG and Radiance HDR, told by their first bytes
// whatever the file is called; the plugin for the rest), its one-line
// errors, file names to formats, OpenImageIO's value conversions, and what
// every texkit reader shares (SingleImageInput, CodecInput).
#include "helpers.h"
#include "texkit/core/error.h"
#include "texkit/io/codecs.h"
#include "texkit/io/oiioconvert.h"

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

using namespace texkit;

namespace {

// A small image in the format of path's extension, written by OpenImageIO.
void write_with_oiio(const std::string& path, int w, int h, int nc, TypeDesc type) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out) << path << ": " << OIIO::geterror();
    const ImageSpec spec(w, h, nc, type);
    std::vector<float> px(size_t(w) * size_t(h) * size_t(nc));
    for (size_t i = 0; i < px.size(); ++i)
        px[i] = float((i * 37) % 101) / 100.0f;  // in [0, 1]: every type holds it
    ASSERT_TRUE(out->open(path, to_oiio(spec))) << path << ": " << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeFloat, px.data())) << path << ": " << out->geterror();
    ASSERT_TRUE(out->close()) << path;
}

std::string bytes_of(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// The pixels as OpenImageIO reads them, in the file's own type, alpha as
// the file stores it (as texkit reads every file, open_image_input(path, true)).
std::vector<unsigned char> oiio_codes(const std::string& path, TypeDesc* type = nullptr) {
    OIIO::ImageSpec hint;
    hint.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &hint);
    EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
    if (!in)
        return {};
    const OIIO::ImageSpec& s = in->spec();
    std::vector<unsigned char> px(s.image_bytes());
    EXPECT_TRUE(in->read_image(0, 0, 0, s.nchannels, s.format, px.data())) << path;
    if (type)
        *type = from_oiio(s.format);
    return px;
}

// Whether a reader is one of texkit's own: they share CodecInput; the
// plugin's are ImageInputs of its own.
bool is_texkits_own(const ImageInput& in) { return dynamic_cast<const CodecInput*>(&in) != nullptr; }

// The message of the Error that f throws ("" when it throws none), which
// must name subject.
template <class F>
std::string error_of(F&& f, const std::string& subject) {
    try {
        f();
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), subject);
        return e.what();
    }
    ADD_FAILURE() << subject << ": no error";
    return {};
}

}  // namespace

// The first bytes decide, not the name: each file is read by texkit's own
// codec under a name that says nothing (and under one that says another
// format), with OpenImageIO's pixels.
TEST(Codecs, OwnReadersAreChosenByTheFirstBytes) {
    const std::string dir = texkit_test::scratch("codecs_magic");
    struct Case {
        const char* ext;
        const char* format_name;
        int nc;
        TypeDesc type;
    };
    const Case cases[] = {{"png", "png", 4, TypeDesc::UINT8},    {"tif", "tiff", 3, TypeDesc::UINT16},
                          {"exr", "openexr", 3, TypeDesc::HALF}, {"jpg", "jpeg", 3, TypeDesc::UINT8},
                          {"hdr", "hdr", 3, TypeDesc::FLOAT}};
    for (const Case& c : cases) {
        const std::string named = dir + "/a." + c.ext;
        write_with_oiio(named, 13, 7, c.nc, c.type);
        TypeDesc type;
        const std::vector<unsigned char> theirs = oiio_codes(named, &type);
        const std::string bytes = bytes_of(named);
        for (const std::string& name : {named, dir + "/" + c.ext + ".bytes", dir + "/" + c.ext + "-really.bmp"}) {
            if (name != named)
                write_bytes(name, bytes);
            std::unique_ptr<ImageInput> in = open_image_input(name, true);
            ASSERT_TRUE(in) << name;
            EXPECT_EQ(std::string(in->format_name()), c.format_name) << name;
            EXPECT_TRUE(is_texkits_own(*in)) << name << " went to the plugin";
            const ImageSpec& s = in->spec();
            EXPECT_EQ(s.width, 13) << name;
            EXPECT_EQ(s.height, 7) << name;
            EXPECT_EQ(s.nchannels, c.nc) << name;
            EXPECT_EQ(s.format, type) << name;
            std::vector<unsigned char> ours(s.image_bytes());
            ASSERT_TRUE(in->read_image(0, 0, 0, s.nchannels, s.format, ours.data())) << name << ": " << in->geterror();
            EXPECT_TRUE(ours == theirs) << name << ": other pixels than OpenImageIO's";
        }
    }
}

// A format with no magic texkit knows (Targa) goes to the plugin, which
// reads it as OpenImageIO does.
TEST(Codecs, AFormatTexkitDoesNotReadGoesToThePlugin) {
    const std::string dir = texkit_test::scratch("codecs_plugin");
    for (const char* ext : {"tga", "bmp"}) {
        const std::string path = dir + "/a." + ext;
        write_with_oiio(path, 9, 5, 3, TypeDesc::UINT8);
        std::unique_ptr<ImageInput> in = open_image_input(path, true);
        ASSERT_TRUE(in) << path;
        EXPECT_FALSE(is_texkits_own(*in)) << path;
        EXPECT_EQ(std::string(in->format_name()), format_for_name(path)) << path;
        const ImageSpec& s = in->spec();
        ASSERT_EQ(s.width, 9);
        ASSERT_EQ(s.height, 5);
        std::vector<unsigned char> ours(s.image_bytes());
        ASSERT_TRUE(in->read_image(0, 0, 0, s.nchannels, s.format, ours.data())) << in->geterror();
        EXPECT_TRUE(ours == oiio_codes(path)) << path;
    }
}

// A file no codec reads fails with one line that names it, whether its
// first bytes are no image's (the plugin's refusal) or a PNG's that stop
// there (texkit's reader's).
TEST(Codecs, AFileNoCodecReadsFailsInOneLineNamingIt) {
    const std::string dir = texkit_test::scratch("codecs_unreadable");
    const std::string junk = dir + "/junk.png";
    write_bytes(junk, "this is no image at all\nnot even close\n");
    const std::string m = error_of([&] { open_image_input(junk, false); }, junk);
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind("cannot read: ", 0), 0u) << m;
    EXPECT_GT(m.size(), std::string("cannot read: ").size()) << m;

    const std::string cut = dir + "/cut.png";
    write_bytes(cut, "\x89PNG\r\n\x1a\n");
    const std::string c = error_of([&] { open_image_input(cut, false); }, cut);
    EXPECT_FALSE(c.empty());
    EXPECT_EQ(c.find('\n'), std::string::npos) << c;
}

// unassociated: the PNG reader says so in the spec, as OpenImageIO does
// when asked; otherwise the attribute is not there.
TEST(Codecs, TheUnassociatedHintIsInTheSpec) {
    const std::string dir = texkit_test::scratch("codecs_hint");
    const std::string path = dir + "/a.png";
    write_with_oiio(path, 4, 4, 4, TypeDesc::UINT8);
    EXPECT_EQ(open_image_input(path, true)->spec().get_int_attribute("oiio:UnassociatedAlpha", 0), 1);
    EXPECT_EQ(open_image_input(path, false)->spec().find_attribute("oiio:UnassociatedAlpha"), nullptr);
}

TEST(Codecs, FormatForName) {
    EXPECT_EQ(format_for_name("a.png"), "png");
    EXPECT_EQ(format_for_name("dir/A.PNG"), "png");
    EXPECT_EQ(format_for_name("x.tx"), "tiff");
    EXPECT_EQ(format_for_name("x.tif"), "tiff");
    EXPECT_EQ(format_for_name("x.exr"), "openexr");
    EXPECT_EQ(format_for_name("x.jpeg"), "jpeg");
    EXPECT_EQ(format_for_name("x.hdr"), "hdr");
    EXPECT_EQ(format_for_name("x.tga"), "targa");
    EXPECT_EQ(format_for_name("a.b.exr"), "openexr");  // the last extension
    EXPECT_EQ(format_for_name("noextension"), "");
    EXPECT_EQ(format_for_name("dir.exr/noextension"), "");  // a folder's dot is no extension
    EXPECT_EQ(format_for_name("x.notaformat"), "");
    EXPECT_EQ(format_for_name("x."), "");
}

// Integer codes to float are code * (1 / max), half to float exact: the
// very values OpenImageIO's conversion gives.
TEST(Codecs, ConvertValuesAsOpenImageIOConverts) {
    const uint8_t u8[] = {0, 1, 51, 128, 254, 255};
    const uint16_t u16[] = {0, 1, 257, 32768, 65534, 65535};
    const uint32_t u32[] = {0u, 1u, 65536u, 2147483648u, 4294967294u, 4294967295u};
    auto expect_as_oiio = [](TypeDesc from, const void* src, size_t n) {
        std::vector<float> ours(n, -1.0f), theirs(n, -2.0f);
        ASSERT_TRUE(convert_values(from, src, TypeFloat, ours.data(), n)) << from.c_str();
        ASSERT_TRUE(OIIO::convert_pixel_values(to_oiio(from), src, OIIO::TypeFloat, theirs.data(), int(n)));
        for (size_t i = 0; i < n; ++i)
            EXPECT_EQ(ours[i], theirs[i]) << from.c_str() << " value " << i;
    };
    expect_as_oiio(TypeDesc::UINT8, u8, 6);
    expect_as_oiio(TypeDesc::UINT16, u16, 6);
    expect_as_oiio(TypeDesc::UINT32, u32, 6);
    float f[6];
    ASSERT_TRUE(convert_values(TypeDesc::UINT8, u8, TypeFloat, f, 6));
    EXPECT_EQ(f[0], 0.0f);
    EXPECT_EQ(f[2], 51.0f * (1.0f / 255.0f));
    EXPECT_EQ(f[5], 1.0f);

    // Half exactly, a signalling NaN's payload too.
    const uint16_t halves[] = {0x3c00, 0xc000, 0x0001, 0x7c00, 0x7c01, 0xfe00};
    ASSERT_TRUE(convert_values(TypeDesc::HALF, halves, TypeFloat, f, 6));
    for (int i = 0; i < 6; ++i) {
        Imath::half h;
        h.setBits(halves[i]);
        const float want = float(h);
        EXPECT_EQ(std::memcmp(&f[i], &want, 4), 0) << "half 0x" << std::hex << halves[i];
    }
    EXPECT_TRUE(std::isnan(f[4]));

    // The same type is copied; other pairs are refused.
    uint16_t copy[6] = {};
    ASSERT_TRUE(convert_values(TypeDesc::UINT16, u16, TypeDesc::UINT16, copy, 6));
    EXPECT_EQ(std::memcmp(copy, u16, sizeof copy), 0);
    uint8_t back[6];
    EXPECT_FALSE(convert_values(TypeFloat, f, TypeDesc::UINT8, back, 6));
    EXPECT_FALSE(convert_values(TypeDesc::UINT8, u8, TypeDesc::UINT16, copy, 6));
}

// A channel range of packed pixels, as convert_values converts each.
TEST(Codecs, ConvertPixelsTakesAChannelRange) {
    const uint8_t px[] = {10, 20, 30, 40, 50, 60};  // two RGB pixels
    float gb[4] = {};
    ASSERT_TRUE(convert_pixels(TypeDesc::UINT8, px, 3, 1, 3, TypeFloat, gb, 2));
    EXPECT_EQ(gb[0], 20.0f * (1.0f / 255.0f));
    EXPECT_EQ(gb[1], 30.0f * (1.0f / 255.0f));
    EXPECT_EQ(gb[2], 50.0f * (1.0f / 255.0f));
    EXPECT_EQ(gb[3], 60.0f * (1.0f / 255.0f));
    uint8_t r[2] = {};
    ASSERT_TRUE(convert_pixels(TypeDesc::UINT8, px, 3, 0, 1, TypeDesc::UINT8, r, 2));
    EXPECT_EQ(r[0], 10);
    EXPECT_EQ(r[1], 40);
    EXPECT_FALSE(convert_pixels(TypeFloat, gb, 2, 0, 1, TypeDesc::UINT8, r, 2));
}

// Writers come from the plugin; a name it has none for is a usage error
// naming the output.
TEST(Codecs, CreateImageOutput) {
    std::unique_ptr<ImageOutput> out = create_image_output("x.tga", "final.tga");
    ASSERT_TRUE(out);
    EXPECT_EQ(std::string(out->format_name()), "targa");
    std::unique_ptr<ImageOutput> by_format = create_image_output("openexr", "final.exr");
    ASSERT_TRUE(by_format);
    EXPECT_EQ(std::string(by_format->format_name()), "openexr");
    EXPECT_TRUE(by_format->supports("mipmap"));
    try {
        create_image_output("x.notaformat", "final.notaformat");
        FAIL() << "no error";
    } catch (const UsageError& e) {
        EXPECT_EQ(e.subject(), "final.notaformat");
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
}

TEST(Codecs, NativeCodecsNameEachFormatTexkitReadsItself) {
    const std::string s = native_codecs();
    for (const char* f : {"png", "jpeg", "hdr", "tiff", "openexr", "ktx2", "dds"})
        EXPECT_NE(s.find(f), std::string::npos) << f << " in: " << s;
    EXPECT_EQ(s.find('\n'), std::string::npos);
}

// SingleImageInput (a PNG): one subimage of one level, read whole or by
// scanlines in any order (PngInput reopens the file for rows behind it).
TEST(Codec, ASingleImageIsOneLevelReadWholeOrByScanlines) {
    const std::string dir = texkit_test::scratch("codec_single");
    const std::string path = dir + "/a.png";
    write_with_oiio(path, 11, 6, 3, TypeDesc::UINT8);
    std::unique_ptr<ImageInput> in = open_image_input(path, false);
    ASSERT_TRUE(in);
    EXPECT_TRUE(in->seek_subimage(0, 0));
    EXPECT_FALSE(in->seek_subimage(1, 0));
    EXPECT_FALSE(in->seek_subimage(0, 1));
    const ImageSpec s = in->spec();
    const size_t row = s.scanline_bytes();
    std::vector<unsigned char> whole(s.image_bytes());
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, TypeDesc::UINT8, whole.data()));
    EXPECT_TRUE(whole == oiio_codes(path));
    std::vector<unsigned char> rows(whole.size());
    ASSERT_TRUE(in->read_scanlines(0, 0, 3, 6, 0, 3, TypeDesc::UINT8, rows.data() + 3 * row));
    ASSERT_TRUE(in->read_scanlines(0, 0, 0, 3, 0, 3, TypeDesc::UINT8, rows.data()));  // behind: reopened
    EXPECT_TRUE(rows == whole);
    // One channel as float: code * (1/255).
    std::vector<float> green(size_t(s.width) * size_t(s.height));
    ASSERT_TRUE(in->read_image(0, 0, 1, 2, TypeFloat, green.data()));
    for (size_t p = 0; p < green.size(); ++p)
        ASSERT_EQ(green[p], float(whole[3 * p + 1]) * (1.0f / 255.0f)) << "pixel " << p;
}

// A failed read returns false and leaves its reason for geterror(), which
// gives it once.
TEST(Codec, AFailedReadLeavesItsReasonOnce) {
    const std::string dir = texkit_test::scratch("codec_error");
    const std::string path = dir + "/a.png";
    write_with_oiio(path, 4, 4, 1, TypeDesc::UINT8);
    std::unique_ptr<ImageInput> in = open_image_input(path, false);
    ASSERT_TRUE(in);
    std::vector<unsigned char> buf(64);
    EXPECT_FALSE(in->read_scanlines(0, 0, 2, 9, 0, 1, TypeDesc::UINT8, buf.data()));  // past the last row
    EXPECT_FALSE(in->geterror().empty());
    EXPECT_TRUE(in->geterror().empty());
    EXPECT_FALSE(in->read_scanlines(1, 0, 0, 1, 0, 1, TypeDesc::UINT8, buf.data()));  // no subimage 1
    EXPECT_FALSE(in->geterror().empty());
    EXPECT_TRUE(in->read_scanlines(0, 0, 0, 4, 0, 1, TypeDesc::UINT8, buf.data()));
    EXPECT_TRUE(in->geterror().empty());
}
