#include "texkit/imaging/sampler.h"

#include "texkit/core/error.h"
#include "texkit/core/texspace.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace texkit {

SampleMode parse_samplemode(std::string_view word) {
    return parse_word(kSampleModeWords, word, "sample mode");
}

const char* to_string(SampleMode m) { return word_of(kSampleModeWords, m); }

float williams_rho(const Footprint& fp, int width, int height) {
    // (sqrt of the sum, not hypot: texel-scale values never overflow a
    // float's square, and hypot's care costs a third of a lookup.)
    const float ax = fp.dsdx * float(width), ay = fp.dtdx * float(height);
    const float bx = fp.dsdy * float(width), by = fp.dtdy * float(height);
    const float a = std::sqrt(ax * ax + ay * ay), b = std::sqrt(bx * bx + by * by);
    return std::max(a, b);
}

float williams_lod(const Footprint& fp, int width, int height) {
    return std::log2(williams_rho(fp, width, height));
}

namespace {

// floor(v) as an int, for any float: NaN and values past the int range (a
// texture coordinate divided by a q near 0) land far outside, where every
// wrap mode still gives a texel.
inline int floor_to_int(float v) {
    if (!(v > -1.0e9f))
        return -1000000000;
    if (v > 1.0e9f)
        return 1000000000;
    return int(std::floor(v));
}

}  // namespace

void sample_nearest(const Image& level, float s, float t, WrapModes wrap, float* out) {
    const int nc = level.nchannels;
    int x = wrap_index(wrap.s, floor_to_int(s * float(level.width)), level.width);
    int y = wrap_index(wrap.t, floor_to_int((1.0f - t) * float(level.height)), level.height);
    if (x < 0 || y < 0) {
        std::fill(out, out + nc, 0.0f);
        return;
    }
    std::copy(level.at(x, y), level.at(x, y) + nc, out);
}

void sample_bilinear(const Image& level, float s, float t, WrapModes wrap, float* out) {
    const int nc = level.nchannels;
    // Periodic: bring the coordinate into [0, 1) first (exact in float), so
    // that the taps need no integer division but at the seam.
    if (wrap.s == Wrap::Periodic && std::isfinite(s))
        s -= std::floor(s);
    if (wrap.t == Wrap::Periodic && std::isfinite(t))
        t -= std::floor(t);
    float fx, fy;
    st_to_texel(s, t, level.width, level.height, fx, fy);
    if (fx >= 0.0f && fy >= 0.0f && fx < float(level.width - 1) && fy < float(level.height - 1)) {
        // All four taps inside: no wrapping, no tests.
        const int x = int(fx), y = int(fy);
        const float ax = fx - float(x), ay = fy - float(y);
        const float* a = level.at(x, y);
        const float* c = level.at(x, y + 1);
        blend_corners(a, a + nc, c, c + nc, ax, ay, nc, out);
        return;
    }
    const int x0 = floor_to_int(fx), y0 = floor_to_int(fy);
    const float ax = std::isfinite(fx) ? fx - std::floor(fx) : 0.0f;
    const float ay = std::isfinite(fy) ? fy - std::floor(fy) : 0.0f;
    const int xs[2] = {wrap_index(wrap.s, x0, level.width), wrap_index(wrap.s, x0 + 1, level.width)};
    const int ys[2] = {wrap_index(wrap.t, y0, level.height), wrap_index(wrap.t, y0 + 1, level.height)};
    const float wx[2] = {1.0f - ax, ax}, wy[2] = {1.0f - ay, ay};
    std::fill(out, out + nc, 0.0f);
    for (int j = 0; j < 2; ++j) {
        if (ys[j] < 0)
            continue;
        for (int i = 0; i < 2; ++i) {
            if (xs[i] < 0)
                continue;
            const float w = wx[i] * wy[j];
            const float* p = level.at(xs[i], ys[j]);
            for (int c = 0; c < nc; ++c)
                out[c] += w * p[c];
        }
    }
}

namespace {

void trilinear_at(const Pyramid& pyr, float s, float t, float lod, WrapModes wrap,
                  float* out, float* tmp) {
    const int nc = pyr[0].nchannels;
    const int last = int(pyr.size()) - 1;
    lod = std::clamp(std::isnan(lod) ? 0.0f : lod, 0.0f, float(last));  // NaN footprints: level 0
    const int l0 = std::min(int(std::floor(lod)), last);
    const float f = lod - float(l0);
    sample_bilinear(pyr[l0], s, t, wrap, out);
    if (f > 0.0f && l0 < last) {
        sample_bilinear(pyr[l0 + 1], s, t, wrap, tmp);
        for (int c = 0; c < nc; ++c)
            out[c] = out[c] * (1.0f - f) + tmp[c] * f;
    }
}

}  // namespace

float sample(const Pyramid& pyr, float s, float t, const Footprint& fp,
             const SampleOptions& opts, float* out) {
    if (pyr.empty())
        throw Error("", "sampling an empty pyramid");
    const Image& base = pyr[0];
    const int nc = base.nchannels;
    const int last = int(pyr.size()) - 1;
    // Scratch for two pixels: on the stack for the usual channel counts
    // (this runs once per rendered pixel), on the heap beyond.
    float stack[32];
    std::vector<float> heap;
    float* tmp = stack;
    if (nc > 16) {
        heap.resize(size_t(nc) * 2);
        tmp = heap.data();
    }
    switch (opts.mode) {
    case SampleMode::Nearest:
        sample_nearest(base, s, t, opts.wrap, out);
        return 0.0f;
    case SampleMode::Bilinear:
        sample_bilinear(base, s, t, opts.wrap, out);
        return 0.0f;
    case SampleMode::Trilinear: {
        const float raw = williams_lod(fp, base.width, base.height) + opts.lod_bias;
        float lod = std::clamp(std::isnan(raw) ? 0.0f : raw, 0.0f,
                               float(last));
        trilinear_at(pyr, s, t, lod, opts.wrap, out, tmp);
        return lod;
    }
    case SampleMode::Anisotropic: {
        const float W = float(base.width), H = float(base.height);
        const float lx = std::hypot(fp.dsdx * W, fp.dtdx * H);
        const float ly = std::hypot(fp.dsdy * W, fp.dtdy * H);
        float major = std::max(lx, ly), minor = std::min(lx, ly);
        const float ms = lx >= ly ? fp.dsdx : fp.dsdy;  // major axis, in s,t
        const float mt = lx >= ly ? fp.dtdx : fp.dtdy;
        int n = 1;
        const float ratio = minor > 0.0f ? major / minor : major > 0.0f ? HUGE_VALF : 1.0f;
        // (Compared as a float first: a huge or NaN ratio must not reach int.)
        if (ratio >= float(opts.max_aniso))
            n = opts.max_aniso;
        else if (ratio > 1.0f)
            n = int(std::ceil(ratio - 1e-3f));
        n = std::clamp(n, 1, std::max(1, opts.max_aniso));
        float lod = std::log2(std::max(major / float(n), minor)) + opts.lod_bias;
        lod = std::clamp(std::isfinite(lod) ? lod : 0.0f, 0.0f, float(last));
        std::fill(out, out + nc, 0.0f);
        float* probe = tmp;
        float* scratch = tmp + nc;
        for (int i = 0; i < n; ++i) {
            const float u = (float(i) + 0.5f) / float(n) - 0.5f;
            trilinear_at(pyr, s + u * ms, t + u * mt, lod, opts.wrap, probe, scratch);
            for (int c = 0; c < nc; ++c)
                out[c] += probe[c];
        }
        for (int c = 0; c < nc; ++c)
            out[c] /= float(n);
        return lod;
    }
    }
    return 0.0f;
}

}  // namespace texkit
