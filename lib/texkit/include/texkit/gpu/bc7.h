// BC7 blocks (issue 24): texkit's own encoder and decoder of one 4x4 block
// of RGBA8 codes in 16 bytes, per the specification (Microsoft's "BC7
// Format", the Khronos Data Format Specification's "BC7").
//
// A block's 16 texels are RGBA8 codes row by row: texel (x, y) at
// rgba[4 * (4 * y + x) + c], channel c 0 R, 1 G, 2 B, 3 A. The codes are
// taken as they are, whatever they mean (sRGB or linear): the encoder
// minimises the squared error of the codes themselves, every channel alike
// (or weighted, with Options::perceptual).
//
// The decoder reads all eight modes, their 64 two-subset and 64
// three-subset partitions, p-bits, and modes 4 and 5's rotation and
// index-selection bits. A block of the reserved mode (first byte 0) decodes
// to transparent black (0, 0, 0, 0), as Direct3D does.
//
// The encoder writes every mode. An opaque block (every alpha 255) decodes
// with alpha exactly 255: it is coded in modes 0 to 3 (which have no alpha)
// or in 4 to 7 with alpha endpoints 255; a block with alpha in modes 4 to 7.
// A block of one colour is coded exactly (mode 5). Each try is a full fit
// (principal axis, then least squares on the indices), and the block keeps
// the one of least squared error. The quality:
//   0  fast: mode 6, and mode 1 on the partition that a cheap estimate
//      ranks best (opaque) or mode 5 (alpha)
//   1  normal (the default mipgen uses): opaque in modes 6, 1 (the two best
//      partitions) and 3, and on blocks those leave far off 2 and 0; alpha
//      in modes 6, 5, 4 and 7 (the two best partitions); every p-bit pair
//   2  slow: every mode, more partitions, modes 4 and 5's rotations, the
//      nearest palette entry by full search, more refinement.
// Quality 0 and 1 stop early on a block already coded within a squared
// error of 4 or 2 a texel. Options::perceptual weighs the channels' squared
// errors 3 (R), 6 (G), 1 (B), 3 (A).
//
// The encoder is deterministic (the same block gives the same bytes on
// every run and thread) and keeps no state: blocks may be encoded in
// parallel.
#pragma once

#include <cstdint>

namespace texkit {

struct Bc7Options {
    int quality = 1;          // 0 fast, 1 normal, 2 slow (more partitions and refinement)
    bool perceptual = false;  // weight the channels' errors: green most, then red and alpha, blue least
};

// One 4x4 block: 16 texels of RGBA8 codes, row by row.
void encode_bc7_block(const uint8_t rgba[64], uint8_t out[16], const Bc7Options& options = {});
void decode_bc7_block(const uint8_t in[16], uint8_t rgba[64]);

// The mode of an encoded block (0 to 7), -1 for the reserved mode.
int bc7_block_mode(const uint8_t in[16]);

}  // namespace texkit
