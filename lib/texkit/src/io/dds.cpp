// DDS with the DX10 header, written and read (gputexture.h).
#include "gpubytes.h"

#include "texkit/io/gputexture.h"

#include <algorithm>
#include <cstdio>

namespace texkit {

using gpubytes::put32;

namespace {

constexpr uint32_t fourcc(const char (&s)[5]) {
    return uint32_t(uint8_t(s[0])) | uint32_t(uint8_t(s[1])) << 8 | uint32_t(uint8_t(s[2])) << 16 |
           uint32_t(uint8_t(s[3])) << 24;
}
constexpr uint32_t kCaps = 0x1, kHeight = 0x2, kWidth = 0x4, kPixelFormat = 0x1000, kMipCount = 0x20000,
                   kLinearSize = 0x80000;
constexpr uint32_t kCapsComplex = 0x8, kCapsTexture = 0x1000, kCapsMipmap = 0x400000;
constexpr uint32_t kCaps2Cube = 0x200 | 0xFC00;  // DDSCAPS2_CUBEMAP and its six faces
constexpr uint32_t kFourccFlag = 0x4;
constexpr uint64_t kHeaderEnd = 4 + 124, kDx10End = kHeaderEnd + 20;

// The FourCC of a format that older readers (OpenImageIO 2.4, DirectX 9)
// know without the DX10 header: linear BC1 to BC5; 0 for the rest, which
// get the DX10 header (sRGB, BC6H, BC7).
uint32_t legacy_fourcc(const BlockFormat& f) {
    if (f.srgb && f.can_be_srgb())
        return 0;
    switch (f.codec) {
    case BlockCodec::Bc1: return fourcc("DXT1");
    case BlockCodec::Bc3: return fourcc("DXT5");
    case BlockCodec::Bc4: return fourcc("ATI1");
    case BlockCodec::Bc5: return fourcc("ATI2");
    default: return 0;
    }
}

bool has_alpha(const BlockFormat& f) {
    return f.codec == BlockCodec::Bc3 || f.codec == BlockCodec::Bc7 || f.codec == BlockCodec::Astc;
}

uint64_t fingerprint_value(const std::string& hex) {
    uint64_t v = 0;
    for (char c : hex)
        v = v << 4 | uint64_t(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
    return v;
}

}  // namespace

void write_dds(const std::string& path, const std::string& final_path, const GpuTexture& t) {
    if (t.format.dxgi_format() == 0)
        throw UsageError(final_path, "DDS carries BC formats; write " + t.format.word() + " as .ktx2");
    if (t.levels.empty() || (t.faces != 1 && t.faces != 6))
        throw Error(final_path, "a GPU texture needs levels, and 1 or 6 faces");
    const uint32_t nlevels = uint32_t(t.levels.size());
    std::vector<uint8_t> b = {'D', 'D', 'S', ' '};
    put32(b, 124);
    put32(b, kCaps | kHeight | kWidth | kPixelFormat | kMipCount | kLinearSize);
    put32(b, uint32_t(t.height));
    put32(b, uint32_t(t.width));
    put32(b, uint32_t(t.face_bytes(0)));
    put32(b, 0);  // depth
    put32(b, nlevels);
    // dwReserved1[11]: "TXKT" and the provenance's fingerprint, then zeros.
    const std::string tool = t.attributes.get_string("texkit:tool");
    uint64_t fp = 0;
    if (!tool.empty())
        fp = fingerprint_value(provenance_fingerprint(
            tool, t.attributes.get_string("texkit:version"), t.attributes.get_string("texkit:options"),
            t.attributes.get_string("texkit:sourcehash")));
    // (and a flag word: 1 for a normal map, whose z a reader rebuilds).
    const std::string normal = t.attributes.get_string("texkit:normalmap");
    const uint32_t flags = !normal.empty() && normal != "0" ? 1u : 0u;
    put32(b, fp || flags ? fourcc("TXKT") : 0);
    put32(b, uint32_t(fp));
    put32(b, uint32_t(fp >> 32));
    put32(b, flags);
    for (int i = 4; i < 11; ++i)
        put32(b, 0);
    const uint32_t legacy = legacy_fourcc(t.format);
    for (uint32_t v : {32u, kFourccFlag, legacy ? legacy : fourcc("DX10"), 0u, 0u, 0u, 0u, 0u})  // DDS_PIXELFORMAT
        put32(b, v);
    put32(b, kCapsTexture | (nlevels > 1 ? kCapsMipmap | kCapsComplex : 0) | (t.faces == 6 ? kCapsComplex : 0));
    put32(b, t.faces == 6 ? kCaps2Cube : 0);
    put32(b, 0), put32(b, 0), put32(b, 0);
    if (!legacy) {
        put32(b, t.format.dxgi_format());
        put32(b, 3);                       // D3D10_RESOURCE_DIMENSION_TEXTURE2D
        put32(b, t.faces == 6 ? 0x4 : 0);  // DDS_RESOURCE_MISC_TEXTURECUBE
        put32(b, 1);                       // one texture (or one cube)
        put32(b, has_alpha(t.format) ? (t.premultiplied ? 2 : 1) : 0);  // DDS_ALPHA_MODE_*
    }
    // Face by face, each face's levels largest first.
    for (int f = 0; f < t.faces; ++f)
        for (uint32_t l = 0; l < nlevels; ++l) {
            const size_t n = t.face_bytes(int(l));
            if (t.levels[l].size() != n * size_t(t.faces))
                throw Error(final_path, "level " + std::to_string(l) + " has the wrong size");
            const uint8_t* p = t.levels[l].data() + n * size_t(f);
            b.insert(b.end(), p, p + n);
        }
    gpubytes::write_bytes(path, final_path, b);
}

namespace {

BlockFormat format_of_dds(const gpubytes::Reader& r, bool& dx10) {
    const uint32_t code = r.u32(84, "pixel format");
    dx10 = code == fourcc("DX10");
    BlockFormat f;
    if (!dx10) {
        if (code == fourcc("DXT1"))
            f.codec = BlockCodec::Bc1;
        else if (code == fourcc("DXT5"))
            f.codec = BlockCodec::Bc3;
        else if (code == fourcc("ATI1") || code == fourcc("BC4U"))
            f.codec = BlockCodec::Bc4;
        else if (code == fourcc("ATI2") || code == fourcc("BC5U"))
            f.codec = BlockCodec::Bc5;
        else
            throw UnsupportedGpuFormat(r.path(), "is a DDS file of a format texkit does not decode (it reads BC1, BC3, BC4, BC5, "
                                  "BC6H and BC7 blocks)");
        return f;
    }
    const uint32_t dxgi = r.u32(kHeaderEnd, "DX10 header");
    for (const BlockFormat& k : gpubytes::known_block_formats())
        if (k.dxgi_format() == dxgi && k.dxgi_format() != 0)
            return k;
    throw UnsupportedGpuFormat(r.path(), "is a DDS file of DXGI format " + std::to_string(dxgi) +
                              ", not a block format texkit decodes (BC1, BC3, BC4, BC5, BC6H, BC7)");
}

}  // namespace

GpuTexture read_dds(const gpubytes::Reader& r, bool header_only) {
    if (r.u32(4, "header") != 124)
        throw Error(r.path(), "has a DDS header of the wrong size");
    GpuTexture t;
    t.height = int(r.u32(12, "header"));
    t.width = int(r.u32(16, "header"));
    const uint32_t flags = r.u32(8, "header");
    const uint32_t nlevels = flags & kMipCount ? std::max(1u, r.u32(28, "header")) : 1u;
    bool dx10 = false;
    t.format = format_of_dds(r, dx10);
    const uint32_t caps2 = r.u32(112, "header");
    t.faces = (caps2 & 0x200) ? 6 : 1;
    if (dx10 && (r.u32(kHeaderEnd + 8, "DX10 header") & 0x4))
        t.faces = 6;
    if (dx10 && r.u32(kHeaderEnd + 4, "DX10 header") != 3)
        throw UnsupportedGpuFormat(r.path(), "is a DDS file that is not a 2D texture (texkit reads 2D textures and cube maps)");
    if ((t.faces == 6 && (caps2 & 0xFC00) != 0xFC00 && !dx10) ||
        (dx10 && r.u32(kHeaderEnd + 12, "DX10 header") != 1))
        throw UnsupportedGpuFormat(r.path(), "is a DDS array or partial cube map, which texkit does not read");
    if (t.width < 1 || t.height < 1 || t.width > 65536 || t.height > 65536 || nlevels > 17)
        throw Error(r.path(), "has a DDS header of impossible sizes");
    if (dx10)
        t.premultiplied = r.u32(kHeaderEnd + 16, "DX10 header") == 2;
    if (r.u32(32, "header") == fourcc("TXKT")) {
        const uint64_t fp = uint64_t(r.u32(36, "header")) | uint64_t(r.u32(40, "header")) << 32;
        char hex[17];
        std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fp));
        if (fp)
            t.attributes.attribute("texkit:provenancefingerprint", std::string(hex));
        if (r.u32(44, "header") & 1)
            t.attributes.attribute("texkit:normalmap", "1");
    }
    t.levels.resize(nlevels);
    if (header_only)
        return t;
    uint64_t at = dx10 ? kDx10End : kHeaderEnd;
    for (int f = 0; f < t.faces; ++f)
        for (uint32_t l = 0; l < nlevels; ++l) {
            const size_t n = t.face_bytes(int(l));
            const uint8_t* p = r.at(at, n, "level data");
            t.levels[l].insert(t.levels[l].end(), p, p + n);
            at += n;
        }
    return t;
}

}  // namespace texkit
