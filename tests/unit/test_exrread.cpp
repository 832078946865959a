// exrread.h, texkit's own OpenEXR reader, against its oracle: OpenImageIO
// 2.4's OpenEXR reader (differential.h). A generated set of files (written
// by OpenImageIO, by OpenEXR's C++ library and by texkit's own writers:
// every pixel type, channel sets and names, compression, scanlines and
// tiles, MIP levels, parts, data windows and header attribute types), every
// .exr of the tree, and damaged copies of some of them: each must read with
// the same spec, every attribute and the same pixels, or be refused by both.
#include "texkit/io/exrread.h"

#include "differential.h"
#include "exr_fixtures.h"
#include "helpers.h"
#include "texkit/io/imageio.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

using namespace texkit;
using namespace texkit_test;

namespace {

// Whether OpenImageIO gives the same codes twice, into buffers that held
// other bytes: of a damaged file it may leave some of them unwritten.
bool oiio_deterministic(const std::string& path) {
    auto in = OIIO::ImageInput::open(path), again = OIIO::ImageInput::open(path);
    if (!in || !again)
        return true;
    for (int s = 0; in->seek_subimage(s, 0); ++s)
        for (int m = 0; in->seek_subimage(s, m); ++m) {
            const OIIO::ImageSpec& spec = in->spec();
            if (spec.image_bytes() > (size_t(64) << 20))
                return true;
            std::vector<unsigned char> a(spec.image_bytes(), 0), b(spec.image_bytes(), 0xa5);
            const bool ra = in->read_image(s, m, 0, spec.nchannels, spec.format, a.data());
            std::vector<unsigned char> junk(size_t(1) << 20, 0x5a);  // (other bytes in the heap it may reuse)
            const bool rb = again->read_image(s, m, 0, spec.nchannels, spec.format, b.data());
            if (ra != rb || (ra && a != b))
                return false;
        }
    return true;
}

int read_all(const std::vector<std::string>& files) {
    int images = 0;
    for (const std::string& f : files)
        images += expect_reads_as_oiio(f, "openexr", true);
    return images;
}

// Files texkit's reader must take itself (none declined to the plugin).
void expect_native(const std::vector<std::string>& files) {
    for (const std::string& f : files) {
        std::string why;
        EXPECT_TRUE(open_exr_input(f, true, &why) != nullptr) << f << " was declined: " << why;
    }
}

}  // namespace

TEST(ExrRead, EveryTypeChannelSetCompressionAndLayoutReadsAsOpenImageIO) {
    const std::vector<std::string> files = oiio_written_set(scratch("exrread_oiio_set"));
    expect_native(files);
    EXPECT_GE(read_all(files), 600);
}

TEST(ExrRead, PartsAndSubimagesReadAsOpenImageIO) {
    const std::vector<std::string> files = oiio_written_parts(scratch("exrread_oiio_parts"));
    expect_native(files);
    EXPECT_GE(read_all(files), 20);
}

TEST(ExrRead, HeaderAttributesOfEveryTypeReadAsOpenImageIO) {
    const std::vector<std::string> files = imf_written_set(scratch("exrread_imf_set"));
    expect_native(files);
    EXPECT_GE(read_all(files), 10);
}

TEST(ExrRead, TexkitsOwnWritersReadAsOpenImageIO) {
    const std::vector<std::string> files = texkit_written_set(scratch("exrread_texkit_set"));
    expect_native(files);
    EXPECT_GE(read_all(files), 30);
}

TEST(ExrRead, EveryExrOfTheTreeReadsAsOpenImageIO) {
    std::vector<std::string> files;
    for (const char* tree : {"/tests", "/samples", "/fuzz", "/docs"})
        for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(TEXKIT_SOURCE_DIR) + tree))
            if (e.is_regular_file() && e.path().extension() == ".exr" &&
                e.path().string().find("/fuzz/known/") == std::string::npos)  // (slow under ASan: fuzz/README.md)
                files.push_back(e.path().string());
    EXPECT_GE(files.size(), 18u);
    read_all(files);
}

// Cut short anywhere, or with bytes of its header or pixels changed: each
// copy reads as OpenImageIO reads it, or both refuse it; texkit's refusal
// is one line that names the file.
TEST(ExrRead, DamagedFilesReadAsOpenImageIOOrAreRefusedByBoth) {
    const std::string dir = scratch("exrread_damaged");
    std::vector<std::string> sources = oiio_written_parts(dir + "/parts");
    for (const std::string& f : imf_written_set(scratch("exrread_damaged/imf")))
        if (f.find("/attributes.exr") == std::string::npos)  // (OpenImageIO prints a line for each copy)
            sources.push_back(f);
    const std::vector<std::string> set = oiio_written_set(scratch("exrread_damaged/set"));
    for (size_t i = 0; i < set.size(); i += 23)  // every compression and layout among them
        sources.push_back(set[i]);
    const std::vector<std::string> files = damaged_set(dir, sources);
    EXPECT_GE(files.size(), 600u);
    int undefined = 0;
    for (const std::string& f : files) {
        if (oiio_deterministic(f))
            expect_reads_as_oiio(f, "openexr", true);
        else
            ++undefined;
    }
    EXPECT_LE(undefined, 20) << "files of which OpenImageIO leaves codes undefined";
    ColorConfig config;
    for (const std::string& f : files) {
        try {
            read_pyramid(f, config, ReadOptions());
        } catch (const Error& e) {
            EXPECT_EQ(e.subject(), f);
            EXPECT_EQ(e.message().find('\n'), std::string::npos) << e.message();
        }
    }
}

// What the reader declines goes to OpenImageIO's plugin, which reads it as
// before: RIPMAP levels, deep parts, subsampled channels (refused by both).
TEST(ExrRead, DeclinedVariantsReadThroughThePlugin) {
    const std::vector<std::string> files = declined_set(scratch("exrread_declined"));
    for (const std::string& f : files) {
        EXPECT_TRUE(open_exr_input(f, true) == nullptr) << f << " was not declined";
        expect_reads_as_oiio(f, "openexr", true);
    }
    auto in = open_image_input(files[0], false);  // the RIPMAP file
    ASSERT_TRUE(in);
    EXPECT_STREQ(in->format_name(), "openexr");
    std::vector<float> px(in->spec().image_pixels() * size_t(in->spec().nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, in->spec().nchannels, TypeFloat, px.data()));
}

// Scanline ranges and channel ranges, as those rows and channels of
// OpenImageIO's whole image (its read_scanlines() of a tiled file divides
// by zero in some of these cases).
TEST(ExrRead, ScanlinesAndChannelRangesReadAsOpenImageIO) {
    const std::vector<std::string> files = oiio_written_parts(scratch("exrread_ranges"));
    std::mt19937 rng(7);
    int compared = 0;
    for (const std::string& f : files) {
        auto ours = open_exr_input(f, false);
        auto theirs = OIIO::ImageInput::open(f);
        ASSERT_TRUE(ours && theirs) << f;
        for (int sub = 0; theirs->seek_subimage(sub, 0); ++sub) {
            ASSERT_TRUE(ours->seek_subimage(sub, 0));
            const ImageSpec s = ours->spec();
            for (int k = 0; k < 4; ++k, ++compared) {
                const int y0 = int(rng() % unsigned(s.height)), y1 = y0 + 1 + int(rng() % unsigned(s.height - y0));
                const int c0 = int(rng() % unsigned(s.nchannels)), c1 = c0 + 1 + int(rng() % unsigned(s.nchannels - c0));
                const size_t row = size_t(s.width) * size_t(c1 - c0);
                std::vector<float> a(row * size_t(y1 - y0)), b(row * size_t(s.height));
                ASSERT_TRUE(ours->read_scanlines(sub, 0, s.y + y0, s.y + y1, c0, c1, TypeFloat, a.data()))
                    << ours->geterror();
                ASSERT_TRUE(theirs->read_image(sub, 0, c0, c1, OIIO::TypeFloat, b.data()));
                EXPECT_EQ(0, std::memcmp(a.data(), b.data() + row * size_t(y0), a.size() * sizeof(float)))
                    << f << " rows " << y0 << "-" << y1 << " channels " << c0 << "-" << c1;
            }
        }
    }
    EXPECT_GE(compared, 40);
}
