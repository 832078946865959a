// KTX2, written and read (gputexture.h).
#include "gpubytes.h"

#include "texkit/core/strutil.h"
#include "texkit/io/gputexture.h"
#include "texkit/version.h"

#include <zstd.h>

#include <algorithm>
#include <map>
#include <numeric>

namespace texkit {

using gpubytes::pad_to;
using gpubytes::put32;
using gpubytes::put64;

namespace {

constexpr uint8_t kIdentifier[12] = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n', 0x1A, '\n'};
constexpr uint32_t kZstd = 2;  // supercompressionScheme
constexpr uint64_t kLevelIndexAt = 80;

// Khronos Data Format Specification: colour models and channels.
uint32_t colour_model(BlockCodec c) {
    switch (c) {
    case BlockCodec::Bc1: return 128;  // KHR_DF_MODEL_BC1A
    case BlockCodec::Bc3: return 130;
    case BlockCodec::Bc4: return 131;
    case BlockCodec::Bc5: return 132;
    case BlockCodec::Bc6h: return 133;
    case BlockCodec::Bc7: return 134;
    case BlockCodec::Astc: return 162;
    }
    return 0;
}

struct Sample {
    uint32_t offset, bits, channel;
};

// The samples of a block (createDFDCompressed's): BC3 is alpha then colour,
// BC5 red then green, the rest one sample of the whole block.
std::vector<Sample> samples_of(const BlockFormat& f) {
    const uint32_t bits = uint32_t(f.block_bytes()) * 8;
    if (f.codec == BlockCodec::Bc3)
        return {{0, 64, 15}, {64, 64, 0}};  // KHR_DF_CHANNEL_BC3_ALPHA, _COLOR
    if (f.codec == BlockCodec::Bc5)
        return {{0, 64, 0}, {64, 64, 1}};  // KHR_DF_CHANNEL_BC5_RED, _GREEN
    return {{0, bits, 0}};
}

std::vector<uint8_t> dfd_of(const BlockFormat& f, bool premultiplied, bool supercompressed) {
    const std::vector<Sample> samples = samples_of(f);
    const uint32_t block_size = 24 + 16 * uint32_t(samples.size());
    std::vector<uint8_t> d;
    put32(d, 4 + block_size);
    put32(d, 0);                     // vendorId Khronos, descriptorType basic
    put32(d, 2 | block_size << 16);  // versionNumber 1.3
    const uint32_t transfer = f.srgb && f.can_be_srgb() ? 2 : 1;  // KHR_DF_TRANSFER_SRGB, _LINEAR
    put32(d, colour_model(f.codec) | 1u << 8 | transfer << 16 | (premultiplied ? 1u : 0u) << 24);
    put32(d, uint32_t(f.block_w - 1) | uint32_t(f.block_h - 1) << 8);
    put32(d, supercompressed ? 0 : uint32_t(f.block_bytes()));  // bytesPlane0
    put32(d, 0);
    // BC6H unsigned: a float sample; HDR ASTC a signed float one.
    const bool is_float = f.holds_halves();
    const uint32_t qualifiers = f.codec == BlockCodec::Bc6h ? 0x80 : is_float ? 0xC0 : 0;
    for (const Sample& s : samples) {
        put32(d, s.offset | (s.bits - 1) << 16 | (s.channel | qualifiers) << 24);
        put32(d, 0);  // sample position
        if (f.codec == BlockCodec::Bc6h)
            put32(d, 0), put32(d, 0x3F800000);  // 0.0f, 1.0f
        else if (is_float)
            put32(d, 0xBF800000), put32(d, 0x3F800000);  // -1.0f, 1.0f
        else
            put32(d, 0), put32(d, 0xFFFFFFFF);
    }
    return d;
}

std::vector<uint8_t> kvd_of(const GpuTexture& t) {
    std::map<std::string, std::string> kv;  // sorted by key, as the specification asks
    kv["KTXorientation"] = "rd";
    kv["KTXwriter"] = std::string("texkit ") + kVersion;
    for (const auto& p : t.attributes)
        kv[p.name()] = p.get_string();
    std::vector<uint8_t> d;
    for (const auto& [key, value] : kv) {
        put32(d, uint32_t(key.size() + 1 + value.size() + 1));
        d.insert(d.end(), key.begin(), key.end());
        d.push_back(0);
        d.insert(d.end(), value.begin(), value.end());
        d.push_back(0);
        pad_to(d, 4);
    }
    return d;
}

std::vector<uint8_t> level_bytes(const GpuTexture& t, size_t l, int zstd_level) {
    if (zstd_level <= 0)
        return t.levels[l];
    std::vector<uint8_t> out(ZSTD_compressBound(t.levels[l].size()));
    const size_t n = ZSTD_compress(out.data(), out.size(), t.levels[l].data(), t.levels[l].size(), zstd_level);
    if (ZSTD_isError(n))
        throw Error("", std::string("zstd: ") + ZSTD_getErrorName(n));
    out.resize(n);
    return out;
}

void check_texture(const GpuTexture& t, const std::string& final_path) {
    if (t.levels.empty() || (t.faces != 1 && t.faces != 6))
        throw Error(final_path, "a GPU texture needs levels, and 1 or 6 faces");
    for (size_t l = 0; l < t.levels.size(); ++l)
        if (t.levels[l].size() != t.face_bytes(int(l)) * size_t(t.faces))
            throw Error(final_path, "level " + std::to_string(l) + " holds " + std::to_string(t.levels[l].size()) +
                                        " bytes, not its " + std::to_string(t.face_bytes(int(l)) * size_t(t.faces)));
}

}  // namespace

void write_ktx2(const std::string& path, const std::string& final_path, const GpuTexture& t, int zstd_level) {
    check_texture(t, final_path);
    const uint32_t nlevels = uint32_t(t.levels.size());
    const std::vector<uint8_t> dfd = dfd_of(t.format, t.premultiplied, zstd_level > 0);
    const std::vector<uint8_t> kvd = kvd_of(t);
    std::vector<std::vector<uint8_t>> data(nlevels);
    for (size_t l = 0; l < nlevels; ++l)
        data[l] = level_bytes(t, l, zstd_level);
    std::vector<uint8_t> b(kIdentifier, kIdentifier + 12);
    for (uint32_t v : {t.format.vk_format(), 1u, uint32_t(t.width), uint32_t(t.height), 0u, 0u, uint32_t(t.faces),
                       nlevels, zstd_level > 0 ? kZstd : 0u})
        put32(b, v);
    const uint64_t dfd_at = kLevelIndexAt + 24ull * nlevels, kvd_at = dfd_at + dfd.size();
    put32(b, uint32_t(dfd_at));
    put32(b, uint32_t(dfd.size()));
    put32(b, kvd.empty() ? 0 : uint32_t(kvd_at));
    put32(b, uint32_t(kvd.size()));
    put64(b, 0);  // no supercompression global data (zstd has none)
    put64(b, 0);
    // The levels, smallest first, each aligned to lcm(block bytes, 4) (1
    // when supercompressed).
    const size_t align = zstd_level > 0 ? 1 : std::lcm(size_t(t.format.block_bytes()), size_t(4));
    std::vector<uint64_t> at(nlevels);
    uint64_t end = kvd_at + kvd.size();
    for (size_t l = nlevels; l-- > 0;) {
        end = (end + align - 1) / align * align;
        at[l] = end;
        end += data[l].size();
    }
    for (size_t l = 0; l < nlevels; ++l) {
        put64(b, at[l]);
        put64(b, data[l].size());
        put64(b, t.levels[l].size());
    }
    b.insert(b.end(), dfd.begin(), dfd.end());
    b.insert(b.end(), kvd.begin(), kvd.end());
    for (size_t l = nlevels; l-- > 0;) {
        pad_to(b, align);
        b.insert(b.end(), data[l].begin(), data[l].end());
    }
    gpubytes::write_bytes(path, final_path, b);
}

namespace {

BlockFormat format_of_vk(uint32_t vk, const std::string& path) {
    for (const BlockFormat& f : gpubytes::known_block_formats())
        if (f.vk_format() == vk)
            return f;
    throw Error(path, "holds vkFormat " + std::to_string(vk) +
                          ", not a block format texkit decodes (BC1, BC3, BC4, BC5, BC6H, BC7, ASTC)");
}

void read_kvd(const gpubytes::Reader& r, uint64_t at, uint64_t length, GpuTexture& t) {
    const uint8_t* p = r.at(at, length, "key/value data");
    uint64_t i = 0;
    while (i + 4 <= length) {
        const uint32_t n = r.u32(at + i, "key/value data");
        if (n > length - i - 4)
            throw Error(r.path(), "has a key/value entry that runs past its key/value data");
        const std::string entry(reinterpret_cast<const char*>(p + i + 4), n);
        const size_t nul = entry.find('\0');
        if (nul != std::string::npos && (starts_with(entry, "texkit:") || starts_with(entry, std::string("wrapmodes\0", 10)))) {
            std::string value = entry.substr(nul + 1);
            if (!value.empty() && value.back() == '\0')
                value.pop_back();
            t.attributes.attribute(entry.substr(0, nul), value);
        }
        i += 4 + (n + 3) / 4 * 4;
    }
}

}  // namespace

GpuTexture read_ktx2(const gpubytes::Reader& r, bool header_only) {
    GpuTexture t;
    const uint32_t vk = r.u32(12, "header"), type_size = r.u32(16, "header");
    t.width = int(r.u32(20, "header"));
    t.height = int(r.u32(24, "header"));
    const uint32_t depth = r.u32(28, "header"), layers = r.u32(32, "header");
    t.faces = int(r.u32(36, "header"));
    const uint32_t nlevels = std::max(1u, r.u32(40, "header")), scheme = r.u32(44, "header");
    t.format = format_of_vk(vk, r.path());
    if (type_size != 1 || depth != 0 || layers != 0 || (t.faces != 1 && t.faces != 6))
        throw Error(r.path(), "is a KTX2 file texkit does not read: it reads 2D textures and cube maps, "
                              "not arrays or volumes");
    if (t.width < 1 || t.height < 1 || t.width > 65536 || t.height > 65536 || nlevels > 17)
        throw Error(r.path(), "has a KTX2 header of impossible sizes");
    if (scheme != 0 && scheme != kZstd)
        throw Error(r.path(), "is supercompressed with scheme " + std::to_string(scheme) +
                                  "; texkit reads none or Zstandard (2)");
    // The DFD's transfer function says sRGB or linear; its flags the alpha.
    const uint32_t dfd_at = r.u32(48, "index");
    if (r.u32(52, "index") >= 16) {
        const uint32_t model_word = r.u32(uint64_t(dfd_at) + 12, "data format descriptor");
        t.premultiplied = (model_word >> 24 & 1) != 0;
    }
    read_kvd(r, r.u32(56, "index"), r.u32(60, "index"), t);
    if (header_only) {
        t.levels.resize(nlevels);
        return t;
    }
    for (uint32_t l = 0; l < nlevels; ++l) {
        const uint64_t at = r.u64(kLevelIndexAt + 24ull * l, "level index");
        const uint64_t length = r.u64(kLevelIndexAt + 24ull * l + 8, "level index");
        const size_t expected = t.face_bytes(int(l)) * size_t(t.faces);
        const uint8_t* p = r.at(at, length, "level data");
        std::vector<uint8_t> level(expected);
        if (scheme == kZstd) {
            const size_t n = ZSTD_decompress(level.data(), level.size(), p, length);
            if (ZSTD_isError(n) || n != expected)
                throw Error(r.path(), "has a Zstandard level " + std::to_string(l) + " that does not inflate to its " +
                                          std::to_string(expected) + " bytes");
        } else {
            if (length != expected)
                throw Error(r.path(), "has a level " + std::to_string(l) + " of " + std::to_string(length) +
                                          " bytes, not its " + std::to_string(expected));
            std::copy(p, p + length, level.begin());
        }
        t.levels.push_back(std::move(level));
    }
    return t;
}

}  // namespace texkit
