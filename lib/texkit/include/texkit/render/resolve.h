// The resolve stage of the rendering pipeline: the sample buffer that the
// raster stage fills (n x n samples a pixel, with its z-buffer), and the
// pixels made of it.
//
//   beauty, normal, uv   the mean of a pixel's samples
//   depth                the nearest sample: a mean of depths across an edge
//                        is a depth where nothing is, a false shadow in a
//                        shadow map
//   miplevel             the mean of the textured samples only (-1: none)
#pragma once

#include "texkit/core/image.h"
#include "texkit/render/aov.h"

#include <Imath/ImathVec.h>

#include <memory>

namespace texkit {

// The sample buffer of one render: the AOV's channels and a z-buffer,
// cleared a band at a time by the band that draws there.
struct SampleBuffer {
    Image samples;  // width x height samples, the AOV's channels
    std::unique_ptr<float[]> z;
    float clear[4] = {0, 0, 0, 0};  // the background: scene colour, -1 levels, infinite depth

    // alpha_slot: a fourth channel after a beauty's RGB, for the coverage
    // (fill_coverage), so that the RGBA image needs no copy of its own.
    SampleBuffer(int width, int height, Aov aov, const Imath::V3f& background, bool alpha_slot = false);
    // Clears rows y0 .. y1 (inclusive) to the background and infinite depth.
    void clear_rows(int y0, int y1);
    float& depth(int x, int y) { return z[size_t(y) * size_t(samples.width) + size_t(x)]; }
};

// The pixels of n x n samples each, for the AOV.
Image resolve(Image samples, int n, Aov aov);

// One channel per sample: 1 where something was drawn (or everywhere, for
// an opaque background), else 0; resolved, a pixel's coverage.
Image sample_coverage(const SampleBuffer& buf, bool opaque, int threads = 0);
// RGB and a coverage of the same size as one RGBA image (A its alpha).
Image with_alpha(const Image& rgb, const Image& coverage, int threads = 0);
// The same in place, in a buffer made with its alpha slot: the samples'
// coverage into channel 3, which becomes the alpha (sample_coverage's values).
void fill_coverage(SampleBuffer& buf, bool opaque, int threads = 0);

// The miplevel AOV as a picture (for 8- and 16-bit files): each level its
// own colour, blended between levels (0 blue, 1 cyan, 2 green, 3 yellow,
// 4 orange, 5 red, 6 magenta, 7 and up white), grey on surfaces drawn
// without a colour texture, black where nothing was drawn: the classic
// picture of Williams' selection. With legend, a band along the bottom
// left shows each level's colour and number (and the grey, marked x).
Image miplevel_heatmap(const Image& lod, bool legend = false);

}  // namespace texkit
