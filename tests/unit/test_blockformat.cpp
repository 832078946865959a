#include "texkit/core/error.h"
#include "texkit/gpu/blockformat.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(BlockFormat, EncodeWordsParseAndPrintBack) {
    for (const char* w : {"bc1", "bc3", "bc4", "bc5", "bc6h", "bc7", "astc:6x6:medium", "astc:12x10:thorough"})
        EXPECT_EQ(parse_block_format(w).word(), w);
    const BlockFormat a = parse_block_format("astc:8x5");
    EXPECT_EQ(a.block_w, 8);
    EXPECT_EQ(a.block_h, 5);
    EXPECT_EQ(a.preset, AstcPreset::Medium);
    EXPECT_EQ(a.blocks_x(17), 3);
    EXPECT_EQ(a.blocks_y(17), 4);
    EXPECT_EQ(a.level_bytes(17, 17), size_t(3 * 4 * 16));
    for (const char* bad : {"", "bc2", "BC1", "bc1:4x4", "astc", "astc:7x7", "astc:6x6x", "astc:6x6:best"})
        EXPECT_THROW(parse_block_format(bad), UsageError) << bad;
}

TEST(BlockFormat, ContainerNumbersAreTheSpecifications) {
    BlockFormat f = parse_block_format("bc1");
    EXPECT_EQ(f.block_bytes(), 8);
    EXPECT_EQ(f.vk_format(), 131u);  // VK_FORMAT_BC1_RGB_UNORM_BLOCK
    EXPECT_EQ(f.dxgi_format(), 71u);  // DXGI_FORMAT_BC1_UNORM
    f.srgb = true;
    EXPECT_EQ(f.vk_format(), 132u);
    EXPECT_EQ(f.dxgi_format(), 72u);
    f = parse_block_format("bc5");
    f.srgb = true;  // no sRGB variant: stays linear
    EXPECT_EQ(f.vk_format(), 141u);
    EXPECT_EQ(f.dxgi_format(), 83u);
    EXPECT_EQ(parse_block_format("bc6h").vk_format(), 143u);
    EXPECT_EQ(parse_block_format("bc6h").dxgi_format(), 95u);
    f = parse_block_format("bc7");
    f.srgb = true;
    EXPECT_EQ(f.vk_format(), 146u);
    EXPECT_EQ(f.dxgi_format(), 99u);
    f = parse_block_format("astc:6x6");
    EXPECT_EQ(f.vk_format(), 165u);  // VK_FORMAT_ASTC_6x6_UNORM_BLOCK
    f.srgb = true;
    EXPECT_EQ(f.vk_format(), 166u);
    f.hdr = true;
    EXPECT_EQ(f.vk_format(), 1000066004u);  // VK_FORMAT_ASTC_6x6_SFLOAT_BLOCK
    EXPECT_EQ(parse_block_format("astc:12x12").vk_format(), 183u);
    EXPECT_EQ(f.dxgi_format(), 0u);
}
