// BC1, BC3, BC4 and BC5 blocks (gpu/bcn.h) and levels (gpu/blocks.h).
#include "texkit/gpu/bcn.h"
#include "texkit/gpu/blocks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace texkit;

namespace {

// A varied RGBA image of 8-bit codes: gradients, noise, hard edges, alpha ramps.
std::vector<uint8_t> test_codes(int w, int h, int nc) {
    std::vector<uint8_t> px(size_t(w) * size_t(h) * size_t(nc));
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> noise(-12, 12);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < nc; ++c) {
                int v = (c == 0 ? 4 * x : c == 1 ? 4 * y : c == 2 ? 2 * (x + y) : 255 - 3 * x) & 255;
                if ((x / 8 + y / 8) % 3 == 0)
                    v = std::clamp(v + noise(rng), 0, 255);
                if (x % 16 >= 12 && c < 3)
                    v = 255 - v;  // edges
                px[(size_t(y) * size_t(w) + size_t(x)) * size_t(nc) + size_t(c)] = uint8_t(v);
            }
    return px;
}

double psnr(const std::vector<uint8_t>& a, int anc, const std::vector<uint8_t>& b, int bnc, int channels) {
    double se = 0;
    size_t n = 0;
    for (size_t i = 0; i < a.size() / size_t(anc); ++i)
        for (int c = 0; c < channels; ++c) {
            const double d = double(a[i * size_t(anc) + size_t(c)]) - double(b[i * size_t(bnc) + size_t(c)]);
            se += d * d, ++n;
        }
    return se == 0 ? 99.0 : 10 * std::log10(255.0 * 255.0 * double(n) / se);
}

}  // namespace

TEST(Bcn, Bc1DecodesItsPalettesAsTheSpecificationSays) {
    // colour0 = pure red 5:6:5 (0xF800) > colour1 = pure blue (0x001F): four colours.
    const uint8_t four[8] = {0x00, 0xF8, 0x1F, 0x00, 0b11100100, 0, 0, 0};  // texels 0..3 take indices 0, 1, 2, 3
    uint8_t rgba[64];
    decode_bc1_block(four, rgba);
    const int expect[4][3] = {{255, 0, 0}, {0, 0, 255}, {170, 0, 85}, {85, 0, 170}};  // (2a + b + 1) / 3
    for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(rgba[4 * i + c], expect[i][c]) << i << " " << c;
    EXPECT_EQ(rgba[4 * 4 + 0], 255);  // the rest take index 0
    // colour0 <= colour1: three colours and transparent black.
    const uint8_t three[8] = {0x1F, 0x00, 0x00, 0xF8, 0b11100100, 0, 0, 0};
    decode_bc1_block(three, rgba);
    EXPECT_EQ(rgba[4 * 2 + 0], 128);  // (0 + 255 + 1) / 2
    EXPECT_EQ(rgba[4 * 2 + 2], 128);
    EXPECT_EQ(rgba[4 * 3 + 3], 0);
    EXPECT_EQ(rgba[4 * 3 + 0], 0);
    EXPECT_EQ(rgba[4 * 0 + 3], 255);
    // 5 and 6 bits widen to round(v * 255 / 31), round(v * 255 / 63): 0x3A07 is (7, 16, 7).
    const uint8_t grey[8] = {0x07, 0x3A, 0x07, 0x3A, 0, 0, 0, 0};
    decode_bc1_block(grey, rgba);
    EXPECT_EQ(rgba[0], 58);
    EXPECT_EQ(rgba[1], 65);
    EXPECT_EQ(rgba[2], 58);
}

TEST(Bcn, Bc4DecodesBothPalettes) {
    // value0 200 > value1 60: eight values by sevenths.
    uint8_t block[8] = {200, 60, 0, 0, 0, 0, 0, 0};
    uint64_t bits = 0;
    for (int i = 0; i < 8; ++i)
        bits |= uint64_t(i) << (3 * i);
    for (int b = 0; b < 6; ++b)
        block[2 + b] = uint8_t(bits >> (8 * b));
    uint8_t v[16];
    decode_bc4_block(block, v);
    EXPECT_EQ(v[0], 200);
    EXPECT_EQ(v[1], 60);
    for (int i = 1; i < 7; ++i)
        EXPECT_EQ(v[1 + i], ((7 - i) * 200 + i * 60 + 1) / 7) << i;  // as OpenImageIO (bcdec) takes them
    // value0 60 <= value1 200: six by fifths, then 0 and 255.
    block[0] = 60, block[1] = 200;
    decode_bc4_block(block, v);
    for (int i = 1; i < 5; ++i)
        EXPECT_EQ(v[1 + i], ((5 - i) * 60 + i * 200 + 1) / 5) << i;
    EXPECT_EQ(v[6], 0);
    EXPECT_EQ(v[7], 255);
}

TEST(Bcn, ConstantBlocksComeBackNearTheirColour) {
    std::mt19937 rng(3);
    for (int k = 0; k < 200; ++k) {
        uint8_t rgba[64], out[8], back[64];
        const uint8_t r = uint8_t(rng()), g = uint8_t(rng()), b = uint8_t(rng());
        for (int i = 0; i < 16; ++i)
            rgba[4 * i] = r, rgba[4 * i + 1] = g, rgba[4 * i + 2] = b, rgba[4 * i + 3] = 255;
        encode_bc1_block(rgba, out);
        decode_bc1_block(out, back);
        // The single-colour fit: 5 bits of red and blue and 6 of green, with the
        // thirds between, come within 2 codes of any colour.
        for (int i = 0; i < 16; ++i)
            for (int c = 0; c < 3; ++c)
                ASSERT_LE(std::abs(int(back[4 * i + c]) - int(rgba[4 * i + c])), 2) << int(r) << "," << int(g) << "," << int(b);
        uint8_t v[16], b4[8], v2[16];
        std::fill(v, v + 16, r);
        encode_bc4_block(v, b4);
        decode_bc4_block(b4, v2);
        for (int i = 0; i < 16; ++i)
            ASSERT_EQ(v2[i], r);  // BC4 holds any one value exactly
    }
}

TEST(Bcn, LevelsEncodeToFloorsOfQualityAndTheSearchHelps) {
    const int w = 64, h = 64;
    const std::vector<uint8_t> rgba = test_codes(w, h, 4);
    double q0 = 0, q1 = 0;
    for (int q : {0, 1}) {
        const BlockLevel l = encode_level_codes(parse_block_format("bc1"), rgba.data(), w, h, 4, q, 1);
        const double p = psnr(rgba, 4, decode_level_codes(parse_block_format("bc1"), l, 1), 4, 3);
        (q == 0 ? q0 : q1) = p;
    }
    EXPECT_GT(q0, 30.0);
    EXPECT_GT(q1, q0);  // the endpoint search keeps only moves that lower the error (+0.8 dB on a photo)
    const BlockFormat bc3 = parse_block_format("bc3"), bc4 = parse_block_format("bc4"), bc5 = parse_block_format("bc5");
    const std::vector<uint8_t> d3 = decode_level_codes(bc3, encode_level_codes(bc3, rgba.data(), w, h, 4, 1, 1), 1);
    EXPECT_NEAR(psnr(rgba, 4, d3, 4, 3), q1, 1e-9);  // BC3's colour is BC1's
    std::vector<uint8_t> alpha(size_t(w) * size_t(h)), rg(size_t(w) * size_t(h) * 2);
    for (size_t i = 0; i < alpha.size(); ++i)
        alpha[i] = rgba[4 * i + 3], rg[2 * i] = rgba[4 * i], rg[2 * i + 1] = rgba[4 * i + 1];
    const double alpha_psnr = psnr(alpha, 1, std::vector<uint8_t>(d3.begin(), d3.end()), 1, 1);
    (void)alpha_psnr;
    const std::vector<uint8_t> d4 = decode_level_codes(bc4, encode_level_codes(bc4, alpha.data(), w, h, 1, 1, 1), 1);
    EXPECT_GT(psnr(alpha, 1, d4, 1, 1), 40.0);
    const std::vector<uint8_t> d5 = decode_level_codes(bc5, encode_level_codes(bc5, rg.data(), w, h, 2, 1, 1), 1);
    EXPECT_GT(psnr(rg, 2, d5, 2, 2), 38.0);
    for (size_t i = 0; i < alpha.size(); ++i)
        ASSERT_EQ(d3[4 * i + 3], d4[i]);  // BC3's alpha is BC4's
}

TEST(Bcn, EdgeBlocksAndThreadsChangeNothing) {
    const int w = 37, h = 19;  // partial blocks at the right and bottom
    const std::vector<uint8_t> rgba = test_codes(w, h, 4);
    for (const char* word : {"bc1", "bc3", "bc4", "bc5"}) {
        const BlockFormat f = parse_block_format(word);
        const BlockLevel one = encode_level_codes(f, rgba.data(), w, h, 4, 1, 1);
        const BlockLevel two = encode_level_codes(f, rgba.data(), w, h, 4, 1, 2);
        ASSERT_EQ(one.bytes.size(), size_t(10 * 5 * f.block_bytes())) << word;
        EXPECT_EQ(one.bytes, two.bytes) << word;
        const std::vector<uint8_t> d = decode_level_codes(f, one, 2);
        EXPECT_EQ(d.size(), size_t(w) * size_t(h) * size_t(decoded_channels(f)));
        EXPECT_GT(psnr(rgba, 4, d, decoded_channels(f), std::min(3, decoded_channels(f))), 28.0) << word;
    }
    EXPECT_THROW(decode_level_codes(parse_block_format("bc1"), BlockLevel{8, 8, std::vector<uint8_t>(31)}, 1),
                 std::exception);
}
