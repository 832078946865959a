// mipgen's detections, alpha coverage and artist's levels (mipgen_extras.cpp,
// issue 25). Private to mipgen.
#pragma once

#include "mipgen_steps.h"

#include <string>
#include <vector>

namespace texkit::mipgen_detail {

// Whether a run needs level 0 whole, as floats (not in its codes, nor as a
// cascade of bands): a detection, --alpha-coverage or --mipimage.
bool reads_whole_source(const MipgenOptions& o);

// maketx's detections, each said with -v: an alpha of 1 everywhere dropped
// (--opaque-detect), R = G = B made one channel and alpha
// (--monochrome-detect), one colour made a texture of the tile's size
// (--constant-color-detect). Exact: one texel off, one code, is no match.
// Returns what was found ("opaque", "monochrome", "constant").
std::vector<std::string> apply_detections(const MipgenOptions& o, MipgenSource& src, const Log& log);

// The fraction of texels whose alpha is above cutoff (0 without alpha), and
// the level's alpha (with its premultiplied colour) scaled so that it is
// coverage as nearly as the texels allow, once alpha is stored as type.
double alpha_coverage(const Image& img, float cutoff);
void scale_alpha_to_coverage(Image& img, double coverage, float cutoff, TypeDesc type);

// How a texture stores alpha: its type, 8-bit codes for GPU blocks.
inline TypeDesc stored_alpha_type(const MipgenOptions& o, const TextureWriteOptions& wo) {
    return o.encode.empty() ? wo.type : wo.blocks.holds_halves() ? TypeDesc::HALF : TypeDesc::UINT8;
}

// Every --mipimage, read as level 0 is (once: for -u's hash and as its
// level); level k (from 1) as the k-th of them, of its size and channels
// (else an Error naming the file).
std::vector<Image> read_mipimages(const MipgenOptions& o, const ColorConfig& config, bool data);
const Image& mipimage_level(const MipgenOptions& o, const std::vector<Image>& mipimages, size_t k, LevelSize size,
                            const RowSource& level0);

// The source's hash with every --mipimage's pixels, for -u.
std::string with_mipimages_hash(const std::vector<Image>& mipimages, const std::string& source_hash);

}  // namespace texkit::mipgen_detail
