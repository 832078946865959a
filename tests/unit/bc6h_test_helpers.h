// Helpers of the BC6H tests (test_bc6h.cpp, test_bc6h_encode.cpp): the
// specification's arithmetic retyped (not taken from bc6h.h), bit layouts,
// and the test images with their encode, decode and error measures.
#pragma once

#include "texkit/gpu/bc6h.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace bc6h_test {

using namespace texkit;

// ---- The specification, retyped here (not taken from bc6h.h) ----

inline float from_half_bits(int bits) {
    half h;
    h.setBits(uint16_t(bits));
    return float(h);
}

inline int spec_unquantize(int v, int bits) {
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
inline float spec_texel(int a, int b, int weight) {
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
inline void run(std::vector<FieldBit>& out, const char* name, int from, int to) {
    for (int b = from;; b += from <= to ? 1 : -1) {
        out.push_back({name, b});
        if (b == to)
            break;
    }
}

inline int field_value(const char* name, const int fields[4][3], int partition) {
    if (name[0] == 'd')
        return partition;
    const int channel = name[0] == 'r' ? 0 : name[0] == 'g' ? 1 : 2;
    const int endpoint = name[1] == 'w' ? 0 : name[1] == 'x' ? 1 : name[1] == 'y' ? 2 : 3;
    return fields[endpoint][channel];
}

inline void put_fields(BitWriter& w, const std::vector<FieldBit>& layout, const int fields[4][3], int partition) {
    for (const FieldBit& f : layout)
        w.put(field_value(f.name, fields, partition) >> f.bit, 1);
}

// ---- Images ----

// A lat-long sky: a gradient from ~0.1-0.45 at the zenith to ~1 at the
// horizon, a darker ground, a glow and a sun of ~50 a few texels wide.
inline std::vector<float> sky(int w, int h) {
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
inline std::vector<float> varied(int w, int h) {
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

inline void get_block(const std::vector<float>& img, int w, int bx, int by, float rgb[48]) {
    for (int t = 0; t < 16; ++t)
        for (int c = 0; c < 3; ++c)
            rgb[3 * t + c] = img[((size_t(by) * 4 + size_t(t / 4)) * size_t(w) + size_t(bx) * 4 + size_t(t % 4)) * 3 + size_t(c)];
}
inline void put_block(std::vector<float>& img, int w, int bx, int by, const float rgb[48]) {
    for (int t = 0; t < 16; ++t)
        for (int c = 0; c < 3; ++c)
            img[((size_t(by) * 4 + size_t(t / 4)) * size_t(w) + size_t(bx) * 4 + size_t(t % 4)) * 3 + size_t(c)] = rgb[3 * t + c];
}

// Blocks row by row.
inline std::vector<uint8_t> encode_image(const std::vector<float>& img, int w, int h, int quality) {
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

inline std::vector<float> decode_image(const std::vector<uint8_t>& blocks, int w, int h) {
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
inline double tonemapped_psnr(const std::vector<float>& ref, const std::vector<float>& test, int exposure) {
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
inline double half_error(const std::vector<float>& ref, const std::vector<float>& test) {
    double se = 0.0;
    for (size_t i = 0; i < ref.size(); ++i) {
        const float r = std::min(std::max(ref[i], 0.0f), 65504.0f);
        const double d = double(half(r).bits()) - double(half(test[i]).bits());
        se += d * d;
    }
    return se;
}

}  // namespace bc6h_test
