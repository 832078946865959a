// oiioplugin.h and oiioconvert.h: OpenImageIO as a plugin, loaded from its
// one place beside the executable, reading and writing what OpenImageIO
// reads and writes, failing with an error and never an exception; and
// texkit's specs carried to OpenImageIO's and back field by field.
#include "helpers.h"
#include "texkit/core/error.h"
#include "texkit/io/exrwrite.h"
#include "texkit/io/oiioconvert.h"
#include "texkit/io/oiioplugin.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

using namespace texkit;

namespace {

std::string executable_folder() {
    return std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
}

const OiioPlugin& plugin() {
    const OiioPlugin* p = oiio_plugin();
    if (!p)
        throw std::runtime_error("no plugin: " + oiio_plugin_error());
    return *p;
}

std::vector<float> ramp(size_t n) {
    std::vector<float> px(n);
    for (size_t i = 0; i < n; ++i)
        px[i] = float(i % 256) / 255.0f;
    return px;
}

}  // namespace

// Found at TEXKIT_PLUGIN_RELDIR from the executable's folder (the build
// tree has the install's layout), loaded once, this texkit's ABI and the
// OpenImageIO the tests link.
TEST(OiioPlugin, LoadsFromBesideTheExecutable) {
    const std::string path = oiio_plugin_path();
    EXPECT_EQ(path.rfind(executable_folder() + "/", 0), 0u) << path;
    EXPECT_EQ(std::filesystem::path(path).filename().string(), "texkit-oiio.so");
    EXPECT_TRUE(std::filesystem::is_regular_file(path)) << path;
    const OiioPlugin* p = oiio_plugin();
    ASSERT_NE(p, nullptr) << oiio_plugin_error();
    EXPECT_EQ(oiio_plugin_error(), "");
    EXPECT_EQ(oiio_plugin(), p);  // loaded once
    EXPECT_EQ(p->abi, OiioPlugin::kAbi);
    EXPECT_STREQ(p->version(), OIIO_VERSION_STRING);
    EXPECT_EQ(&require_oiio_plugin("any.file", "anything"), p);
}

// What OpenImageIO reads, the plugin reads: the same spec, the same pixels.
TEST(OiioPlugin, ReadsAFileOpenImageIOReads) {
    const std::string dir = texkit_test::scratch("oiioplugin_read");
    const std::string path = dir + "/a.tga";
    {
        auto out = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(out);
        OIIO::ImageSpec spec(10, 4, 4, OIIO::TypeUInt8);
        spec.attribute("Artist", "texkit");
        ASSERT_TRUE(out->open(path, spec));
        const std::vector<float> px = ramp(10 * 4 * 4);
        ASSERT_TRUE(out->write_image(OIIO::TypeFloat, px.data()));
        ASSERT_TRUE(out->close());
    }
    auto theirs = OIIO::ImageInput::open(path);
    ASSERT_TRUE(theirs);
    std::string error;
    std::unique_ptr<ImageInput> ours = plugin().open_input(path, nullptr, error);
    ASSERT_TRUE(ours) << error;
    EXPECT_EQ(std::string(ours->format_name()), "targa");
    const ImageSpec& s = ours->spec();
    const ImageSpec t = from_oiio(theirs->spec());
    EXPECT_EQ(s.width, t.width);
    EXPECT_EQ(s.height, t.height);
    EXPECT_EQ(s.nchannels, t.nchannels);
    EXPECT_EQ(s.format, t.format);
    EXPECT_EQ(s.channelnames, t.channelnames);
    EXPECT_EQ(s.alpha_channel, 3);
    EXPECT_EQ(s.get_string_attribute("Artist"), "texkit");
    EXPECT_EQ(s.extra_attribs.size(), t.extra_attribs.size());
    std::vector<unsigned char> a(s.image_bytes()), b(s.image_bytes());
    ASSERT_TRUE(ours->read_image(0, 0, 0, 4, TypeDesc::UINT8, a.data())) << ours->geterror();
    ASSERT_TRUE(theirs->read_image(0, 0, 0, 4, OIIO::TypeUInt8, b.data()));
    EXPECT_TRUE(a == b);
    // Scanlines as float, one channel: OpenImageIO's conversion.
    std::vector<float> fa(10), fb(10);
    ASSERT_TRUE(ours->read_scanlines(0, 0, 2, 3, 1, 2, TypeFloat, fa.data())) << ours->geterror();
    ASSERT_TRUE(theirs->read_scanlines(0, 0, 2, 3, 0, 1, 2, OIIO::TypeFloat, fb.data()));
    EXPECT_EQ(fa, fb);
    EXPECT_FALSE(ours->seek_subimage(1, 0));
    EXPECT_TRUE(ours->seek_subimage(0, 0));
}

// The hint reaches OpenImageIO's reader: a PNG's alpha kept unassociated.
TEST(OiioPlugin, PassesTheHints) {
    const std::string dir = texkit_test::scratch("oiioplugin_hints");
    const std::string path = dir + "/a.png";
    {
        auto out = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(path, OIIO::ImageSpec(2, 2, 4, OIIO::TypeUInt8)));
        const std::vector<float> px = ramp(16);
        ASSERT_TRUE(out->write_image(OIIO::TypeFloat, px.data()));
        ASSERT_TRUE(out->close());
    }
    ImageSpec hints;
    hints.attribute("oiio:UnassociatedAlpha", 1);
    std::string error;
    auto in = plugin().open_input(path, &hints, error);
    ASSERT_TRUE(in) << error;
    EXPECT_EQ(in->spec().get_int_attribute("oiio:UnassociatedAlpha", 0), 1);
    auto plain = plugin().open_input(path, nullptr, error);
    ASSERT_TRUE(plain) << error;
    EXPECT_EQ(plain->spec().get_int_attribute("oiio:UnassociatedAlpha", 0), 0);
}

// A writer for a name or a format, writing what OpenImageIO reads back.
TEST(OiioPlugin, WritesWhatOpenImageIOReadsBack) {
    const std::string dir = texkit_test::scratch("oiioplugin_write");
    const std::string path = dir + "/a.bmp";
    std::string error;
    std::unique_ptr<ImageOutput> out = plugin().create_output(path, error);
    ASSERT_TRUE(out) << error;
    EXPECT_EQ(std::string(out->format_name()), "bmp");
    const ImageSpec spec(6, 3, 3, TypeDesc::UINT8);
    ASSERT_TRUE(out->open(path, spec));
    EXPECT_EQ(out->spec().width, 6);
    std::vector<unsigned char> px(6 * 3 * 3);
    for (size_t i = 0; i < px.size(); ++i)
        px[i] = (unsigned char)(i * 13);
    ASSERT_TRUE(out->write_image(TypeDesc::UINT8, px.data())) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();
    auto back = OIIO::ImageInput::open(path);
    ASSERT_TRUE(back) << OIIO::geterror();
    std::vector<unsigned char> got(px.size());
    ASSERT_TRUE(back->read_image(0, 0, 0, 3, OIIO::TypeUInt8, got.data()));
    EXPECT_EQ(got, px);
}

// Failures come back as null (or false) and a message, never as an
// exception out of the plugin.
TEST(OiioPlugin, FailsWithAMessageNotAnException) {
    const std::string dir = texkit_test::scratch("oiioplugin_fail");
    std::string error;
    EXPECT_EQ(plugin().open_input(dir + "/missing.tga", nullptr, error), nullptr);
    EXPECT_FALSE(error.empty());
    error.clear();
    EXPECT_EQ(plugin().create_output(dir + "/a.notaformat", error), nullptr);
    EXPECT_FALSE(error.empty());
    error.clear();
    std::unique_ptr<ImageOutput> out = plugin().create_output(dir + "/a.tga", error);
    ASSERT_TRUE(out) << error;
    EXPECT_FALSE(out->open(dir + "/no/such/folder/a.tga", ImageSpec(2, 2, 3, TypeDesc::UINT8)));
    EXPECT_FALSE(out->geterror().empty());
}

// OpenImageIO's OpenEXR header for a part: the file's first bytes, magic
// number first; exrwrite.h's oiio_exr_header asks the plugin for them.
TEST(OiioPlugin, GivesOpenImageIOsOpenExrHeader) {
    const std::string dir = texkit_test::scratch("oiioplugin_exr");
    ImageSpec spec(16, 8, 3, TypeDesc::HALF);
    spec.attribute("compression", "zip");
    const std::vector<unsigned char> h = plugin().exr_header({spec}, dir + "/scratch.exr");
    ASSERT_GT(h.size(), 4u);
    EXPECT_EQ(h[0], 0x76);
    EXPECT_EQ(h[1], 0x2f);
    EXPECT_EQ(h[2], 0x31);
    EXPECT_EQ(h[3], 0x01);
    const std::string text(h.begin(), h.end());
    EXPECT_NE(text.find("dataWindow"), std::string::npos);
    EXPECT_EQ(oiio_exr_header({spec}, dir + "/scratch.exr"), h);
}

// A spec to OpenImageIO's and back keeps every field and attribute.
TEST(OiioConvert, ASpecRoundTrips) {
    ImageSpec s(32, 16, 5, TypeDesc::HALF);
    s.x = 3, s.y = -2, s.full_x = 1, s.full_y = 2, s.full_width = 40, s.full_height = 20;
    s.tile_width = 16, s.tile_height = 8, s.tile_depth = 1;
    s.channelnames = {"R", "G", "B", "A", "Z"};
    s.channelformats = {TypeDesc::HALF, TypeDesc::HALF, TypeDesc::HALF, TypeDesc::HALF, TypeDesc::FLOAT};
    s.alpha_channel = 3;
    s.z_channel = 4;
    s.attribute("texkit:source", "abc");
    s.attribute("oiio:Gamma", 2.2f);
    s.attribute("tiff:RowsPerStrip", 7);
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1};
    s.attribute("worldtocamera", TypeMatrix, m);
    const OIIO::ImageSpec o = to_oiio(s);
    EXPECT_EQ(o.width, 32);
    EXPECT_EQ(o.x, 3);
    EXPECT_EQ(o.full_width, 40);
    EXPECT_EQ(o.tile_height, 8);
    EXPECT_EQ(o.format, OIIO::TypeHalf);
    EXPECT_EQ(o.channelformats.size(), 5u);
    EXPECT_EQ(o.get_string_attribute("texkit:source"), "abc");
    EXPECT_EQ(o.get_int_attribute("tiff:RowsPerStrip"), 7);
    const ImageSpec b = from_oiio(o);
    EXPECT_EQ(b.width, s.width);
    EXPECT_EQ(b.height, s.height);
    EXPECT_EQ(b.x, s.x);
    EXPECT_EQ(b.y, s.y);
    EXPECT_EQ(b.full_x, s.full_x);
    EXPECT_EQ(b.full_y, s.full_y);
    EXPECT_EQ(b.full_width, s.full_width);
    EXPECT_EQ(b.full_height, s.full_height);
    EXPECT_EQ(b.tile_width, s.tile_width);
    EXPECT_EQ(b.tile_height, s.tile_height);
    EXPECT_EQ(b.nchannels, s.nchannels);
    EXPECT_EQ(b.format, s.format);
    EXPECT_EQ(b.channelformats, s.channelformats);
    EXPECT_EQ(b.channelnames, s.channelnames);
    EXPECT_EQ(b.alpha_channel, 3);
    EXPECT_EQ(b.z_channel, 4);
    ASSERT_EQ(b.extra_attribs.size(), s.extra_attribs.size());
    for (size_t i = 0; i < s.extra_attribs.size(); ++i) {
        const ParamValue &p = s.extra_attribs[i], &q = b.extra_attribs[i];
        EXPECT_EQ(q.name(), p.name());
        EXPECT_EQ(q.type(), p.type()) << p.name();
        EXPECT_EQ(q.get_string(), p.get_string()) << p.name();
    }
    const ParamValueList l = from_oiio(to_oiio(s.extra_attribs));
    ASSERT_EQ(l.size(), s.extra_attribs.size());
    EXPECT_EQ(l[0].get_string(), "abc");
}

// A reader that names a channel past the last as the alpha (OpenImageIO
// 2.4's GIF reader: channel 4 of 4) has the channel named so as its alpha;
// with none so named, no alpha.
TEST(OiioConvert, AnAlphaPastTheLastChannelIsTheOneNamedSo) {
    OIIO::ImageSpec o(4, 4, 4, OIIO::TypeUInt8);
    o.alpha_channel = 4;
    EXPECT_EQ(from_oiio(o).alpha_channel, 3);  // R G B A
    o.channelnames = {"Y", "Alpha", "U", "V"};
    EXPECT_EQ(from_oiio(o).alpha_channel, 1);
    o.channelnames = {"R", "G", "B", "W"};
    EXPECT_EQ(from_oiio(o).alpha_channel, -1);
    o.alpha_channel = -1;
    o.z_channel = 7;
    o.channelnames = {"R", "G", "B", "depth"};
    EXPECT_EQ(from_oiio(o).z_channel, 3);
    o.z_channel = 2;
    EXPECT_EQ(from_oiio(o).z_channel, 2);  // in range: as it is
}
