// core/magic.h: the one table of magic numbers.
#include "helpers.h"
#include "texkit/core/magic.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

using namespace texkit;

namespace {

std::string format_of(const std::string& bytes) {
    return format_by_magic(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
}

}  // namespace

TEST(Magic, EachFormatByItsFirstBytes) {
    EXPECT_EQ(format_of(std::string("\x89PNG\r\n\x1a\n", 8) + "rest"), "png");
    EXPECT_EQ(format_of(std::string("\x76\x2f\x31\x01", 4)), "exr");
    EXPECT_EQ(format_of(std::string("II*\0", 4)), "tif");
    EXPECT_EQ(format_of(std::string("MM\0*", 4)), "tif");
    EXPECT_EQ(format_of(std::string("II+\0", 4)), "tif");  // BigTIFF
    EXPECT_EQ(format_of("\xff\xd8\xff\xe0"), "jpg");
    EXPECT_EQ(format_of("#?RADIANCE\n"), "hdr");
    EXPECT_EQ(format_of("PF\n4 4\n-1\n"), "pfm");
    EXPECT_EQ(format_of("GIF89a...."), "gif");
    EXPECT_EQ(format_of("P6\n"), "pnm");
    EXPECT_EQ(format_of("BM" + std::string(12, '\0')), "bmp");
}

TEST(Magic, ShortOrUnknownBytesAreNoFormat) {
    EXPECT_EQ(format_of(std::string("\x89PNG\r\n\x1a", 7)), "");  // one byte short
    EXPECT_EQ(format_of("II*"), "");
    EXPECT_EQ(format_of("BM"), "");  // a BMP's header is 14 bytes
    EXPECT_EQ(format_of("PFx"), "");
    EXPECT_EQ(format_of("hello, world"), "");
    EXPECT_EQ(format_of(""), "");
}

TEST(Magic, AFileByItsFirstBytesNotItsName) {
    const std::string dir = texkit_test::scratch("magic_file");
    std::ofstream(dir + "/really_a_png.exr", std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8);
    EXPECT_EQ(file_format(dir + "/really_a_png.exr"), "png");
    std::ofstream(dir + "/empty.png", std::ios::binary);
    EXPECT_EQ(file_format(dir + "/empty.png"), "");
    EXPECT_EQ(file_format(dir + "/missing.png"), "");
}
