// GPU block formats (issue 24): what `--encode` names, and each format's
// block, channels, colour space and numbers in the containers (Vulkan's
// VkFormat for KTX2, DXGI_FORMAT for DDS).
//
//   bc1   4x4 blocks of  8 bytes, RGB (1-bit alpha unused), colour: sRGB
//   bc3   4x4 blocks of 16 bytes, RGBA (BC1 colour + BC4 alpha), colour: sRGB
//   bc4   4x4 blocks of  8 bytes, one channel, linear
//   bc5   4x4 blocks of 16 bytes, two channels (a normal map's x and y), linear
//   bc6h  4x4 blocks of 16 bytes, RGB half float, unsigned, linear (HDR)
//   bc7   4x4 blocks of 16 bytes, RGBA, colour: sRGB
//   astc:WxH[:PRESET]  WxH blocks of 16 bytes, RGBA, colour: sRGB (LDR) or
//         linear half float (HDR, chosen for float sources); PRESET one of
//         fastest, fast, medium (default), thorough, exhaustive
//
// "Colour: sRGB" means the blocks hold sRGB codes (the _SRGB formats) when
// the texture is colour, and linear codes for data (--data, normal maps).
#pragma once

#include "texkit/core/words.h"

#include <cstdint>
#include <string>

namespace texkit {

enum class BlockCodec { Bc1, Bc3, Bc4, Bc5, Bc6h, Bc7, Astc };
inline constexpr Word<BlockCodec> kBlockCodecWords[] = {
    {BlockCodec::Bc1, "bc1"},   {BlockCodec::Bc3, "bc3"}, {BlockCodec::Bc4, "bc4"}, {BlockCodec::Bc5, "bc5"},
    {BlockCodec::Bc6h, "bc6h"}, {BlockCodec::Bc7, "bc7"}, {BlockCodec::Astc, "astc"}};

enum class AstcPreset { Fastest, Fast, Medium, Thorough, Exhaustive };
inline constexpr Word<AstcPreset> kAstcPresetWords[] = {{AstcPreset::Fastest, "fastest"},
                                                        {AstcPreset::Fast, "fast"},
                                                        {AstcPreset::Medium, "medium"},
                                                        {AstcPreset::Thorough, "thorough"},
                                                        {AstcPreset::Exhaustive, "exhaustive"}};

struct BlockFormat {
    BlockCodec codec = BlockCodec::Bc7;
    int block_w = 4, block_h = 4;            // ASTC's footprint; 4x4 for BC
    AstcPreset preset = AstcPreset::Medium;  // ASTC only
    bool srgb = false;                       // sRGB codes (colour in bc1, bc3, bc7, LDR astc)
    bool hdr = false;                        // half-float blocks: bc6h, HDR astc

    int block_bytes() const { return codec == BlockCodec::Bc1 || codec == BlockCodec::Bc4 ? 8 : 16; }
    // Whether the blocks hold half floats (bc6h, HDR ASTC) rather than 8-bit codes.
    bool holds_halves() const { return codec == BlockCodec::Bc6h || (codec == BlockCodec::Astc && hdr); }
    // The channels the blocks keep: 1 (bc4), 2 (bc5), 3 (bc6h) or 4.
    int channels() const;
    // Whether the format has an _SRGB variant (colour is then stored as sRGB codes).
    bool can_be_srgb() const;
    // The blocks across and down a level of w x h texels.
    int blocks_x(int w) const { return (w + block_w - 1) / block_w; }
    int blocks_y(int h) const { return (h + block_h - 1) / block_h; }
    size_t level_bytes(int w, int h) const {
        return size_t(blocks_x(w)) * size_t(blocks_y(h)) * size_t(block_bytes());
    }
    // "bc7", "astc:6x6:thorough": the word --encode takes back.
    std::string word() const;
    // Vulkan's VkFormat (KTX2's vkFormat), and DXGI_FORMAT (DDS's DX10
    // header; 0 for ASTC, which DDS does not carry).
    uint32_t vk_format() const;
    uint32_t dxgi_format() const;
};

// --encode's word: bc1 | bc3 | bc4 | bc5 | bc6h | bc7 | astc:WxH[:PRESET],
// ASTC's footprints those of the specification (4x4 to 12x12). Throws
// UsageError("--encode", ...) naming what it accepts. srgb and hdr are the
// tool's to set.
BlockFormat parse_block_format(const std::string& word);

}  // namespace texkit
