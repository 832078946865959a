// A level in GPU blocks, and back (blocks.h).
#include "texkit/gpu/blocks.h"

#include "texkit/core/error.h"
#include "texkit/core/parallel.h"
#include "texkit/gpu/astc.h"
#include "texkit/gpu/bc6h.h"
#include "texkit/gpu/bc7.h"
#include "texkit/gpu/bcn.h"

#include <algorithm>
#include <cstring>

namespace texkit {

namespace {

// A 4x4 block's texels from the level, nc channels a texel into out_nc
// (missing colour channels 0, missing alpha `opaque`), the edges repeated.
template <class T>
void gather(const T* src, int w, int h, int nc, int bx, int by, int out_nc, T opaque, T* out) {
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const int sx = std::min(bx * 4 + x, w - 1), sy = std::min(by * 4 + y, h - 1);
            const T* p = src + (size_t(sy) * size_t(w) + size_t(sx)) * size_t(nc);
            T* o = out + size_t(4 * y + x) * size_t(out_nc);
            for (int c = 0; c < out_nc; ++c)
                o[c] = c < nc ? p[c] : (c == 3 ? opaque : T(0));
        }
}

template <class T>
void scatter(const T* block, int block_nc, int w, int h, int bx, int by, T* dst) {
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const int dx = bx * 4 + x, dy = by * 4 + y;
            if (dx < w && dy < h)
                std::memcpy(dst + (size_t(dy) * size_t(w) + size_t(dx)) * size_t(block_nc),
                            block + size_t(4 * y + x) * size_t(block_nc), sizeof(T) * size_t(block_nc));
        }
}

// RGBA of the level for libastcenc (4 a texel).
template <class T>
std::vector<T> rgba_of(const T* src, int w, int h, int nc, T opaque) {
    std::vector<T> out(size_t(w) * size_t(h) * 4);
    for (size_t i = 0; i < size_t(w) * size_t(h); ++i)
        for (int c = 0; c < 4; ++c)
            out[4 * i + size_t(c)] = c < nc ? src[i * size_t(nc) + size_t(c)] : (c == 3 ? opaque : T(0));
    return out;
}

void refuse_hdr_mismatch(const BlockFormat& f, bool floats) {
    const bool half = f.holds_halves();
    if (half != floats)
        throw Error("", f.word() + (half ? " holds half floats, not 8-bit codes" : " holds 8-bit codes, not floats"));
}

// Runs block(bx, by, out) for every block of the level in parallel.
// Runs block(bx, by, offset) for every block of a w x h level, offset its
// first byte in the level's blocks, a row of blocks a task.
template <class Block>
void for_each_block(const BlockFormat& f, int w, int h, int threads, Block block) {
    const int bw = f.blocks_x(w), bh = f.blocks_y(h);
    parallel_for(
        0, bh,
        [&](int64_t by) {
            for (int bx = 0; bx < bw; ++bx)
                block(bx, int(by), (size_t(by) * size_t(bw) + size_t(bx)) * size_t(f.block_bytes()));
        },
        parallel_options(threads));
}

// The level's blocks, block(bx, by, out) encoding each into out.
template <class Block>
BlockLevel each_block(const BlockFormat& f, int w, int h, int threads, Block block) {
    BlockLevel level{w, h, std::vector<uint8_t>(f.level_bytes(w, h))};
    for_each_block(f, w, h, threads, [&](int bx, int by, size_t at) { block(bx, by, &level.bytes[at]); });
    return level;
}

void check_level(const BlockFormat& f, const BlockLevel& level) {
    if (level.width < 1 || level.height < 1 || level.bytes.size() != f.level_bytes(level.width, level.height))
        throw Error("", "a " + f.word() + " level of " + std::to_string(level.width) + "x" +
                            std::to_string(level.height) + " needs " +
                            std::to_string(f.level_bytes(std::max(level.width, 1), std::max(level.height, 1))) +
                            " bytes of blocks, not " + std::to_string(level.bytes.size()));
}

}  // namespace

int decoded_channels(const BlockFormat& f) {
    switch (f.codec) {
    case BlockCodec::Bc4: return 1;
    case BlockCodec::Bc5: return 2;
    case BlockCodec::Bc6h: return 3;
    default: return 4;
    }
}

LevelEncoder::LevelEncoder(const BlockFormat& f, int quality, int threads)
    : f_(f), quality_(quality), threads_(threads) {}

LevelEncoder::~LevelEncoder() = default;

AstcCodec& LevelEncoder::astc() {
    if (!astc_)
        astc_ = std::make_unique<AstcCodec>(f_, threads_, false);
    return *astc_;
}

BlockLevel LevelEncoder::codes(const uint8_t* codes, int w, int h, int nc) {
    const BlockFormat& f = f_;
    refuse_hdr_mismatch(f, false);
    if (f.codec == BlockCodec::Astc)
        return {w, h, astc().encode(rgba_of<uint8_t>(codes, w, h, nc, 255).data(), nullptr, w, h)};
    const int bnc = decoded_channels(f);
    const Bc7Options bc7{quality_};
    const int quality = quality_;
    return each_block(f, w, h, threads_, [&](int bx, int by, uint8_t* out) {
        uint8_t texels[64];
        gather<uint8_t>(codes, w, h, nc, bx, by, bnc, 255, texels);
        switch (f.codec) {
        case BlockCodec::Bc1: encode_bc1_block(texels, out, quality); break;
        case BlockCodec::Bc3: encode_bc3_block(texels, out, quality); break;
        case BlockCodec::Bc4: encode_bc4_block(texels, out, quality); break;
        case BlockCodec::Bc5: encode_bc5_block(texels, out, quality); break;
        case BlockCodec::Bc7: encode_bc7_block(texels, out, bc7); break;
        default: throw Error("", f.word() + " holds half floats, not 8-bit codes");
        }
    });
}

BlockLevel LevelEncoder::floats(const float* values, int w, int h, int nc) {
    const BlockFormat& f = f_;
    refuse_hdr_mismatch(f, true);
    if (f.codec == BlockCodec::Astc)
        return {w, h, astc().encode(nullptr, rgba_of<float>(values, w, h, nc, 1.0f).data(), w, h)};
    const Bc6hOptions options{quality_};
    return each_block(f, w, h, threads_, [&](int bx, int by, uint8_t* out) {
        float texels[48];
        gather<float>(values, w, h, nc, bx, by, 3, 1.0f, texels);
        encode_bc6h_block(texels, out, options);
    });
}

BlockLevel encode_level_codes(const BlockFormat& f, const uint8_t* codes, int w, int h, int nc, int quality,
                              int threads) {
    return LevelEncoder(f, quality, threads).codes(codes, w, h, nc);
}

BlockLevel encode_level_floats(const BlockFormat& f, const float* values, int w, int h, int nc, int quality,
                               int threads) {
    return LevelEncoder(f, quality, threads).floats(values, w, h, nc);
}

std::vector<uint8_t> decode_level_codes(const BlockFormat& f, const BlockLevel& level, int threads) {
    refuse_hdr_mismatch(f, false);
    check_level(f, level);
    const int w = level.width, h = level.height, bnc = decoded_channels(f);
    std::vector<uint8_t> out(size_t(w) * size_t(h) * size_t(bnc));
    if (f.codec == BlockCodec::Astc) {
        astc_decode(f, level.bytes.data(), level.bytes.size(), w, h, out.data(), nullptr, threads);
        return out;
    }
    for_each_block(f, w, h, threads, [&](int bx, int by, size_t at) {
        const uint8_t* in = &level.bytes[at];
        uint8_t texels[64];
        switch (f.codec) {
        case BlockCodec::Bc1: decode_bc1_block(in, texels); break;
        case BlockCodec::Bc3: decode_bc3_block(in, texels); break;
        case BlockCodec::Bc4: decode_bc4_block(in, texels); break;
        case BlockCodec::Bc5: decode_bc5_block(in, texels); break;
        case BlockCodec::Bc7: decode_bc7_block(in, texels); break;
        default: throw Error("", f.word() + " holds half floats, not 8-bit codes");
        }
        scatter<uint8_t>(texels, bnc, w, h, bx, by, out.data());
    });
    return out;
}

std::vector<float> decode_level_floats(const BlockFormat& f, const BlockLevel& level, int threads) {
    refuse_hdr_mismatch(f, true);
    check_level(f, level);
    const int w = level.width, h = level.height;
    std::vector<float> out(size_t(w) * size_t(h) * size_t(decoded_channels(f)));
    if (f.codec == BlockCodec::Astc) {
        astc_decode(f, level.bytes.data(), level.bytes.size(), w, h, nullptr, out.data(), threads);
        return out;
    }
    for_each_block(f, w, h, threads, [&](int bx, int by, size_t at) {
        float texels[48];
        decode_bc6h_block(&level.bytes[at], texels);
        scatter<float>(texels, 3, w, h, bx, by, out.data());
    });
    return out;
}

}  // namespace texkit
