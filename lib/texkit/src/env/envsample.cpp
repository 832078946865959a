#include "texkit/env/envsample.h"

#include "texkit/core/error.h"
#include "texkit/imaging/sampler.h"
#include "texkit/core/texspace.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace texkit {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Face f of a w x 6w cube image, as an image of its own.
Image face_image(const Image& img, int f) {
    const int n = img.width;
    Image out(n, n, img.nchannels);
    out.channelnames = img.channelnames;
    out.alpha_channel = img.alpha_channel;
    for (int y = 0; y < n; ++y)
        std::copy(img.row(f * n + y), img.row(f * n + y) + size_t(n) * img.nchannels, out.row(y));
    return out;
}

}  // namespace

EnvironmentMap::EnvironmentMap(const Image& img, EnvLayout layout, const MipOptions& mip)
    : layout_(layout), nchannels_(img.nchannels) {
    build(img, nullptr, mip);
}

EnvironmentMap::EnvironmentMap(Image&& img, EnvLayout layout, const MipOptions& mip)
    : layout_(layout), nchannels_(img.nchannels) {
    build(img, &img, mip);
}

// owned: img itself when the map may take its memory (then level 0 of a
// lat-long or sphere map is img, not a copy of it).
void EnvironmentMap::build(const Image& img, Image* owned, const MipOptions& mip) {
    MipOptions o = mip;
    const int w = img.width, h = img.height;
    auto level0 = [&]() -> Image {
        if (owned)
            return std::move(*owned);
        return img;
    };
    if (layout_ == EnvLayout::LatLong) {
        o.wrap = {Wrap::Periodic, Wrap::Clamp};
        latlong_ = build_pyramid(level0(), o);
    } else if (layout_ == EnvLayout::Cube) {
        if (h != 6 * w)
            throw Error("", "a cube map is one image of width W and height 6W, this one is " +
                                std::to_string(w) + "x" + std::to_string(h));
        o.wrap = {Wrap::Clamp, Wrap::Clamp};
        for (int f = 0; f < 6; ++f)
            faces_[size_t(f)] = build_pyramid(face_image(img, f), o);
    } else {
        o.wrap = {Wrap::Clamp, Wrap::Clamp};
        latlong_ = build_pyramid(level0(), o);
    }
    set_scales_and_angle();
}

// Level 0's texel angle, and a lat-long map's level-0 -> level-l scales.
void EnvironmentMap::set_scales_and_angle() {
    if (layout_ == EnvLayout::Cube) {
        const int w = faces_[0][0].width;
        texel_angle_ = 2.0 / std::max(1, w - 1);  // at a face's centre, tan ~ angle
        return;
    }
    const int w = latlong_[0].width, h = latlong_[0].height;
    if (layout_ == EnvLayout::LatLong) {
        texel_angle_ = kPi / std::max(1, h - 1);  // one texel of latitude
        for (const Image& l : latlong_)
            scale_.emplace_back(w > 1 ? double(l.width - 1) / (w - 1) : 0.0,
                                h > 1 ? double(l.height - 1) / (h - 1) : 0.0);
    } else {
        // Near the centre one texel turns the normal by 2/w and the
        // reflection by twice that.
        texel_angle_ = 4.0 / std::max(1, w);
    }
}

EnvironmentMap EnvironmentMap::with_levels(std::vector<Image> levels, EnvLayout layout) {
    if (levels.empty())
        throw Error("", "an environment of no levels");
    EnvironmentMap m;
    m.layout_ = layout;
    m.nchannels_ = levels[0].nchannels;
    if (layout == EnvLayout::Cube) {
        for (const Image& l : levels) {
            if (l.height != 6 * l.width)
                throw Error("", "a cube map's level is W x 6W, this one is " + std::to_string(l.width) + "x" +
                                    std::to_string(l.height));
            for (int f = 0; f < 6; ++f)
                m.faces_[size_t(f)].push_back(face_image(l, f));
        }
    } else {
        m.latlong_ = std::move(levels);
    }
    m.set_scales_and_angle();
    return m;
}

EnvironmentMap EnvironmentMap::coarser(int k) && {
    const Pyramid& levels0 = layout_ == EnvLayout::Cube ? faces_[0] : latlong_;
    if (k < 0 || k >= int(levels0.size()))
        throw Error("", "an environment of " + std::to_string(levels0.size()) + " levels has no level " +
                            std::to_string(k));
    EnvironmentMap m;
    m.layout_ = layout_;
    m.nchannels_ = nchannels_;
    m.frame_x_ = frame_x_, m.frame_y_ = frame_y_, m.frame_z_ = frame_z_;
    auto tail = [k](Pyramid& p) {
        Pyramid t(std::make_move_iterator(p.begin() + k), std::make_move_iterator(p.end()));
        p.clear();
        return t;
    };
    if (layout_ == EnvLayout::Cube)
        for (size_t f = 0; f < 6; ++f)
            m.faces_[f] = tail(faces_[f]);
    else
        m.latlong_ = tail(latlong_);
    scale_.clear();
    m.set_scales_and_angle();
    return m;
}

void EnvironmentMap::bilinear_latlong(int lod, const Imath::V2d& p0, float* out) const {
    // Level coordinates: the same longitudes over [0, w-1] at every level.
    const Image& level = latlong_[size_t(lod)];
    const int w = level.width, h = level.height, nc = nchannels_;
    const double x = p0.x * scale_[size_t(lod)].x, y = p0.y * scale_[size_t(lod)].y;
    const int period = std::max(1, w - 1);  // columns 0 and w-1 are one meridian
    const double fx = std::floor(x), fy = std::floor(y);
    const float ax = float(x - fx), ay = float(y - fy);
    int x0 = int(fx);
    if (x0 < 0 || x0 >= period)
        x0 = ((x0 % period) + period) % period;
    const int x1 = x0 + 1 < period ? x0 + 1 : 0;
    const int y0 = std::clamp(int(fy), 0, h - 1), y1 = std::clamp(int(fy) + 1, 0, h - 1);
    const float* a = level.at(x0, y0);
    const float* b = level.at(x1, y0);
    const float* c = level.at(x0, y1);
    const float* d = level.at(x1, y1);
    blend_corners(a, b, c, d, ax, ay, nc, out);
}

void EnvironmentMap::bilinear_cube(int lod, CubeFace face, const Imath::V2d& pos0,
                                   float* out) const {
    const int n0 = faces_[0][0].width;
    const Image& level = faces_[size_t(face)][size_t(lod)];
    const int n = level.width, nc = nchannels_;
    const double scale = n0 > 1 ? double(n - 1) / double(n0 - 1) : 0.0;
    const Imath::V2d p(pos0.x * scale, pos0.y * scale);
    if (n < 2 || p.x < 0 || p.y < 0 || p.x >= n - 1 || p.y >= n - 1) {
        bilinear_cube_slow(lod, face, p, out);
        return;
    }
    // All four taps inside the face: bilinear in the face image's memory
    // coordinates (cube_pixel, with the face's own origin, maps the integer
    // grid onto itself, so the weights are the same).
    Imath::V2d m = cube_pixel(face, p, n);
    m.y -= double(int(face) * n);
    const double fx = std::floor(m.x), fy = std::floor(m.y);
    const float ax = float(m.x - fx), ay = float(m.y - fy);
    const int x0 = int(fx), y0 = int(fy);
    const int x1 = std::min(x0 + 1, n - 1), y1 = std::min(y0 + 1, n - 1);
    const float* a = level.at(x0, y0);
    const float* b = level.at(x1, y0);
    const float* c = level.at(x0, y1);
    const float* d = level.at(x1, y1);
    blend_corners(a, b, c, d, ax, ay, nc, out);
}

void EnvironmentMap::bilinear_cube_slow(int lod, CubeFace face, const Imath::V2d& p,
                                        float* out) const {
    const int n = faces_[0][size_t(lod)].width, nc = nchannels_;
    const double fx = std::floor(p.x), fy = std::floor(p.y);
    const double ax = p.x - fx, ay = p.y - fy;
    std::fill(out, out + nc, 0.0f);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            Imath::V2d tap(fx + i, fy + j);
            CubeFace f = face;
            if (n > 1 && (tap.x < 0 || tap.y < 0 || tap.x > n - 1 || tap.y > n - 1)) {
                // Past the edge: onto the neighbouring face, through the direction.
                cube_face_position(cube_direction(face, tap, n), n, f, tap);
            }
            const int xi = std::clamp(int(std::lround(tap.x)), 0, n - 1);
            const int yi = std::clamp(int(std::lround(tap.y)), 0, n - 1);
            // Face position (x along the face's first axis, y its second) to
            // the face image's memory texel: the same as cube_pixel does in
            // the stacked image, with the face's own origin.
            const Imath::V2d px = cube_pixel(f, Imath::V2d(xi, yi), n);
            const int mx = std::clamp(int(std::lround(px.x)), 0, n - 1);
            const int my = std::clamp(int(std::lround(px.y)) - int(f) * n, 0, n - 1);
            const double wgt = (i ? ax : 1.0 - ax) * (j ? ay : 1.0 - ay);
            const float* q = faces_[size_t(f)][size_t(lod)].at(mx, my);
            for (int c = 0; c < nc; ++c)
                out[c] += float(wgt) * q[c];
        }
}

void EnvironmentMap::set_sphere_frame(const Imath::V3d& x, const Imath::V3d& y,
                                      const Imath::V3d& z) {
    frame_x_ = x;
    frame_y_ = y;
    frame_z_ = z;
}

double EnvironmentMap::lod_for(double footprint) const {
    // The level from the footprint in latitude texels (for lat-long maps):
    // toward the poles a footprint covers more longitude texels, but picking
    // the level from those would blur (and bias) along latitude; the
    // caller's sub-texel samples and the levels' own filtering cover the rest.
    return lod_for_texels(footprint / texel_angle_);
}

double EnvironmentMap::lod_for_texels(double texels) const {
    const Pyramid& levels0 = layout_ == EnvLayout::Cube ? faces_[0] : latlong_;
    const int last = int(levels0.size()) - 1;
    return std::clamp(std::log2(std::max(texels, 1e-9)), 0.0, double(last));
}

Imath::V2d EnvironmentMap::texel_change(const Imath::V3d& dir, const Imath::V3d& d) const {
    using Imath::V3d;
    if (layout_ == EnvLayout::Sphere) {
        // s = rx / m + 1/2, t = ry / m + 1/2, m = 2 |r + z| (envmap.h), r the
        // unit direction in the map's frame.
        const V3d r0(dir.dot(frame_x_), dir.dot(frame_y_), dir.dot(frame_z_));
        const V3d d0(d.dot(frame_x_), d.dot(frame_y_), d.dot(frame_z_));
        const double len = r0.length();
        const V3d r = r0 / len, dr = (d0 - r * r.dot(d0)) / len;
        const double q = r.x * r.x + r.y * r.y + (r.z + 1) * (r.z + 1);
        if (!(q > 0))
            return {1e30, 1e30};  // straight behind: the whole rim
        const double m = 2 * std::sqrt(q), dm = 4 * (r.x * dr.x + r.y * dr.y + (r.z + 1) * dr.z) / m;
        const Image& l0 = latlong_[0];
        return {(dr.x - r.x * dm / m) / m * l0.width, (dr.y - r.y * dm / m) / m * l0.height};
    }
    if (layout_ == EnvLayout::Cube) {
        // The face's position is the direction's point on the cube, x / |x_k|
        // (k its longest axis), scaled by (n - 1) / 2 (cube_face_position).
        const int k = std::abs(dir.x) >= std::abs(dir.y) && std::abs(dir.x) >= std::abs(dir.z) ? 0
                      : std::abs(dir.y) >= std::abs(dir.z)                                   ? 1
                                                                                             : 2;
        const double m = dir[k];
        if (m == 0)
            return {0, 0};
        const V3d dx = (d * m - dir * d[k]) / (m * m);
        const double scale = (faces_[0][0].width - 1) / 2.0;
        return {dx[(k + 1) % 3] * scale, dx[(k + 2) % 3] * scale};
    }
    // Lat-long: the angle, across dir, over one texel of latitude.
    const double len = dir.length();
    const V3d u = dir / len, du = (d - u * u.dot(d)) / len;
    const V3d a = std::abs(u.x) < 0.6 ? V3d(1, 0, 0) : V3d(0, 1, 0);
    const V3d e1 = (a - u * u.dot(a)).normalized(), e2 = u.cross(e1);
    return {du.dot(e1) / texel_angle_, du.dot(e2) / texel_angle_};
}

double EnvironmentMap::lookup_ewa(const Imath::V3d& dir, const Imath::V3d& d1, const Imath::V3d& d2,
                                  float* out) const {
    using Imath::V2d;
    SampleOptions o;
    o.mode = SampleMode::Ewa;
    o.wrap = {Wrap::Clamp, Wrap::Clamp};
    if (layout_ == EnvLayout::LatLong)
        return -1;
    const Place where = place(dir);
    if (layout_ == EnvLayout::Sphere) {
        const V2d st = where.pos;
        const double w = latlong_[0].width, h = latlong_[0].height;
        const V2d a = texel_change(dir, d1), b = texel_change(dir, d2);
        const Footprint fp{float(a.x / w), float(a.y / h), float(b.x / w), float(b.y / h)};
        return sample(latlong_, float(st.x), float(st.y), fp, o, out);
    }
    // The face's position (cube_face_position: the direction's point on the
    // cube, dir / |dir_k|, scaled by (n - 1) / 2), its exact change, and the
    // face image's texels (cube_pixel, affine).
    const int n = faces_[0][0].width;
    const CubeFace face = where.face;
    const V2d pos = where.pos;
    const int k = int(face) / 2, u = k == 0 ? 1 : 0, v = k == 2 ? 1 : 2;
    const double mk = std::abs(dir[k]), sk = dir[k] > 0 ? 1.0 : -1.0, half = (n - 1) / 2.0;
    if (!(mk > 0))
        return -1;
    auto change = [&](const Imath::V3d& d) {
        const double dk = sk * d[k];
        return V2d((d[u] * mk - dir[u] * dk) / (mk * mk) * half, (d[v] * mk - dir[v] * dk) / (mk * mk) * half);
    };
    const V2d o0 = cube_pixel(face, V2d(0, 0), n), ex = cube_pixel(face, V2d(1, 0), n) - o0,
              ey = cube_pixel(face, V2d(0, 1), n) - o0;
    const V2d pa = change(d1), pb = change(d2);
    const V2d ma = ex * pa.x + ey * pa.y, mb = ex * pb.x + ey * pb.y;
    V2d m = cube_pixel(face, pos, n);
    m.y -= double(int(face) * n);
    // Inside the face with the kernel's reach: else the caller's probes,
    // which cross edges. The reach: the footprint with its minor axis
    // lengthened to the eccentricity's clamp, and a texel of the coarser
    // level it blends (at most its minor axis: kMinorTexels is 2) on each
    // side.
    const double s1 = std::max(std::hypot(ma.x, ma.y), std::hypot(mb.x, mb.y));
    const double s2 = std::max({std::abs(ma.x * mb.y - ma.y * mb.x) / std::max(s1, 1e-30), s1 / 16, 1.0});
    const double rx = std::abs(ma.x) + std::abs(mb.x) + 3 * s2, ry = std::abs(ma.y) + std::abs(mb.y) + 3 * s2;
    if (!(m.x - rx >= 0 && m.x + rx <= n - 1 && m.y - ry >= 0 && m.y + ry <= n - 1))
        return -1;
    const Footprint fp{float(ma.x / n), float(-ma.y / n), float(mb.x / n), float(-mb.y / n)};
    return sample(faces_[size_t(face)], float((m.x + 0.5) / n), float(1 - (m.y + 0.5) / n), fp, o, out);
}

EnvironmentMap::Place EnvironmentMap::place(const Imath::V3d& dir) const {
    Place p;
    if (layout_ == EnvLayout::Sphere)
        p.pos = sphere_st(Imath::V3d(dir.dot(frame_x_), dir.dot(frame_y_), dir.dot(frame_z_)));
    else if (layout_ == EnvLayout::LatLong)
        p.pos = latlong_pixel(dir, latlong_[0].width, latlong_[0].height);
    else
        cube_face_position(dir, faces_[0][0].width, p.face, p.pos);
    return p;
}

void EnvironmentMap::probe(int l, const Place& where, float* dst) const {
    if (layout_ == EnvLayout::Sphere)
        sample_bilinear(latlong_[size_t(l)], float(where.pos.x), float(where.pos.y), {Wrap::Clamp, Wrap::Clamp}, dst);
    else if (layout_ == EnvLayout::LatLong)
        bilinear_latlong(l, where.pos, dst);
    else
        bilinear_cube(l, where.face, where.pos, dst);
}

void EnvironmentMap::lookup_lod(const Imath::V3d& dir, double lod, float* out) const {
    const Pyramid& levels0 = layout_ == EnvLayout::Cube ? faces_[0] : latlong_;
    const int last = int(levels0.size()) - 1;
    const int l0 = std::clamp(int(lod), 0, last);
    const float f = float(lod - l0);
    const Place where = place(dir);
    probe(l0, where, out);
    if (f > 0.0f && l0 < last) {
        constexpr int kStack = 16;
        float stack[kStack];
        std::vector<float> heap;
        float* b = stack;
        if (nchannels_ > kStack) {
            heap.resize(size_t(nchannels_));
            b = heap.data();
        }
        probe(l0 + 1, where, b);
        for (int c = 0; c < nchannels_; ++c)
            out[c] += f * (b[c] - out[c]);
    }
}

void EnvironmentMap::lookup(const Imath::V3d& dir, double footprint, float* out) const {
    lookup_lod(dir, lod_for(footprint), out);
}

}  // namespace texkit
