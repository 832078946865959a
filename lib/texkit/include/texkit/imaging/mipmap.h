// Williams' MIP pyramid (chapter 12.3).
//
// Level 0 is the full-resolution image (the chapter's level i = 1). Each next
// level is ROUND_DOWN half size, max(1, w/2) x max(1, h/2), down to 1x1, as
// OpenEXR's MIPMAP_LEVELS with ROUND_DOWN. Every level covers the same
// [0,1]^2 texture space (filter.h maps texel centres through texture space),
// so non-power-of-two sizes carry no half-texel shift.
//
// Two ways to build the levels:
//   previous  each level is filtered from the one above: Williams' pyramid,
//             the cheapest; errors of a sharp filter compound a little.
//   level0    each level is filtered directly from level 0 with the kernel
//             stretched by 2^k: the best quality, more work per level.
//
// Wrap modes while filtering: periodic and mirror filter across the edge as
// the texture repeats; clamp extends the edge texels; and black filters like
// clamp too. The black beyond the edge is the lookup's business (sampler.h
// returns it): a level must stand for the texture inside [0,1]^2, and
// filtering black in would darken every border of every coarser level (and
// tilt the border normals of a normal map). maketx does the same.
//
// Colour levels are filtered in linear light with alpha premultiplied (the
// caller converts; see imageio.h). Normal maps (normal_map) are decoded from
// RGB = N/2 + 1/2, filtered as vectors and renormalised at every level.
#pragma once

#include "texkit/imaging/filter.h"
#include "texkit/core/image.h"
#include "texkit/imaging/wrap.h"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace texkit {

enum class MipSource { Previous, Level0 };
inline constexpr Word<MipSource> kMipSourceWords[] = {{MipSource::Previous, "previous"},
                                                      {MipSource::Level0, "level0"}};
MipSource parse_mipsource(std::string_view word);  // "previous" | "level0"
const char* to_string(MipSource m);

struct LevelSize {
    int width, height;
    bool operator==(const LevelSize& o) const {
        return width == o.width && height == o.height;
    }
};

// The wrap modes the filters use for a texture's wrap modes (black -> clamp).
WrapModes filter_wrap(WrapModes texture_wrap);

// Sizes of every level, level 0 first, ending at 1x1.
std::vector<LevelSize> level_sizes(int width, int height);

struct MipOptions {
    FilterKind filter = kDefaultFilter;
    MipSource source = MipSource::Previous;
    WrapModes wrap;
    bool normal_map = false;
    // Clamp every level at zero (levels >= 1; normal maps are renormalised
    // instead): for sources with no negative value, whose levels a kernel
    // with negative lobes would ring below zero (an HDR sun's black halo).
    bool nonnegative = false;
    int threads = 0;
    std::string to_string() const;  // "filter=mitchell source=previous ..."
    bool operator==(const MipOptions& o) const;
};

using Pyramid = std::vector<Image>;

// Builds all levels from level0 (which becomes levels[0]). progress, if set,
// is called after each level with (levels done, levels total).
Pyramid build_pyramid(Image level0, const MipOptions& opts,
                      const std::function<void(int, int)>& progress = {});

// Builds levels 1..n-1 from a level 0 that is only read (rows.h), so that
// level 0 can stay in its file's own codes. Level 0 is not renormalised.
std::vector<Image> build_levels(const RowSource& level0, const MipOptions& opts,
                                const std::function<void(int, int)>& progress = {});

// Renormalises encoded normals (RGB = N/2 + 1/2) of one image in place.
void renormalize_encoded_normals(Image& img);

}  // namespace texkit
