// The separable filter family, and resampling at any ratio.
//
// Each filter is a 1-D kernel f(x) with a support radius r (f = 0 for |x| > r),
// in units of the texel spacing of whichever image is coarser. Resampling from
// n_in to n_out texels along one axis maps output texel i to the centre
//     c = (i + 0.5) * n_in / n_out - 0.5          (in input texel units)
// so that every level covers the same [0,1] texture space with no half-texel
// shift, whatever the sizes. When minifying (n_in > n_out) the kernel is
// stretched by the ratio n_in / n_out; when magnifying it is used as is. The
// weights of each output texel are normalised to sum to one. The box filter is
// integrated exactly (each input texel weighs by its overlap with the box), so
// a box minification by 2 is the exact 2x2 average.
//
//   filter       radius  notes
//   box          0.5     exact area average
//   triangle     1       tent, bilinear
//   gaussian     1.5     sigma 0.5 (in coarse texels), truncated at 3 sigma
//   mitchell     2       Mitchell-Netravali B = C = 1/3 (the default)
//   catmull-rom  2       B = 0, C = 1/2, interpolating, sharper
//   lanczos3     3       windowed sinc
//   kaiser       3       Kaiser-windowed sinc, alpha 4 (NVIDIA's kaiser)
#pragma once

#include "texkit/core/image.h"
#include "texkit/core/rows.h"
#include "texkit/imaging/wrap.h"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace texkit {

enum class FilterKind { Box, Triangle, Gaussian, Mitchell, CatmullRom, Lanczos3, Kaiser };
inline constexpr Word<FilterKind> kFilterWords[] = {
    {FilterKind::Box, "box"},           {FilterKind::Triangle, "triangle"},
    {FilterKind::Gaussian, "gaussian"}, {FilterKind::Mitchell, "mitchell"},
    {FilterKind::CatmullRom, "catmull-rom"}, {FilterKind::Lanczos3, "lanczos3"},
    {FilterKind::Kaiser, "kaiser"}};

constexpr FilterKind kDefaultFilter = FilterKind::Mitchell;

FilterKind parse_filter(std::string_view word);  // throws UsageError
// Whether the kernel has negative lobes (mitchell, catmull-rom, lanczos3,
// kaiser): it rings, and below zero next to bright texels.
bool has_negative_lobes(FilterKind f);
const char* to_string(FilterKind f);
const char* filter_words();  // "box, triangle, ..." for --help

float filter_radius(FilterKind f);
float filter_eval(FilterKind f, float x);  // unnormalised kernel value

// Weights for resampling one axis from n_in to n_out texels.
struct AxisWeights {
    // For output texel i, taps are [offset[i], offset[i+1]) into index/weight.
    std::vector<int> offset;
    std::vector<int> index;    // input texel index, already wrapped (>= 0)
    std::vector<float> weight; // normalised: the taps of one output sum to 1
                               // (taps of black texels are dropped, but their
                               // weight still counted in the normalisation)
    int taps(int i) const { return offset[i + 1] - offset[i]; }
    bool box_halving = false;  // box, n_in = 2 n_out: texel i is (2i + 2i+1) / 2
};

AxisWeights axis_weights(FilterKind f, int n_in, int n_out, Wrap wrap);
// The same with the index of input texel k (any integer) given by index_of,
// -1 for black: the wrap above is index_of = wrap_index(wrap, k, n_in).
// Repeated indices merge and the taps are in index order, as above.
AxisWeights axis_weights(FilterKind f, int n_in, int n_out, const std::function<int(int)>& index_of);

// Output row y of a separable resample from rows of in_width x nchannels
// floats (row(i) gives input row i): the vertical taps into tmp, a row of
// the input's width, then the horizontal taps, in tap order. A box halving
// of both axes sums as maketx does, 0.5 (0.5 (a + b) + 0.5 (c + d)) with
// a, b and c, d the pairs of each row, so that its levels agree to the bit.
void filter_row(const AxisWeights& wx, const AxisWeights& wy, int y, int in_width, int nchannels,
                const std::function<const float*(int)>& row, float* dst, std::vector<float>& tmp);

// Resamples img to w x h with filter f, honouring wrap modes at the borders.
// Deterministic: each output row is computed independently, so the result is
// the same whatever the thread count (threads <= 0: all cores).
Image resample(const Image& img, int w, int h, FilterKind f, WrapModes wrap,
               int threads = 0);
Image resample(const RowSource& src, int w, int h, FilterKind f, WrapModes wrap,
               int threads = 0);
// The same with the weights given: the output is wx's by wy's outputs, and
// their indices are src's columns and rows.
Image resample(const RowSource& src, const AxisWeights& wx, const AxisWeights& wy, int threads = 0);

// One tile of a UDIM set resampled with its neighbours' texels across its
// edges (issue 25): tile(dx, dy) is the tile dx to the right and dy down in
// memory order at the same level (tile(0, 0) itself), null where there is
// none. Where a
// neighbour exists the taps beyond the edge read it, so that the tiles of a
// set filter as one big texture would; where it is missing the tile's own
// wrap mode applies at that edge, and a tile with no neighbours resamples
// exactly as resample() does. Every tile has tile(0, 0)'s size and channels.
using TileAt = std::function<const RowSource*(int dx, int dy)>;
Image resample_across_tiles(const TileAt& tile, int w, int h, FilterKind f, WrapModes wrap, int threads = 0);

}  // namespace texkit
