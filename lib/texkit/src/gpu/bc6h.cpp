// BC6H blocks (bc6h.h): the modes, their bit layouts, packing and decoding.
// The encoder is bc6h_encode.cpp.
#include "texkit/gpu/bc6h.h"

#include <Imath/half.h>

#include <cstring>

namespace texkit {

namespace {

// The 14 modes in the specification's order.
constexpr Bc6hMode kModes[14] = {
    {2, 10, {5, 5, 5}, true, 0x00},     {2, 7, {6, 6, 6}, true, 0x01},     {2, 11, {5, 4, 4}, true, 0x02},
    {2, 11, {4, 5, 4}, true, 0x06},     {2, 11, {4, 4, 5}, true, 0x0A},    {2, 9, {5, 5, 5}, true, 0x0E},
    {2, 8, {6, 5, 5}, true, 0x12},      {2, 8, {5, 6, 5}, true, 0x16},     {2, 8, {5, 5, 6}, true, 0x1A},
    {2, 6, {6, 6, 6}, false, 0x1E},     {1, 10, {10, 10, 10}, false, 0x03}, {1, 11, {9, 9, 9}, true, 0x07},
    {1, 12, {8, 8, 8}, true, 0x0B},     {1, 16, {4, 4, 4}, true, 0x0F}};

// A run of one field's bits in the block, in stream order: bits `from`,
// `from` +-1, ..., `to` of the field (from > to where the specification
// stores high bits reversed, modes 13 and 14). Fields: the endpoint (w x y z)
// times 3 plus the channel; D is the partition number.
enum Field : uint8_t { RW, GW, BW, RX, GX, BX, RY, GY, BY, RZ, GZ, BZ, D, END };
struct Run {
    uint8_t field, from, to;
};
constexpr int kMaxRuns = 32;
using Layout = Run[kMaxRuns];

// After the mode bits (2 for modes 1 and 2, else 5), from the specification's
// table of the compressed endpoint formats.
constexpr Layout kLayouts[14] = {
    // 1: 10.555 x3
    {{GY, 4, 4}, {BY, 4, 4}, {BZ, 4, 4}, {RW, 0, 9}, {GW, 0, 9}, {BW, 0, 9}, {RX, 0, 4}, {GZ, 4, 4},
     {GY, 0, 3}, {GX, 0, 4}, {BZ, 0, 0}, {GZ, 0, 3}, {BX, 0, 4}, {BZ, 1, 1}, {BY, 0, 3}, {RY, 0, 4},
     {BZ, 2, 2}, {RZ, 0, 4}, {BZ, 3, 3}, {D, 0, 4}, {END, 0, 0}},
    // 2: 7.666 x3
    {{GY, 5, 5}, {GZ, 4, 4}, {GZ, 5, 5}, {RW, 0, 6}, {BZ, 0, 0}, {BZ, 1, 1}, {BY, 4, 4}, {GW, 0, 6},
     {BY, 5, 5}, {BZ, 2, 2}, {GY, 4, 4}, {BW, 0, 6}, {BZ, 3, 3}, {BZ, 5, 5}, {BZ, 4, 4}, {RX, 0, 5},
     {GY, 0, 3}, {GX, 0, 5}, {GZ, 0, 3}, {BX, 0, 5}, {BY, 0, 3}, {RY, 0, 5}, {RZ, 0, 5}, {D, 0, 4}, {END, 0, 0}},
    // 3: 11.5, 11.4, 11.4
    {{RW, 0, 9}, {GW, 0, 9}, {BW, 0, 9}, {RX, 0, 4}, {RW, 10, 10}, {GY, 0, 3}, {GX, 0, 3}, {GW, 10, 10},
     {BZ, 0, 0}, {GZ, 0, 3}, {BX, 0, 3}, {BW, 10, 10}, {BZ, 1, 1}, {BY, 0, 3}, {RY, 0, 4}, {BZ, 2, 2},
     {RZ, 0, 4}, {BZ, 3, 3}, {D, 0, 4}, {END, 0, 0}},
    // 4: 11.4, 11.5, 11.4
    {{RW, 0, 9}, {GW, 0, 9}, {BW, 0, 9}, {RX, 0, 3}, {RW, 10, 10}, {GZ, 4, 4}, {GY, 0, 3}, {GX, 0, 4},
     {GW, 10, 10}, {GZ, 0, 3}, {BX, 0, 3}, {BW, 10, 10}, {BZ, 1, 1}, {BY, 0, 3}, {RY, 0, 3}, {BZ, 0, 0},
     {BZ, 2, 2}, {RZ, 0, 3}, {GY, 4, 4}, {BZ, 3, 3}, {D, 0, 4}, {END, 0, 0}},
    // 5: 11.4, 11.4, 11.5
    {{RW, 0, 9}, {GW, 0, 9}, {BW, 0, 9}, {RX, 0, 3}, {RW, 10, 10}, {BY, 4, 4}, {GY, 0, 3}, {GX, 0, 3},
     {GW, 10, 10}, {BZ, 0, 0}, {GZ, 0, 3}, {BX, 0, 4}, {BW, 10, 10}, {BY, 0, 3}, {RY, 0, 3}, {BZ, 1, 1},
     {BZ, 2, 2}, {RZ, 0, 3}, {BZ, 4, 4}, {BZ, 3, 3}, {D, 0, 4}, {END, 0, 0}},
    // 6: 9.5 x3
    {{RW, 0, 8}, {BY, 4, 4}, {GW, 0, 8}, {GY, 4, 4}, {BW, 0, 8}, {BZ, 4, 4}, {RX, 0, 4}, {GZ, 4, 4},
     {GY, 0, 3}, {GX, 0, 4}, {BZ, 0, 0}, {GZ, 0, 3}, {BX, 0, 4}, {BZ, 1, 1}, {BY, 0, 3}, {RY, 0, 4},
     {BZ, 2, 2}, {RZ, 0, 4}, {BZ, 3, 3}, {D, 0, 4}, {END, 0, 0}},
    // 7: 8.6, 8.5, 8.5
    {{RW, 0, 7}, {GZ, 4, 4}, {BY, 4, 4}, {GW, 0, 7}, {BZ, 2, 2}, {GY, 4, 4}, {BW, 0, 7}, {BZ, 3, 3},
     {BZ, 4, 4}, {RX, 0, 5}, {GY, 0, 3}, {GX, 0, 4}, {BZ, 0, 0}, {GZ, 0, 3}, {BX, 0, 4}, {BZ, 1, 1},
     {BY, 0, 3}, {RY, 0, 5}, {RZ, 0, 5}, {D, 0, 4}, {END, 0, 0}},
    // 8: 8.5, 8.6, 8.5
    {{RW, 0, 7}, {BZ, 0, 0}, {BY, 4, 4}, {GW, 0, 7}, {GY, 5, 5}, {GY, 4, 4}, {BW, 0, 7}, {GZ, 5, 5},
     {BZ, 4, 4}, {RX, 0, 4}, {GZ, 4, 4}, {GY, 0, 3}, {GX, 0, 5}, {GZ, 0, 3}, {BX, 0, 4}, {BZ, 1, 1},
     {BY, 0, 3}, {RY, 0, 4}, {BZ, 2, 2}, {RZ, 0, 4}, {BZ, 3, 3}, {D, 0, 4}, {END, 0, 0}},
    // 9: 8.5, 8.5, 8.6
    {{RW, 0, 7}, {BZ, 1, 1}, {BY, 4, 4}, {GW, 0, 7}, {BY, 5, 5}, {GY, 4, 4}, {BW, 0, 7}, {BZ, 5, 5},
     {BZ, 4, 4}, {RX, 0, 4}, {GZ, 4, 4}, {GY, 0, 3}, {GX, 0, 4}, {BZ, 0, 0}, {GZ, 0, 3}, {BX, 0, 5},
     {BY, 0, 3}, {RY, 0, 4}, {BZ, 2, 2}, {RZ, 0, 4}, {BZ, 3, 3}, {D, 0, 4}, {END, 0, 0}},
    // 10: 6.6.6.6 x3, not transformed
    {{RW, 0, 5}, {GZ, 4, 4}, {BZ, 0, 0}, {BZ, 1, 1}, {BY, 4, 4}, {GW, 0, 5}, {GY, 5, 5}, {BY, 5, 5},
     {BZ, 2, 2}, {GY, 4, 4}, {BW, 0, 5}, {GZ, 5, 5}, {BZ, 3, 3}, {BZ, 5, 5}, {BZ, 4, 4}, {RX, 0, 5},
     {GY, 0, 3}, {GX, 0, 5}, {GZ, 0, 3}, {BX, 0, 5}, {BY, 0, 3}, {RY, 0, 5}, {RZ, 0, 5}, {D, 0, 4}, {END, 0, 0}},
    // 11: 10.10 x3, not transformed
    {{RW, 0, 9}, {GW, 0, 9}, {BW, 0, 9}, {RX, 0, 9}, {GX, 0, 9}, {BX, 0, 9}, {END, 0, 0}},
    // 12: 11.9 x3
    {{RW, 0, 9}, {GW, 0, 9}, {BW, 0, 9}, {RX, 0, 8}, {RW, 10, 10}, {GX, 0, 8}, {GW, 10, 10}, {BX, 0, 8},
     {BW, 10, 10}, {END, 0, 0}},
    // 13: 12.8 x3, w's bits 11 and 10 in that order
    {{RW, 0, 9}, {GW, 0, 9}, {BW, 0, 9}, {RX, 0, 7}, {RW, 11, 10}, {GX, 0, 7}, {GW, 11, 10}, {BX, 0, 7},
     {BW, 11, 10}, {END, 0, 0}},
    // 14: 16.4 x3, w's bits 15 down to 10
    {{RW, 0, 9}, {GW, 0, 9}, {BW, 0, 9}, {RX, 0, 3}, {RW, 15, 10}, {GX, 0, 3}, {GW, 15, 10}, {BX, 0, 3},
     {BW, 15, 10}, {END, 0, 0}}};

int get_bit(const uint8_t* b, int i) { return (b[i >> 3] >> (i & 7)) & 1; }
void set_bit(uint8_t* b, int i, int v) { b[i >> 3] = uint8_t(b[i >> 3] | (v << (i & 7))); }

int read_bits(const uint8_t* b, int& pos, int n) {
    int v = 0;
    for (int k = 0; k < n; ++k)
        v |= get_bit(b, pos++) << k;
    return v;
}
void write_bits(uint8_t* b, int& pos, int n, int v) {
    for (int k = 0; k < n; ++k)
        set_bit(b, pos++, (v >> k) & 1);
}

// The mode (1..14) of a block's first bits, or 0 for a reserved one.
int mode_of(const uint8_t* in, int& pos) {
    pos = 0;
    int code = read_bits(in, pos, 2);
    if (code >= 2)
        code |= read_bits(in, pos, 3) << 2;
    for (int m = 0; m < 14; ++m)
        if (kModes[m].code == code)
            return m + 1;
    return 0;
}

int sign_extend(int v, int bits) { return (v & (1 << (bits - 1))) ? v - (1 << bits) : v; }

// Where a texel's index starts and how many bits it has, with the anchors'
// one bit fewer.
int index_width(int regions, int partition, int texel) {
    const int bits = regions == 2 ? 3 : 4;
    const bool anchor = texel == 0 || (regions == 2 && texel == kBc6hAnchors[partition]);
    return anchor ? bits - 1 : bits;
}

}  // namespace

const Bc6hMode& bc6h_mode(int mode) { return kModes[mode - 1]; }

bool unpack_bc6h_block(const uint8_t in[16], Bc6hBlock& block) {
    block = Bc6hBlock{};
    int pos = 0;
    block.mode = mode_of(in, pos);
    if (block.mode == 0)
        return false;
    for (const Run& r : kLayouts[block.mode - 1]) {
        if (r.field == END)
            break;
        const int step = r.from <= r.to ? 1 : -1;
        for (int bit = r.from;; bit += step) {
            const int v = get_bit(in, pos++);
            if (r.field == D)
                block.partition |= v << bit;
            else
                block.fields[r.field / 3][r.field % 3] = uint16_t(block.fields[r.field / 3][r.field % 3] | (v << bit));
            if (bit == r.to)
                break;
        }
    }
    const int regions = kModes[block.mode - 1].regions;
    for (int t = 0; t < 16; ++t)
        block.indices[t] = uint8_t(read_bits(in, pos, index_width(regions, block.partition, t)));
    return true;
}

void pack_bc6h_block(const Bc6hBlock& block, uint8_t out[16]) {
    std::memset(out, 0, 16);
    const Bc6hMode& m = kModes[block.mode - 1];
    int pos = 0;
    write_bits(out, pos, block.mode <= 2 ? 2 : 5, m.code);
    for (const Run& r : kLayouts[block.mode - 1]) {
        if (r.field == END)
            break;
        const int value = r.field == D ? block.partition : block.fields[r.field / 3][r.field % 3];
        const int step = r.from <= r.to ? 1 : -1;
        for (int bit = r.from;; bit += step) {
            set_bit(out, pos++, (value >> bit) & 1);
            if (bit == r.to)
                break;
        }
    }
    for (int t = 0; t < 16; ++t) {
        const int w = index_width(m.regions, block.partition, t);
        write_bits(out, pos, w, block.indices[t] & ((1 << w) - 1));
    }
}

void bc6h_endpoints(const Bc6hBlock& block, int endpoints[4][3]) {
    const Bc6hMode& m = kModes[block.mode - 1];
    const int mask = (1 << m.endpoint_bits) - 1;
    for (int e = 0; e < 4; ++e)
        for (int c = 0; c < 3; ++c) {
            int v = block.fields[e][c];
            if (e > 0 && m.transformed)
                v = (block.fields[0][c] + sign_extend(v, m.delta_bits[c])) & mask;
            endpoints[e][c] = e < 2 * m.regions ? v : 0;
        }
}

void decode_bc6h_block(const uint8_t in[16], float rgb[48]) {
    Bc6hBlock block;
    if (!unpack_bc6h_block(in, block)) {
        for (int i = 0; i < 48; ++i)
            rgb[i] = 0.0f;
        return;
    }
    const Bc6hMode& m = kModes[block.mode - 1];
    int ep[4][3];
    bc6h_endpoints(block, ep);
    for (int e = 0; e < 4; ++e)
        for (int c = 0; c < 3; ++c)
            ep[e][c] = bc6h_unquantize(ep[e][c], m.endpoint_bits);
    const int* weights = m.regions == 2 ? kBc6hWeights3 : kBc6hWeights4;
    const uint16_t regions = m.regions == 2 ? kBc6hPartitions[block.partition] : 0;
    for (int t = 0; t < 16; ++t) {
        const int s = (regions >> t) & 1;
        const int w = weights[block.indices[t]];
        for (int c = 0; c < 3; ++c) {
            const int v = ((64 - w) * ep[2 * s][c] + w * ep[2 * s + 1][c] + 32) >> 6;
            half h;
            h.setBits(uint16_t((v * 31) >> 6));
            rgb[3 * t + c] = float(h);
        }
    }
}

}  // namespace texkit
