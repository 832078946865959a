// ASTC blocks through ARM's libastcenc (Debian libastcenc-dev, 4.2): LDR
// (8-bit codes, sRGB or linear) and HDR (linear half floats), any 2D block
// footprint, with the library's quality presets (blockformat.h). texkit
// calls the library on its own threads, one context a call: the same
// bytes whatever the thread count (each block is compressed alone).
#pragma once

#include "texkit/gpu/blockformat.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace texkit {

// One libastcenc context, kept for every level of a texture (making one
// costs more than encoding a small level): encode and decode take RGBA
// texels (4 a texel, rows top first), 8-bit codes for LDR, floats for HDR.
class AstcCodec {
public:
    AstcCodec(const BlockFormat& f, int threads, bool decode_only);
    ~AstcCodec();
    AstcCodec(const AstcCodec&) = delete;
    AstcCodec& operator=(const AstcCodec&) = delete;
    std::vector<uint8_t> encode(const uint8_t* rgba8, const float* rgba32, int w, int h);
    void decode(const uint8_t* blocks, size_t bytes, int w, int h, uint8_t* rgba8, float* rgba32);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The same, a context for one call (decoding a level).
// Decodes into rgba8 (LDR) or rgba32 (HDR), w x h x 4.
void astc_decode(const BlockFormat& f, const uint8_t* blocks, size_t bytes, int w, int h, uint8_t* rgba8,
                 float* rgba32, int threads);

}  // namespace texkit
