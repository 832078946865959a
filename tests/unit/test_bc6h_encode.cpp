// BC6H (unsigned) blocks, the encoder (gpu/bc6h.h): its round trips, the
// sky's tonemapped PSNR, quality and determinism. (The decoder is
// test_bc6h.cpp's.)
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
