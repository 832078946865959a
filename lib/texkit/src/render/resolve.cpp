#include "texkit/render/resolve.h"

#include "texkit/core/parallel.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace texkit {

SampleBuffer::SampleBuffer(int width, int height, Aov aov, const Imath::V3f& background, bool alpha_slot)
    // Uninitialised: each band clears its own rows, in parallel, before it
    // draws (one pass over the memory, not three).
    : samples(Image::uninitialized(width, height, aov_channels(aov) + (alpha_slot && aov == Aov::Beauty ? 1 : 0))),
      z(new float[size_t(width) * height]) {
    const int nc = samples.nchannels;
    if (nc == 3)
        samples.channelnames = {"R", "G", "B"};
    if (nc == 4)
        samples.channelnames = {"R", "G", "B", "A"};  // (the alpha once fill_coverage has made it)
    if (aov == Aov::Depth)
        samples.channelnames = {"Z"};
    else if (aov == Aov::Uv)
        samples.channelnames = {"s", "t"};
    else if (aov == Aov::MipLevel)
        samples.channelnames = {"Y"};
    samples.alpha_channel = -1;
    if (aov == Aov::Beauty)
        clear[0] = background.x, clear[1] = background.y, clear[2] = background.z;
    else if (aov == Aov::MipLevel)
        clear[0] = kLodNothing;
    else if (aov == Aov::Depth)
        clear[0] = std::numeric_limits<float>::infinity();  // nothing: as far as can be
}

void SampleBuffer::clear_rows(int y0, int y1) {
    const int W = samples.width, nc = samples.nchannels;
    std::fill(z.get() + size_t(y0) * W, z.get() + size_t(y1 + 1) * W, std::numeric_limits<float>::infinity());
    for (int y = y0; y <= y1; ++y)
        for (int x = 0; x < W; ++x)
            std::copy(clear, clear + nc, samples.at(x, y));
}

namespace {

// One pixel's value of one channel from its n x n samples.
float resolve_pixel(const Image& fine, int x, int y, int c, int ns, Aov aov) {
    double sum = 0, lsum = 0;
    int count = 0;
    float nearest = std::numeric_limits<float>::infinity();
    for (int j = 0; j < ns; ++j)
        for (int i = 0; i < ns; ++i) {
            const float v = fine.at(x * ns + i, y * ns + j)[c];
            sum += v;
            nearest = std::min(nearest, v);
            if (v >= 0)
                lsum += v, ++count;
        }
    if (aov == Aov::MipLevel)  // (the textured samples' mean; else a surface, else nothing)
        return count ? float(lsum / count) : nearest <= kLodUntextured ? kLodUntextured : kLodNothing;
    return aov == Aov::Depth ? nearest : float(sum / (ns * ns));
}

}  // namespace

Image resolve(Image fine, int ns, Aov aov) {
    if (ns == 1)
        return fine;
    Image out(fine.width / ns, fine.height / ns, fine.nchannels);
    out.channelnames = fine.channelnames;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < out.nchannels; ++c)
                out.at(x, y)[c] = resolve_pixel(fine, x, y, c, ns, aov);
    return out;
}

Image sample_coverage(const SampleBuffer& buf, bool opaque, int threads) {
    const Image& s = buf.samples;
    Image out = Image::uninitialized(s.width, s.height, 1);  // every value is written
    out.channelnames = {"A"};
    const size_t w = size_t(s.width);
    texkit::parallel_for_chunked(
        0, s.height, 0,
        [&](int64_t y0, int64_t y1) {
            for (size_t i = size_t(y0) * w; i < size_t(y1) * w; ++i)
                out.pixels[i] = opaque || buf.z[i] < std::numeric_limits<float>::infinity() ? 1.0f : 0.0f;
        },
        parallel_options(threads));
    return out;
}

void fill_coverage(SampleBuffer& buf, bool opaque, int threads) {
    Image& s = buf.samples;
    const size_t w = size_t(s.width);
    texkit::parallel_for_chunked(
        0, s.height, 0,
        [&](int64_t y0, int64_t y1) {
            for (size_t i = size_t(y0) * w; i < size_t(y1) * w; ++i)
                s.pixels[i * 4 + 3] = opaque || buf.z[i] < std::numeric_limits<float>::infinity() ? 1.0f : 0.0f;
        },
        parallel_options(threads));
    s.alpha_channel = 3;
}

Image with_alpha(const Image& rgb, const Image& coverage, int threads) {
    const int nc = rgb.nchannels;
    Image out = Image::uninitialized(rgb.width, rgb.height, nc + 1);  // every value is written
    const size_t w = size_t(rgb.width);
    texkit::parallel_for_chunked(
        0, rgb.height, 0,
        [&](int64_t y0, int64_t y1) {
            for (size_t i = size_t(y0) * w; i < size_t(y1) * w; ++i) {
                std::copy_n(&rgb.pixels[i * size_t(nc)], nc, &out.pixels[i * size_t(nc + 1)]);
                out.pixels[i * size_t(nc + 1) + size_t(nc)] = coverage.pixels[i];
            }
        },
        parallel_options(threads));
    out.channelnames = rgb.channelnames;
    out.channelnames.push_back("A");
    out.alpha_channel = nc;
    return out;
}

namespace {

constexpr float kLevelColours[8][3] = {{0, 0, 1},   {0, 1, 1}, {0, 1, 0}, {1, 1, 0},
                                       {1, 0.5f, 0}, {1, 0, 0}, {1, 0, 1}, {1, 1, 1}};
constexpr float kUntexturedGrey = 0.3f;

// Glyphs of 3 x 5 pixels (rows top down, bit 2 the left column): the
// digits, '+' and 'x'.
constexpr uint8_t kGlyphs[12][5] = {{7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7},
                                    {5, 5, 7, 1, 1}, {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1},
                                    {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}, {0, 2, 7, 2, 0}, {0, 5, 2, 5, 0}};

void fill_box(Image& img, int x0, int y0, int w, int h, const float* rgb) {
    for (int y = std::max(0, y0); y < std::min(img.height, y0 + h); ++y)
        for (int x = std::max(0, x0); x < std::min(img.width, x0 + w); ++x)
            std::copy(rgb, rgb + 3, img.at(x, y));
}

// Glyph g at (x0, y0), each of its pixels a square of `scale` pixels.
void draw_glyph(Image& img, int g, int x0, int y0, int scale, const float* rgb) {
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 3; ++c)
            if (kGlyphs[g][r] & (4 >> c))
                fill_box(img, x0 + c * scale, y0 + r * scale, scale, scale, rgb);
}

// The legend along the bottom left: a swatch per level, 0 to 7+, each with
// its number, and a grey one marked x for surfaces without a colour
// texture; on a black band, so that it reads on any picture.
void draw_legend(Image& img) {
    const int scale = std::max(1, img.height / 120), cell = 7 * scale, pad = scale;
    const int band_w = 9 * (cell + pad) + pad, band_h = cell + 2 * pad;
    if (img.width < band_w || img.height < 4 * band_h)
        return;  // (too small a picture for one)
    const float black[3] = {0, 0, 0}, white[3] = {1, 1, 1};
    const int y0 = img.height - band_h;
    fill_box(img, 0, y0, band_w, band_h, black);
    for (int k = 0; k < 9; ++k) {
        const float grey[3] = {kUntexturedGrey, kUntexturedGrey, kUntexturedGrey};
        const float* colour = k < 8 ? kLevelColours[k] : grey;
        const int x = pad + k * (cell + pad);
        fill_box(img, x, y0 + pad, cell, cell, colour);
        // The number in black on light swatches, white on dark ones.
        const float luma = 0.2126f * colour[0] + 0.7152f * colour[1] + 0.0722f * colour[2];
        const float* ink = luma > 0.4f ? black : white;
        const int gx = x + 2 * scale, gy = y0 + pad + scale;
        if (k == 7) {  // "7+" in the width of one: 7 and a small plus
            draw_glyph(img, 7, gx - scale, gy, scale, ink);
            fill_box(img, gx + 2 * scale + scale / 2, gy + 2 * scale, std::max(1, scale), std::max(1, scale), ink);
        } else {
            draw_glyph(img, k < 7 ? k : 11, gx, gy, scale, ink);
        }
    }
}

}  // namespace

Image miplevel_heatmap(const Image& lod, bool legend) {
    Image out(lod.width, lod.height, 3);
    for (size_t i = 0; i < lod.npixels(); ++i) {
        const float l = lod.pixels[i * size_t(lod.nchannels)];
        float* p = &out.pixels[3 * i];
        if (!(l >= 0)) {
            p[0] = p[1] = p[2] = l <= kLodUntextured ? kUntexturedGrey : 0.0f;
            continue;
        }
        const float c = std::min(l, 7.0f);
        const int a = int(c), b = std::min(a + 1, 7);
        const float f = c - float(a);
        for (int k = 0; k < 3; ++k)
            p[k] = kLevelColours[a][k] * (1 - f) + kLevelColours[b][k] * f;
    }
    if (legend)
        draw_legend(out);
    return out;
}

}  // namespace texkit
