// The in-memory image: 32-bit float, linear light, N interleaved channels.
//
// Rows are stored in file order: row 0 is the TOP row of the picture, as every
// image file stores it. Texture space (texspace.h) counts t from the bottom, so
// texel (i, j) of texture space lives in memory row (height - 1 - j). Only
// texspace.h and the sampler make that flip; everything else thinks in rows.
//
// Colour is linear (converted at the file boundary by color.h) unless the image
// is data (heights, normals, masks). When alpha_channel >= 0 the colour
// channels are premultiplied by alpha while in memory ("associated" alpha);
// imageio.h converts at the file boundary as the format expects.
#pragma once

#include "texkit/core/words.h"

#include "texkit/core/spec.h"

#include <cstddef>
#include <memory>
#include <utility>
#include <string>
#include <vector>

namespace texkit {

// An allocator that leaves new floats uninitialised (default-initialised)
// instead of zeroing them, so a large image that is about to be written row
// by row does not touch all of its memory at once.
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
    template <typename U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    using std::allocator<T>::allocator;
    template <typename U>
    void construct(U* p) noexcept {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

using PixelBuffer = std::vector<float, DefaultInitAllocator<float>>;

struct Image {
    int width = 0;
    int height = 0;
    int nchannels = 0;
    PixelBuffer pixels;                     // width * height * nchannels
    std::vector<std::string> channelnames;  // one per channel
    int alpha_channel = -1;                 // -1: no alpha
    ParamValueList metadata;          // attributes carried along

    Image() = default;
    Image(int w, int h, int c) { reset(w, h, c); }

    // Resizes to w x h x c, zero-filled, with default channel names R,G,B,A.
    void reset(int w, int h, int c);
    // Like Image(w, h, c), but the pixels are left uninitialised: for
    // outputs that are about to be written whole.
    static Image uninitialized(int w, int h, int c);

    size_t npixels() const { return size_t(width) * size_t(height); }
    size_t nvalues() const { return npixels() * size_t(nchannels); }
    bool empty() const { return width == 0 || height == 0; }

    float* row(int y) { return pixels.data() + size_t(y) * width * nchannels; }
    const float* row(int y) const {
        return pixels.data() + size_t(y) * width * nchannels;
    }
    float* at(int x, int y) { return row(y) + size_t(x) * nchannels; }
    const float* at(int x, int y) const { return row(y) + size_t(x) * nchannels; }

    // Copies channel names, alpha index and metadata (not pixels) from other.
    void copy_layout_from(const Image& other);
};

// Default channel names for c channels: Y, YA, RGB, RGBA, then R,G,B,A,4,5...
std::vector<std::string> default_channel_names(int c);

// Multiplies (premultiply) or divides (unpremultiply) the colour channels by
// alpha. Dividing by an alpha of 0 leaves the colour as it is (it is 0 anyway
// for a well-formed associated image). No-op without alpha.
void premultiply(Image& img);
void unpremultiply(Image& img);

}  // namespace texkit

namespace texkit {

// Non-finite values (NaN, +-Inf) in an image: how many, and the first one in
// memory order (x, y in memory rows, c the channel).
struct NonFinite {
    size_t count = 0;
    int x = -1, y = -1, c = -1;
};
NonFinite find_nonfinite(const Image& img);

// Whether any value is below zero; every value below zero made zero (the
// count of them returned).
bool any_negative(const Image& img);
size_t clamp_at_zero(Image& img);

// The range of each channel: lo[c] <= every value of channel c <= hi[c].
// Empty: no bounds. A filter with negative lobes rings outside the range of
// what it filters (an HDR sun's black halo); clamp_to_range() puts a level
// back inside its source's (NaN is left as it is). Returns the count of
// values moved.
struct ChannelRange {
    std::vector<float> lo, hi;
    bool empty() const { return lo.empty(); }
};
ChannelRange channel_range(const Image& img);
size_t clamp_to_range(float* values, size_t count, int nchannels, const ChannelRange& range);
size_t clamp_to_range(Image& img, const ChannelRange& range);

enum class FixNan { None, Black, Box3 };
inline constexpr Word<FixNan> kFixNanWords[] = {
    {FixNan::None, "none"}, {FixNan::Black, "black"}, {FixNan::Box3, "box3"}};
FixNan parse_fixnan(const std::string& word);  // "none" | "black" | "box3"
const char* to_string(FixNan f);
// black: every non-finite value becomes 0. box3: it becomes the mean of the
// finite values of the same channel in its 3x3 neighbourhood (0 if none).
// Returns how many values were repaired.
size_t fix_nonfinite(Image& img, FixNan how);

}  // namespace texkit
