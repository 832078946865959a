// BC6H blocks, unsigned (DXGI_FORMAT_BC6H_UF16, VK_FORMAT_BC6H_UFLOAT_BLOCK):
// texkit's own encoder and decoder (issue 24).
//
// A block is 16 bytes for 4x4 texels of RGB half floats without a sign. Bit i
// of the block is bit (i % 8) of byte i / 8 (little-endian, as DDS and KTX2
// store it). Texels go row by row: texel (x, y) is number 4 * y + x, and the
// float arrays hold rgb[3 * (4 * y + x) + c], c = 0 red, 1 green, 2 blue.
//
// Modes are numbered 1 to 14 as the specification numbers them (Microsoft's
// "BC6H Format", the Khronos Data Format Specification's "BC6H"): 1 to 10
// split the block into two regions by one of 32 partitions and have 3-bit
// indices; 11 to 14 are one region with 4-bit indices. The four reserved mode
// values decode to zero, as Direct3D does, and unpack_bc6h_block() says so
// by returning false.
//
// The decoder gives what a GPU gives: the endpoints unquantised to 16 bits,
// interpolated with the 6-bit weights, scaled by 31/64 to a half's bit
// pattern (at most 0x7BFF, 65504), and that half widened to float (exactly).
//
// The encoder takes linear floats: negative values, -0 and NaN encode as 0,
// values above 65504 (infinity too) as 65504. It fits in the unquantised
// 16-bit space, where the decoded half's bit pattern is the interpolated value
// times 31/64, and measures error as the squared difference of half bit
// patterns: roughly relative error, as an eye (or a tonemap) sees it. It is
// deterministic (the same bytes for the same texels and options, on every
// run and thread) and thread-safe: it keeps no state between calls.
#pragma once

#include <cstdint>

namespace texkit {

struct Bc6hOptions {
    // 0 fast: the best partition by estimate tried in full, one refinement.
    // 1 normal (the default): the best three partitions, two refinements.
    //   Both skip the two-region search where the one-region result is
    //   already below what two regions could reach.
    // 2 slow: the best twelve partitions, every mode level that fits, four
    //   refinements and an endpoint search by single steps; never worse than
    //   quality 1 in the encoder's error (it searches a superset).
    // Other values are taken as the nearest of these.
    int quality = 1;
};

// One 4x4 block of linear RGB (see the conventions above).
void encode_bc6h_block(const float rgb[48], uint8_t out[16], const Bc6hOptions& options = {});
// Decodes to the half values a GPU gives (BC6H_UF16), widened to float.
void decode_bc6h_block(const uint8_t in[16], float rgb[48]);

// ---- The format's facts, for the encoder and for tests ----

struct Bc6hMode {
    int regions;        // 2 (modes 1-10) or 1 (modes 11-14)
    int endpoint_bits;  // precision of the endpoints (of w, the base, when transformed)
    int delta_bits[3];  // stored bits of x, y, z per channel (= endpoint_bits when not transformed)
    bool transformed;   // x, y, z stored as signed deltas from w
    int code;           // the mode's value in the first 2 (modes 1, 2) or 5 bits
};
// mode 1..14.
const Bc6hMode& bc6h_mode(int mode);

// The 32 two-region partitions: bit t set when texel t is in region 1
// (texel 0 is always in region 0).
inline constexpr uint16_t kBc6hPartitions[32] = {
    0xCCCC, 0x8888, 0xEEEE, 0xECC8, 0xC880, 0xFEEC, 0xFEC8, 0xEC80, 0xC800, 0xFFEC, 0xFE80,
    0xE800, 0xFFE8, 0xFF00, 0xFFF0, 0xF000, 0xF710, 0x008E, 0x7100, 0x08CE, 0x008C, 0x7310,
    0x3100, 0x8CCE, 0x088C, 0x3110, 0x6666, 0x366C, 0x17E8, 0x0FF0, 0x718E, 0x399C};
// The anchor texel of region 1 (region 0's is texel 0): its index is stored
// with one bit fewer, the top bit being 0.
inline constexpr uint8_t kBc6hAnchors[32] = {15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15,
                                             15, 2,  8,  2,  2,  8,  8,  15, 2,  8,  2,  2,  8,  8,  2,  2};
// Interpolation weights (of 64) for 3-bit and 4-bit indices.
inline constexpr int kBc6hWeights3[8] = {0, 9, 18, 27, 37, 46, 55, 64};
inline constexpr int kBc6hWeights4[16] = {0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64};

// An endpoint value of `bits` bits unquantised to 16 bits (unsigned).
inline int bc6h_unquantize(int value, int bits) {
    if (bits >= 15)
        return value;
    if (value == 0)
        return 0;
    if (value == (1 << bits) - 1)
        return 0xFFFF;
    return ((value << 16) + 0x8000) >> bits;
}

// A block's fields as stored: the mode, the partition (two-region modes), the
// raw bits of the endpoints w, x, y, z (deltas not yet added to w; y and z
// only in two-region modes) and each texel's index (an anchor's top bit 0).
struct Bc6hBlock {
    int mode = 0;
    int partition = 0;
    uint16_t fields[4][3] = {};
    uint8_t indices[16] = {};
};
// False (and mode 0) for a reserved mode.
bool unpack_bc6h_block(const uint8_t in[16], Bc6hBlock& block);
// mode 1..14; fields are masked to their stored bits, anchor indices to theirs.
void pack_bc6h_block(const Bc6hBlock& block, uint8_t out[16]);
// The endpoints a decoder uses (the deltas added to w, wrapped to the
// endpoint bits), before unquantisation: A0 B0 (region 0), A1 B1 (region 1).
void bc6h_endpoints(const Bc6hBlock& block, int endpoints[4][3]);

// ---- The encoder's stages (bc6h_fit.cpp), for bc6h_encode.cpp and tests ----
// Texels are u[channel][texel] in the unquantised 16-bit space (a half with
// bit pattern q wants u = (q + 1/2) * 64 / 31); `members` has bit t set for
// each texel t taken. Ends are clamped to [0, 65535].

// The segment through the members along their principal axis, from the
// least to the greatest projection (a = b = their mean when they are alike).
void bc6h_fit_line(const float u[3][16], uint16_t members, float a[3], float b[3]);
// The ends that interpolate the members best (least squares, per channel)
// for their indices idx[t] into weights (kBc6hWeights3 or 4); a and b are
// left as they are when all the members' weights are alike.
void bc6h_refit(const float u[3][16], uint16_t members, const uint8_t idx[16], const int* weights, float a[3],
                float b[3]);
// Each partition's estimated squared error in u: per region, the scatter off
// its principal axis plus the scatter along it over 7 index steps (the axis
// by power iteration from the whole block's axis: an estimate, for ranking).
void bc6h_estimate_partitions(const float u[3][16], float est[32]);

}  // namespace texkit
