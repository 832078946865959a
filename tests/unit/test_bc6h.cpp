// BC6H (unsigned) blocks: gpu/bc6h.h. The decoder against blocks built here
// bit by bit from the specification's tables (Microsoft's "BC6H Format") and
// against OpenImageIO's DDS reader; the encoder's round trips, the sky's
// tonemapped PSNR, and determinism.
#include "texkit/gpu/bc6h.h"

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

namespace {

// ---- The specification, retyped here (not taken from bc6h.h) ----

float from_half_bits(int bits) {
    half h;
    h.setBits(uint16_t(bits));
    return float(h);
}

int spec_unquantize(int v, int bits) {
    if (bits >= 15)
        return v;
    if (v == 0)
        return 0;
    if (v == (1 << bits) - 1)
        return 0xFFFF;
    return ((v << 16) + 0x8000) >> bits;
}

// A texel as the specification decodes it: interpolation of the unquantised
// ends, then the unsigned scale by 31/64 to a half.
float spec_texel(int a, int b, int weight) {
    const int v = ((64 - weight) * a + weight * b + 32) >> 6;
    return from_half_bits((v * 31) >> 6);
}

constexpr int kW3[8] = {0, 9, 18, 27, 37, 46, 55, 64};
constexpr int kW4[16] = {0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64};

// Writes a block bit by bit, from bit 0 of byte 0.
struct BitWriter {
    uint8_t bytes[16] = {};
    int pos = 0;
    void put(int value, int count) {
        for (int k = 0; k < count; ++k, ++pos)
            bytes[pos / 8] = uint8_t(bytes[pos / 8] | (((value >> k) & 1) << (pos % 8)));
    }
};

// One field bit of the specification's layout tables, e.g. {"gy", 4}.
struct FieldBit {
    const char* name;
    int bit;
};
// name[from], name[from +- 1], ..., name[to], in stream order.
void run(std::vector<FieldBit>& out, const char* name, int from, int to) {
    for (int b = from;; b += from <= to ? 1 : -1) {
        out.push_back({name, b});
        if (b == to)
            break;
    }
}

int field_value(const char* name, const int fields[4][3], int partition) {
    if (name[0] == 'd')
        return partition;
    const int channel = name[0] == 'r' ? 0 : name[0] == 'g' ? 1 : 2;
    const int endpoint = name[1] == 'w' ? 0 : name[1] == 'x' ? 1 : name[1] == 'y' ? 2 : 3;
    return fields[endpoint][channel];
}

void put_fields(BitWriter& w, const std::vector<FieldBit>& layout, const int fields[4][3], int partition) {
    for (const FieldBit& f : layout)
        w.put(field_value(f.name, fields, partition) >> f.bit, 1);
}

// ---- Images ----

// A lat-long sky: a gradient from ~0.1-0.45 at the zenith to ~1 at the
// horizon, a darker ground, a glow and a sun of ~50 a few texels wide.
std::vector<float> sky(int w, int h) {
    std::vector<float> img(size_t(w) * size_t(h) * 3);
    const float sun_az = 1.3f, sun_el = 0.35f, texel = 3.14159265f / float(h);
    const float sun[3] = {std::cos(sun_el) * std::cos(sun_az), std::sin(sun_el), std::cos(sun_el) * std::sin(sun_az)};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float el = 1.5707963f - (float(y) + 0.5f) * texel, az = (float(x) + 0.5f) * 2.0f * texel;
            const float d[3] = {std::cos(el) * std::cos(az), std::sin(el), std::cos(el) * std::sin(az)};
            float c[3];
            if (el > 0.0f) {
                const float t = std::exp(-3.0f * el);
                c[0] = 0.10f + 0.85f * t, c[1] = 0.18f + 0.80f * t, c[2] = 0.45f + 0.55f * t;
            } else {
                const float t = 0.5f * std::exp(8.0f * el);
                c[0] = 0.12f + t, c[1] = 0.10f + t, c[2] = 0.08f + t;
            }
            const float angle = std::acos(std::min(1.0f, std::max(-1.0f, d[0] * sun[0] + d[1] * sun[1] + d[2] * sun[2])));
            const float glow = 1.5f * std::exp(-angle / 0.12f);
            const float disk = std::min(1.0f, std::max(0.0f, (2.5f * texel - angle) / texel + 0.5f));
            const float tint[3] = {1.0f, 0.9f, 0.7f}, sun_rgb[3] = {50.0f, 48.0f, 44.0f};
            for (int k = 0; k < 3; ++k)
                img[(size_t(y) * size_t(w) + size_t(x)) * 3 + size_t(k)] = c[k] + glow * tint[k] + disk * sun_rgb[k];
        }
    return img;
}

// Varied HDR content in 16x16 patches: wide ramps, noise, hard edges,
// smooth waves, log noise, coloured stripes, flat colours.
std::vector<float> varied(int w, int h) {
    std::vector<float> img(size_t(w) * size_t(h) * 3);
    std::mt19937 rng(7);
    auto unit = [&] { return float(rng() >> 8) * (1.0f / 16777216.0f); };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                float v;
                switch ((x / 16 + y / 16 * 3) % 7) {
                case 0: v = std::exp2(-8.0f + 20.0f * float(x) / float(w) + float(c)); break;
                case 1: v = unit() * 4.0f * float(c + 1); break;
                case 2: v = ((x / 3 + y / 5) % 2) ? 100.0f * float(c + 1) : 0.01f; break;
                case 3: v = 0.5f + 0.5f * std::sin(0.3f * float(x) + 2.0f * float(c)) * std::cos(0.2f * float(y)); break;
                case 4: v = std::exp2(unit() * 12.0f - 6.0f); break;
                case 5: v = c == (x + y) % 3 ? 20.0f : 0.2f; break;
                default: v = 0.25f * float(c + 1); break;
                }
                img[(size_t(y) * size_t(w) + size_t(x)) * 3 + size_t(c)] = v;
            }
    return img;
}

void get_block(const std::vector<float>& img, int w, int bx, int by, float rgb[48]) {
    for (int t = 0; t < 16; ++t)
        for (int c = 0; c < 3; ++c)
            rgb[3 * t + c] = img[((size_t(by) * 4 + size_t(t / 4)) * size_t(w) + size_t(bx) * 4 + size_t(t % 4)) * 3 + size_t(c)];
}
void put_block(std::vector<float>& img, int w, int bx, int by, const float rgb[48]) {
    for (int t = 0; t < 16; ++t)
        for (int c = 0; c < 3; ++c)
            img[((size_t(by) * 4 + size_t(t / 4)) * size_t(w) + size_t(bx) * 4 + size_t(t % 4)) * 3 + size_t(c)] = rgb[3 * t + c];
}

// Blocks row by row.
std::vector<uint8_t> encode_image(const std::vector<float>& img, int w, int h, int quality) {
    std::vector<uint8_t> blocks(size_t(w / 4) * size_t(h / 4) * 16);
    Bc6hOptions options;
    options.quality = quality;
    for (int by = 0; by < h / 4; ++by)
        for (int bx = 0; bx < w / 4; ++bx) {
            float rgb[48];
            get_block(img, w, bx, by, rgb);
            encode_bc6h_block(rgb, &blocks[(size_t(by) * size_t(w / 4) + size_t(bx)) * 16], options);
        }
    return blocks;
}

std::vector<float> decode_image(const std::vector<uint8_t>& blocks, int w, int h) {
    std::vector<float> img(size_t(w) * size_t(h) * 3);
    for (int by = 0; by < h / 4; ++by)
        for (int bx = 0; bx < w / 4; ++bx) {
            float rgb[48];
            decode_bc6h_block(&blocks[(size_t(by) * size_t(w / 4) + size_t(bx)) * 16], rgb);
            put_block(img, w, bx, by, rgb);
        }
    return img;
}

// PSNR of the tonemapped images: x * 2^exposure clamped to [0, 1], then the
// sRGB transfer; peak 1.
double tonemapped_psnr(const std::vector<float>& ref, const std::vector<float>& test, int exposure) {
    auto tone = [&](float x) {
        const float v = std::min(1.0f, std::max(0.0f, std::ldexp(x, exposure)));
        return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    };
    double se = 0.0;
    for (size_t i = 0; i < ref.size(); ++i) {
        const double d = double(tone(ref[i])) - double(tone(test[i]));
        se += d * d;
    }
    return 10.0 * std::log10(double(ref.size()) / std::max(se, 1e-30));
}

// The encoder's own measure: squared differences of half bit patterns.
double half_error(const std::vector<float>& ref, const std::vector<float>& test) {
    double se = 0.0;
    for (size_t i = 0; i < ref.size(); ++i) {
        const float r = std::min(std::max(ref[i], 0.0f), 65504.0f);
        const double d = double(half(r).bits()) - double(half(test[i]).bits());
        se += d * d;
    }
    return se;
}

}  // namespace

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

TEST(Bc6hEncode, ConstantBlocksAreExact) {
    // With both ends at one 16-bit value c, mode 14 decodes (c * 31) >> 6:
    // for any half q there is a c with (c * 31) >> 6 == q (the interval
    // [q, q + 1) * 64 / 31 is 2.06 wide), so a constant block comes back as
    // exactly its half: within 2^-11 relative of the float (for normal
    // halves), 65504 for anything above.
    const float colours[][3] = {{0.0f, 0.0f, 0.0f},   {1.0f, 1.0f, 1.0f},     {0.1f, 0.5f, 0.9f},
                                {1e-6f, 3e-5f, 7e-8f}, {1000.0f, 1.0f, 0.001f}, {65504.0f, 70000.0f, 1e9f},
                                {std::numeric_limits<float>::infinity(), 12.5f, 3.25f}};
    for (int quality = 0; quality <= 2; ++quality)
        for (const auto& colour : colours) {
            float rgb[48], back[48];
            for (int t = 0; t < 16; ++t)
                std::memcpy(rgb + 3 * t, colour, sizeof(colour));
            uint8_t block[16];
            Bc6hOptions options;
            options.quality = quality;
            encode_bc6h_block(rgb, block, options);
            decode_bc6h_block(block, back);
            for (int t = 0; t < 16; ++t)
                for (int c = 0; c < 3; ++c) {
                    const float want = float(half(std::min(colour[c], 65504.0f)));
                    EXPECT_EQ(back[3 * t + c], want) << "quality " << quality << " colour " << colour[c];
                    if (colour[c] >= 6.2e-5f && colour[c] <= 65504.0f) {
                        EXPECT_LE(std::fabs(back[3 * t + c] - colour[c]), colour[c] * (1.0f / 2048.0f));
                    }
                }
        }
}

TEST(Bc6hEncode, NegativeNanAndZeroGiveZero) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float bad[] = {0.0f, -0.0f, -1.0f, -70000.0f, nan, -inf, -1e-30f};
    float rgb[48], back[48];
    uint8_t block[16];
    // All of one kind: exactly zero.
    for (float v : bad) {
        std::fill(rgb, rgb + 48, v);
        encode_bc6h_block(rgb, block);
        decode_bc6h_block(block, back);
        for (float x : back)
            EXPECT_EQ(std::memcmp(&x, "\0\0\0\0", 4), 0) << v;  // +0, not -0 or NaN
    }
    // Mixed with a colour: the bad ones still come back as 0 (an end of
    // mode 11 at 0), the colour within mode 11's half step (32 of 65536 in
    // 16 bits, 15.5 in half bits: under 1.6%).
    for (int t = 0; t < 16; ++t)
        for (int c = 0; c < 3; ++c)
            rgb[3 * t + c] = t % 2 ? 0.5f + 0.1f * float(c) : bad[(t / 2 + c) % 7];
    encode_bc6h_block(rgb, block);
    decode_bc6h_block(block, back);
    for (int t = 0; t < 16; ++t)
        for (int c = 0; c < 3; ++c) {
            if (t % 2) {
                EXPECT_NEAR(back[3 * t + c], rgb[3 * t + c], rgb[3 * t + c] * 0.016f);
            } else {
                EXPECT_EQ(back[3 * t + c], 0.0f) << "texel " << t;
            }
        }
}

TEST(Bc6hEncode, DeltasThatDoNotFitFallBackToMode11) {
    // Texels at 0.001 and 60000: the ends are too far apart for the deltas
    // of modes 12-14 (9, 8 and 4 bits) and of the finer two-region modes, so
    // the block must use mode 11 (10-bit ends, no deltas): each end within
    // half a step of 64 in 16 bits, 15.5 in half bits: under 1.6% of the value.
    float rgb[48], back[48];
    for (int t = 0; t < 16; ++t)
        for (int c = 0; c < 3; ++c)
            rgb[3 * t + c] = (t * 7) % 3 ? 0.001f * float(c + 1) : 60000.0f / float(c + 1);
    for (int quality = 0; quality <= 2; ++quality) {
        Bc6hOptions options;
        options.quality = quality;
        uint8_t block[16];
        encode_bc6h_block(rgb, block, options);
        Bc6hBlock b;
        ASSERT_TRUE(unpack_bc6h_block(block, b));
        EXPECT_EQ(b.mode, 11) << "quality " << quality;
        decode_bc6h_block(block, back);
        for (int i = 0; i < 48; ++i)
            EXPECT_NEAR(back[i], rgb[i], rgb[i] * 0.016f) << "quality " << quality << " value " << i;
    }
}

TEST(Bc6hEncode, DeltasWrapAsTheDecoderAddsThem) {
    // Red at 0 and at 65504, green and blue constant. A decoder adds a delta
    // to w modulo 2^bits, so 16-bit ends 1 and 65535 are a delta of -2 apart:
    // mode 14 fits, and every texel comes back exactly (1 and 65535 scale to
    // the halves 0 and 0x7BFF). Without the wrap only mode 11 would fit, and
    // green and blue would lose their low bits.
    float rgb[48], back[48];
    for (int t = 0; t < 16; ++t) {
        rgb[3 * t + 0] = t % 3 ? 0.0f : 65504.0f;
        rgb[3 * t + 1] = 0.3f;
        rgb[3 * t + 2] = 7.7f;
    }
    uint8_t block[16];
    encode_bc6h_block(rgb, block);
    Bc6hBlock b;
    ASSERT_TRUE(unpack_bc6h_block(block, b));
    EXPECT_EQ(b.mode, 14);
    decode_bc6h_block(block, back);
    for (int i = 0; i < 48; ++i)
        EXPECT_EQ(back[i], float(half(rgb[i]))) << i;
}

TEST(Bc6hEncode, SkyMeetsTheTonemappedPsnrGoal) {
    // Issue 24's goal: >= 40 dB at each exposure from -2 to +2, on a sky of
    // smooth gradients (~0.1 to ~1) with a sun of ~50.
    const int w = 128, h = 64;
    const std::vector<float> img = sky(w, h);
    const std::vector<uint8_t> q1 = encode_image(img, w, h, 1), q2 = encode_image(img, w, h, 2);
    const std::vector<float> d1 = decode_image(q1, w, h), d2 = decode_image(q2, w, h);
    std::string figures;
    for (int exposure = -2; exposure <= 2; ++exposure) {
        const double p1 = tonemapped_psnr(img, d1, exposure), p2 = tonemapped_psnr(img, d2, exposure);
        EXPECT_GE(p1, 40.0) << "exposure " << exposure;
        EXPECT_GE(p2, p1) << "exposure " << exposure;
        char line[64];
        std::snprintf(line, sizeof(line), " %+d: %.2f/%.2f", exposure, p1, p2);
        figures += line;
    }
    std::printf("BC6H sky %dx%d tonemapped PSNR (dB, quality 1/2):%s\n", w, h, figures.c_str());
    // Quality 2 searches a superset of quality 1's encodings: never worse in
    // the encoder's own measure.
    EXPECT_LE(half_error(img, d2), half_error(img, d1));
    // Both kinds of mode are used.
    int one = 0, two = 0;
    for (size_t b = 0; b < q1.size(); b += 16) {
        Bc6hBlock block;
        ASSERT_TRUE(unpack_bc6h_block(&q1[b], block));
        (bc6h_mode(block.mode).regions == 1 ? one : two)++;
    }
    EXPECT_GT(one, 0);
    EXPECT_GT(two, 0);
}

TEST(Bc6hEncode, QualityTwoIsNeverWorseBlockByBlock) {
    const int w = 64, h = 32;
    const std::vector<float> img = varied(w, h);
    for (int by = 0; by < h / 4; ++by)
        for (int bx = 0; bx < w / 4; ++bx) {
            float rgb[48], back1[48], back2[48];
            get_block(img, w, bx, by, rgb);
            uint8_t b1[16], b2[16];
            Bc6hOptions o1, o2;
            o2.quality = 2;
            encode_bc6h_block(rgb, b1, o1);
            encode_bc6h_block(rgb, b2, o2);
            decode_bc6h_block(b1, back1);
            decode_bc6h_block(b2, back2);
            const std::vector<float> ref(rgb, rgb + 48);
            EXPECT_LE(half_error(ref, std::vector<float>(back2, back2 + 48)),
                      half_error(ref, std::vector<float>(back1, back1 + 48)))
                << "block " << bx << ", " << by;
        }
}

TEST(Bc6hEncode, DeterministicAndThreadSafe) {
    const int w = 64, h = 32;
    const std::vector<float> img = varied(w, h);
    for (int quality = 0; quality <= 2; ++quality) {
        const std::vector<uint8_t> a = encode_image(img, w, h, quality), b = encode_image(img, w, h, quality);
        EXPECT_EQ(a, b) << "quality " << quality;
        // Two threads at once, each the whole image: the same bytes again.
        std::vector<uint8_t> c, d;
        std::thread t1([&] { c = encode_image(img, w, h, quality); });
        std::thread t2([&] { d = encode_image(img, w, h, quality); });
        t1.join();
        t2.join();
        EXPECT_EQ(a, c) << "quality " << quality;
        EXPECT_EQ(a, d) << "quality " << quality;
    }
}
