// The draw stage of the rendering pipeline: one rasteriser loop for every
// pass, with the depth test inside it and the shading behind one interface
// (tinyrenderer's rasterize(clip, IShader, framebuffer); STYLE.md item 17).
//
//   draw_bins(bins, shader, buffer)
//     every band of bin_triangles' bins (raster.h), in parallel, each
//     drawing its triangles in their order:
//       coverage (rasterize_rows) -> depth test -> FragmentBatch -> shader.shade
//
//   pass                        shader                     writes
//   render_scene (texrender)    FrameShader (shading.h:    the AOV's values
//                               a FragmentShader's)
//   render_depth (shadowbake)   DepthShader (below)        eye depth: no colour
//
// The depth test: a sample's window depth is affine in screen space (the
// screen barycentrics, not the perspective weights); the sample passes
// where that depth, as a float, is less than the z-buffer's (so of equal
// depths the first drawn stays), and the z-buffer takes it. The samples
// that pass go to the shader in batches of the shader's size, each batch
// all of one triangle (its samples are distinct, so batching changes no
// value): simd::kLanes for a shader that interpolates lanes together, 1
// for one whose work per sample is a few operations (batching would cost
// it more than it saves).
//
// A shader is any type with
//   static constexpr int kBatch;      its batch size (1 .. simd::kLanes)
//   const TriangleSetup& setup(uint32_t i) const;
//       triangle i's edges and window depths (i: as the bins number it)
//   void shade(uint32_t i, const FragmentBatchOf<kBatch>& batch, FragmentCounts& counts) const;
//       the values of batch's samples of triangle i (each nearer than
//       anything drawn there before it) into batch.px[k], the sample
//       buffer's channels; counts.textured for those it textures (the loop
//       counts the fragments)
// and is a template parameter, not a virtual call: the loop is hot.
// A shader with kAlphaTest also has
//   bool tests_alpha(uint32_t i) const;   whether triangle i is alpha-tested
//   bool shade_tested(uint32_t i, const double* l, float* px, FragmentCounts& counts) const;
//       one sample: false (px untouched) where its texture's alpha fails
// and an alpha-tested triangle's samples are shaded one at a time before
// the depth is written: a sample that fails leaves the buffer as it was.
#pragma once

#include "texkit/core/simd.h"
#include "texkit/render/raster.h"
#include "texkit/render/resolve.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <vector>

namespace texkit {

// Up to N samples of one triangle that passed the depth test: their screen
// barycentrics and where each one's value goes.
template <int N>
struct FragmentBatchOf {
    static_assert(N >= 1 && N <= simd::kLanes, "a batch is 1 to simd::kLanes samples");
    int n = 0;
    double l[N][3];
    float* px[N];
    bool full() const { return n == N; }
    void add(const double* lambda, float* out) {
        l[n][0] = lambda[0], l[n][1] = lambda[1], l[n][2] = lambda[2];
        px[n++] = out;
    }
};
using FragmentBatch = FragmentBatchOf<simd::kLanes>;

// Counts for RenderStats: the samples that passed the depth test, and of
// those the ones textured.
struct FragmentCounts {
    long long fragments = 0, textured = 0;
};

struct DrawOptions {
    int threads = 0;  // for_each_band's (0: all)
    // Each band clears its rows of the buffer (SampleBuffer::clear_rows)
    // before it draws them: one pass over the memory. False where the
    // buffer is cleared already and the bins are one chunk of a pass's
    // triangles (render_depth).
    bool clear = true;
    // Called as each band is done, from the thread that drew it (null: not).
    std::function<void(int y0, int y1, const FragmentCounts&)> band_done;
};

// The triangles of one band, rows y0 .. y1, into buf: the one rasteriser
// loop (above). Flattened: the coverage loop, the depth test and an inline
// shader's work in one function, whatever the shader's linkage. (GCC would
// otherwise call rasterize_rows out of line for a shader declared in a
// header and reload the loop's state from memory at every sample: the
// bands of shadowbake's depth pass took 4% more instructions than the two
// loops this one replaces; flattened, 7% fewer.)
// Whether a shader says kAlphaTest = true (none need say false).
template <class S, class = void>
struct alpha_tests : std::false_type {};
template <class S>
struct alpha_tests<S, std::void_t<decltype(S::kAlphaTest)>> : std::bool_constant<S::kAlphaTest> {};

#if defined(__GNUC__)
#define TEXKIT_DRAW_FLATTEN __attribute__((flatten))
#else
#define TEXKIT_DRAW_FLATTEN
#endif
template <class Shader>
TEXKIT_DRAW_FLATTEN void draw_band(const std::vector<uint32_t>& triangles, int y0, int y1, const Shader& shader,
                                   SampleBuffer& buf, FragmentCounts& counts) {
    using Batch = FragmentBatchOf<Shader::kBatch>;
    for (const uint32_t i : triangles) {
        const TriangleSetup& t = shader.setup(i);
        if constexpr (alpha_tests<Shader>::value) {
            if (shader.tests_alpha(i)) {
                rasterize_rows(t, y0, y1, [&](int x, int y, const double* l) {
                    const double z = l[0] * t.z[0] + l[1] * t.z[1] + l[2] * t.z[2];
                    float& zb = buf.depth(x, y);
                    if (float(z) < zb && shader.shade_tested(i, l, buf.samples.at(x, y), counts)) {
                        zb = float(z);
                        ++counts.fragments;
                    }
                });
                continue;
            }
        }
        Batch batch;
        rasterize_rows(t, y0, y1, [&](int x, int y, const double* l) {
            const double z = l[0] * t.z[0] + l[1] * t.z[1] + l[2] * t.z[2];
            float& zb = buf.depth(x, y);
            if (!(float(z) < zb))
                return;
            zb = float(z);
            if constexpr (Shader::kBatch == 1) {  // (a batch of its own, in registers)
                Batch one;
                one.add(l, buf.samples.at(x, y));
                shader.shade(i, one, counts);
                ++counts.fragments;
            } else {
                batch.add(l, buf.samples.at(x, y));
                if (batch.full()) {
                    shader.shade(i, batch, counts);
                    counts.fragments += batch.n;
                    batch.n = 0;
                }
            }
        });
        if (Shader::kBatch > 1 && batch.n > 0) {
            shader.shade(i, batch, counts);
            counts.fragments += batch.n;
        }
    }
}

// Every band of bins into buf, in parallel; the image is the same whatever
// the thread count. Returns the counts of all bands.
template <class Shader>
FragmentCounts draw_bins(const Bins& bins, const Shader& shader, SampleBuffer& buf, const DrawOptions& opts = {}) {
    std::atomic<long long> fragments{0}, textured{0};
    for_each_band(bins, opts.threads, [&](int band) {
        const int y0 = bins.first_row(band), y1 = bins.last_row(band);
        if (opts.clear)
            buf.clear_rows(y0, y1);
        FragmentCounts counts;
        draw_band(bins.band[size_t(band)], y0, y1, shader, buf, counts);
        fragments += counts.fragments;
        textured += counts.textured;
        if (opts.band_done)
            opts.band_done(y0, y1, counts);
    });
    return {fragments, textured};
}

// A triangle of the depth-only pass: its edges and its corners' distances
// along the view axis.
struct DepthTriangle {
    TriangleSetup setup;
    std::array<float, 3> eye_depth{};
};

// The depth-only pass's shader (shadow maps): a sample's value (one
// channel) is its eye depth, interpolated perspective-correctly. One sample
// at a time: its whole work is a few multiplications and divisions.
struct DepthShader {
    static constexpr int kBatch = 1;
    const std::vector<DepthTriangle>& triangles;

    const TriangleSetup& setup(uint32_t i) const { return triangles[i].setup; }
    void shade(uint32_t i, const FragmentBatchOf<1>& batch, FragmentCounts&) const {
        const DepthTriangle& d = triangles[i];
        const std::array<double, 3> w = PerspectiveInterpolator(d.setup, batch.l[0]).weights();
        batch.px[0][0] = float(double(d.eye_depth[0]) * w[0] + double(d.eye_depth[1]) * w[1] +
                               double(d.eye_depth[2]) * w[2]);
    }
};

}  // namespace texkit
