#include "texkit/shadow/shadowmap.h"
#include "texkit/core/strutil.h"

#include "texkit/env/envmap.h"  // files_of_name
#include "texkit/core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace texkit {

using Imath::V3d;
using Imath::V4d;

std::string EvsmParams::canonical() const {
    return "evsm near=" + shortest(near) + " far=" + shortest(far) + " cpos=" + shortest(cpos) +
           " cneg=" + shortest(cneg) + " bleed=" + shortest(bleed);
}

EvsmParams EvsmParams::parse(const std::string& text) {
    std::istringstream in(text);
    std::string word;
    if (!(in >> word) || word != "evsm")
        throw std::invalid_argument("not an EVSM description");
    EvsmParams p;
    int seen = 0;
    while (in >> word) {
        const auto eq = word.find('=');
        if (eq == std::string::npos)
            throw std::invalid_argument("'" + word + "' is not name=value");
        const std::string k = word.substr(0, eq);
        const double v = std::stod(word.substr(eq + 1));
        double* slot = k == "near" ? &p.near : k == "far" ? &p.far : k == "cpos" ? &p.cpos
                     : k == "cneg" ? &p.cneg : k == "bleed" ? &p.bleed : nullptr;
        if (!slot || !std::isfinite(v))
            throw std::invalid_argument("'" + word + "' is not an EVSM parameter");
        *slot = v;
        ++seen;
    }
    if (seen != 5 || !(p.far > p.near) || p.cpos <= 0 || p.cneg <= 0 || p.bleed < 0 || p.bleed >= 1)
        throw std::invalid_argument("incomplete or inconsistent EVSM parameters");
    return p;
}

namespace {

double warp_depth(double depth, const EvsmParams& p) {
    return std::clamp(2 * (depth - p.near) / (p.far - p.near) - 1, -1.0, 1.0);
}

// Chebyshev's upper bound on the lit fraction of a receiver at t, given
// the mean and the second moment.
double chebyshev(double mean, double second, double t, double min_variance) {
    if (t <= mean)
        return 1;
    const double variance = std::max(second - mean * mean, min_variance);
    const double d = t - mean;
    return variance / (variance + d * d);
}

}  // namespace

void evsm_moments(double depth, const EvsmParams& p, float out[4]) {
    const double x = warp_depth(depth, p);
    const double pos = std::exp(p.cpos * x), neg = -std::exp(-p.cneg * x);
    out[0] = float(neg);
    out[1] = float(neg * neg);
    out[2] = float(pos);
    out[3] = float(pos * pos);
}

double evsm_visibility(const float m[4], double depth, const EvsmParams& p) {
    const double x = warp_depth(depth, p);
    const double pos = std::exp(p.cpos * x), neg = -std::exp(-p.cneg * x);
    // The smallest variance a filtered depth can have, in warped units
    // (the warp's slope times a depth resolution of 1e-4 of the range).
    constexpr double kDepthEpsilon = 1e-4;
    const double vpos = std::pow(p.cpos * pos * kDepthEpsilon, 2), vneg = std::pow(p.cneg * neg * kDepthEpsilon, 2);
    const double lit = std::min(chebyshev(m[2], m[3], pos, vpos), chebyshev(m[0], m[1], neg, vneg));
    // Lauritzen's light-bleeding reduction: the tail of the bound below
    // `bleed` is shadow, the rest is stretched back to [0, 1].
    return std::clamp((lit - p.bleed) / (1 - p.bleed), 0.0, 1.0);
}

V4d row_times(const V4d& p, const Imath::M44d& m) {
    V4d r(0, 0, 0, 0);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            r[j] += p[i] * m[i][j];
    return r;
}

namespace {

// A point in one view: screen x, y in [-1, 1] when inside, and its depth.
struct ViewPoint {
    bool inside = false;
    double x = 0, y = 0, depth = 0;
    V4d screen{0, 0, 0, 0};
};

ViewPoint project(const ShadowView& v, const V3d& p) {
    ViewPoint r;
    const V4d ph(p.x, p.y, p.z, 1);
    r.screen = row_times(ph, v.to_screen);
    if (!(r.screen.w > 0))
        return r;
    r.x = r.screen.x / r.screen.w, r.y = r.screen.y / r.screen.w;
    if (r.x < -1 || r.x > 1 || r.y < -1 || r.y > 1)
        return r;
    const V4d cp = row_times(ph, v.to_camera);
    r.depth = -cp.z / cp.w;  // depth in front of the light
    r.inside = true;
    return r;
}

// The size of one map texel on the receiver: unproject a texel over.
double texel_on_receiver(const ShadowView& v, const ViewPoint& vp, const V3d& p, int width) {
    const V4d& sp = vp.screen;
    const V4d w = row_times(V4d((vp.x + 2.0 / width) * sp.w, vp.y * sp.w, sp.z, sp.w), v.from_screen);
    return (V3d(w.x / w.w, w.y / w.w, w.z / w.w) - p).length();
}

// 2x2 bilinear percentage-closer filtering at memory position (fx, fy) of
// the test d <= stored + bias.
double pcf2x2(const Image& depth, double fx, double fy, double d, double bias) {
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    const double ax = fx - x0, ay = fy - y0;
    double lit = 0;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const int xx = std::clamp(x0 + i, 0, depth.width - 1), yy = std::clamp(y0 + j, 0, depth.height - 1);
            const double w = (i ? ax : 1 - ax) * (j ? ay : 1 - ay);
            if (d <= depth.at(xx, yy)[0] + bias)
                lit += w;
        }
    return lit;
}

double depth_visibility(const ShadowView& v, const ViewPoint& vp, const ShadowQuery& q) {
    const Image& depth = v.depth;
    const double reach = 1.5 + q.softness;  // how far from p the compared texels lie, in texels
    const double bias = q.bias + reach * texel_on_receiver(v, vp, q.p, depth.width) * std::min(q.tan_theta, 10.0);
    const double d = vp.depth;
    // Memory coordinates: screen y up is row 0 at the top.
    const double fx = (vp.x + 1) / 2 * depth.width - 0.5, fy = (1 - vp.y) / 2 * depth.height - 0.5;
    if (q.softness <= 0)
        return pcf2x2(depth, fx, fy, d, bias);
    // A square of 2 softness texels: bilinear PCF on a grid finer than a texel.
    const int n = int(std::ceil(2 * q.softness)) + 1;
    double lit = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double ox = -q.softness + 2 * q.softness * (i + 0.5) / n;
            const double oy = -q.softness + 2 * q.softness * (j + 0.5) / n;
            lit += pcf2x2(depth, fx + ox, fy + oy, d, bias);
        }
    return lit / (n * n);
}

double moments_visibility(const ShadowMap& m, const ShadowView& v, const ViewPoint& vp, const ShadowQuery& q) {
    const int w = v.moments[0].width, h = v.moments[0].height;
    auto st = [&](const V3d& p) {
        const V4d s = row_times(V4d(p.x, p.y, p.z, 1), v.to_screen);
        return Imath::V2d((s.x / s.w + 1) / 2, (s.y / s.w + 1) / 2);
    };
    const Imath::V2d c((vp.x + 1) / 2, (vp.y + 1) / 2);
    Imath::V2d ex = q.dpdx.length() > 0 ? st(q.p + q.dpdx) - c : Imath::V2d(0, 0);
    Imath::V2d ey = q.dpdy.length() > 0 ? st(q.p + q.dpdy) - c : Imath::V2d(0, 0);
    // At least 2 softness texels wide (and one texel, the bilinear floor).
    const double wmin = std::max(1.0, 2 * q.softness) / std::max(w, h);
    auto widen = [&](Imath::V2d e, const Imath::V2d& dir) {
        const double len = e.length();
        return len >= wmin ? e : len > 0 ? e * (wmin / len) : dir * wmin;
    };
    ex = widen(ex, {1, 0});
    ey = widen(ey, {0, 1});
    Footprint fp;
    fp.dsdx = float(ex.x), fp.dtdx = float(ex.y), fp.dsdy = float(ey.x), fp.dtdy = float(ey.y);
    SampleOptions so;
    so.mode = m.sampling;
    so.wrap = {Wrap::Clamp, Wrap::Clamp};
    float mom[4];
    sample(v.moments, float(c.x), float(c.y), fp, so, mom);
    const double d = vp.depth - q.bias - 1.5 * texel_on_receiver(v, vp, q.p, w) * std::min(q.tan_theta, 10.0);
    return evsm_visibility(mom, d, m.evsm);
}

}  // namespace

double ShadowMap::visibility(const ShadowQuery& q) const {
    // The view that sees p nearest its centre (a point light's six overlap
    // at their edges).
    const ShadowView* best = nullptr;
    ViewPoint at;
    for (const ShadowView& v : views) {
        const ViewPoint vp = project(v, q.p);
        if (vp.inside && (!best || std::max(std::abs(vp.x), std::abs(vp.y)) < std::max(std::abs(at.x), std::abs(at.y))))
            best = &v, at = vp;
    }
    if (!best)
        return 1;
    return moments ? moments_visibility(*this, *best, at, q) : depth_visibility(*best, at, q);
}

MapPoint locate(const ShadowMap& map, const V3d& p, bool texel) {
    MapPoint r;
    ViewPoint at;
    for (const ShadowView& v : map.views) {
        const ViewPoint vp = project(v, p);
        if (vp.inside && (!r.view || std::max(std::abs(vp.x), std::abs(vp.y)) < std::max(std::abs(at.x), std::abs(at.y))))
            r.view = &v, at = vp;
    }
    if (!r.view)
        return r;
    const Image& depth = r.view->depth;
    r.x = (at.x + 1) / 2 * depth.width - 0.5, r.y = (1 - at.y) / 2 * depth.height - 0.5;
    r.depth = at.depth;
    if (texel)
        r.texel = texel_on_receiver(*r.view, at, p, depth.width);
    return r;
}

void build_min_depths(ShadowMap& map) {
    for (ShadowView& v : map.views) {
        v.min_depths.assign(1, v.depth);
        while (v.min_depths.back().width > 1 || v.min_depths.back().height > 1) {
            const Image& a = v.min_depths.back();
            Image b((a.width + 1) / 2, (a.height + 1) / 2, 1);
            for (int y = 0; y < b.height; ++y)
                for (int x = 0; x < b.width; ++x) {
                    float m = std::numeric_limits<float>::infinity();
                    for (int j = 0; j < 2; ++j)
                        for (int i = 0; i < 2; ++i)
                            if (2 * x + i < a.width && 2 * y + j < a.height)
                                m = std::min(m, a.at(2 * x + i, 2 * y + j)[0]);
                    b.at(x, y)[0] = m;
                }
            v.min_depths.push_back(std::move(b));
        }
    }
}

bool clear_of_blockers(const MapPoint& at, double radius, double below, const Imath::V2d& gradient) {
    const std::vector<Image>& levels = at.view->min_depths;
    // The level whose blocks are a quarter as wide as the square (and the
    // bilinear taps' reach): it meets at most 5 x 5 of them. A block is
    // clear when its nearest depth is no nearer than the plane anywhere
    // in it.
    const double side = 2 * radius + 2;
    const int l = std::clamp(int(std::floor(std::log2(std::max(1.0, side / 4)))), 0, int(levels.size()) - 1);
    const Image& m = levels[size_t(l)];
    const double scale = std::ldexp(1.0, -l), block = std::ldexp(1.0, l);
    const double spread = (std::abs(gradient.x) + std::abs(gradient.y)) * block / 2;
    const int x0 = std::clamp(int(std::floor((at.x - radius - 1) * scale)), 0, m.width - 1);
    const int x1 = std::clamp(int(std::floor((at.x + radius + 1) * scale)), 0, m.width - 1);
    const int y0 = std::clamp(int(std::floor((at.y - radius - 1) * scale)), 0, m.height - 1);
    const int y1 = std::clamp(int(std::floor((at.y + radius + 1) * scale)), 0, m.height - 1);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const double cx = (x + 0.5) * block - 0.5, cy = (y + 0.5) * block - 0.5;  // the block's centre
            const double plane = below + gradient.x * (cx - at.x) + gradient.y * (cy - at.y) + spread;
            if (!(double(m.at(x, y)[0]) >= plane))
                return false;
        }
    return true;
}

double mean_blocker_depth(const MapPoint& at, double below, const Imath::V2d& gradient, double radius, int k) {
    const Image& depth = at.view->depth;
    double sum = 0;
    int count = 0;
    for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
            const int x = std::clamp(int(std::lround(at.x + radius * (2 * (i + 0.5) / k - 1))), 0, depth.width - 1);
            const int y = std::clamp(int(std::lround(at.y + radius * (2 * (j + 0.5) / k - 1))), 0, depth.height - 1);
            const double d = depth.at(x, y)[0];
            if (d < below + gradient.x * (x - at.x) + gradient.y * (y - at.y))
                sum += d, ++count;
        }
    return count ? sum / count : 0;
}

double disc_pcf(const MapPoint& at, double bias, double radius, int n, double turn) {
    if (n <= 1)
        return pcf2x2(at.view->depth, at.x, at.y, at.depth, bias);
    const double golden = M_PI * (3 - std::sqrt(5.0));
    double lit = 0;
    for (int i = 0; i < n; ++i) {
        const double r = radius * std::sqrt((i + 0.5) / n), a = turn + i * golden;
        lit += pcf2x2(at.view->depth, at.x + r * std::cos(a), at.y + r * std::sin(a), at.depth, bias);
    }
    return lit / n;
}

namespace {

Imath::M44d matrix_attribute(const ImageSpec& spec, const char* name, const std::string& path) {
    const ParamValue* a = spec.find_attribute(name, TypeMatrix44);
    if (!a)
        throw Error(path, std::string("has no ") + name +
                              " matrix: not a shadow map (make one with shadowbake, or texrender --aov "
                              "depth to .exr from the light)");
    const float* m = static_cast<const float*>(a->data());
    Imath::M44d r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            r[i][j] = m[i * 4 + j];
    return r;
}

// One view from a file's subimage: its matrices and its pixels, depth or
// moments (all its MIP levels).
ShadowView read_view(const std::string& path, int subimage, bool moments, const ColorConfig& config,
                     ReadOptions ro) {
    ro.data = true;
    ro.subimage = subimage;
    ro.allow_nonfinite = true;  // +Inf: nothing seen there
    ShadowView v;
    const ImageSpec spec = read_spec(path, subimage);
    v.to_camera = matrix_attribute(spec, "worldtocamera", path);
    v.to_screen = matrix_attribute(spec, "worldtoscreen", path);
    v.from_screen = v.to_screen.inverse();
    if (moments) {
        v.moments = read_pyramid(path, config, ro);
        if (v.moments[0].nchannels != 4)
            throw Error(path, "an EVSM moment map has 4 channels, not " + std::to_string(v.moments[0].nchannels));
    } else {
        v.depth = read_image(path, config, ro);
        if (v.depth.nchannels != 1)
            throw Error(path, "a shadow map has one channel of depth, not " + std::to_string(v.depth.nchannels) +
                                  " (a moment map says texkit:shadow \"evsm ...\")");
    }
    return v;
}

}  // namespace

ShadowMap read_shadow_map(const std::string& path, const ColorConfig& config, const ReadOptions& ro) {
    const std::vector<std::string> files = files_of_name(path);
    ShadowMap m;
    const ImageSpec first = read_spec(files[0]);
    const std::string kind = first.get_string_attribute("texkit:shadow");
    m.moments = !kind.empty();
    if (m.moments) {
        try {
            m.evsm = EvsmParams::parse(kind);
        } catch (const std::exception& e) {
            throw Error(files[0], "texkit:shadow \"" + kind + "\": " + e.what());
        }
    }
    for (const std::string& f : files) {
        const int n = count_subimages(f);
        if (n != 1 && n != 6)
            throw Error(f, "holds " + std::to_string(n) + " subimages: a shadow map has one view, or six (a point light's)");
        for (int s = 0; s < n; ++s)
            m.views.push_back(read_view(f, s, m.moments, config, ro));
    }
    return m;
}

}  // namespace texkit
