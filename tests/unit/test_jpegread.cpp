// JPEG read by texkit (jpegread.h), against OpenImageIO's reader: the same
// pixels and attributes (differential.h); and, where OpenImageIO 2.4 gives
// grey for what is missing, a truncated file is an error.
#include "differential.h"
#include "helpers.h"
#include "texkit/io/jpegread.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

namespace {

std::string oiio_jpeg(const std::string& path, int w, int h, int nc, const std::vector<std::pair<const char*, std::string>>& attrs,
                      int orientation = 0) {
    std::mt19937 rng(unsigned(w * 31 + nc));
    std::vector<unsigned char> px(size_t(w) * size_t(h) * size_t(nc));
    for (size_t i = 0; i < px.size(); ++i)
        px[i] = (unsigned char)((i / size_t(nc)) % size_t(w) * 255 / size_t(w) + rng() % 32);
    OIIO::ImageSpec spec(w, h, nc, OIIO::TypeUInt8);
    for (const auto& [name, value] : attrs)
        spec.attribute(name, value);
    if (orientation)
        spec.attribute("Orientation", orientation);
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeUInt8, px.data()) && out->close());
    return path;
}

std::string bytes_of(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
}

}  // namespace

TEST(JpegRead, ReadsEveryFileAsOpenImageIODoes) {
    const std::string dir = texkit_test::scratch("jpeg_read");
    int images = 0, n = 0;
    auto name = [&] { return dir + "/j" + std::to_string(n++) + ".jpg"; };
    for (int nc : {1, 3})
        for (auto [w, h] : {std::pair{1, 1}, {17, 9}, {64, 64}, {301, 77}})
            images += texkit_test::expect_reads_as_oiio(oiio_jpeg(name(), w, h, nc, {}), "jpeg");
    images += texkit_test::expect_reads_as_oiio(
        oiio_jpeg(name(), 40, 30, 3, {{"ImageDescription", "a wood grain"}, {"DateTime", "2026:12:24 10:11:12"}}, 6), "jpeg");
    images += texkit_test::expect_reads_as_oiio(oiio_jpeg(name(), 40, 30, 3, {{"jpeg:progressive", "1"}}), "jpeg");
    images += texkit_test::expect_reads_as_oiio(oiio_jpeg(name(), 40, 30, 3, {{"jpeg:subsampling", "4:4:4"}}), "jpeg");
    images += texkit_test::expect_reads_as_oiio(oiio_jpeg(name(), 40, 30, 3, {{"Compression", "jpeg:30"}}), "jpeg");
    // Not the files cut or corrupted on purpose, which OpenImageIO 2.4 reads
    // with grey from the damage on and texkit refuses (ATruncatedFileIsAnError,
    // cli.corrupt.images).
    auto damaged = [](const std::string& name) {
        for (const char* word : {"trunc", "_cut_", "_bad_"})
            if (name.find(word) != std::string::npos)
                return true;
        return false;
    };
    for (const char* tree : {"/tests", "/samples"})
        for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(TEXKIT_SOURCE_DIR) + tree))
            if (e.is_regular_file() && (e.path().extension() == ".jpg" || e.path().extension() == ".jpeg") &&
                !damaged(e.path().filename().string()))
                images += texkit_test::expect_reads_as_oiio(e.path().string(), "jpeg");
    // More files to compare, for a developer: TEXKIT_DIFF_JPEGS=a.jpg:b.jpg.
    if (const char* more = std::getenv("TEXKIT_DIFF_JPEGS"))
        for (std::string list = more; !list.empty();) {
            const size_t colon = list.find(':');
            images += texkit_test::expect_reads_as_oiio(list.substr(0, colon), "jpeg");
            list = colon == std::string::npos ? "" : list.substr(colon + 1);
        }
    EXPECT_GE(images, 12);
}

// OpenImageIO 2.4 reads a cut JPEG as grey from the cut on; texkit refuses
// it, however little is missing.
TEST(JpegRead, ATruncatedFileIsAnError) {
    const std::string dir = texkit_test::scratch("jpeg_truncated");
    const std::string whole = bytes_of(oiio_jpeg(dir + "/whole.jpg", 300, 200, 3, {}));
    for (size_t keep : {size_t(3), size_t(200), whole.size() / 2, whole.size() * 98 / 100, whole.size() - 2}) {
        const std::string path = dir + "/cut.jpg";
        std::ofstream(path, std::ios::binary) << whole.substr(0, keep);
        try {
            auto in = texkit::open_jpeg_input(path);
            ASSERT_TRUE(in) << keep;
            std::vector<unsigned char> px(300 * 200 * 3);
            EXPECT_FALSE(in->read_image(0, 0, 0, 3, texkit::TypeUInt8, px.data())) << keep << " bytes of " << whole.size();
        } catch (const texkit::Error& e) {
            EXPECT_EQ(e.subject(), path);
        }
    }
}
