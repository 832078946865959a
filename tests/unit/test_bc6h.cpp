// BC6H (unsigned) blocks: gpu/bc6h.h. The decoder against blocks built here
// bit by bit from the specification's tables (Microsoft's "BC6H Format") and
// against OpenImageIO's DDS reader. (The encoder: test_bc6h_encode.cpp.)
#include "texkit/gpu/bc6h.h"

#include "bc6h_test_helpers.h"
#include "helpers.h"

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace texkit;

using namespace bc6h_test;

// ---- The layouts ----

TEST(Bc6hLayout, EveryModeStoresEachFieldBitOnceInItsHeader) {
    // Each field bit alone packs to one block bit of the header (after the
    // mode bits, before the indices), a different one for every field bit,
    // and unpacks to itself.
    for (int mode = 1; mode <= 14; ++mode) {
        const Bc6hMode& m = bc6h_mode(mode);
        const int mode_bits = mode <= 2 ? 2 : 5, header = m.regions == 2 ? 82 : 65;
        std::vector<int> used(128, 0);
        int fields_bits = 0;
        auto check = [&](const Bc6hBlock& b, const char* what) {
            Bc6hBlock empty;
            empty.mode = mode;
            uint8_t base[16], one[16];
            pack_bc6h_block(empty, base);
            pack_bc6h_block(b, one);
            int where = -1, count = 0;
            for (int i = 0; i < 128; ++i)
                if (((base[i / 8] ^ one[i / 8]) >> (i % 8)) & 1) {
                    where = i;
                    ++count;
                }
            ASSERT_EQ(count, 1) << "mode " << mode << " " << what;
            EXPECT_GE(where, mode_bits) << "mode " << mode << " " << what;
            EXPECT_LT(where, header) << "mode " << mode << " " << what;
            if (where >= 0)
                used[size_t(where)]++;
            Bc6hBlock back;
            ASSERT_TRUE(unpack_bc6h_block(one, back));
            EXPECT_EQ(std::memcmp(back.fields, b.fields, sizeof(b.fields)), 0) << "mode " << mode << " " << what;
            EXPECT_EQ(back.partition, b.partition) << "mode " << mode << " " << what;
            ++fields_bits;
        };
        for (int e = 0; e < 2 * m.regions; ++e)
            for (int c = 0; c < 3; ++c) {
                const int bits = e == 0 ? m.endpoint_bits : m.delta_bits[c];
                for (int k = 0; k < bits; ++k) {
                    Bc6hBlock b;
                    b.mode = mode;
                    b.fields[e][c] = uint16_t(1 << k);
                    check(b, ("endpoint " + std::to_string(e) + " channel " + std::to_string(c)).c_str());
                }
            }
        for (int k = 0; k < (m.regions == 2 ? 5 : 0); ++k) {
            Bc6hBlock b;
            b.mode = mode;
            b.partition = 1 << k;
            check(b, "partition");
        }
        EXPECT_EQ(fields_bits, header - mode_bits) << "mode " << mode;
        for (int i = mode_bits; i < header; ++i)
            EXPECT_EQ(used[size_t(i)], 1) << "mode " << mode << " bit " << i;
    }
}

// ---- The decoder: known answers ----

TEST(Bc6hDecode, Mode11FromTheSpecification) {
    // Mode 11 (00011): rw gw bw rx gx bx, 10 bits each, then 4-bit indices
    // (texel 0's has 3 bits).
    const int a[3] = {0, 512, 1023}, b[3] = {1023, 100, 300};
    BitWriter w;
    w.put(0x03, 5);
    for (int c = 0; c < 3; ++c)
        w.put(a[c], 10);
    for (int c = 0; c < 3; ++c)
        w.put(b[c], 10);
    for (int t = 0; t < 16; ++t)
        w.put(t, t == 0 ? 3 : 4);  // index t: every weight once
    ASSERT_EQ(w.pos, 128);
    float rgb[48];
    decode_bc6h_block(w.bytes, rgb);
    for (int t = 0; t < 16; ++t)
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(rgb[3 * t + c], spec_texel(spec_unquantize(a[c], 10), spec_unquantize(b[c], 10), kW4[t]))
                << "texel " << t << " channel " << c;
    // The ends by hand: 0 and 1023 unquantise to 0 and 0xFFFF, which scale
    // to the halves 0 and 0x7BFF (65504); 512 to 0x8020, whose half is
    // (0x8020 * 31) >> 6 = 0x3E0F.
    EXPECT_EQ(rgb[0], 0.0f);
    EXPECT_EQ(rgb[45], 65504.0f);
    EXPECT_EQ(rgb[1], from_half_bits(0x3E0F));
}

TEST(Bc6hDecode, Mode1TwoRegionsWithDeltasFromTheSpecification) {
    // Mode 1 (00): w 10 bits, x y z signed 5-bit deltas from w, partition 19
    // (region 1's anchor is texel 2), 3-bit indices.
    std::vector<FieldBit> layout;
    run(layout, "gy", 4, 4), run(layout, "by", 4, 4), run(layout, "bz", 4, 4), run(layout, "rw", 0, 9);
    run(layout, "gw", 0, 9), run(layout, "bw", 0, 9), run(layout, "rx", 0, 4), run(layout, "gz", 4, 4);
    run(layout, "gy", 0, 3), run(layout, "gx", 0, 4), run(layout, "bz", 0, 0), run(layout, "gz", 0, 3);
    run(layout, "bx", 0, 4), run(layout, "bz", 1, 1), run(layout, "by", 0, 3), run(layout, "ry", 0, 4);
    run(layout, "bz", 2, 2), run(layout, "rz", 0, 4), run(layout, "bz", 3, 3), run(layout, "d", 0, 4);
    const int base[3] = {1020, 300, 5};
    const int delta[3][3] = {{7, -16, 15}, {-1, 3, -9}, {12, -5, 0}};  // x, y, z
    int fields[4][3];
    for (int c = 0; c < 3; ++c) {
        fields[0][c] = base[c];
        for (int e = 1; e < 4; ++e)
            fields[e][c] = delta[e - 1][c] & 31;
    }
    const int partition = 19;
    BitWriter w;
    w.put(0x00, 2);
    put_fields(w, layout, fields, partition);
    ASSERT_EQ(w.pos, 82);
    for (int t = 0; t < 16; ++t)
        w.put(t % 8, t == 0 || t == 2 ? 2 : 3);
    ASSERT_EQ(w.pos, 128);
    // Partition 19's rows: 0111 0011 0001 0000 (1: region 1).
    const char* regions = "0111001100010000";
    float rgb[48];
    decode_bc6h_block(w.bytes, rgb);
    for (int t = 0; t < 16; ++t) {
        const int s = regions[t] - '0';
        for (int c = 0; c < 3; ++c) {
            // The ends w + delta, wrapped to 10 bits: red's 1020 + 7 is 3.
            const int lo = s == 0 ? base[c] : (base[c] + delta[1][c]) & 1023;
            const int hi = (base[c] + delta[s == 0 ? 0 : 2][c]) & 1023;
            EXPECT_EQ(rgb[3 * t + c], spec_texel(spec_unquantize(lo, 10), spec_unquantize(hi, 10), kW3[t % 8]))
                << "texel " << t << " channel " << c;
        }
    }
    Bc6hBlock block;
    ASSERT_TRUE(unpack_bc6h_block(w.bytes, block));
    EXPECT_EQ(block.mode, 1);
    EXPECT_EQ(block.partition, 19);
    int ends[4][3];
    bc6h_endpoints(block, ends);
    EXPECT_EQ(ends[1][0], 3);
    EXPECT_EQ(ends[2][2], 1020);  // 5 - 9 wrapped
}

TEST(Bc6hDecode, Mode14HighBitsReversedFromTheSpecification) {
    // Mode 14 (01111): rw[9:0] gw[9:0] bw[9:0], rx[3:0] rw[10:15], gx[3:0]
    // gw[10:15], bx[3:0] bw[10:15], the [10:15] runs stored from bit 15 down.
    std::vector<FieldBit> layout;
    run(layout, "rw", 0, 9), run(layout, "gw", 0, 9), run(layout, "bw", 0, 9);
    run(layout, "rx", 0, 3), run(layout, "rw", 15, 10), run(layout, "gx", 0, 3), run(layout, "gw", 15, 10);
    run(layout, "bx", 0, 3), run(layout, "bw", 15, 10);
    const int base[3] = {0x0C37, 0x8001, 0x7BFF}, delta[3] = {-3, 7, -8};
    int fields[4][3] = {};
    for (int c = 0; c < 3; ++c) {
        fields[0][c] = base[c];
        fields[1][c] = delta[c] & 15;
    }
    BitWriter w;
    w.put(0x0F, 5);
    put_fields(w, layout, fields, 0);
    ASSERT_EQ(w.pos, 65);
    int idx[16];
    for (int t = 0; t < 16; ++t) {
        idx[t] = (5 * t + 7) % 16;
        w.put(idx[t], t == 0 ? 3 : 4);
    }
    float rgb[48];
    decode_bc6h_block(w.bytes, rgb);
    for (int t = 0; t < 16; ++t)
        for (int c = 0; c < 3; ++c)  // 16 bits: no unquantisation
            EXPECT_EQ(rgb[3 * t + c], spec_texel(base[c], (base[c] + delta[c]) & 0xFFFF, kW4[idx[t]]))
                << "texel " << t << " channel " << c;
}

TEST(Bc6hDecode, ReservedModesDecodeToZero) {
    std::mt19937 rng(3);
    for (int code : {0x13, 0x17, 0x1B, 0x1F})
        for (int trial = 0; trial < 8; ++trial) {
            uint8_t block[16];
            for (auto& b : block)
                b = uint8_t(rng());
            block[0] = uint8_t((block[0] & ~0x1F) | code);
            float rgb[48];
            std::fill(rgb, rgb + 48, 1.0f);
            decode_bc6h_block(block, rgb);
            for (float v : rgb)
                EXPECT_EQ(v, 0.0f) << "mode code " << code;
            Bc6hBlock b;
            EXPECT_FALSE(unpack_bc6h_block(block, b));
            EXPECT_EQ(b.mode, 0);
        }
}

// ---- The decoder against OpenImageIO's ----

namespace {

void put32(std::vector<uint8_t>& f, size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i)
        f[at + size_t(i)] = uint8_t(v >> (8 * i));
}

// A DDS file of one level of BC6H_UF16 blocks (row by row): the magic, the
// 124-byte header, the DX10 header, the blocks.
void write_dds(const std::string& path, int w, int h, const std::vector<uint8_t>& blocks) {
    std::vector<uint8_t> f(148, 0);
    std::memcpy(&f[0], "DDS ", 4);
    put32(f, 4, 124);
    put32(f, 8, 0x1 | 0x2 | 0x4 | 0x1000 | 0x20000 | 0x80000);  // caps height width pixelformat mipmapcount linearsize
    put32(f, 12, uint32_t(h));
    put32(f, 16, uint32_t(w));
    put32(f, 20, uint32_t(blocks.size()));  // the level's bytes
    put32(f, 28, 1);                        // mip levels
    put32(f, 76, 32);                       // the pixel format's size
    put32(f, 80, 0x4);                      // DDPF_FOURCC
    std::memcpy(&f[84], "DX10", 4);
    put32(f, 108, 0x1000);  // DDSCAPS_TEXTURE
    put32(f, 128, 95);      // DXGI_FORMAT_BC6H_UF16
    put32(f, 132, 3);       // D3D10_RESOURCE_DIMENSION_TEXTURE2D
    put32(f, 140, 1);       // array size
    f.insert(f.end(), blocks.begin(), blocks.end());
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(f.data()), std::streamsize(f.size()));
}

}  // namespace

TEST(Bc6hDecode, MatchesOpenImageIOsDdsReader) {
    // 16 blocks across: 8 rows of the encoder's blocks of a varied HDR image,
    // then 18 rows of random bytes under each mode value (the 14 modes and
    // the 4 reserved ones). OpenImageIO (2.4) decodes BC6H with bcdec, to
    // halves; read as float they are widened exactly, as decode_bc6h_block
    // widens its own, so every texel must match bit for bit.
    const int bw = 16, encoded_rows = 8, w = 4 * bw;
    const std::vector<float> img = varied(w, 4 * encoded_rows);
    std::vector<uint8_t> blocks = encode_image(img, w, 4 * encoded_rows, 1);
    const int codes[18] = {0x00, 0x01, 0x02, 0x06, 0x0A, 0x0E, 0x12, 0x16, 0x1A,
                           0x1E, 0x03, 0x07, 0x0B, 0x0F, 0x13, 0x17, 0x1B, 0x1F};
    std::mt19937 rng(11);
    for (int code : codes)
        for (int k = 0; k < bw; ++k) {
            uint8_t b[16];
            for (auto& v : b)
                v = uint8_t(rng());
            const int mode_bits = code < 2 ? 2 : 5;
            b[0] = uint8_t((b[0] & ~((1 << mode_bits) - 1)) | code);
            blocks.insert(blocks.end(), b, b + 16);
        }
    const int h = 4 * int(blocks.size() / 16 / size_t(bw));
    const std::string path = texkit_test::scratch("bc6h") + "/blocks.dds";
    write_dds(path, w, h, blocks);

    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec spec = in->spec();
    ASSERT_EQ(spec.width, w);
    ASSERT_EQ(spec.height, h);
    ASSERT_EQ(spec.nchannels, 3);
    std::vector<float> theirs(size_t(w) * size_t(h) * 3);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, theirs.data())) << in->geterror();
    in->close();

    const std::vector<float> ours = decode_image(blocks, w, h);
    size_t differ = 0, nonzero = 0;
    int modes_seen[15] = {};
    for (size_t i = 0; i < ours.size(); ++i) {
        differ += std::memcmp(&ours[i], &theirs[i], sizeof(float)) != 0;
        nonzero += ours[i] != 0.0f;
    }
    for (size_t b = 0; b < blocks.size(); b += 16) {
        Bc6hBlock block;
        unpack_bc6h_block(&blocks[b], block);
        modes_seen[block.mode]++;
    }
    EXPECT_EQ(differ, 0u);
    for (int mode = 0; mode <= 14; ++mode)
        EXPECT_GE(modes_seen[mode], bw) << "mode " << mode;  // 0: reserved
    // Not a comparison of zeros: all but the reserved rows decode to something.
    EXPECT_GT(nonzero, ours.size() * 3 / 4);
}

// ---- The encoder ----

