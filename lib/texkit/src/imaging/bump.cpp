#include "texkit/imaging/bump.h"
#include "texkit/core/parallel.h"

#include "texkit/core/error.h"


#include <cmath>
#include <vector>

namespace texkit {

namespace {

// The 3x3 neighbourhood of one texel, scaled heights, wrapped at the edges
// (black reads as clamp): n[dy + 1][dx + 1] for dx, dy in -1..1.
using Neighbours = float[3][3];

// b_s, b_t from a texel's neighbourhood. Memory row y grows downward while t
// grows upward: dh/dt = -dh/dy * H.
inline void derivative_from(const Neighbours& n, DerivKernel kernel, float W, float H, float& ds,
                            float& dt) {
    switch (kernel) {
    case DerivKernel::Forward:
        ds = (n[1][2] - n[1][1]) * W;
        dt = (n[0][1] - n[1][1]) * H;  // one texel up
        return;
    case DerivKernel::Central:
        ds = (n[1][2] - n[1][0]) * 0.5f * W;
        dt = (n[0][1] - n[2][1]) * 0.5f * H;
        return;
    default: {
        const float side = kernel == DerivKernel::Sobel ? 0.25f : 3.0f / 16.0f;
        const float mid = kernel == DerivKernel::Sobel ? 0.5f : 10.0f / 16.0f;
        ds = (side * (n[0][2] - n[0][0]) + mid * (n[1][2] - n[1][0]) + side * (n[2][2] - n[2][0])) *
             0.5f * W;
        dt = (side * (n[0][0] - n[2][0]) + mid * (n[0][1] - n[2][1]) + side * (n[0][2] - n[2][2])) *
             0.5f * H;
        return;
    }
    }
}

inline void encode_normal(float ds, float dt, bool directx, float* o) {
    const double x = -ds, y = -dt, z = 1.0;
    const double inv = 1.0 / std::sqrt(x * x + y * y + z * z);
    o[0] = float(0.5 * x * inv + 0.5);
    o[1] = float(0.5 * (directx ? -y : y) * inv + 0.5);
    o[2] = float(0.5 * z * inv + 0.5);
}

void check_height(const Image& height) {
    if (height.nchannels != 1)
        throw Error("", "a height field has one channel, this image has " +
                            std::to_string(height.nchannels));
}

// The wrapped neighbour columns of every column (black reads as clamp).
void neighbour_columns(const Image& height, const SlopeOptions& opts, std::vector<int>& left,
                       std::vector<int>& right) {
    const int w = height.width;
    const Wrap ws = opts.wrap.s == Wrap::Black ? Wrap::Clamp : opts.wrap.s;
    left.assign(static_cast<size_t>(w), 0);
    right.assign(static_cast<size_t>(w), 0);
    for (int x = 0; x < w; ++x) {
        left[size_t(x)] = wrap_index(ws, x - 1, w);
        right[size_t(x)] = wrap_index(ws, x + 1, w);
    }
}

// fn(x, ds, dt) for every texel of row y. The wrapped row and column indices
// are worked out once per row and per column, not per tap.
template <typename Fn>
void row_derivatives(const Image& height, const SlopeOptions& opts, const std::vector<int>& left,
                     const std::vector<int>& right, int y, Fn fn) {
    const int w = height.width, h = height.height;
    const Wrap wt = opts.wrap.t == Wrap::Black ? Wrap::Clamp : opts.wrap.t;
    const float k = opts.invert ? -opts.scale : opts.scale;
    const float W = float(w), H = float(h);
    const float* rows[3] = {height.row(wrap_index(wt, y - 1, h)), height.row(y),
                            height.row(wrap_index(wt, y + 1, h))};
    for (int x = 0; x < w; ++x) {
        const int cols[3] = {left[size_t(x)], x, right[size_t(x)]};
        Neighbours n;
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i)
                n[j][i] = rows[j][cols[i]] * k;
        float ds, dt;
        derivative_from(n, opts.kernel, W, H, ds, dt);
        fn(x, ds, dt);
    }
}

// Runs fn(x, y, ds, dt) for every texel, rows in parallel.
template <typename Fn>
void for_each_derivative(const Image& height, const SlopeOptions& opts, Fn fn) {
    std::vector<int> left, right;
    neighbour_columns(height, opts, left, right);
    texkit::parallel_for_chunked(
        0, height.height, 0,
        [&](int64_t y0, int64_t y1) {
            for (int64_t y = y0; y < y1; ++y)
                row_derivatives(height, opts, left, right, int(y),
                                [&](int x, float ds, float dt) { fn(x, int(y), ds, dt); });
        },
        parallel_options(opts.threads));
}

}  // namespace

Image height_derivatives(const Image& height, const SlopeOptions& opts) {
    check_height(height);
    Image out = Image::uninitialized(height.width, height.height, 2);
    out.channelnames = {"dhds", "dhdt"};
    out.alpha_channel = -1;
    for_each_derivative(height, opts, [&](int x, int y, float ds, float dt) {
        float* d = out.at(x, y);
        d[0] = ds;
        d[1] = dt;
    });
    return out;
}

Image normals_from_derivatives(const Image& derivs, bool directx) {
    Image out = Image::uninitialized(derivs.width, derivs.height, 3);
    out.alpha_channel = -1;
    const size_t n = derivs.npixels();
    for (size_t i = 0; i < n; ++i)
        encode_normal(derivs.pixels[2 * i], derivs.pixels[2 * i + 1], directx,
                      out.pixels.data() + 3 * i);
    return out;
}

Image normals_from_height(const Image& height, const SlopeOptions& opts, bool directx) {
    check_height(height);
    Image out = Image::uninitialized(height.width, height.height, 3);
    out.alpha_channel = -1;
    for_each_derivative(height, opts, [&](int x, int y, float ds, float dt) {
        encode_normal(ds, dt, directx, out.at(x, y));
    });
    return out;
}

namespace {

// maketx's names of the six slope channels.
std::vector<std::string> slope_channel_names() {
    return {"b0_h", "b1_dhds", "b2_dhdt", "b3_dhds2", "b4_dhdt2", "b5_dh2dsdt"};
}

// One texel's six slope channels (bump_slopes()).
void put_slopes(float h, float bs, float bt, float* o) {
    o[0] = h;
    o[1] = bs;
    o[2] = bt;
    o[3] = bs * bs;
    o[4] = bt * bt;
    o[5] = bs * bt;
}

}  // namespace

Image bump_slopes(const Image& height, const Image& derivs, const SlopeOptions& opts) {
    Image out = Image::uninitialized(height.width, height.height, 6);
    out.channelnames = slope_channel_names();
    out.alpha_channel = -1;
    const float k = opts.invert ? -opts.scale : opts.scale;
    const size_t n = height.npixels();
    for (size_t i = 0; i < n; ++i)
        put_slopes(height.pixels[i] * k, derivs.pixels[2 * i], derivs.pixels[2 * i + 1], out.pixels.data() + 6 * i);
    return out;
}

HeightRows::HeightRows(const Image& height, const SlopeOptions& opts, std::vector<std::string> names)
    : height_(height), opts_(opts), names_(std::move(names)) {
    check_height(height);
    neighbour_columns(height, opts, left_, right_);
}

SlopeRows::SlopeRows(const Image& height, const SlopeOptions& opts) : HeightRows(height, opts, slope_channel_names()) {}

const float* SlopeRows::row(int y, std::vector<float>& scratch) const {
    scratch.resize(size_t(height_.width) * 6);
    float* out = scratch.data();
    const float k = opts_.invert ? -opts_.scale : opts_.scale;
    const float* h = height_.row(y);
    row_derivatives(height_, opts_, left_, right_, y,
                    [&](int x, float ds, float dt) { put_slopes(h[x] * k, ds, dt, out + 6 * x); });
    return out;
}

NormalRows::NormalRows(const Image& height, const SlopeOptions& opts, bool directx)
    : HeightRows(height, opts, {"R", "G", "B"}), directx_(directx) {}

const float* NormalRows::row(int y, std::vector<float>& scratch) const {
    scratch.resize(size_t(height_.width) * 3);
    float* out = scratch.data();
    row_derivatives(height_, opts_, left_, right_, y,
                    [&](int x, float ds, float dt) { encode_normal(ds, dt, directx_, out + 3 * x); });
    return out;
}

Imath::V3d blinn_normal(const Imath::V3d& r_u, const Imath::V3d& r_v, double b_s, double b_t) {
    const Imath::V3d n = r_u.cross(r_v);
    const double len = n.length();
    if (len == 0.0)
        throw Error("", "degenerate surface: r_u and r_v are parallel");
    return n + (b_s * n.cross(r_v) - b_t * n.cross(r_u)) / len;
}

Imath::V3d displaced_point(const Imath::V3d& p, const Imath::V3d& n, double b) {
    return p + b * n / n.length();
}

TangentFrame tangent_frame(const Imath::V3d& p0, const Imath::V3d& p1, const Imath::V3d& p2,
                           const Imath::V2d& st0, const Imath::V2d& st1, const Imath::V2d& st2) {
    const Imath::V3d e1 = p1 - p0, e2 = p2 - p0;
    const Imath::V2d d1 = st1 - st0, d2 = st2 - st0;
    const double det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-300)
        throw Error("", "degenerate texture coordinates: the triangle has no (s, t) area");
    const double r = 1.0 / det;
    TangentFrame f;
    f.tangent = (e1 * d2.y - e2 * d1.y) * r;
    f.bitangent = (e2 * d1.x - e1 * d2.x) * r;
    f.normal = e1.cross(e2);
    return f;
}

Imath::V3d tangent_to_surface(const TangentFrame& f, const Imath::V3d& n) {
    return f.tangent.normalized() * n.x + f.bitangent.normalized() * n.y +
           f.normal.normalized() * n.z;
}

}  // namespace texkit
