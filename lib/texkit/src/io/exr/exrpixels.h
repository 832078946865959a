// Private to exrread.cpp: decoded OpenEXR pixels (every channel of a part,
// interleaved in the spec's order, each in its own type) into a caller's
// buffer (the channels asked for, packed, converted as convert_values()
// converts: the same type copied, half to float exactly, uint to float as
// code * (1 / 4294967295)).
#pragma once

#include "texkit/core/spec.h"

#include <vector>

namespace texkit {

struct ExrLayout {
    std::vector<TypeDesc> from, to;            // per channel asked for
    std::vector<size_t> from_offset, to_offset;
    size_t from_pixel = 0, to_pixel = 0;       // bytes
    bool copy = true;                          // every channel, each in its own type
    bool halves = true;                        // every channel, half to float
};

// The layout of channels [chbegin, chend) of s read as format (TypeUnknown:
// each in its own type); false when a channel's type does not convert to it.
bool make_exr_layout(const ImageSpec& s, int chbegin, int chend, TypeDesc format, ExrLayout& L);

// A block of decoded pixels: w x h at (x, y) of its level (0 = the level's
// first row and column), every channel.
struct ExrBlock {
    const unsigned char* pixels = nullptr;
    int x = 0, y = 0, w = 0, h = 0;
};

// The block's rows among [r0, r1) of a level `width` wide into dst, which
// holds those rows (r0 first) as L says.
void put_exr_block(const ExrBlock& b, const ExrLayout& L, int r0, int r1, int width, unsigned char* dst);

}  // namespace texkit
