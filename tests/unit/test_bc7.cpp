// BC7 blocks (gpu/bc7.h): known answers computed here from the
// specification, the decoder against OpenImageIO's DDS reader (its own BC7
// decoder), and the encoder's round trips.
#include "texkit/gpu/bc7.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

using namespace texkit;

namespace {

using Block = std::array<uint8_t, 16>;
using Texels = std::array<uint8_t, 64>;

// Fields laid from bit 0 of byte 0 up, each field's low bit first.
struct BitWriter {
    Block bytes{};
    int pos = 0;
    void put(unsigned v, int n) {
        for (int i = 0; i < n; ++i, ++pos)
            if ((v >> i) & 1)
                bytes[pos >> 3] = uint8_t(bytes[pos >> 3] | (1 << (pos & 7)));
    }
};

// The specification's interpolation and weights.
constexpr int kW2[4] = {0, 21, 43, 64};
constexpr int kW3[8] = {0, 9, 18, 27, 37, 46, 55, 64};
constexpr int kW4[16] = {0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64};
int lerp(int a, int b, int w) { return ((64 - w) * a + w * b + 32) >> 6; }

Texels decode(const Block& b) {
    Texels t;
    decode_bc7_block(b.data(), t.data());
    return t;
}

// The block at (bx, by) of a w-wide RGBA image.
Texels block_of(const std::vector<uint8_t>& img, int w, int bx, int by) {
    Texels t;
    for (int y = 0; y < 4; ++y)
        std::memcpy(&t[16 * y], &img[4 * (size_t(by * 4 + y) * w + bx * 4)], 16);
    return t;
}

// A varied 64x64 RGBA image: 16 regions of 16x16 texels, each of one kind
// (smooth, noisy, sharp-edged, with or without alpha).
std::vector<uint8_t> varied_image() {
    const int w = 64;
    std::vector<uint8_t> img(4 * w * w);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> u(0, 255);
    for (int y = 0; y < w; ++y)
        for (int x = 0; x < w; ++x) {
            const int region = (y / 16) * 4 + x / 16, lx = x % 16, ly = y % 16;
            uint8_t* p = &img[4 * (size_t(y) * w + x)];
            int r = 0, g = 0, b = 0, a = 255;
            switch (region % 8) {
            case 0:
                if (region == 8) {  // each block a ramp of 16 steps along one line of colours
                    const int k = 4 * (ly % 4) + lx % 4;
                    r = 20 + 13 * k, g = 200 - 11 * k, b = 50 + 7 * k;
                } else {  // a plane of colours
                    r = 16 * lx, g = 16 * ly, b = 128 + 4 * (lx - ly);
                }
                break;
            case 1: r = 90 + u(rng) % 40, g = 140 + u(rng) % 40, b = 60 + u(rng) % 40; break;  // noise
            case 2: {  // sharp edges: two colours across a diagonal, three in stripes
                const int k = (lx + 2 * ly) % 12;
                r = k < 4 ? 230 : k < 8 ? 20 : 120, g = k < 4 ? 40 : k < 8 ? 200 : 90, b = k < 8 ? 60 : 250;
                break;
            }
            case 3: r = 200 - 5 * ly + u(rng) % 8, g = 60 + 9 * lx, b = 90, a = 17 * lx; break;  // alpha ramp
            case 4: r = 100 + lx * 8, g = r / 2, b = 30, a = 100 + u(rng) % 60; break;            // alpha noise
            case 5:
                if (region == 13) {  // two colours with alphas of their own, each a gradient
                    const bool left = lx % 4 < 2;
                    r = left ? 240 - 3 * ly : 20, g = left ? 30 + 12 * (ly % 4) : 90 + 3 * ly;
                    b = left ? 40 : 220 - 10 * (lx % 4), a = left ? 255 : 70 + 20 * (ly % 4);
                } else {  // cut-out
                    r = 250, g = 180 + 4 * ly, b = 10 + 15 * lx, a = (lx + ly) % 7 < 3 ? 0 : 255;
                }
                break;
            case 6: r = 128 + 7 * (lx % 4) - 9 * (ly % 4), g = 128, b = (x * 37 + y * 91) % 256; break;  // independent blue
            default: {  // gentle noise over a gradient, three patches of colour
                const int k = lx < 6 ? 0 : ly < 8 ? 1 : 2;
                r = (k == 0 ? 40 : k == 1 ? 220 : 120) + u(rng) % 12, g = (k == 2 ? 30 : 150) + 3 * ly;
                b = k == 1 ? 200 - 5 * lx : 60 + u(rng) % 6;
            }
            }
            if (region > 8 && region % 8 < 3)  // the lower half's opaque kinds, brighter and fainter
                r = (r + 255) / 2, g = (g * 3) / 4;
            p[0] = uint8_t(std::clamp(r, 0, 255)), p[1] = uint8_t(std::clamp(g, 0, 255));
            p[2] = uint8_t(std::clamp(b, 0, 255)), p[3] = uint8_t(std::clamp(a, 0, 255));
        }
    return img;
}

double psnr(double se, double n) { return 10 * std::log10(255.0 * 255.0 / (se / n)); }

// Encode every block of the varied image; the modes chosen and the PSNR
// (RGBA) of its decode.
struct ImageResult {
    std::vector<Block> blocks;
    std::set<int> modes;
    double psnr = 0;
};
ImageResult encode_varied(const Bc7Options& options) {
    const std::vector<uint8_t> img = varied_image();
    ImageResult r;
    double se = 0;
    for (int by = 0; by < 16; ++by)
        for (int bx = 0; bx < 16; ++bx) {
            const Texels t = block_of(img, 64, bx, by);
            Block b;
            encode_bc7_block(t.data(), b.data(), options);
            r.blocks.push_back(b);
            r.modes.insert(bc7_block_mode(b.data()));
            const Texels d = decode(b);
            for (int i = 0; i < 64; ++i)
                se += double(d[i] - t[i]) * double(d[i] - t[i]);
        }
    r.psnr = psnr(se, 64.0 * 64.0 * 4.0);
    return r;
}

std::string tmp_path(const std::string& name) {
    const char* env = std::getenv("TEXKIT_TEST_TMP");
    std::filesystem::path dir = env ? env : "/tmp";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

void put32(std::vector<uint8_t>& v, size_t at, uint32_t x) {
    for (int i = 0; i < 4; ++i)
        v[at + i] = uint8_t(x >> (8 * i));
}

// A DDS file of BC7_UNORM blocks, `across` blocks a row (the last row
// padded with copies of the first block).
void write_dds(const std::string& path, std::vector<Block> blocks, int across) {
    const int down = int((blocks.size() + across - 1) / across);
    while (blocks.size() < size_t(across * down))
        blocks.push_back(blocks.front());
    std::vector<uint8_t> h(148, 0);
    std::memcpy(&h[0], "DDS ", 4);
    put32(h, 4, 124);
    put32(h, 8, 0x1 | 0x2 | 0x4 | 0x1000 | 0x80000);  // caps, height, width, pixel format, linear size
    put32(h, 12, uint32_t(4 * down));
    put32(h, 16, uint32_t(4 * across));
    put32(h, 20, uint32_t(16 * blocks.size()));
    put32(h, 76, 32);   // pixel format: size,
    put32(h, 80, 0x4);  // fourCC
    std::memcpy(&h[84], "DX10", 4);
    put32(h, 108, 0x1000);  // caps: texture
    put32(h, 128, 98);      // DX10: DXGI_FORMAT_BC7_UNORM,
    put32(h, 132, 3);       // a 2D texture,
    put32(h, 140, 1);       // one
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(h.data()), std::streamsize(h.size()));
    for (const Block& b : blocks)
        f.write(reinterpret_cast<const char*>(b.data()), 16);
}

// Every block of `blocks` decoded by OpenImageIO equals decode_bc7_block's.
void expect_oiio_agrees(const std::vector<Block>& blocks, const std::string& name) {
    const int across = 16;
    const std::string path = tmp_path(name);
    write_dds(path, blocks, across);
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    ASSERT_EQ(spec.nchannels, 4);
    ASSERT_EQ(spec.width, 4 * across);
    std::vector<uint8_t> img(size_t(spec.width) * spec.height * 4);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, img.data())) << in->geterror();
    int differ = 0;
    for (size_t i = 0; i < blocks.size(); ++i) {
        const Texels ours = decode(blocks[i]);
        const Texels theirs = block_of(img, spec.width, int(i % across), int(i / across));
        if (ours != theirs && ++differ <= 5)
            ADD_FAILURE() << name << ": block " << i << " (mode " << bc7_block_mode(blocks[i].data())
                          << ") decodes otherwise in OpenImageIO";
    }
    EXPECT_EQ(differ, 0);
    std::filesystem::remove(path);
}

}  // namespace

// Mode 6: 7-bit endpoints and a p-bit each (8 bits, so the values are the
// codes and p-bits themselves), 4-bit indices (texel 0's 3 bits).
TEST(Bc7Decode, Mode6KnownAnswer) {
    const int e0[4] = {10, 100, 127, 64}, e1[4] = {120, 3, 0, 127};  // 7-bit codes R, G, B, A
    const int p0 = 1, p1 = 0;
    BitWriter w;
    w.put(1 << 6, 7);
    for (int c = 0; c < 4; ++c)
        w.put(unsigned(e0[c]), 7), w.put(unsigned(e1[c]), 7);
    w.put(p0, 1), w.put(p1, 1);
    int index[16];
    for (int t = 0; t < 16; ++t)
        index[t] = (t * 7) % 16;  // texel 0: 0 (the anchor's top bit is 0)
    for (int t = 0; t < 16; ++t)
        w.put(unsigned(index[t]), t == 0 ? 3 : 4);
    ASSERT_EQ(w.pos, 128);
    const Texels d = decode(w.bytes);
    for (int t = 0; t < 16; ++t)
        for (int c = 0; c < 4; ++c)
            EXPECT_EQ(d[4 * t + c], lerp(2 * e0[c] + p0, 2 * e1[c] + p1, kW4[index[t]])) << t << " " << c;
    EXPECT_EQ(bc7_block_mode(w.bytes.data()), 6);
    EXPECT_EQ(d[0], 21);  // texel 0: endpoint 0, R = 10 << 1 | 1
}

// Mode 1, partition 13: the top two rows subset 0, the bottom two subset 1
// (whose anchor is texel 15); 6-bit endpoints with a p-bit per subset,
// 3-bit indices. 7-bit values widen as (v << 1) | (v >> 6).
TEST(Bc7Decode, Mode1PartitionKnownAnswer) {
    const int ends[2][2][3] = {{{5, 40, 63}, {60, 0, 20}}, {{33, 33, 33}, {1, 62, 10}}};  // [subset][end][rgb]
    const int pbit[2] = {0, 1};
    BitWriter w;
    w.put(1 << 1, 2);
    w.put(13, 6);
    for (int c = 0; c < 3; ++c)
        for (int s = 0; s < 2; ++s)
            for (int e = 0; e < 2; ++e)
                w.put(unsigned(ends[s][e][c]), 6);
    w.put(pbit[0], 1), w.put(pbit[1], 1);
    int index[16];
    for (int t = 0; t < 16; ++t)
        index[t] = (t * 3 + 1) % 8;
    index[0] = 2, index[15] = 3;  // the anchors: below 4
    for (int t = 0; t < 16; ++t)
        w.put(unsigned(index[t]), t == 0 || t == 15 ? 2 : 3);
    ASSERT_EQ(w.pos, 128);
    const Texels d = decode(w.bytes);
    for (int t = 0; t < 16; ++t) {
        const int s = t >= 8 ? 1 : 0;
        for (int c = 0; c < 3; ++c) {
            const int v0 = (ends[s][0][c] << 1) | pbit[s], v1 = (ends[s][1][c] << 1) | pbit[s];
            const int x0 = (v0 << 1) | (v0 >> 6), x1 = (v1 << 1) | (v1 >> 6);
            EXPECT_EQ(d[4 * t + c], lerp(x0, x1, kW3[index[t]])) << t << " " << c;
        }
        EXPECT_EQ(d[4 * t + 3], 255);
    }
    // Texel 8's green, by hand: subset 1's endpoints 33 << 1 | 1 = 67 and
    // 62 << 1 | 1 = 125, widened to 135 and 251; index 1, weight 9.
    EXPECT_EQ(d[4 * 8 + 1], (55 * 135 + 9 * 251 + 32) >> 6);
}

// Mode 4 with rotation 1 (red and alpha swap) and the index-selection bit
// (colour from the 3-bit indices, alpha from the 2-bit ones); 5-bit colour
// and 6-bit alpha endpoints, no p-bits.
TEST(Bc7Decode, Mode4RotationAndIndexSelection) {
    const int c0[3] = {31, 0, 17}, c1[3] = {2, 29, 8}, a0 = 63, a1 = 5;
    BitWriter w;
    w.put(1 << 4, 5);
    w.put(1, 2);  // rotation
    w.put(1, 1);  // index selection
    for (int c = 0; c < 3; ++c)
        w.put(unsigned(c0[c]), 5), w.put(unsigned(c1[c]), 5);
    w.put(a0, 6), w.put(a1, 6);
    int i2[16], i3[16];
    for (int t = 0; t < 16; ++t)
        i2[t] = (t + 1) % 4, i3[t] = (t * 5) % 8;
    i2[0] = 1, i3[0] = 3;
    for (int t = 0; t < 16; ++t)
        w.put(unsigned(i2[t]), t ? 2 : 1);
    for (int t = 0; t < 16; ++t)
        w.put(unsigned(i3[t]), t ? 3 : 2);
    ASSERT_EQ(w.pos, 128);
    const Texels d = decode(w.bytes);
    auto x5 = [](int v) { return (v << 3) | (v >> 2); };
    auto x6 = [](int v) { return (v << 2) | (v >> 4); };
    for (int t = 0; t < 16; ++t) {
        const int r = lerp(x5(c0[0]), x5(c1[0]), kW3[i3[t]]);
        const int a = lerp(x6(a0), x6(a1), kW2[i2[t]]);
        EXPECT_EQ(d[4 * t + 0], a) << t;  // rotation 1: red and alpha swapped
        EXPECT_EQ(d[4 * t + 1], lerp(x5(c0[1]), x5(c1[1]), kW3[i3[t]])) << t;
        EXPECT_EQ(d[4 * t + 2], lerp(x5(c0[2]), x5(c1[2]), kW3[i3[t]])) << t;
        EXPECT_EQ(d[4 * t + 3], r) << t;
    }
}

// Mode 5 with rotation 2 (green and alpha swap): 7-bit colour, 8-bit alpha,
// 2-bit indices for both.
TEST(Bc7Decode, Mode5Rotation) {
    const int c0[3] = {127, 64, 1}, c1[3] = {0, 90, 100}, a0 = 7, a1 = 250;
    BitWriter w;
    w.put(1 << 5, 6);
    w.put(2, 2);
    for (int c = 0; c < 3; ++c)
        w.put(unsigned(c0[c]), 7), w.put(unsigned(c1[c]), 7);
    w.put(a0, 8), w.put(a1, 8);
    int ci[16], ai[16];
    for (int t = 0; t < 16; ++t)
        ci[t] = t % 4, ai[t] = (15 - t) % 4;
    ci[0] = 1, ai[0] = 0;
    for (int t = 0; t < 16; ++t)
        w.put(unsigned(ci[t]), t ? 2 : 1);
    for (int t = 0; t < 16; ++t)
        w.put(unsigned(ai[t]), t ? 2 : 1);
    ASSERT_EQ(w.pos, 128);
    const Texels d = decode(w.bytes);
    auto x7 = [](int v) { return (v << 1) | (v >> 6); };
    for (int t = 0; t < 16; ++t) {
        EXPECT_EQ(d[4 * t + 0], lerp(x7(c0[0]), x7(c1[0]), kW2[ci[t]])) << t;
        EXPECT_EQ(d[4 * t + 1], lerp(a0, a1, kW2[ai[t]])) << t;
        EXPECT_EQ(d[4 * t + 2], lerp(x7(c0[2]), x7(c1[2]), kW2[ci[t]])) << t;
        EXPECT_EQ(d[4 * t + 3], lerp(x7(c0[1]), x7(c1[1]), kW2[ci[t]])) << t;
    }
}

// Mode 2, partition 0 (the specification's first three-subset shape): 5-bit
// endpoints, no p-bits, 2-bit indices; anchors texels 0, 3 and 15.
TEST(Bc7Decode, Mode2ThreeSubsetsKnownAnswer) {
    const char* shape = "0011001102212222";
    int ends[3][2][3];
    for (int s = 0; s < 3; ++s)
        for (int e = 0; e < 2; ++e)
            for (int c = 0; c < 3; ++c)
                ends[s][e][c] = (s * 11 + e * 17 + c * 5) % 32;
    BitWriter w;
    w.put(1 << 2, 3);
    w.put(0, 6);
    for (int c = 0; c < 3; ++c)
        for (int s = 0; s < 3; ++s)
            for (int e = 0; e < 2; ++e)
                w.put(unsigned(ends[s][e][c]), 5);
    int index[16];
    for (int t = 0; t < 16; ++t)
        index[t] = (t * 7 + 3) % 4;
    index[0] = index[3] = index[15] = 1;
    for (int t = 0; t < 16; ++t)
        w.put(unsigned(index[t]), t == 0 || t == 3 || t == 15 ? 1 : 2);
    ASSERT_EQ(w.pos, 128);
    const Texels d = decode(w.bytes);
    auto x5 = [](int v) { return (v << 3) | (v >> 2); };
    for (int t = 0; t < 16; ++t) {
        const int s = shape[t] - '0';
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(d[4 * t + c], lerp(x5(ends[s][0][c]), x5(ends[s][1][c]), kW2[index[t]])) << t << " " << c;
        EXPECT_EQ(d[4 * t + 3], 255);
    }
}

TEST(Bc7Decode, ReservedModeIsTransparentBlack) {
    Block b{};
    EXPECT_EQ(bc7_block_mode(b.data()), -1);
    Texels zero{};
    EXPECT_EQ(decode(b), zero);
    for (int i = 1; i < 16; ++i)
        b[i] = uint8_t(37 * i + 1);
    EXPECT_EQ(decode(b), zero);
}

// The decoder against OpenImageIO's on blocks of random bytes, every mode.
TEST(Bc7Decode, AgreesWithOpenImageIOOnRandomBlocks) {
    std::mt19937 rng(11);
    std::vector<Block> blocks;
    int modes[8] = {};
    for (int i = 0; i < 8 * 64; ++i) {
        Block b;
        for (auto& x : b)
            x = uint8_t(rng());
        const int m = i % 8;
        b[0] = uint8_t((b[0] << (m + 1)) | (1 << m));  // m zero bits, then a one
        blocks.push_back(b);
        ++modes[bc7_block_mode(b.data())];
    }
    for (int m = 0; m < 8; ++m)
        EXPECT_EQ(modes[m], 64);
    expect_oiio_agrees(blocks, "bc7_random.dds");
}

// ... and on the encoder's blocks of the varied image, every mode it chose.
TEST(Bc7Decode, AgreesWithOpenImageIOOnEncodedBlocks) {
    std::vector<Block> blocks;
    std::set<int> modes;
    for (int q = 0; q <= 2; ++q) {
        Bc7Options o;
        o.quality = q;
        const ImageResult r = encode_varied(o);
        blocks.insert(blocks.end(), r.blocks.begin(), r.blocks.end());
        modes.insert(r.modes.begin(), r.modes.end());
    }
    EXPECT_EQ(modes, (std::set<int>{0, 1, 2, 3, 4, 5, 6, 7}));
    expect_oiio_agrees(blocks, "bc7_encoded.dds");
}

TEST(Bc7Encode, ConstantBlocksAreExact) {
    std::mt19937 rng(3);
    for (int i = 0; i < 256 + 200; ++i) {
        Texels t;
        const uint8_t r = uint8_t(i < 256 ? i : rng()), g = uint8_t(i < 256 ? i : rng());
        const uint8_t b = uint8_t(i < 256 ? i : rng()), a = uint8_t(i < 256 ? 255 : i < 356 ? rng() : 255);
        for (int k = 0; k < 16; ++k)
            t[4 * k] = r, t[4 * k + 1] = g, t[4 * k + 2] = b, t[4 * k + 3] = a;
        for (int q = 0; q <= 2; ++q) {
            Bc7Options o;
            o.quality = q;
            Block out;
            encode_bc7_block(t.data(), out.data(), o);
            EXPECT_EQ(decode(out), t) << int(r) << " " << int(g) << " " << int(b) << " " << int(a) << " q" << q;
        }
    }
}

TEST(Bc7Encode, OpaqueBlocksStayOpaque) {
    std::mt19937 rng(5);
    const std::vector<uint8_t> img = varied_image();
    for (int i = 0; i < 300; ++i) {
        Texels t;
        if (i < 256)
            t = block_of(img, 64, i % 16, i / 16);
        else
            for (auto& x : t)
                x = uint8_t(rng());
        for (int k = 0; k < 16; ++k)
            t[4 * k + 3] = 255;
        for (int q = 0; q <= 2; ++q) {
            Bc7Options o;
            o.quality = q;
            o.perceptual = i % 2;
            Block out;
            encode_bc7_block(t.data(), out.data(), o);
            const Texels d = decode(out);
            for (int k = 0; k < 16; ++k)
                ASSERT_EQ(d[4 * k + 3], 255) << "block " << i << " q" << q << " mode " << bc7_block_mode(out.data());
        }
    }
}

// PSNR (RGBA) over the varied image: the floors are those measured (q0
// 37.3, q1 39.2, q2 40.4 dB) less half a decibel.
TEST(Bc7Encode, VariedImageQuality) {
    double last = 0;
    const double floors[3] = {36.8, 38.7, 39.8};
    for (int q = 0; q <= 2; ++q) {
        Bc7Options o;
        o.quality = q;
        const ImageResult r = encode_varied(o);
        EXPECT_GE(r.psnr, floors[q]) << "q" << q;
        EXPECT_GE(r.psnr, last) << "q" << q;
        last = r.psnr;
    }
}

TEST(Bc7Encode, EveryModeOfEachQualityIsChosen) {
    const std::set<int> expected[3] = {{1, 5, 6}, {0, 1, 2, 3, 4, 5, 6, 7}, {0, 1, 2, 3, 4, 5, 6, 7}};
    for (int q = 0; q <= 2; ++q) {
        Bc7Options o;
        o.quality = q;
        EXPECT_EQ(encode_varied(o).modes, expected[q]) << "q" << q;
    }
}

TEST(Bc7Encode, Deterministic) {
    for (int q = 0; q <= 2; ++q) {
        Bc7Options o;
        o.quality = q;
        const ImageResult a = encode_varied(o);
        ImageResult b;
        std::thread([&] { b = encode_varied(o); }).join();
        EXPECT_EQ(a.blocks, b.blocks) << "q" << q;
        for (const Block& x : a.blocks) {
            Block y, z;
            uint8_t texels[64];
            decode_bc7_block(x.data(), texels);
            encode_bc7_block(texels, y.data(), o);
            encode_bc7_block(texels, z.data(), o);
            EXPECT_EQ(y, z);
        }
    }
}

// Perceptual weights trade blue's error for green's.
TEST(Bc7Encode, PerceptualFavoursGreenOverBlue) {
    const std::vector<uint8_t> img = varied_image();
    double se[2][4] = {};
    for (int perceptual = 0; perceptual < 2; ++perceptual)
        for (int i = 0; i < 256; ++i) {
            const Texels t = block_of(img, 64, i % 16, i / 16);
            Bc7Options o;
            o.perceptual = perceptual;
            Block b;
            encode_bc7_block(t.data(), b.data(), o);
            const Texels d = decode(b);
            for (int k = 0; k < 64; ++k)
                se[perceptual][k % 4] += double(d[k] - t[k]) * double(d[k] - t[k]);
        }
    EXPECT_LT(se[1][1], 0.9 * se[0][1]);  // green
    EXPECT_GT(se[1][2], 1.1 * se[0][2]);  // blue
}
