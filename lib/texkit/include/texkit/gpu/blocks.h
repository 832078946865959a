// A level of texels in GPU blocks, and back (issue 24): the blocks of
// blockformat.h, encoded or decoded in parallel on the tool's threads. A
// level of w x h texels has blocks_x(w) x blocks_y(h) blocks, row by row,
// top row first; a block that runs past the level's right or bottom edge
// repeats the edge texels (a clamp), which a reader never shows.
//
// Integer formats (bc1, bc3, bc4, bc5, bc7, LDR astc) take and give 8-bit
// codes, the texture's channels interleaved, rows top first: the tool has
// already encoded them into the file's colour space (sRGB for colour). Half
// formats (bc6h, HDR astc) take and give linear floats. A level of nc
// channels is read as the format's channels (blockformat.h): missing ones
// are 0 (alpha 255, or 1), extra ones are not stored.
//
// Each block is encoded alone from its texels: the same bytes whatever the
// thread count.
#pragma once

#include "texkit/gpu/blockformat.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace texkit {

struct BlockLevel {
    int width = 0, height = 0;
    std::vector<uint8_t> bytes;  // blocks_x x blocks_y blocks
};

class AstcCodec;

// quality: the BC encoders' (0 fast, 1 normal, 2 slow); ASTC takes the
// format's preset. One encoder serves every level of a texture (it keeps
// libastcenc's context).
class LevelEncoder {
public:
    LevelEncoder(const BlockFormat& f, int quality, int threads);
    ~LevelEncoder();
    BlockLevel codes(const uint8_t* codes, int w, int h, int nc);
    BlockLevel floats(const float* values, int w, int h, int nc);

private:
    BlockFormat f_;
    int quality_, threads_;
    std::unique_ptr<AstcCodec> astc_;
    AstcCodec& astc();
};

// The same for one level.
BlockLevel encode_level_codes(const BlockFormat& f, const uint8_t* codes, int w, int h, int nc, int quality,
                              int threads);
BlockLevel encode_level_floats(const BlockFormat& f, const float* values, int w, int h, int nc, int quality,
                               int threads);

// Decoded texels, f.channels() a texel (4 for ASTC; BC1 gives 4 with alpha
// 255), rows top first. Throws Error("", ...) when the bytes are not a
// whole level.
std::vector<uint8_t> decode_level_codes(const BlockFormat& f, const BlockLevel& level, int threads);
std::vector<float> decode_level_floats(const BlockFormat& f, const BlockLevel& level, int threads);

// The channels decode_level_* gives a texel.
int decoded_channels(const BlockFormat& f);

}  // namespace texkit
