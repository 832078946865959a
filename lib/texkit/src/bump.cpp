#include "texkit/bump.h"

#include "texkit/error.h"

#include <OpenImageIO/parallel.h>

#include <cmath>

namespace texkit {

namespace {

// Height at memory texel (x, y) after wrapping (black reads as clamp).
struct Heights {
    const Image& img;
    Wrap ws, wt;
    float scale;
    float at(int x, int y) const {
        const int xx = wrap_index(ws == Wrap::Black ? Wrap::Clamp : ws, x, img.width);
        const int yy = wrap_index(wt == Wrap::Black ? Wrap::Clamp : wt, y, img.height);
        return img.at(xx, yy)[0] * scale;
    }
};

}  // namespace

Image height_derivatives(const Image& height, const SlopeOptions& opts) {
    if (height.nchannels != 1)
        throw Error("", "a height field has one channel, this image has " +
                            std::to_string(height.nchannels));
    const int w = height.width, h = height.height;
    Image out = Image::uninitialized(w, h, 2);
    out.channelnames = {"dhds", "dhdt"};
    out.alpha_channel = -1;
    const Heights b{height, opts.wrap.s, opts.wrap.t, opts.invert ? -opts.scale : opts.scale};
    const float W = float(w), H = float(h);
    // Memory row y grows downward while t grows upward: dh/dt = -dh/dy * H.
    OIIO::parallel_for_chunked(
        0, h, 0,
        [&](int64_t y0, int64_t y1) {
            for (int64_t yy = y0; yy < y1; ++yy) {
                const int y = int(yy);
                float* d = out.row(y);
                for (int x = 0; x < w; ++x, d += 2) {
                    float ds, dt;
                    switch (opts.kernel) {
                    case DerivKernel::Forward:
                        ds = (b.at(x + 1, y) - b.at(x, y)) * W;
                        dt = (b.at(x, y - 1) - b.at(x, y)) * H;  // one texel up
                        break;
                    case DerivKernel::Central:
                        ds = (b.at(x + 1, y) - b.at(x - 1, y)) * 0.5f * W;
                        dt = (b.at(x, y - 1) - b.at(x, y + 1)) * 0.5f * H;
                        break;
                    default: {
                        const float side = opts.kernel == DerivKernel::Sobel ? 0.25f : 3.0f / 16.0f;
                        const float mid = opts.kernel == DerivKernel::Sobel ? 0.5f : 10.0f / 16.0f;
                        ds = (side * (b.at(x + 1, y - 1) - b.at(x - 1, y - 1)) +
                              mid * (b.at(x + 1, y) - b.at(x - 1, y)) +
                              side * (b.at(x + 1, y + 1) - b.at(x - 1, y + 1))) *
                             0.5f * W;
                        dt = (side * (b.at(x - 1, y - 1) - b.at(x - 1, y + 1)) +
                              mid * (b.at(x, y - 1) - b.at(x, y + 1)) +
                              side * (b.at(x + 1, y - 1) - b.at(x + 1, y + 1))) *
                             0.5f * H;
                        break;
                    }
                    }
                    d[0] = ds;
                    d[1] = dt;
                }
            }
        },
        OIIO::paropt(opts.threads));
    return out;
}

Image normals_from_derivatives(const Image& derivs, bool directx) {
    Image out = Image::uninitialized(derivs.width, derivs.height, 3);
    out.alpha_channel = -1;
    const size_t n = derivs.npixels();
    const float* d = derivs.pixels.data();
    float* o = out.pixels.data();
    for (size_t i = 0; i < n; ++i, d += 2, o += 3) {
        const double x = -d[0], y = -d[1], z = 1.0;
        const double inv = 1.0 / std::sqrt(x * x + y * y + z * z);
        o[0] = float(0.5 * x * inv + 0.5);
        o[1] = float(0.5 * (directx ? -y : y) * inv + 0.5);
        o[2] = float(0.5 * z * inv + 0.5);
    }
    return out;
}

Image bump_slopes(const Image& height, const Image& derivs, const SlopeOptions& opts) {
    Image out = Image::uninitialized(height.width, height.height, 6);
    out.channelnames = {"b0_h", "b1_dhds", "b2_dhdt", "b3_dhds2", "b4_dhdt2", "b5_dh2dsdt"};
    out.alpha_channel = -1;
    const float k = opts.invert ? -opts.scale : opts.scale;
    const size_t n = height.npixels();
    for (size_t i = 0; i < n; ++i) {
        const float bs = derivs.pixels[2 * i], bt = derivs.pixels[2 * i + 1];
        float* o = out.pixels.data() + 6 * i;
        o[0] = height.pixels[i] * k;
        o[1] = bs;
        o[2] = bt;
        o[3] = bs * bs;
        o[4] = bt * bt;
        o[5] = bs * bt;
    }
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
