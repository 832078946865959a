// BC7's tables, its bit layout (pack and unpack) and the decoder.
#include "texkit/gpu/bc7.h"

#include "bc7_internal.h"

namespace texkit::bc7 {

int mode_of(uint8_t first_byte) {
    for (int m = 0; m < 8; ++m)
        if (first_byte & (1 << m))
            return m;
    return -1;
}

namespace {

// 128 bits, written and read from bit 0 of byte 0 up (fields of up to 8 bits).
struct Bits {
    uint64_t word[2] = {0, 0};
    int pos = 0;
    void put(unsigned value, int n) {
        const uint64_t v = value & ((1u << n) - 1);
        word[pos >> 6] |= v << (pos & 63);
        if ((pos & 63) + n > 64)
            word[1] |= v >> (64 - (pos & 63));
        pos += n;
    }
    unsigned get(int n) {
        uint64_t v = word[pos >> 6] >> (pos & 63);
        if ((pos & 63) + n > 64)
            v |= word[1] << (64 - (pos & 63));
        pos += n;
        return unsigned(v & ((1u << n) - 1));
    }
    void from(const uint8_t in[16]) {
        for (int i = 0; i < 16; ++i)
            word[i >> 3] |= uint64_t(in[i]) << (8 * (i & 7));
    }
    void to(uint8_t out[16]) const {
        for (int i = 0; i < 16; ++i)
            out[i] = uint8_t(word[i >> 3] >> (8 * (i & 7)));
    }
};

// The bits of texel t's index in a set of `bits`-bit indices (anchors have one less).
int index_width(const ModeInfo& m, int partition, int t, int bits) {
    const int s = subset_of(m.subsets, partition, t);
    return t == anchor_of(m.subsets, partition, s) ? bits - 1 : bits;
}

// Every field in the specification's order; F is put or get of (field, bits).
template <class F>
void each_field(const ModeInfo& m, Block& b, F&& field) {
    int v;
    v = b.partition, field(v, m.partition_bits), b.partition = v;
    v = b.rotation, field(v, m.rotation_bits), b.rotation = v;
    v = b.isb, field(v, m.isb_bits), b.isb = v;
    for (int c = 0; c < 4; ++c) {
        const int bits = c < 3 ? m.color_bits : m.alpha_bits;
        for (int s = 0; s < m.subsets; ++s)
            for (int e = 0; e < 2; ++e)
                v = b.endpoint[s][e][c], field(v, bits), b.endpoint[s][e][c] = uint8_t(v);
    }
    if (m.pbits == kEndpointPbit)
        for (int s = 0; s < m.subsets; ++s)
            for (int e = 0; e < 2; ++e)
                v = b.pbit[s][e], field(v, 1), b.pbit[s][e] = uint8_t(v);
    if (m.pbits == kSharedPbit)
        for (int s = 0; s < m.subsets; ++s)
            v = b.pbit[s][0], field(v, 1), b.pbit[s][0] = b.pbit[s][1] = uint8_t(v);
    for (int t = 0; t < 16; ++t)
        v = b.index[t], field(v, index_width(m, b.partition, t, m.index_bits)), b.index[t] = uint8_t(v);
    if (m.index2_bits)
        for (int t = 0; t < 16; ++t)
            v = b.index2[t], field(v, index_width(m, 0, t, m.index2_bits)), b.index2[t] = uint8_t(v);
}

}  // namespace

void pack(const Block& block, uint8_t out[16]) {
    const ModeInfo& m = kModes[block.mode];
    Bits bits;
    bits.put(1u << block.mode, block.mode + 1);
    Block b = block;
    each_field(m, b, [&](int& v, int n) { bits.put(unsigned(v), n); });
    bits.to(out);
}

Block unpack(const uint8_t in[16]) {
    Block b;
    b.mode = mode_of(in[0]);
    if (b.mode < 0)
        return b;
    Bits bits;
    bits.from(in);
    bits.pos = b.mode + 1;
    each_field(kModes[b.mode], b, [&](int& v, int n) { v = int(bits.get(n)); });
    return b;
}

void reconstruct(const Block& b, uint8_t rgba[64]) {
    if (b.mode < 0) {
        for (int i = 0; i < 64; ++i)
            rgba[i] = 0;
        return;
    }
    const ModeInfo& m = kModes[b.mode];
    int ends[3][2][4];
    for (int s = 0; s < m.subsets; ++s)
        for (int e = 0; e < 2; ++e)
            for (int c = 0; c < 4; ++c) {
                int bits = c < 3 ? m.color_bits : m.alpha_bits;
                if (bits == 0) {
                    ends[s][e][c] = 255;
                    continue;
                }
                int code = b.endpoint[s][e][c];
                if (m.pbits != kNoPbit)
                    code = (code << 1) | b.pbit[s][e], ++bits;
                ends[s][e][c] = expand(code, bits);
            }
    // Modes 4 and 5: colour from the first set and alpha from the second,
    // or (mode 4 with its index-selection bit) the other way round.
    const bool swap_sets = b.isb != 0;
    const uint8_t* cw = weights(swap_sets ? m.index2_bits : m.index_bits);
    const uint8_t* aw = weights(m.index2_bits && !swap_sets ? m.index2_bits : m.index_bits);
    for (int t = 0; t < 16; ++t) {
        const int s = subset_of(m.subsets, b.partition, t);
        const int ci = swap_sets ? b.index2[t] : b.index[t];
        const int ai = m.index2_bits && !swap_sets ? b.index2[t] : b.index[t];
        uint8_t* px = rgba + 4 * t;
        for (int c = 0; c < 3; ++c)
            px[c] = uint8_t(interpolate(ends[s][0][c], ends[s][1][c], cw[ci]));
        px[3] = uint8_t(interpolate(ends[s][0][3], ends[s][1][3], aw[ai]));
        if (b.rotation) {
            const uint8_t a = px[3];
            px[3] = px[b.rotation - 1];
            px[b.rotation - 1] = a;
        }
    }
}

}  // namespace texkit::bc7

namespace texkit {

void decode_bc7_block(const uint8_t in[16], uint8_t rgba[64]) { bc7::reconstruct(bc7::unpack(in), rgba); }

int bc7_block_mode(const uint8_t in[16]) { return bc7::mode_of(in[0]); }

}  // namespace texkit
