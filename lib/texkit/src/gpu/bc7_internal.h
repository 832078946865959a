// BC7's insides, shared by the decoder (bc7.cpp) and the encoder
// (bc7_fit.cpp, bc7_partition.cpp, bc7_encode.cpp); not installed.
//
// A block is first a Block: its mode's fields as numbers (endpoint codes
// without their p-bits, the p-bits, the indices of the 16 texels in row
// order), which pack() lays out in the specification's bit order (fields
// from bit 0 of byte 0 up, each field's low bit first) and unpack() reads
// back. reconstruct() is the specification's decode of a Block.
//
// Channels are numbered 0 R, 1 G, 2 B, 3 A. Endpoint codes are indexed
// [subset][end][channel]; a mode without alpha keeps no alpha codes (its
// texels decode with alpha 255). A mode whose p-bit is shared by a subset's
// two endpoints (mode 1) holds it twice, equal, in pbit[subset][0] and [1].
#pragma once

#include <climits>
#include <cstdint>

namespace texkit::bc7 {

struct ModeInfo {
    uint8_t subsets, partition_bits, rotation_bits, isb_bits;
    uint8_t color_bits, alpha_bits;   // an endpoint channel's code, without the p-bit; alpha 0: none
    uint8_t pbits;                    // kNoPbit, kSharedPbit or kEndpointPbit
    uint8_t index_bits, index2_bits;  // index2: modes 4 and 5's second set of indices
};
inline constexpr uint8_t kNoPbit = 0, kSharedPbit = 1, kEndpointPbit = 2;

inline constexpr ModeInfo kModes[8] = {
    {3, 4, 0, 0, 4, 0, kEndpointPbit, 3, 0},  // 0
    {2, 6, 0, 0, 6, 0, kSharedPbit, 3, 0},    // 1
    {3, 6, 0, 0, 5, 0, kNoPbit, 2, 0},        // 2
    {2, 6, 0, 0, 7, 0, kEndpointPbit, 2, 0},  // 3
    {1, 0, 2, 1, 5, 6, kNoPbit, 2, 3},        // 4
    {1, 0, 2, 0, 7, 8, kNoPbit, 2, 2},        // 5
    {1, 0, 0, 0, 7, 7, kEndpointPbit, 4, 0},  // 6
    {2, 6, 0, 0, 5, 5, kEndpointPbit, 2, 0},  // 7
};

// Interpolation weights (of 64) for 2-, 3- and 4-bit indices, by index bits.
inline constexpr uint8_t kWeights2[4] = {0, 21, 43, 64};
inline constexpr uint8_t kWeights3[8] = {0, 9, 18, 27, 37, 46, 55, 64};
inline constexpr uint8_t kWeights4[16] = {0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64};
inline const uint8_t* weights(int index_bits) {
    return index_bits == 2 ? kWeights2 : index_bits == 3 ? kWeights3 : kWeights4;
}
constexpr int interpolate(int e0, int e1, int w) { return ((64 - w) * e0 + w * e1 + 32) >> 6; }

// The partitions: for two subsets bit t of kPartitions2[p] is texel t's
// subset; for three, bits 2t and 2t+1 of kPartitions3[p]. The anchors are
// the texels whose index has one bit less: texel 0 for subset 0, and
// kAnchor2[p] (two subsets) or kAnchor3[p][s - 1] (three) for subset s.
inline constexpr uint16_t kPartitions2[64] = {
    0xCCCC, 0x8888, 0xEEEE, 0xECC8, 0xC880, 0xFEEC, 0xFEC8, 0xEC80, 0xC800, 0xFFEC, 0xFE80, 0xE800, 0xFFE8,
    0xFF00, 0xFFF0, 0xF000, 0xF710, 0x008E, 0x7100, 0x08CE, 0x008C, 0x7310, 0x3100, 0x8CCE, 0x088C, 0x3110,
    0x6666, 0x366C, 0x17E8, 0x0FF0, 0x718E, 0x399C, 0xAAAA, 0xF0F0, 0x5A5A, 0x33CC, 0x3C3C, 0x55AA, 0x9696,
    0xA55A, 0x73CE, 0x13C8, 0x324C, 0x3BDC, 0x6996, 0xC33C, 0x9966, 0x0660, 0x0272, 0x04E4, 0x4E40, 0x2720,
    0xC936, 0x936C, 0x39C6, 0x639C, 0x9336, 0x9CC6, 0x817E, 0xE718, 0xCCF0, 0x0FCC, 0x7744, 0xEE22};

inline constexpr uint32_t kPartitions3[64] = {
    0xAA685050, 0x6A5A5040, 0x5A5A4200, 0x5450A0A8, 0xA5A50000, 0xA0A05050, 0x5555A0A0, 0x5A5A5050,
    0xAA550000, 0xAA555500, 0xAAAA5500, 0x90909090, 0x94949494, 0xA4A4A4A4, 0xA9A59450, 0x2A0A4250,
    0xA5945040, 0x0A425054, 0xA5A5A500, 0x55A0A0A0, 0xA8A85454, 0x6A6A4040, 0xA4A45000, 0x1A1A0500,
    0x0050A4A4, 0xAAA59090, 0x14696914, 0x69691400, 0xA08585A0, 0xAA821414, 0x50A4A450, 0x6A5A0200,
    0xA9A58000, 0x5090A0A8, 0xA8A09050, 0x24242424, 0x00AA5500, 0x24924924, 0x24499224, 0x50A50A50,
    0x500AA550, 0xAAAA4444, 0x66660000, 0xA5A0A5A0, 0x50A050A0, 0x69286928, 0x44AAAA44, 0x66666600,
    0xAA444444, 0x54A854A8, 0x95809580, 0x96969600, 0xA85454A8, 0x80959580, 0xAA141414, 0x96960000,
    0xAAAA1414, 0xA05050A0, 0xA0A5A5A0, 0x96000000, 0x40804080, 0xA9A8A9A8, 0xAAAAAA44, 0x2A4A5254};

inline constexpr uint8_t kAnchor2[64] = {15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15,
                              15, 2,  8,  2,  2,  8,  8,  15, 2,  8,  2,  2,  8,  8,  2,  2,
                              15, 15, 6,  8,  2,  8,  15, 15, 2,  8,  2,  2,  2,  15, 15, 6,
                              6,  2,  6,  8,  15, 15, 2,  2,  15, 15, 15, 15, 15, 2,  2,  15};

inline constexpr uint8_t kAnchor3[64][2] = {
    {3, 15},  {3, 8},   {15, 8},  {15, 3}, {8, 15},  {3, 15},  {15, 3},  {15, 8},  {8, 15},  {8, 15},  {6, 15},
    {6, 15},  {6, 15},  {5, 15},  {3, 15}, {3, 8},   {3, 15},  {3, 8},   {8, 15},  {15, 3},  {3, 15},  {3, 8},
    {6, 15},  {10, 8},  {5, 3},   {8, 15}, {8, 6},   {6, 10},  {8, 15},  {5, 15},  {15, 10}, {15, 8},  {8, 15},
    {15, 3},  {3, 15},  {5, 10},  {6, 10}, {10, 8},  {8, 9},   {15, 10}, {15, 6},  {3, 15},  {15, 8},  {5, 15},
    {15, 3},  {15, 6},  {15, 6},  {15, 8}, {3, 15},  {15, 3},  {5, 15},  {5, 15},  {5, 15},  {8, 15},  {5, 15},
    {10, 15}, {5, 15},  {10, 15}, {8, 15}, {13, 15}, {15, 3},  {12, 15}, {3, 15},  {3, 8}};

// The texels of each subset of each partition as 16-bit masks.
struct SubsetMasks {
    uint16_t mask[64][3] = {};
};
inline constexpr SubsetMasks subset_masks(int subsets) {
    SubsetMasks m;
    for (int p = 0; p < 64; ++p)
        for (int t = 0; t < 16; ++t) {
            const int s = subsets == 2 ? (kPartitions2[p] >> t) & 1 : int(kPartitions3[p] >> (2 * t)) & 3;
            m.mask[p][s] = uint16_t(m.mask[p][s] | (1u << t));
        }
    return m;
}
inline constexpr SubsetMasks kMasks2 = subset_masks(2), kMasks3 = subset_masks(3);

inline int subset_of(int subsets, int partition, int texel) {
    if (subsets == 2)
        return (kPartitions2[partition] >> texel) & 1;
    if (subsets == 3)
        return int(kPartitions3[partition] >> (2 * texel)) & 3;
    return 0;
}
inline int anchor_of(int subsets, int partition, int subset) {
    if (subset == 0)
        return 0;
    return subsets == 2 ? kAnchor2[partition] : kAnchor3[partition][subset - 1];
}

struct Block {
    int mode = -1;  // -1: the reserved mode
    int partition = 0, rotation = 0, isb = 0;
    uint8_t endpoint[3][2][4] = {};
    uint8_t pbit[3][2] = {};
    uint8_t index[16] = {}, index2[16] = {};
};

// The mode of a block's first byte (the count of its low zero bits), -1 for 0.
int mode_of(uint8_t first_byte);
// pack() requires every anchor's index below half its range (the high bit
// it does not store is 0).
void pack(const Block& block, uint8_t out[16]);
Block unpack(const uint8_t in[16]);
void reconstruct(const Block& block, uint8_t rgba[64]);
// A code of `bits` bits (p-bit included) widened to 8 bits.
constexpr int expand(int code, int bits) { return (code << (8 - bits)) | (code >> (2 * bits - 8)); }

// The encoder. A block's texels as ints, with the weights of each channel's
// squared error (1 each, or Bc7Options::perceptual's).
struct Texels {
    int v[16][4];
    int w[4];
};
inline constexpr int kHugeError = INT_MAX;

// What fit_subset() makes: `channels` channels from `first` (0 with 3 or 4
// for a mode's colour or colour and alpha, 3 with 1 for modes 4 and 5's
// alpha), each of bits[c - first] bits and the p-bits of `pbits`.
struct FitSpec {
    int first = 0, channels = 3;
    int bits[4] = {};
    uint8_t pbits = kNoPbit;
    bool pbit_one = false;    // p-bits 1 (an opaque block's alpha 255 in modes 6 and 7)
    int index_bits = 2;
    int iterations = 1;       // least-squares refinements of the endpoints
    bool exhaustive = false;  // every palette entry for each texel (else the nearest along the line)
    bool all_pbits = false;   // every choice of p-bits (else each endpoint's nearest)
};

// The fit of one subset: endpoint codes (channels from `first`), p-bits,
// the members' indices (in the order of the members) and the squared error.
struct SubsetFit {
    int error = kHugeError;
    uint8_t code[2][4] = {};
    uint8_t pbit[2] = {};
    uint8_t index[16] = {};
};

SubsetFit fit_subset(const Texels& px, const uint8_t* members, int n, const FitSpec& spec);

// The partitions of 2 or 3 subsets ranked by an estimate of their error
// without endpoint quantisation: for each subset, what its texels lie off
// their best line, plus the spread along the line over (2^index_bits - 1)^2.
struct PartitionEstimates {
    int subsets = 2;
    float off_line[64] = {}, along_line[64] = {};
};
PartitionEstimates estimate_partitions(const Texels& px, int channels, int subsets);
// The `k` partitions of the first `count` with the lowest estimate for
// `index_bits`-bit indices, best first.
void best_partitions(const PartitionEstimates& est, int count, int index_bits, int k, int* out);

}  // namespace texkit::bc7
