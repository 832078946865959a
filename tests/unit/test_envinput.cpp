#include "texkit/env/envinput.h"
#include "texkit/core/error.h"
#include "texkit/io/imageio.h"

#include "helpers.h"

#include <gtest/gtest.h>

using namespace texkit;
using texkit_test::smooth_cube;

TEST(EnvInput, DetectsForms) {
    texkit::ImageSpec s(64, 32, 3, texkit::TypeDesc::HALF);
    EXPECT_EQ(detect_form(s, "a").form, EnvForm::LatLong);
    s = texkit::ImageSpec(16, 96, 3, texkit::TypeDesc::HALF);
    EXPECT_EQ(detect_form(s, "a").form, EnvForm::Cube);
    s = texkit::ImageSpec(64, 48, 3, texkit::TypeDesc::HALF);
    EXPECT_EQ(detect_form(s, "a").form, EnvForm::HorizontalCross);
    s = texkit::ImageSpec(48, 64, 3, texkit::TypeDesc::HALF);
    EXPECT_EQ(detect_form(s, "a").form, EnvForm::VerticalCross);
    s = texkit::ImageSpec(32, 32, 3, texkit::TypeDesc::HALF);
    EXPECT_EQ(detect_form(s, "a").form, EnvForm::Sphere);
    s.attribute("textureformat", "LatLong Environment");  // the attribute wins
    EXPECT_EQ(detect_form(s, "a").form, EnvForm::LatLong);
    s = texkit::ImageSpec(50, 30, 3, texkit::TypeDesc::HALF);
    EXPECT_THROW(detect_form(s, "a"), Error);
}

TEST(EnvInput, FaceFilesFollowExrenvmap) {
    const auto files = cube_face_files("sky_%.exr");
    ASSERT_EQ(files.size(), 6u);
    EXPECT_EQ(files[0], "sky_+X.exr");
    EXPECT_EQ(files[1], "sky_-X.exr");
    EXPECT_EQ(files[4], "sky_+Z.exr");
    EXPECT_EQ(files[5], "sky_-Z.exr");
    EXPECT_EQ(cube_face_files("%/%.tif")[3], "-Y/-Y.tif");
}

namespace {

// The value at pixel (x, y) of face cell (c, r) of a cross of n x n faces.
float cross_value(const Image& cross, int n, int c, int r, int x, int y) {
    return cross.at(c * n + x, r * n + y)[0];
}

}  // namespace

// Every edge two cells of a cross share shows the same directions on both
// sides (OpenEXR's faces have their pixel centres on the face edges), so a
// smooth environment has equal values across it: the faces are placed and
// turned right.
TEST(EnvInput, CrossesAreSeamless) {
    const int n = 9;
    const Image cube = smooth_cube(n);
    for (const CrossLayout layout : {CrossLayout::Horizontal, CrossLayout::Vertical}) {
        const Image cross = cross_from_cube(cube, layout);
        ASSERT_EQ(cross.width, cross_columns(layout) * n);
        ASSERT_EQ(cross.height, cross_rows(layout) * n);
        std::vector<std::vector<bool>> used(size_t(cross_columns(layout)),
                                            std::vector<bool>(size_t(cross_rows(layout)), false));
        for (const auto& w : kCubeFaceWords) {
            const CrossCell c = cross_cell(layout, w.value);
            used[size_t(c.column)][size_t(c.row)] = true;
        }
        int edges = 0;
        for (int c = 0; c < cross_columns(layout); ++c)
            for (int r = 0; r < cross_rows(layout); ++r) {
                if (!used[size_t(c)][size_t(r)])
                    continue;
                if (c + 1 < cross_columns(layout) && used[size_t(c + 1)][size_t(r)]) {
                    ++edges;
                    for (int i = 0; i < n; ++i)
                        ASSERT_NEAR(cross_value(cross, n, c, r, n - 1, i),
                                    cross_value(cross, n, c + 1, r, 0, i), 1e-6)
                            << "cells " << c << "," << r << " | " << c + 1 << "," << r;
                }
                if (r + 1 < cross_rows(layout) && used[size_t(c)][size_t(r + 1)]) {
                    ++edges;
                    for (int i = 0; i < n; ++i)
                        ASSERT_NEAR(cross_value(cross, n, c, r, i, n - 1),
                                    cross_value(cross, n, c, r + 1, i, 0), 1e-6)
                            << "cells " << c << "," << r << " over " << c << "," << r + 1;
                }
            }
        EXPECT_EQ(edges, 5);  // the five edges a cross unfolds along
        // And the horizontal cross's strip closes: the right edge of +Z
        // meets the left edge of -X.
        if (layout == CrossLayout::Horizontal) {
            for (int i = 0; i < n; ++i)
                ASSERT_NEAR(cross_value(cross, n, 3, 1, n - 1, i), cross_value(cross, n, 0, 1, 0, i),
                            1e-6);
        }
        // Round trip: the same texels.
        const Image back = cube_from_cross(cross, layout);
        EXPECT_EQ(back.pixels, cube.pixels);
    }
}

TEST(EnvInput, CrossCentreIsMinusZ) {
    // The middle of the cross is what the default view (down -z) sees.
    const int n = 9;
    const Image cross = cross_from_cube(smooth_cube(n), CrossLayout::Horizontal);
    EXPECT_NEAR(cross.at(n + n / 2, n + n / 2)[0], texkit_test::smooth_env({0, 0, -1}), 1e-6);
    // Right of -Z is +X, above it +Y.
    EXPECT_NEAR(cross.at(2 * n + n / 2, n + n / 2)[0], texkit_test::smooth_env({1, 0, 0}), 1e-6);
    EXPECT_NEAR(cross.at(n + n / 2, n / 2)[0], texkit_test::smooth_env({0, 1, 0}), 1e-6);
}

TEST(EnvInput, WrongCrossSizeThrows) {
    EXPECT_THROW(cube_from_cross(Image(10, 9, 1), CrossLayout::Horizontal), Error);
    EXPECT_THROW(cube_from_cross(Image(12, 12, 1), CrossLayout::Vertical), Error);
}

namespace {

void write_env(const std::string& path, int w, int h, const ParamValueList& attrs) {
    Image img(w, h, 3);
    std::fill(img.pixels.begin(), img.pixels.end(), 0.25f);
    write_flat(path, path, img, ColorConfig(), TypeDesc::FLOAT, "", true, attrs);
}

}  // namespace

// Each file is a RunInput: its header gives the kind warned about and the
// date its map carries, and the limits are checked before its pixels.
TEST(EnvInput, EachFileIsOneInputWithItsKindDateAndLimits) {
    const std::string dir = texkit_test::scratch("envinput_inputs");
    ParamValueList attrs;
    attrs.attribute("DateTime", "2023:11:14 22:13:20");
    attrs.attribute("texkit:kind", "normal");
    write_env(dir + "/sky.tif", 8, 4, attrs);
    const ColorConfig config;
    const EnvironmentInput env = read_environment(dir + "/sky.tif", "", false, config, ReadOptions{});
    EXPECT_EQ(env.layout, EnvLayout::LatLong);
    EXPECT_EQ(env.datetime, "2023:11:14 22:13:20");
    ASSERT_EQ(env.warnings.size(), 1u);
    EXPECT_EQ(env.warnings[0], dir + "/sky.tif: is a normal map (texkit:kind=normal), used as an environment "
                                     "map (read as a lat-long map)");
    ReadOptions small;
    small.limits.max_side = 4;
    try {
        read_environment(dir + "/sky.tif", "", false, config, small);
        ADD_FAILURE() << "read over the limits";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), dir + "/sky.tif");
        EXPECT_NE(std::string(e.what()).find("--max-side"), std::string::npos);
    }

    // Six faces: the first one's date speaks for them.
    for (const std::string& face : cube_face_files(dir + "/room_%.tif")) {
        ParamValueList dated;
        dated.attribute("DateTime", face == dir + "/room_+X.tif" ? "2001:01:01 00:00:00" : "2002:02:02 00:00:00");
        write_env(face, 4, 4, dated);
    }
    const EnvironmentInput cube = read_environment(dir + "/room_%.tif", "", false, config, ReadOptions{});
    EXPECT_EQ(cube.layout, EnvLayout::Cube);
    EXPECT_EQ(cube.image.height, 24);
    EXPECT_EQ(cube.datetime, "2001:01:01 00:00:00");
}
