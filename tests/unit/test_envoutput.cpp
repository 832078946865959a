// Writing a cube map (env/envoutput.h): one OpenEXR-style cube file N x 6N,
// or six face files named by a % pattern, with the depfile.
#include "texkit/env/envoutput.h"

#include "texkit/env/envmap.h"
#include "texkit/io/imageio.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace texkit;

namespace {

// Every value of a's rows [y0, y0 + b.height) is b's.
void expect_rows(const Image& a, int y0, const Image& b) {
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.nchannels, b.nchannels);
    for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x)
            for (int c = 0; c < b.nchannels; ++c)
                ASSERT_EQ(a.at(x, y0 + y)[c], b.at(x, y)[c]) << x << "," << y << " channel " << c;
}

}  // namespace

TEST(EnvOutput, OneCubeFileWithItsAttributesAndDepfile) {
    const std::string d = texkit_test::scratch("envoutput_one") + "/";
    const ColorConfig config;
    const Image cube = texkit_test::noise_image(8, 48, 3, 7);
    ParamValueList attrs;
    attrs.attribute("Software", "test");
    RunOutputs out({d + "cube.exr"}, d + "cube.d");
    out.set_inputs({"in_a.exr", "in b.exr"});
    write_cube(cube, d + "cube.exr", config, TypeDesc::FLOAT, config.linear(), attrs, out);
    out.commit();
    const ImageSpec spec = read_spec(d + "cube.exr");
    EXPECT_EQ(spec.width, 8);
    EXPECT_EQ(spec.height, 48);
    EXPECT_EQ(spec.get_string_attribute("textureformat"), "CubeFace Environment");
    EXPECT_EQ(spec.get_string_attribute("texkit:envmap"), "cube");
    EXPECT_EQ(spec.get_string_attribute("wrapmodes"), "clamp,clamp");
    EXPECT_EQ(spec.get_string_attribute("Software"), "test");
    EXPECT_EQ(spec.get_string_attribute("texkit:face"), "");
    expect_rows(read_image(d + "cube.exr", config, ReadOptions()), 0, cube);
    // (Each input a target of no rule too: make goes on when one is gone.)
    EXPECT_EQ(texkit_test::file_bytes(d + "cube.d"), d + "cube.exr: in_a.exr in\\ b.exr\nin_a.exr:\nin\\ b.exr:\n");
    // Nothing is left behind but the output and its depfile.
    size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(d)) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 2u);
}

// A % pattern: six files as exrenvmap names them, each the face's rows of
// the N x 6N image, in +X, -X, +Y, -Y, +Z, -Z order, all listed as the
// depfile's targets.
TEST(EnvOutput, SixFaceFilesFromAPattern) {
    const std::string d = texkit_test::scratch("envoutput_six") + "/";
    const ColorConfig config;
    const Image cube = texkit_test::noise_image(4, 24, 1, 3);
    RunOutputs out(files_of_name(d + "sky_%.exr"), d + "sky.d");
    out.set_inputs({"in.exr"});
    write_cube(cube, d + "sky_%.exr", config, TypeDesc::FLOAT, config.linear(), ParamValueList(), out, 2);
    EXPECT_FALSE(std::filesystem::exists(d + "sky_+X.exr"));  // in place only once committed
    out.commit();
    EXPECT_FALSE(std::filesystem::exists(d + "sky_%.exr"));
    const std::vector<std::string> files = cube_face_files(d + "sky_%.exr");
    ASSERT_EQ(files.size(), 6u);
    const char* faces[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    std::string targets;
    for (size_t f = 0; f < 6; ++f) {
        EXPECT_EQ(files[f], d + "sky_" + faces[f] + ".exr");
        const ImageSpec spec = read_spec(files[f]);
        EXPECT_EQ(spec.width, 4);
        EXPECT_EQ(spec.height, 4);
        EXPECT_EQ(spec.get_string_attribute("textureformat"), "Plain Texture");
        EXPECT_EQ(spec.get_string_attribute("texkit:face"), faces[f]);
        EXPECT_EQ(spec.get_string_attribute("texkit:envmap"), "cube");
        const Image face = read_image(files[f], config, ReadOptions());
        ASSERT_EQ(face.height, 4);
        expect_rows(cube, int(f) * 4, face);
        targets += (f ? " " : "") + files[f];
    }
    EXPECT_EQ(texkit_test::file_bytes(d + "sky.d"), targets + ": in.exr\nin.exr:\n");
}

// The rows form: the same bytes as the image it gives rows of.
TEST(EnvOutput, RowsWriteTheSameFileAsTheImage) {
    const std::string d = texkit_test::scratch("envoutput_rows") + "/";
    const ColorConfig config;
    const Image cube = texkit_test::noise_image(4, 24, 3, 11);
    RunOutputs out({d + "a.exr", d + "b.exr"}, "");
    write_cube(cube, d + "a.exr", config, TypeDesc::HALF, config.linear(), ParamValueList(), out);
    write_cube(ImageRows(cube), d + "b.exr", config, TypeDesc::HALF, config.linear(), ParamValueList(), out);
    out.commit();
    const std::string a = texkit_test::file_bytes(d + "a.exr");
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, texkit_test::file_bytes(d + "b.exr"));
}
