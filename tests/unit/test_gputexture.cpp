// KTX2 and DDS containers (io/gputexture.h): the specification's layout,
// field by field; OpenImageIO's DDS reader against texkit's decoders; and
// the files as texkit's readers see them.
#include "helpers.h"

#include "texkit/core/error.h"
#include "texkit/gpu/blocks.h"
#include "texkit/io/codecs.h"
#include "texkit/io/gputexture.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstring>

using namespace texkit;

namespace {

uint32_t u32(const std::vector<unsigned char>& b, size_t at) {
    return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 | uint32_t(b[at + 3]) << 24;
}
uint64_t u64(const std::vector<unsigned char>& b, size_t at) { return u32(b, at) | uint64_t(u32(b, at + 4)) << 32; }

// A texture of levels from w x h down to 1 x 1, each encoded from a varied image.
GpuTexture make_texture(const char* word, int w, int h, int nc) {
    GpuTexture t;
    t.format = parse_block_format(word);
    t.width = w, t.height = h;
    for (int l = 0;; ++l) {
        const int lw = t.level_width(l), lh = t.level_height(l);
        std::vector<uint8_t> codes(size_t(lw) * size_t(lh) * size_t(nc));
        for (size_t i = 0; i < codes.size(); ++i)
            codes[i] = uint8_t((i * 37 + size_t(l) * 11 + (i / size_t(nc * lw)) * 5) & 255);
        t.levels.push_back(encode_level_codes(t.format, codes.data(), lw, lh, nc, 1, 1).bytes);
        if (lw == 1 && lh == 1)
            break;
    }
    t.attributes.attribute("texkit:tool", "mipgen");
    t.attributes.attribute("texkit:version", "0.1.0");
    t.attributes.attribute("texkit:options", "filter=box");
    t.attributes.attribute("texkit:sourcehash", "0123456789abcdef");
    return t;
}

}  // namespace

TEST(Ktx2, TheFileIsTheSpecificationsLayoutFieldByField) {
    const std::string dir = texkit_test::scratch("ktx2_layout");
    GpuTexture t = make_texture("bc1", 20, 12, 4);
    t.format = parse_block_format("bc1");  // re-encode as BC1 of sRGB codes
    t.format.srgb = true;
    t.levels.clear();
    for (int l = 0; l < 5; ++l) {
        std::vector<uint8_t> codes(size_t(t.level_width(l)) * size_t(t.level_height(l)) * 4, uint8_t(40 * l));
        t.levels.push_back(encode_level_codes(t.format, codes.data(), t.level_width(l), t.level_height(l), 4, 1, 1).bytes);
    }
    write_ktx2(dir + "/t.ktx2", dir + "/t.ktx2", t);
    const std::vector<unsigned char> b = texkit_test::file_octets(dir + "/t.ktx2");
    const unsigned char id[12] = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n', 0x1A, '\n'};
    ASSERT_GT(b.size(), 200u);
    EXPECT_EQ(std::memcmp(b.data(), id, 12), 0);
    EXPECT_EQ(u32(b, 12), 132u);  // VK_FORMAT_BC1_RGB_SRGB_BLOCK
    EXPECT_EQ(u32(b, 16), 1u);    // typeSize of a block-compressed format
    EXPECT_EQ(u32(b, 20), 20u);
    EXPECT_EQ(u32(b, 24), 12u);
    EXPECT_EQ(u32(b, 28), 0u);  // pixelDepth
    EXPECT_EQ(u32(b, 32), 0u);  // layerCount: not an array
    EXPECT_EQ(u32(b, 36), 1u);  // faceCount
    EXPECT_EQ(u32(b, 40), 5u);  // levelCount
    EXPECT_EQ(u32(b, 44), 0u);  // no supercompression
    const uint32_t dfd_at = u32(b, 48), dfd_len = u32(b, 52), kvd_at = u32(b, 56), kvd_len = u32(b, 60);
    EXPECT_EQ(dfd_at, 80u + 24u * 5u);  // right after the level index
    EXPECT_EQ(u64(b, 64), 0u);          // no supercompression global data
    EXPECT_EQ(u64(b, 72), 0u);
    // The DFD: total size, then one basic block of one sample (BC1).
    EXPECT_EQ(u32(b, dfd_at), dfd_len);
    EXPECT_EQ(dfd_len, 4u + 24u + 16u);
    EXPECT_EQ(u32(b, dfd_at + 4), 0u);                         // Khronos, basic descriptor
    EXPECT_EQ(u32(b, dfd_at + 8), 2u | (24u + 16u) << 16);     // version 1.3, block size
    EXPECT_EQ(b[dfd_at + 12], 128);                            // KHR_DF_MODEL_BC1A
    EXPECT_EQ(b[dfd_at + 13], 1);                              // BT.709 primaries
    EXPECT_EQ(b[dfd_at + 14], 2);                              // sRGB transfer
    EXPECT_EQ(b[dfd_at + 15], 0);                              // straight alpha
    EXPECT_EQ(u32(b, dfd_at + 16), 3u | 3u << 8);              // 4 x 4 x 1 texel blocks
    EXPECT_EQ(b[dfd_at + 20], 8);                              // bytesPlane0
    EXPECT_EQ(u32(b, dfd_at + 28), 0u | 63u << 16 | 0u << 24); // bits 0-63, BC1A_COLOR
    EXPECT_EQ(u32(b, dfd_at + 40), 0xFFFFFFFFu);              // sampleUpper
    // Key/value data: right after the DFD, sorted, each entry padded to 4.
    EXPECT_EQ(kvd_at, dfd_at + dfd_len);
    std::vector<std::string> keys;
    for (uint32_t i = 0; i < kvd_len;) {
        const uint32_t n = u32(b, kvd_at + i);
        keys.emplace_back(reinterpret_cast<const char*>(&b[kvd_at + i + 4]));
        i += 4 + (n + 3) / 4 * 4;
    }
    ASSERT_GE(keys.size(), 6u);
    EXPECT_EQ(keys[0], "KTXorientation");
    EXPECT_EQ(keys[1], "KTXwriter");
    EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
    // Levels: level 0 first in the index, the data smallest level first, 8-byte aligned.
    uint64_t prev = ~0ull;
    for (int l = 0; l < 5; ++l) {
        const uint64_t at = u64(b, 80 + 24 * size_t(l)), len = u64(b, 88 + 24 * size_t(l));
        EXPECT_EQ(at % 8, 0u) << l;
        EXPECT_EQ(len, t.face_bytes(l)) << l;
        EXPECT_EQ(u64(b, 96 + 24 * size_t(l)), len) << l;
        EXPECT_LT(at, prev) << l;
        EXPECT_EQ(std::memcmp(&b[at], t.levels[size_t(l)].data(), len), 0) << l;
        prev = at;
    }
    EXPECT_EQ(u64(b, 80) + u64(b, 88), b.size());  // level 0 ends the file
    const GpuTexture back = read_gpu_texture(dir + "/t.ktx2");
    EXPECT_EQ(back.format.vk_format(), 132u);
    EXPECT_EQ(back.levels, t.levels);
    EXPECT_EQ(back.attributes.get_string("texkit:sourcehash"), "0123456789abcdef");
}

TEST(Ktx2, ZstandardLevelsComeBackTheSameAndCutsShortFail) {
    const std::string dir = texkit_test::scratch("ktx2_zstd");
    const GpuTexture t = make_texture("bc5", 64, 32, 2);
    write_ktx2(dir + "/z.ktx2", dir + "/z.ktx2", t, 9);
    const std::vector<unsigned char> b = texkit_test::file_octets(dir + "/z.ktx2");
    EXPECT_EQ(u32(b, 44), 2u);                      // Zstandard
    EXPECT_EQ(b[u32(b, 48) + 20], 0);               // bytesPlane0 0 when supercompressed
    EXPECT_EQ(u64(b, 96), t.levels[0].size());      // uncompressedByteLength
    const GpuTexture back = read_gpu_texture(dir + "/z.ktx2");
    EXPECT_EQ(back.levels, t.levels);
    std::ofstream(dir + "/cut.ktx2", std::ios::binary).write(reinterpret_cast<const char*>(b.data()), 150);
    try {
        read_gpu_texture(dir + "/cut.ktx2");
        FAIL() << "a cut file read";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("cut.ktx2"), std::string::npos) << e.message();
    }
}

TEST(Dds, OpenImageIOsReaderDecodesTexkitsBlocksToTheSameCodes) {
    const std::string dir = texkit_test::scratch("dds_oiio");
    for (auto [word, nc] : {std::pair{"bc1", 3}, {"bc3", 4}, {"bc4", 1}, {"bc5", 2}}) {
        const GpuTexture t = make_texture(word, 36, 20, nc);
        const std::string path = dir + "/" + word + ".dds";
        write_dds(path, path, t);
        auto in = OIIO::ImageInput::open(path);
        ASSERT_TRUE(in) << word << ": " << OIIO::geterror();
        for (int l = 0; l < int(t.levels.size()); ++l) {
            ASSERT_TRUE(in->seek_subimage(0, l)) << word << " level " << l;
            const OIIO::ImageSpec& s = in->spec();
            ASSERT_EQ(s.width, t.level_width(l));
            std::vector<uint8_t> oiio(size_t(s.width) * size_t(s.height) * size_t(s.nchannels));
            ASSERT_TRUE(in->read_image(0, l, 0, s.nchannels, OIIO::TypeDesc::UINT8, oiio.data()));
            const std::vector<uint8_t> ours =
                decode_level_codes(t.format, BlockLevel{s.width, s.height, t.levels[size_t(l)]}, 1);
            const int dn = decoded_channels(t.format), keep = std::min(dn, nc == 3 ? 3 : nc);
            for (size_t i = 0; i < size_t(s.width) * size_t(s.height); ++i)
                for (int c = 0; c < keep; ++c)
                    ASSERT_EQ(int(oiio[i * size_t(s.nchannels) + size_t(c)]), int(ours[i * size_t(dn) + size_t(c)]))
                        << word << " level " << l << " texel " << i << " channel " << c;
        }
    }
}

TEST(Dds, TheHeaderSaysItsFormatAndKeepsTheProvenancesFingerprint) {
    const std::string dir = texkit_test::scratch("dds_header");
    GpuTexture t = make_texture("bc3", 16, 16, 4);
    t.format.srgb = true;  // needs the DX10 header
    write_dds(dir + "/s.dds", dir + "/s.dds", t);
    const std::vector<unsigned char> b = texkit_test::file_octets(dir + "/s.dds");
    EXPECT_EQ(std::memcmp(b.data(), "DDS ", 4), 0);
    EXPECT_EQ(u32(b, 4), 124u);
    EXPECT_EQ(u32(b, 28), 5u);                                // mip count
    EXPECT_EQ(u32(b, 20), uint32_t(t.face_bytes(0)));         // linear size
    EXPECT_EQ(std::memcmp(&b[84], "DX10", 4), 0);
    EXPECT_EQ(u32(b, 128), 78u);                              // DXGI_FORMAT_BC3_UNORM_SRGB
    EXPECT_EQ(u32(b, 132), 3u);                               // a 2D texture
    EXPECT_EQ(std::memcmp(&b[32], "TXKT", 4), 0);
    EXPECT_EQ(b.size(), 148 + t.levels[0].size() + t.levels[1].size() + t.levels[2].size() + t.levels[3].size() +
                            t.levels[4].size());
    const GpuTexture back = read_gpu_texture(dir + "/s.dds");
    EXPECT_EQ(back.levels, t.levels);
    EXPECT_TRUE(back.format.srgb);
    EXPECT_EQ(back.attributes.get_string("texkit:provenancefingerprint"),
              provenance_fingerprint("mipgen", "0.1.0", "filter=box", "0123456789abcdef"));
}

TEST(GpuTexture, TexkitsReaderGivesCodesColourSpaceAndARebuiltNormal) {
    const std::string dir = texkit_test::scratch("gpu_input");
    GpuTexture t;
    t.format = parse_block_format("bc5");
    t.width = t.height = 8;
    // x = 0.6, y = 0: z = 0.8; as codes (n + 1) / 2.
    std::vector<uint8_t> rg(64 * 2);
    for (size_t i = 0; i < 64; ++i)
        rg[2 * i] = 204, rg[2 * i + 1] = 128;
    for (int l = 0; l < 4; ++l)
        t.levels.push_back(encode_level_codes(t.format, rg.data(), t.level_width(l), t.level_height(l), 2, 1, 1).bytes);
    t.attributes.attribute("texkit:normalmap", "1");
    write_ktx2(dir + "/n.ktx2", dir + "/n.ktx2", t);
    auto in = open_image_input(dir + "/n.ktx2", false);
    ASSERT_EQ(in->spec().nchannels, 3);
    std::vector<float> px(64 * 3);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, TypeFloat, px.data()));
    const float x = 2 * px[0] - 1, y = 2 * px[1] - 1, z = 2 * px[2] - 1;
    EXPECT_NEAR(x, 0.6f, 0.01f);
    EXPECT_NEAR(y, 0.0f, 0.01f);
    EXPECT_NEAR(x * x + y * y + z * z, 1.0f, 1e-4f);
    EXPECT_TRUE(in->seek_subimage(0, 3));
    EXPECT_FALSE(in->seek_subimage(0, 4));
    // A DDS keeps the normal map's flag in its reserved words: z is rebuilt too.
    write_dds(dir + "/n.dds", dir + "/n.dds", t);
    auto din = open_image_input(dir + "/n.dds", false);
    ASSERT_EQ(din->spec().nchannels, 3);
    std::vector<float> dpx(64 * 3);
    ASSERT_TRUE(din->read_image(0, 0, 0, 3, TypeFloat, dpx.data()));
    EXPECT_EQ(dpx, px);
    // An sRGB format says so; a linear one says what was recorded.
    GpuTexture c = make_texture("bc1", 8, 8, 4);
    c.format = parse_block_format("bc1");
    c.format.srgb = true;
    c.levels.clear();
    for (int l = 0; l < 4; ++l) {
        std::vector<uint8_t> codes(size_t(c.level_width(l) * c.level_height(l)) * 4, 77);
        c.levels.push_back(encode_level_codes(c.format, codes.data(), c.level_width(l), c.level_height(l), 4, 1, 1).bytes);
    }
    write_ktx2(dir + "/c.ktx2", dir + "/c.ktx2", c);
    auto cin = open_image_input(dir + "/c.ktx2", false);
    EXPECT_EQ(cin->spec().get_string_attribute("oiio:ColorSpace"), "sRGB");
    EXPECT_EQ(cin->spec().nchannels, 3);
    std::vector<uint8_t> codes(64 * 3);
    ASSERT_TRUE(cin->read_image(0, 0, 0, 3, TypeUInt8, codes.data()));
    EXPECT_LE(std::abs(int(codes[0]) - 77), 3);
}
