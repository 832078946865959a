// RunInput (io/inputs.h): a run's input decided once: its header, kind,
// subimages and date from one opening, its limits checked before any pixel,
// and every read with the same options.
#include "helpers.h"
#include "texkit/core/error.h"
#include "texkit/io/imageio.h"
#include "texkit/io/inputs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace texkit;

namespace {

// A w x h image of value v, written as data (no conversion) with attrs.
void write_image(const std::string& path, int w, int h, int nc, float v, TypeDesc type,
                 const ParamValueList& attrs = {}) {
    Image img(w, h, nc);
    std::fill(img.pixels.begin(), img.pixels.end(), v);
    ColorConfig config;
    write_flat(path, path, img, config, type, "", true, attrs);
}

// The message of what f throws ("" for nothing), its subject included.
template <class F>
std::string error_of(F f) {
    try {
        f();
    } catch (const Error& e) {
        return e.message();
    }
    return "";
}

}  // namespace

TEST(Inputs, OneOpeningGivesTheHeaderKindAndDate) {
    const std::string dir = texkit_test::scratch("inputs_header");
    ParamValueList attrs;
    attrs.attribute("texkit:kind", "normal");  // a TIFF carries it in its description
    attrs.attribute("DateTime", "2023:11:14 22:13:20");
    write_image(dir + "/n.tif", 6, 4, 3, 0.5f, TypeDesc::UINT8, attrs);
    const RunInput in(dir + "/n.tif", ReadOptions{});
    EXPECT_EQ(in.path(), dir + "/n.tif");
    EXPECT_EQ(in.spec().width, 6);
    EXPECT_EQ(in.spec().height, 4);
    EXPECT_EQ(in.spec().nchannels, 3);
    EXPECT_EQ(in.subimages(), 1);
    EXPECT_EQ(in.kind().kind, AssetKind::NormalMap);
    EXPECT_EQ(in.kind().evidence, "texkit:kind=normal");
    EXPECT_EQ(in.datetime(), "2023:11:14 22:13:20");
    EXPECT_EQ(in.contradiction(AssetKind::NormalMap), "");
    EXPECT_EQ(in.contradiction(AssetKind::Colour),
              dir + "/n.tif: is a normal map (texkit:kind=normal), used as a colour texture");

    write_image(dir + "/plain.png", 2, 2, 1, 0.25f, TypeDesc::UINT8);
    const RunInput plain(dir + "/plain.png", ReadOptions{});
    EXPECT_EQ(plain.kind().kind, AssetKind::Unknown);
    EXPECT_EQ(plain.contradiction(AssetKind::Environment), "");
    EXPECT_EQ(plain.datetime(), "");
}

TEST(Inputs, SubimagesAreCountedAndOneIsChosen) {
    const std::string dir = texkit_test::scratch("inputs_subimages");
    const Image a(4, 4, 1), b(2, 2, 1), c(1, 1, 1);
    write_data_subimages(dir + "/s.tif", dir + "/s.tif", {&a, &b, &c}, {{}, {}, {}}, TypeDesc::FLOAT);
    EXPECT_EQ(RunInput(dir + "/s.tif", ReadOptions{}).subimages(), 3);
    ReadOptions second;
    second.subimage = 1;
    const RunInput in(dir + "/s.tif", second);
    EXPECT_EQ(in.subimages(), 3);
    EXPECT_EQ(in.spec().width, 2);
    EXPECT_EQ(in.image(ColorConfig()).width, 2);  // the reads take the same subimage
    ReadOptions none;
    none.subimage = 3;
    EXPECT_EQ(error_of([&] { RunInput(dir + "/s.tif", none); }), dir + "/s.tif: has no subimage 3");
}

// A bad input fails at its opening, before any pixel, in the words its
// read would have used.
TEST(Inputs, ABadInputFailsAtItsOpeningAsItsReadWould) {
    const std::string dir = texkit_test::scratch("inputs_bad");
    write_image(dir + "/big.png", 40, 10, 1, 0.5f, TypeDesc::UINT8);
    std::ofstream(dir + "/empty.png").close();
    std::filesystem::create_directory(dir + "/folder.png");
    ReadOptions small;
    small.limits.max_side = 32;
    const ColorConfig config;
    for (const std::string name : {"big.png", "empty.png", "folder.png", "missing.png"}) {
        const std::string path = dir + "/" + name;
        const std::string opening = error_of([&] { RunInput(path, small); });
        EXPECT_NE(opening, "") << name;
        EXPECT_EQ(opening, error_of([&] { read_image(path, config, small); })) << name;
    }
    EXPECT_NE(error_of([&] { RunInput(dir + "/big.png", small); }).find("(raise it with --max-side)"),
              std::string::npos);
    small.limits.max_side = 40;
    EXPECT_EQ(error_of([&] { RunInput(dir + "/big.png", small); }), "");
}

TEST(Inputs, EveryReadTakesTheInputsOptions) {
    const std::string dir = texkit_test::scratch("inputs_reads");
    // Codes 188: sRGB's 0.5 as colour, 188/255 as data.
    write_image(dir + "/c.png", 4, 2, 3, 188 / 255.0f, TypeDesc::UINT8);
    const ColorConfig config;
    ReadOptions data;
    data.data = true;
    const RunInput colour(dir + "/c.png", ReadOptions{}), raw(dir + "/c.png", data);
    EXPECT_NEAR(colour.image(config).pixels[0], 0.5f, 0.003f);
    EXPECT_FLOAT_EQ(raw.image(config).pixels[0], 188 / 255.0f);
    SourceInfo info;
    const std::unique_ptr<SourceCodes> codes = raw.codes(config, &info);
    ASSERT_TRUE(codes);
    EXPECT_EQ(info.colorspace, "");  // data
    std::vector<float> scratch;
    EXPECT_FLOAT_EQ(codes->row(0, scratch)[0], 188 / 255.0f);
    const std::unique_ptr<SourceCodes> stream = colour.stream(config, &info, 1);
    ASSERT_TRUE(stream);
    EXPECT_EQ(info.colorspace, "sRGB");
    int y0 = 0, y1 = 0, bands = 0;
    while (stream->next_band(y0, y1))
        ++bands;
    EXPECT_EQ(bands, 2);  // a band a row
    EXPECT_EQ(colour.pyramid(config).size(), 1u);

    // Float pixels are no codes: image() reads them.
    write_image(dir + "/f.exr", 2, 2, 1, 2.0f, TypeDesc::FLOAT);
    const RunInput floats(dir + "/f.exr", ReadOptions{});
    EXPECT_FALSE(floats.codes(config, &info));
    EXPECT_FLOAT_EQ(floats.image(config).pixels[0], 2.0f);
}
