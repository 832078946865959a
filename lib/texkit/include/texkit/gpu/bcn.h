// BC1, BC3, BC4 and BC5 blocks (issue 24): texkit's own encoders and
// decoders (Khronos Data Format Specification 1.3, "S3TC" and "RGTC").
//
// A block is 4x4 texels, given row by row: texel (x, y) of a block is
// element 4 * y + x, each of the block's channels interleaved (rgba[4 * i
// + c] for BC1 and BC3, v[i] for BC4, rg[2 * i + c] for BC5). The codes are
// what the file holds: sRGB codes for a colour texture in an _SRGB format,
// linear ones otherwise. Texel i's index sits at bits 2i (BC1's colour) or
// 3i (BC4's) of the block's index field, little-endian.
//
//   BC1   colour0, colour1 (RGB 5:6:5), 16 x 2-bit indices. colour0 >
//         colour1: the palette is c0, c1, (2 c0 + c1) / 3, (c0 + 2 c1) / 3;
//         else c0, c1, (c0 + c1) / 2 and black (transparent in BC1 with
//         alpha; texkit writes opaque BC1, the 4-colour palette).
//   BC4   value0, value1 (8 bits), 16 x 3-bit indices. value0 > value1:
//         eight values from v0 to v1 by sevenths; else six by fifths, then
//         0 and 255.
//   BC3   a BC4 block of alpha, then a BC1 colour block always read with
//         the 4-colour palette.
//   BC5   two BC4 blocks: red (a normal map's x), then green (y).
//
// The palettes' arithmetic: the specification's is in real numbers (a
// 5-bit v is v / 31); texkit decodes to its nearest 8-bit codes, as
// OpenImageIO's DDS reader does (bcdec): 5 and 6 bits widen to
// round(v * 255 / 31) and round(v * 255 / 63), BC1's thirds and half round
// ((2 a + b + 1) / 3), and BC4's sevenths and fifths are ((6 a + b + 1) /
// 7) and ((4 a + b + 1) / 5), as that reader takes them (tested against it). The encoder measures its error on
// these texels. The encoders are deterministic and keep no
// state: blocks encode in parallel, the same bytes whatever the threads.
#pragma once

#include <cstdint>

namespace texkit {

// Colour: a principal axis, least-squares endpoints from the indices, and a
// search of the 5:6:5 endpoints around them on the decoded error (sum of
// squared code differences over R, G, B). quality 0 stops after the least
// squares; 1 (the default) adds the search.
void encode_bc1_block(const uint8_t rgba[64], uint8_t out[8], int quality = 1);
void decode_bc1_block(const uint8_t in[8], uint8_t rgba[64]);  // alpha 255 (or 0 on the 3-colour palette's black)

// One channel: the best endpoints of the eight-value palette (a search
// around the least-squares fit), or the six-value one with 0 and 255 when
// the block reaches them and that is better.
void encode_bc4_block(const uint8_t v[16], uint8_t out[8], int quality = 1);
void decode_bc4_block(const uint8_t in[8], uint8_t v[16]);

// RGBA: BC4 alpha, then BC1's 4-colour colour block.
void encode_bc3_block(const uint8_t rgba[64], uint8_t out[16], int quality = 1);
void decode_bc3_block(const uint8_t in[16], uint8_t rgba[64]);

// Two channels: BC4 red, then BC4 green.
void encode_bc5_block(const uint8_t rg[32], uint8_t out[16], int quality = 1);
void decode_bc5_block(const uint8_t in[16], uint8_t rg[32]);

}  // namespace texkit
