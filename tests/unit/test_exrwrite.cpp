// exrwrite.h: OpenEXR files whose chunks are compressed on our threads must
// be the same bytes whatever the thread count, carry the header OpenImageIO
// writes for the same spec, and hold the same pixels as OpenImageIO's file.
#include "texkit/io/exrwrite.h"

#include "helpers.h"
#include "texkit/imaging/color.h"
#include "texkit/core/error.h"
#include "texkit/io/imageio.h"

#include <Imath/ImathMatrix.h>
#include <OpenImageIO/imageio.h>
#include "texkit/io/oiioconvert.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

using namespace texkit;
using texkit_test::file_bytes;

namespace {

// What a command prints, without its first `skip` lines (which name the file).
std::string output_of(const std::string& cmd, int skip) {
    std::string out;
    if (FILE* p = ::popen((cmd + " 2>&1").c_str(), "r")) {
        char buf[4096];
        for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;)
            out.append(buf, n);
        ::pclose(p);
    }
    for (int i = 0; i < skip && !out.empty(); ++i)
        out.erase(0, out.find('\n') == std::string::npos ? out.size() : out.find('\n') + 1);
    return out;
}

bool have(const char* tool) {
    return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

// Every subimage and MIP level of a file as floats, level after level.
std::vector<std::vector<float>> all_pixels(const std::string& path) {
    std::vector<std::vector<float>> levels;
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path;
    if (!in)
        return levels;
    for (int s = 0; in->seek_subimage(s, 0); ++s)
        for (int m = 0; in->seek_subimage(s, m); ++m) {
            const texkit::ImageSpec spec = texkit::from_oiio(in->spec());
            levels.emplace_back(spec.image_pixels() * size_t(spec.nchannels));
            EXPECT_TRUE(in->read_image(s, m, 0, spec.nchannels, texkit::to_oiio(texkit::TypeFloat),
                                       levels.back().data()));
        }
    return levels;
}

// The new file against OpenImageIO's: the same headers as exrheader and
// iinfo -v print them, the same pixels, and no more than 2% larger.
void expect_same_as_oiio(const std::string& ours, const std::string& oiio) {
    if (have("exrheader")) {
        EXPECT_EQ(output_of("exrheader " + ours, 2), output_of("exrheader " + oiio, 2));
    }
    if (have("iinfo")) {
        EXPECT_EQ(output_of("iinfo -v -a " + ours, 1), output_of("iinfo -v -a " + oiio, 1));
    }
    EXPECT_EQ(all_pixels(ours), all_pixels(oiio));
    const double a = double(file_bytes(ours).size()), b = double(file_bytes(oiio).size());
    EXPECT_LT((a - b) / b, 0.02) << a << " bytes against OpenImageIO's " << b;
}

texkit::ParamValueList texkit_attributes() {
    texkit::ParamValueList attrs;
    attrs.attribute("DateTime", "2026:12:16 00:00:00");  // else the clock's, which moves
    attrs.attribute("textureformat", "CubeFace Environment");
    attrs.attribute("wrapmodes", "clamp,clamp");
    attrs.attribute("texkit:tool", "test_exrwrite");
    attrs.attribute("texkit:options", "a=1 b=two");
    const Imath::M44f m(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    attrs.attribute("worldtocamera", texkit::TypeMatrix, &m);
    return attrs;
}

TextureWriteOptions mip_options(int threads) {
    TextureWriteOptions o;
    o.type = texkit::TypeDesc::HALF;
    o.data = true;
    o.tile_w = o.tile_h = 32;
    o.format = "openexr";
    o.attributes.attribute("DateTime", "2026:12:16 00:00:00");
    o.attributes.attribute("wrapmodes", "periodic,clamp");
    o.attributes.attribute("texkit:tool", "test_exrwrite");
    o.threads = threads;
    return o;
}

// A pyramid with edge tiles (100 x 70 in 32 x 32 tiles), plain decimation.
std::vector<Image> test_levels() {
    std::vector<Image> levels{texkit_test::noise_image(100, 70, 3, 5)};
    while (levels.back().width > 1 || levels.back().height > 1) {
        const Image& a = levels.back();
        Image b(std::max(1, a.width / 2), std::max(1, a.height / 2), 3);
        for (int y = 0; y < b.height; ++y)
            for (int x = 0; x < b.width; ++x)
                std::copy(a.at(2 * x % a.width, 2 * y % a.height),
                          a.at(2 * x % a.width, 2 * y % a.height) + 3, b.at(x, y));
        levels.push_back(std::move(b));
    }
    return levels;
}

}  // namespace

TEST(ExrWrite, TiledMipSameBytesWhateverTheThreads) {
    const std::string dir = texkit_test::scratch("exrwrite_mip_threads");
    ColorConfig cfg;
    const std::vector<Image> levels = test_levels();
    std::vector<std::string> bytes;
    for (int threads : {1, 2, 3}) {
        const std::string path = dir + "/t" + std::to_string(threads) + ".exr";
        write_texture(path, path, levels, cfg, mip_options(threads));
        bytes.push_back(file_bytes(path));
    }
    ASSERT_GT(bytes[0].size(), 1000u);
    EXPECT_EQ(bytes[0], bytes[1]);
    EXPECT_EQ(bytes[0], bytes[2]);
}

TEST(ExrWrite, ScanlineSameBytesWhateverTheThreads) {
    const std::string dir = texkit_test::scratch("exrwrite_scan_threads");
    const Image img = texkit_test::noise_image(300, 333, 3, 7);  // 333: a short last chunk
    texkit::ImageSpec spec(img.width, img.height, 3, texkit::TypeDesc::HALF);
    spec.attribute("compression", "zip");
    spec.attribute("DateTime", "2026:12:16 00:00:00");  // else the clock's (texkit always gives one)
    std::vector<std::string> bytes;
    for (int threads : {1, 2, 3}) {
        const std::string path = dir + "/s" + std::to_string(threads) + ".exr";
        auto w = ExrChunkWriter::create(path, path, {spec}, threads);
        ASSERT_TRUE(w);
        const int band = 4 * w->chunk_rows(0);  // several bands, in flight together
        for (int y0 = 0; y0 < img.height; y0 += band)
            w->add_rows(0, 0, y0, std::min(img.height, y0 + band), img.row(y0));
        w->finish();
        bytes.push_back(file_bytes(path));
    }
    ASSERT_GT(bytes[0].size(), 1000u);
    EXPECT_EQ(bytes[0], bytes[1]);
    EXPECT_EQ(bytes[0], bytes[2]);
}

TEST(ExrWrite, TiledMipMatchesOpenImageIO) {
    const std::string dir = texkit_test::scratch("exrwrite_mip_oiio");
    ColorConfig cfg;
    const std::vector<Image> levels = test_levels();
    TextureWriteOptions o = mip_options(0);
    const std::string ours = dir + "/ours.exr", oiio = dir + "/oiio.exr";
    write_texture(ours, ours, levels, cfg, o);
    // OpenImageIO's own file of the same spec, as TextureWriter made it
    // before exrwrite.h.
    texkit::ImageSpec spec(levels[0].width, levels[0].height, 3, texkit::TypeDesc::HALF);
    spec.tile_width = spec.tile_height = 32;
    spec.attribute("compression", "zip");
    spec.attribute("textureformat", "Plain Texture");
    spec.attribute("openexr:levelmode", 1);
    spec.attribute("openexr:roundingmode", 0);
    for (const auto& p : o.attributes)
        spec.attribute(p.name(), p.type(), p.data());
    auto out = OIIO::ImageOutput::create(oiio);
    for (size_t l = 0; l < levels.size(); ++l) {
        texkit::ImageSpec s = spec;
        s.width = s.full_width = levels[l].width;
        s.height = s.full_height = levels[l].height;
        ASSERT_TRUE(out->open(oiio, texkit::to_oiio(s), l ? OIIO::ImageOutput::AppendMIPLevel : OIIO::ImageOutput::Create));
        ASSERT_TRUE(out->write_image(texkit::to_oiio(texkit::TypeFloat), levels[l].pixels.data()));
    }
    ASSERT_TRUE(out->close());
    out.reset();  // OpenEXR finishes the file when the output is destroyed
    expect_same_as_oiio(ours, oiio);
}

TEST(ExrWrite, ScanlineMatchesOpenImageIO) {
    const std::string dir = texkit_test::scratch("exrwrite_scan_oiio");
    ColorConfig cfg;
    const Image img = texkit_test::noise_image(257, 300, 3, 9);
    const texkit::ParamValueList attrs = texkit_attributes();
    const std::string ours = dir + "/ours.exr", oiio = dir + "/oiio.exr";
    write_flat(ours, ours, img, cfg, texkit::TypeDesc::HALF, "", true, attrs);
    texkit::ImageSpec spec(img.width, img.height, 3, texkit::TypeDesc::HALF);
    spec.channelnames = img.channelnames;
    for (const auto& p : attrs)
        spec.attribute(p.name(), p.type(), p.data());
    auto out = OIIO::ImageOutput::create(oiio);
    ASSERT_TRUE(out->open(oiio, texkit::to_oiio(spec)) && out->write_image(texkit::to_oiio(texkit::TypeFloat), img.pixels.data()) &&
                out->close());
    out.reset();  // OpenEXR finishes the file when the output is destroyed
    expect_same_as_oiio(ours, oiio);
}

TEST(ExrWrite, SubimagesMatchOpenImageIO) {
    // A point light's shadow map: six parts of one float channel, each with
    // its matrices (write_data_subimages).
    const std::string dir = texkit_test::scratch("exrwrite_parts_oiio");
    std::vector<Image> faces;
    std::vector<const Image*> ptrs;
    std::vector<texkit::ParamValueList> attrs(6, texkit_attributes());
    for (int f = 0; f < 6; ++f) {
        faces.push_back(texkit_test::noise_image(40, 40, 1, unsigned(f + 1)));
        faces.back().channelnames = {"Z"};
        attrs[size_t(f)].attribute("texkit:face", std::to_string(f));
    }
    for (const Image& f : faces)
        ptrs.push_back(&f);
    const std::string ours = dir + "/ours.exr", oiio = dir + "/oiio.exr";
    write_data_subimages(ours, ours, ptrs, attrs, texkit::TypeFloat);
    std::vector<texkit::ImageSpec> specs;
    for (int f = 0; f < 6; ++f) {
        specs.emplace_back(40, 40, 1, texkit::TypeFloat);
        specs.back().channelnames = {"Z"};
        for (const auto& p : attrs[size_t(f)])
            specs.back().attribute(p.name(), p.type(), p.data());
    }
    auto out = OIIO::ImageOutput::create(oiio);
    std::vector<OIIO::ImageSpec> oiio_specs;
    for (const texkit::ImageSpec& s : specs)
        oiio_specs.push_back(texkit::to_oiio(s));
    ASSERT_TRUE(out->open(oiio, 6, oiio_specs.data()));
    for (int f = 0; f < 6; ++f) {
        if (f > 0) {
            ASSERT_TRUE(out->open(oiio, oiio_specs[size_t(f)], OIIO::ImageOutput::AppendSubimage));
        }
        ASSERT_TRUE(out->write_image(texkit::to_oiio(texkit::TypeFloat), faces[size_t(f)].pixels.data()));
    }
    ASSERT_TRUE(out->close());
    out.reset();  // OpenEXR finishes the file when the output is destroyed
    expect_same_as_oiio(ours, oiio);
}

TEST(ExrWrite, OtherCompressionsAreLeftToOpenImageIO) {
    texkit::ImageSpec spec(64, 64, 3, texkit::TypeDesc::HALF);
    spec.attribute("compression", "piz");
    const std::string dir = texkit_test::scratch("exrwrite_piz");
    EXPECT_FALSE(ExrChunkWriter::create(dir + "/p.exr", "p.exr", {spec}, 0));
    EXPECT_FALSE(std::ifstream(dir + "/p.exr").good()) << "a file made for nothing";
}

TEST(ExrWrite, AnUnwritablePathIsAnErrorNamingTheOutput) {
    texkit::ImageSpec spec(64, 64, 3, texkit::TypeDesc::HALF);
    spec.attribute("compression", "zip");
    try {
        ExrChunkWriter::create("/nonexistent-dir/x.exr", "final.exr", {spec}, 0);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), "final.exr") << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
    }
}
