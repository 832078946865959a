#include "texkit/imaging/sampler.h"

#include "texkit/core/error.h"
#include "texkit/core/texspace.h"

#include "ewa.h"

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

// Scratch for two pixels of nc channels: on the stack for the usual
// channel counts (a lookup runs once per rendered pixel), on the heap
// beyond.
class Scratch {
public:
    explicit Scratch(int nc) {
        if (nc > 16)
            heap_.resize(size_t(nc) * 2);
    }
    float* get() { return heap_.empty() ? stack_ : heap_.data(); }

private:
    float stack_[32];
    std::vector<float> heap_;
};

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

// Trilinear at lod between the two levels around it, through bilinear(level,
// s, t, out): a pyramid's levels, or a UDIM set's (sample below).
template <class Bilinear>
void trilinear_at(const Bilinear& bilinear, int nlevels, int nc, float s, float t, float lod, float* out,
                  float* tmp) {
    const int last = nlevels - 1;
    lod = std::clamp(std::isnan(lod) ? 0.0f : lod, 0.0f, float(last));  // NaN footprints: level 0
    const int l0 = std::min(int(std::floor(lod)), last);
    const float f = lod - float(l0);
    bilinear(l0, s, t, out);
    if (f > 0.0f && l0 < last) {
        bilinear(l0 + 1, s, t, tmp);
        for (int c = 0; c < nc; ++c)
            out[c] = out[c] * (1.0f - f) + tmp[c] * f;
    }
}

// The filtered lookups of sample() on levels of width x height at level 0:
// bilinear(level, s, t, out) and nearest(s, t, out) look the levels up.
template <class Bilinear, class Nearest>
float sample_levels(const Bilinear& bilinear, const Nearest& nearest, int width, int height, int nlevels,
                    int nc, float s, float t, const Footprint& fp, const SampleOptions& opts, float* out) {
    const int last = nlevels - 1;
    Scratch scratch_space(nc);
    float* tmp = scratch_space.get();
    switch (opts.mode) {
    case SampleMode::Ewa:  // (sample() sends it to ewa::lookup)
    case SampleMode::Nearest:
        nearest(s, t, out);
        return 0.0f;
    case SampleMode::Bilinear:
        bilinear(0, s, t, out);
        return 0.0f;
    case SampleMode::Trilinear: {
        const float raw = williams_lod(fp, width, height) + opts.lod_bias;
        float lod = std::clamp(std::isnan(raw) ? 0.0f : raw, 0.0f,
                               float(last));
        trilinear_at(bilinear, nlevels, nc, s, t, lod, out, tmp);
        return lod;
    }
    case SampleMode::Anisotropic: {
        const float W = float(width), H = float(height);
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
            trilinear_at(bilinear, nlevels, nc, s + u * ms, t + u * mt, lod, probe, scratch);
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

// A UDIM set's texel (x, y) of level `level`, counted from the home tile
// (u, v)'s own (texture space's t runs up, memory rows down: the row above
// a tile's top is the tile above's bottom): from the tile it falls in; in a
// missing tile, an axis at a time (as mipgen's levels are made,
// tilefilter.cpp): the neighbour above or below with x wrapped, then the
// one beside with y wrapped, then home's own wrap. Null: black.
const float* udim_texel(const UdimPyramids& set, const Pyramid& home, int u, int v, int level, int x, int y,
                        WrapModes wrap) {
    const Image& img = home[size_t(level)];
    const int w = img.width, h = img.height, dx = floor_div(x, w), dy = floor_div(y, h);
    if (!dx && !dy)
        return img.at(x, y);
    if (const Pyramid* nb = set.at(u + dx, v - dy))
        return (*nb)[size_t(level)].at(x - dx * w, y - dy * h);
    const int xi = wrap_index(wrap.s, x, w), yi = wrap_index(wrap.t, y, h);
    const Pyramid* across = dy ? set.at(u, v - dy) : nullptr;
    const Pyramid* beside = !across && dx && yi >= 0 ? set.at(u + dx, v) : nullptr;
    if (across)
        return xi >= 0 ? (*across)[size_t(level)].at(xi, y - dy * h) : nullptr;
    if (beside)
        return (*beside)[size_t(level)].at(x - dx * w, yi);
    return xi >= 0 && yi >= 0 ? img.at(xi, yi) : nullptr;
}

// A UDIM set's bilinear lookup at one level: the tile (floor(s), floor(t))
// and its taps, each from udim_texel; no home tile is black.
void udim_bilinear(const UdimPyramids& set, int level, float s, float t, WrapModes wrap, float* out) {
    const int nc = set.nchannels();
    const int u = floor_to_int(s), v = floor_to_int(t);
    const Pyramid* home = set.at(u, v);
    if (!home) {
        std::fill(out, out + nc, 0.0f);
        return;
    }
    const Image& img = (*home)[size_t(level)];
    const int w = img.width, h = img.height;
    float fx, fy;
    st_to_texel(s - float(u), t - float(v), w, h, fx, fy);
    if (fx >= 0.0f && fy >= 0.0f && fx < float(w - 1) && fy < float(h - 1)) {
        const int x = int(fx), y = int(fy);
        const float* a = img.at(x, y);
        const float* c = img.at(x, y + 1);
        blend_corners(a, a + nc, c, c + nc, fx - float(x), fy - float(y), nc, out);
        return;
    }
    const int x0 = floor_to_int(fx), y0 = floor_to_int(fy);
    const float ax = std::isfinite(fx) ? fx - std::floor(fx) : 0.0f;
    const float ay = std::isfinite(fy) ? fy - std::floor(fy) : 0.0f;
    const float wx[2] = {1.0f - ax, ax}, wy[2] = {1.0f - ay, ay};
    std::fill(out, out + nc, 0.0f);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const float* p = udim_texel(set, *home, u, v, level, x0 + i, y0 + j, wrap);
            if (!p)
                continue;
            const float wgt = wx[i] * wy[j];
            for (int c = 0; c < nc; ++c)
                out[c] += wgt * p[c];
        }
}

}  // namespace

float sample(const Pyramid& pyr, float s, float t, const Footprint& fp,
             const SampleOptions& opts, float* out) {
    if (pyr.empty())
        throw Error("", "sampling an empty pyramid");
    const Image& base = pyr[0];
    if (opts.mode == SampleMode::Ewa) {
        // Periodic: the coordinate brought into [0, 1) first, as bilinear
        // does, so that far repeats keep their precision.
        if (opts.wrap.s == Wrap::Periodic && std::isfinite(s))
            s -= std::floor(s);
        if (opts.wrap.t == Wrap::Periodic && std::isfinite(t))
            t -= std::floor(t);
        Scratch tmp(base.nchannels);
        return ewa::lookup(pyr,
                           [&](int k, int x, int y) -> const float* {
                               const Image& im = pyr[size_t(k)];
                               const int xi = wrap_index(opts.wrap.s, x, im.width);
                               const int yi = wrap_index(opts.wrap.t, y, im.height);
                               return xi < 0 || yi < 0 ? nullptr : im.at(xi, yi);
                           },
                           s, t, fp, opts, out, tmp.get());
    }
    return sample_levels([&](int k, float ls, float lt, float* o) { sample_bilinear(pyr[size_t(k)], ls, lt, opts.wrap, o); },
                         [&](float ls, float lt, float* o) { sample_nearest(base, ls, lt, opts.wrap, o); },
                         base.width, base.height, int(pyr.size()), base.nchannels, s, t, fp, opts, out);
}

void UdimPyramids::add(int u, int v, Pyramid p) {
    if (u < 0 || v < 0 || p.empty())
        throw Error("", "a UDIM tile needs u, v >= 0 and levels");
    if (!tiles_.empty() && (p.size() != tiles_[0].size() || p[0].width != tiles_[0][0].width ||
                            p[0].height != tiles_[0][0].height || p[0].nchannels != tiles_[0][0].nchannels))
        throw Error("", "every tile of a UDIM set has one size, channel count and number of levels");
    if (at(u, v))
        throw Error("", "a UDIM tile given twice");
    tiles_.push_back(std::move(p));
    where_.push_back({u, v});
    cols_ = std::max(cols_, u + 1), rows_ = std::max(rows_, v + 1);
    grid_.assign(size_t(cols_) * size_t(rows_), -1);
    for (size_t i = 0; i < where_.size(); ++i)
        grid_[size_t(where_[i].second) * size_t(cols_) + size_t(where_[i].first)] = int(i);
}

const Pyramid* UdimPyramids::at(int u, int v) const {
    if (u < 0 || v < 0 || u >= cols_ || v >= rows_)
        return nullptr;
    const int i = grid_[size_t(v) * size_t(cols_) + size_t(u)];
    return i < 0 ? nullptr : &tiles_[size_t(i)];
}

float sample(const UdimPyramids& set, float s, float t, const Footprint& fp, const SampleOptions& opts,
             float* out) {
    if (set.empty())
        throw Error("", "sampling an empty UDIM set");
    const Image& base = set.first()[0];
    if (opts.mode == SampleMode::Ewa) {
        // From the home tile under (s, t), its coordinates its own; texels
        // past its edges from udim_texel.
        const int u = floor_to_int(s), v = floor_to_int(t);
        const Pyramid* home = set.at(u, v);
        if (!home) {
            std::fill(out, out + base.nchannels, 0.0f);
            return 0.0f;
        }
        Scratch tmp(base.nchannels);
        return ewa::lookup(*home, [&](int k, int x, int y) { return udim_texel(set, *home, u, v, k, x, y, opts.wrap); },
                           s - float(u), t - float(v), fp, opts, out, tmp.get());
    }
    auto nearest = [&](float ls, float lt, float* o) {
        const int u = floor_to_int(ls), v = floor_to_int(lt);
        if (const Pyramid* p = set.at(u, v))
            sample_nearest((*p)[0], ls - float(u), lt - float(v), opts.wrap, o);
        else
            std::fill(o, o + base.nchannels, 0.0f);
    };
    return sample_levels([&](int k, float ls, float lt, float* o) { udim_bilinear(set, k, ls, lt, opts.wrap, o); },
                         nearest, base.width, base.height, int(set.first().size()), base.nchannels, s, t, fp,
                         opts, out);
}

}  // namespace texkit
