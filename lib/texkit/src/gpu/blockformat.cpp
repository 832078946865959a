// GPU block formats (blockformat.h).
#include "texkit/gpu/blockformat.h"

#include <array>
#include <cstdio>

namespace texkit {

namespace {

// The ASTC footprints of the specification, in VkFormat's order.
constexpr std::array<std::array<int, 2>, 14> kAstcFootprints = {{{4, 4}, {5, 4}, {5, 5}, {6, 5}, {6, 6},
                                                                 {8, 5}, {8, 6}, {8, 8}, {10, 5}, {10, 6},
                                                                 {10, 8}, {10, 10}, {12, 10}, {12, 12}}};

int astc_index(int w, int h) {
    for (size_t i = 0; i < kAstcFootprints.size(); ++i)
        if (kAstcFootprints[i][0] == w && kAstcFootprints[i][1] == h)
            return int(i);
    return -1;
}

}  // namespace

int BlockFormat::channels() const {
    switch (codec) {
    case BlockCodec::Bc4: return 1;
    case BlockCodec::Bc5: return 2;
    case BlockCodec::Bc1:
    case BlockCodec::Bc6h: return 3;
    default: return 4;
    }
}

bool BlockFormat::can_be_srgb() const {
    return codec == BlockCodec::Bc1 || codec == BlockCodec::Bc3 || codec == BlockCodec::Bc7 ||
           (codec == BlockCodec::Astc && !hdr);
}

std::string BlockFormat::word() const {
    std::string w = word_of(kBlockCodecWords, codec);
    if (codec == BlockCodec::Astc)
        w += ":" + std::to_string(block_w) + "x" + std::to_string(block_h) + ":" + word_of(kAstcPresetWords, preset);
    return w;
}

uint32_t BlockFormat::vk_format() const {
    const uint32_t s = srgb && can_be_srgb() ? 1 : 0;
    switch (codec) {
    case BlockCodec::Bc1: return 131 + s;  // VK_FORMAT_BC1_RGB_UNORM_BLOCK, _SRGB_BLOCK
    case BlockCodec::Bc3: return 137 + s;  // VK_FORMAT_BC3_UNORM_BLOCK
    case BlockCodec::Bc4: return 139;      // VK_FORMAT_BC4_UNORM_BLOCK
    case BlockCodec::Bc5: return 141;      // VK_FORMAT_BC5_UNORM_BLOCK
    case BlockCodec::Bc6h: return 143;     // VK_FORMAT_BC6H_UFLOAT_BLOCK
    case BlockCodec::Bc7: return 145 + s;  // VK_FORMAT_BC7_UNORM_BLOCK
    case BlockCodec::Astc: {
        const int i = astc_index(block_w, block_h);
        if (hdr)
            return 1000066000u + uint32_t(i);  // VK_FORMAT_ASTC_4x4_SFLOAT_BLOCK (EXT_texture_compression_astc_hdr)
        return 157u + 2 * uint32_t(i) + s;     // VK_FORMAT_ASTC_4x4_UNORM_BLOCK, _SRGB_BLOCK
    }
    }
    return 0;
}

uint32_t BlockFormat::dxgi_format() const {
    const uint32_t s = srgb && can_be_srgb() ? 1 : 0;
    switch (codec) {
    case BlockCodec::Bc1: return 71 + s;  // DXGI_FORMAT_BC1_UNORM, _UNORM_SRGB
    case BlockCodec::Bc3: return 77 + s;  // DXGI_FORMAT_BC3_UNORM
    case BlockCodec::Bc4: return 80;      // DXGI_FORMAT_BC4_UNORM
    case BlockCodec::Bc5: return 83;      // DXGI_FORMAT_BC5_UNORM
    case BlockCodec::Bc6h: return 95;     // DXGI_FORMAT_BC6H_UF16
    case BlockCodec::Bc7: return 98 + s;  // DXGI_FORMAT_BC7_UNORM
    case BlockCodec::Astc: return 0;
    }
    return 0;
}

BlockFormat parse_block_format(const std::string& word) {
    const std::string accepted = "bc1, bc3, bc4, bc5, bc6h, bc7 or astc:WxH[:PRESET]";
    BlockFormat f;
    const size_t colon = word.find(':');
    const std::string head = word.substr(0, colon);
    bool known = false;
    for (const auto& t : kBlockCodecWords)
        if (head == t.word)
            f.codec = t.value, known = true;
    if (!known) {
        // The names other tools use, and the case: say what texkit calls them.
        std::string lower;
        for (char c : head)
            lower += char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
        const std::pair<const char*, const char*> kOther[] = {
            {"dxt1", "bc1"}, {"dxt5", "bc3"}, {"ati1", "bc4"}, {"ati2", "bc5"}, {"3dc", "bc5"}};
        std::string hint;
        for (const auto& t : kBlockCodecWords)
            if (lower == t.word)
                hint = std::string(t.word);
        for (const auto& [other, ours] : kOther)
            if (lower == other)
                hint = ours;
        if (lower == "bc2" || lower == "dxt3")
            throw UsageError("--encode", "'" + word + "' (BC2) is not written: bc3 or bc7 hold alpha");
        throw UsageError("--encode", "'" + word + "' is not a block format" +
                                         (hint.empty() ? ": give " + accepted : "; did you mean " + hint + "?"));
    }
    if (f.codec != BlockCodec::Astc) {
        if (colon != std::string::npos)
            throw UsageError("--encode", "'" + word + "': only astc takes a block size (" + accepted + ")");
        return f;
    }
    if (colon == std::string::npos)
        throw UsageError("--encode", "astc needs its block size, for example astc:6x6 or astc:8x8:thorough");
    const std::string rest = word.substr(colon + 1);
    const size_t colon2 = rest.find(':');
    const std::string size = rest.substr(0, colon2);
    int w = 0, h = 0;
    char extra = 0;
    if (std::sscanf(size.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || astc_index(w, h) < 0)
        throw UsageError("--encode", "'" + size + "' is not an ASTC block size: give one of 4x4, 5x4, 5x5, 6x5, "
                                                   "6x6, 8x5, 8x6, 8x8, 10x5, 10x6, 10x8, 10x10, 12x10, 12x12");
    f.block_w = w, f.block_h = h;
    if (colon2 != std::string::npos)
        f.preset = parse_word(kAstcPresetWords, rest.substr(colon2 + 1), "--encode");
    return f;
}

}  // namespace texkit
