// Radiance HDR read and written by texkit (hdr.h), against OpenImageIO's
// codec: the same pixels and attributes (differential.h), the same bytes.
#include "differential.h"
#include "helpers.h"
#include "texkit/io/hdr.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

namespace {

std::vector<float> radiance(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<float> px(size_t(w) * size_t(h) * 3);
    for (size_t i = 0; i < px.size(); ++i) {
        const size_t x = (i / 3) % size_t(w);
        // Runs (flat areas), a ramp, noise over six decades, and zeros.
        px[i] = x < size_t(w) / 4 ? 0.5f : x < size_t(w) / 2 ? float(x) / float(w) : std::pow(10.0f, 6 * u(rng) - 3);
        if (i % 97 == 0)
            px[i] = 0;
    }
    return px;
}

std::string oiio_hdr(const std::string& path, int w, int h, const std::vector<float>& px) {
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out && out->open(path, OIIO::ImageSpec(w, h, 3, OIIO::TypeFloat)) &&
                out->write_image(OIIO::TypeFloat, px.data()) && out->close());
    return path;
}

std::string bytes_of(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
}

}  // namespace

TEST(Hdr, ReadsEveryFileAsOpenImageIODoes) {
    const std::string dir = texkit_test::scratch("hdr_read");
    int images = 0;
    for (auto [w, h] : {std::pair{1, 1}, {7, 3}, {8, 5}, {64, 32}, {300, 7}, {1000, 2}})
        images += texkit_test::expect_reads_as_oiio(
            oiio_hdr(dir + "/" + std::to_string(w) + "x" + std::to_string(h) + ".hdr", w, h, radiance(w, h, unsigned(w))),
            "hdr");
    // Flat (not run-length encoded) scanlines of a wide image, and the other
    // orders of the resolution line.
    const std::vector<float> px = radiance(16, 4, 3);
    std::string flat = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1.0\n\n-Y 4 +X 16\n";
    for (int i = 0; i < 64; ++i)
        flat += std::string{char(10 + i), char(200 - i), char(i), char(128 + i % 5)};
    std::ofstream(dir + "/flat.hdr", std::ios::binary) << flat;
    images += texkit_test::expect_reads_as_oiio(dir + "/flat.hdr", "hdr");
    for (const char* order : {"+Y 4 +X 16", "-Y 4 -X 16", "+X 16 -Y 4"}) {
        std::string o = flat;
        o.replace(o.find("-Y 4 +X 16"), 10, order);
        const std::string path = dir + "/order" + std::to_string(images) + ".hdr";
        std::ofstream(path, std::ios::binary) << o;
        images += texkit_test::expect_reads_as_oiio(path, "hdr");
    }
    EXPECT_EQ(images, 10);
}

TEST(Hdr, WritesOpenImageIOsBytes) {
    const std::string dir = texkit_test::scratch("hdr_write");
    for (auto [w, h] : {std::pair{1, 1}, {7, 3}, {8, 5}, {131, 40}, {40000, 1}}) {
        const std::vector<float> px = radiance(w, h, unsigned(h));
        const std::string ours = dir + "/ours.hdr";
        texkit::write_hdr(ours, ours, w, h, px.data());
        EXPECT_EQ(bytes_of(ours), bytes_of(oiio_hdr(dir + "/oiio.hdr", w, h, px))) << w << "x" << h;
    }
}

TEST(Hdr, ATruncatedFileIsAnError) {
    const std::string dir = texkit_test::scratch("hdr_truncated");
    const std::string whole = bytes_of(oiio_hdr(dir + "/whole.hdr", 64, 32, radiance(64, 32, 9)));
    for (size_t keep : {size_t(5), size_t(30), whole.size() / 2, whole.size() - 1}) {
        const std::string path = dir + "/cut.hdr";
        std::ofstream(path, std::ios::binary) << whole.substr(0, keep);
        try {
            auto in = texkit::open_hdr_input(path);
            std::vector<float> px(64 * 32 * 3);
            EXPECT_FALSE(in && in->read_image(0, 0, 0, 3, texkit::TypeFloat, px.data())) << keep << " bytes";
        } catch (const texkit::Error& e) {
            EXPECT_EQ(e.subject(), path);
        }
    }
}
