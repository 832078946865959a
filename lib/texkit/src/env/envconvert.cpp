#include "texkit/env/envconvert.h"
#include "texkit/env/prefilter.h"

#include "texkit/core/parse.h"
#include "texkit/core/parallel.h"

#include "texkit/core/error.h"


#include <algorithm>
#include <atomic>
#include <mutex>
#include <cmath>
#include <vector>

namespace texkit {

Imath::V3d ViewFrame::to_world(const Imath::V3d& eye) const {
    const Imath::V3d back = -look;  // eye +z
    if (back.length() == 0)
        throw Error("--view", "the viewing direction is zero");
    const Imath::V3d z = back.normalized();
    Imath::V3d x = up.cross(z);
    if (x.length() < 1e-12)
        throw Error("--view", "the up vector is parallel to the viewing direction");
    x.normalize();
    const Imath::V3d y = z.cross(x);
    return x * eye.x + y * eye.y + z * eye.z;
}

ViewFrame parse_view(const std::string& spec) {
    ViewFrame f;
    if (spec.empty())
        return f;
    const auto colon = spec.find(':');
    f.look = parse_vec3(spec.substr(0, colon), "--view", "DX,DY,DZ or DX,DY,DZ:UX,UY,UZ (in '" + spec + "')");
    if (colon != std::string::npos)
        f.up = parse_vec3(spec.substr(colon + 1), "--view", "DX,DY,DZ or DX,DY,DZ:UX,UY,UZ (in '" + spec + "')");
    try {
        f.to_world(Imath::V3d(0, 0, 1));  // validates
    } catch (const Error& e) {
        throw UsageError("--view", std::string(e.what()) + " in '" + spec + "'");
    }
    return f;
}

namespace {

// Directions of the points (u, v) in [0,1]^2 of output texel (x, y) of a
// layout; at() is false where the layout has no direction (outside the
// sphere map's disc). What the hot loop needs is set up once from envmap.h's
// functions: the view frame's basis, each cube face's affine map from pixel
// to direction, and the lat-long map's separable sines and cosines.
class TexelDirections {
public:
    TexelDirections(const EnvConvertOptions& o, int w, int h) : o_(o), w_(w), h_(h) {
        if (o.layout == EnvLayout::Sphere) {
            bx_ = o.view.to_world({1, 0, 0});
            by_ = o.view.to_world({0, 1, 0});
            bz_ = o.view.to_world({0, 0, 1});
        } else if (o.layout == EnvLayout::Cube) {
            for (int f = 0; f < 6; ++f)
                cube_face_affine(CubeFace(f), w, origin_[f], du_[f], dv_[f]);
        } else {
            // latlong_direction(x, y) = (sin lon cos lat, sin lat, cos lon cos lat):
            // the equator row gives (sin lon, 0, cos lon), the centre column
            // (0, sin lat, cos lat).
            equator_ = (h - 1) / 2.0;
            centre_ = (w - 1) / 2.0;
        }
    }

    bool at(int x, int y, double u, double v, Imath::V3d& dir) const {
        const double px = x + u - 0.5, py = y + v - 0.5;  // pixel-centre coordinates
        switch (o_.layout) {
        case EnvLayout::Sphere: {
            // Memory row y is t = 1 - (y + 0.5)/h at its centre (texspace.h).
            const double s = (px + 0.5) / w_, t = 1.0 - (py + 0.5) / h_;
            Imath::V3d eye;
            if (!sphere_direction(s, t, eye))
                return false;
            dir = bx_ * eye.x + by_ * eye.y + bz_ * eye.z;
            return true;
        }
        case EnvLayout::LatLong: {
            // Longitude wraps (past the first column is the last meridian);
            // latitude stops at the poles.
            const Imath::V3d lon = latlong_direction(Imath::V2d(px, equator_), w_, h_);
            const Imath::V3d lat =
                latlong_direction(Imath::V2d(centre_, std::clamp(py, 0.0, double(h_ - 1))), w_, h_);
            dir = {lon.x * lat.z, lat.y, lon.z * lat.z};
            return true;
        }
        case EnvLayout::Cube: {
            // Sub-texel points stay on the texel's own face of the stacked image.
            const int f = std::clamp(y / w_, 0, 5);
            const double fy = std::clamp(py - f * w_, -0.5 + 1e-9, w_ - 0.5 - 1e-9);
            dir = origin_[f] + du_[f] * px + dv_[f] * fy;
            return true;
        }
        }
        return false;
    }

private:
    const EnvConvertOptions& o_;
    int w_, h_;
    Imath::V3d bx_, by_, bz_;
    Imath::V3d origin_[6], du_[6], dv_[6];
    double equator_ = 0, centre_ = 0;
};

double angle_between(const Imath::V3d& a, const Imath::V3d& b) {
    return fast_atan2(a.cross(b).length(), a.dot(b));
}

}  // namespace

namespace {

// One output texel (x, y) into dst: n x n lookups over its footprint, and
// for a sphere map its covered fraction as alpha.
// With a filter, one value at the texel's centre in place of the lookups.
void render_texel(const EnvironmentMap* env, const DirectionFilter* filter, const TexelDirections& dirs, int x,
                  int y, int n, bool alpha, int nc, float* dst, std::vector<float>& v, std::vector<double>& sum) {
    const int ne = filter ? filter->nchannels() : env->nchannels();
    // The texel's angular size, from the mapping itself.
    Imath::V3d c, cx, cy;
    double fp = 0;
    if (dirs.at(x, y, 0.5, 0.5, c)) {
        if (dirs.at(x, y, 1.0, 0.5, cx))
            fp = std::max(fp, 2 * angle_between(c, cx));
        if (dirs.at(x, y, 0.5, 1.0, cy))
            fp = std::max(fp, 2 * angle_between(c, cy));
    }
    const double lod = filter ? 0.0 : env->lod_for(fp / n);
    std::fill(sum.begin(), sum.end(), 0.0);
    int inside = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            Imath::V3d d;
            if (!dirs.at(x, y, (i + 0.5) / n, (j + 0.5) / n, d))
                continue;
            ++inside;
            if (filter)
                filter->value(d, v.data());
            else
                env->lookup_lod(d, lod, v.data());
            for (int k = 0; k < ne; ++k)
                sum[size_t(k)] += v[size_t(k)];
        }
    const double total = double(n) * n;
    double coverage = inside / total;
    // (The disc is convex: a texel whose corners are all
    // inside is wholly inside.)
    Imath::V3d corner;
    if (alpha && (inside < n * n || !dirs.at(x, y, 0, 0, corner) || !dirs.at(x, y, 1, 0, corner) ||
                  !dirs.at(x, y, 0, 1, corner) || !dirs.at(x, y, 1, 1, corner))) {
        // A texel the rim crosses: its covered fraction from a
        // finer grid of point tests (no lookups), and its
        // colour the mean of the samples inside the disc.
        constexpr int kFine = 16;
        int in = 0;
        Imath::V3d d, first;
        for (int j = 0; j < kFine; ++j)
            for (int i = 0; i < kFine; ++i)
                if (dirs.at(x, y, (i + 0.5) / kFine, (j + 0.5) / kFine, d) && in++ == 0)
                    first = d;
        coverage = in / double(kFine * kFine);
        if (inside == 0 && in > 0) {
            if (filter)
                filter->value(first, v.data());
            else
                env->lookup_lod(first, lod, v.data());
            for (int k = 0; k < ne; ++k)
                sum[size_t(k)] = v[size_t(k)];
            inside = 1;
        }
    }
    for (int k = 0; k < ne; ++k)  // premultiplied by coverage
        dst[k] = inside ? float(sum[size_t(k)] / inside * coverage) : 0.0f;
    if (alpha)
        dst[nc - 1] = float(coverage);
}

// Rows [y0, y1) of a lat-long or cube map through a filter, a tile of t x t
// texels at a time (the filter shares its work within a tile): each texel
// the filter's value at its centre.
void render_filtered_tiles(const DirectionFilter& filter, const TexelDirections& dirs, int w, int t, int64_t y0,
                           int64_t y1, int64_t ybegin, int nc, float* pixels) {
    std::vector<Imath::V3d> d;
    std::vector<float> v;
    for (int64_t ty = y0; ty < y1; ty += t)
        for (int tx = 0; tx < w; tx += t) {
            d.clear();
            const int64_t ey = std::min<int64_t>(y1, ty + t);
            const int ex = std::min(w, tx + t);
            for (int64_t y = ty; y < ey; ++y)
                for (int x = tx; x < ex; ++x) {
                    Imath::V3d dir(0, 0, 1);
                    dirs.at(x, int(y), 0.5, 0.5, dir);  // (always a direction outside a sphere map)
                    d.push_back(dir);
                }
            v.resize(d.size() * size_t(nc));
            filter.values(d.data(), int(d.size()), v.data());
            size_t k = 0;
            for (int64_t y = ty; y < ey; ++y)
                for (int x = tx; x < ex; ++x, ++k)
                    std::copy(&v[k * size_t(nc)], &v[k * size_t(nc)] + nc,
                              pixels + (size_t(y - ybegin) * size_t(w) + size_t(x)) * size_t(nc));
        }
}

// The output's shape for the options: sizes, channels and names.
Image output_shape(int channels, const EnvConvertOptions& o, bool allocate) {
    if (o.size < 1)
        throw UsageError("--size", "must be at least 1");
    const int w = o.layout == EnvLayout::LatLong ? 2 * o.size : o.size;
    const int h = o.layout == EnvLayout::Cube ? 6 * o.size : o.size;
    const bool alpha = o.layout == EnvLayout::Sphere;
    const int nc = channels + (alpha ? 1 : 0);
    Image out = allocate ? Image::uninitialized(w, h, nc) : Image();
    out.width = w, out.height = h, out.nchannels = nc;
    if (alpha) {
        out.alpha_channel = nc - 1;
        if (nc == 2)
            out.channelnames = {"Y", "A"};
        else if (nc == 4)
            out.channelnames = {"R", "G", "B", "A"};
    } else {
        out.alpha_channel = -1;
        out.channelnames = default_channel_names(nc);
    }
    return out;
}

}  // namespace

namespace {

// Rows [ybegin, yend) through env's lookups, or through o.filter (then env
// may be null).
void render_rows(const EnvironmentMap* env, const EnvConvertOptions& o, int ybegin, int yend, float* pixels,
                 std::atomic<int>* rows_done) {
    const int w = o.layout == EnvLayout::LatLong ? 2 * o.size : o.size;
    const int h = o.layout == EnvLayout::Cube ? 6 * o.size : o.size;
    const bool alpha = o.layout == EnvLayout::Sphere;
    const int ne = o.filter ? o.filter->nchannels() : env->nchannels();
    const int nc = ne + (alpha ? 1 : 0);
    const int n = o.filter ? 1 : std::max(1, o.samples);
    const TexelDirections dirs(o, w, h);
    std::mutex progress_mutex;  // o.progress is called one call at a time
    texkit::parallel_for_chunked(
        ybegin, yend, 16,
        [&](int64_t y0, int64_t y1) {
            std::vector<float> v(static_cast<size_t>(ne));
            std::vector<double> sum(static_cast<size_t>(ne));
            const bool tiled = o.filter && !alpha;  // (tiles of 4 x 4 texels, fewer on a smaller face)
            if (tiled)
                render_filtered_tiles(*o.filter, dirs, w, std::min(4, o.size), y0, y1, ybegin, nc, pixels);
            for (int64_t yy = tiled ? y1 : y0; yy < y1; ++yy)
                for (int x = 0; x < w; ++x) {
                    render_texel(env, o.filter, dirs, x, int(yy), n, alpha, nc,
                                 pixels + (size_t(yy - ybegin) * w + size_t(x)) * size_t(nc), v,
                                 sum);
                }
            const int done = *rows_done += int(y1 - y0);
            if (o.progress) {
                std::lock_guard<std::mutex> lock(progress_mutex);
                o.progress(done, h);
            }
        },
        parallel_options(o.threads));
}

}  // namespace

Image render_environment(const EnvironmentMap& env, const EnvConvertOptions& o) {
    Image out = output_shape(env.nchannels(), o, true);
    std::atomic<int> rows_done{0};
    render_rows(&env, o, 0, out.height, out.pixels.data(), &rows_done);
    return out;
}

Image render_filtered(const EnvConvertOptions& o) {
    if (!o.filter)
        throw Error("", "render_filtered needs a filter");
    Image out = output_shape(o.filter->nchannels(), o, true);
    std::atomic<int> rows_done{0};
    render_rows(nullptr, o, 0, out.height, out.pixels.data(), &rows_done);
    return out;
}

void render_environment_rows(const EnvironmentMap& env, const EnvConvertOptions& o, int ybegin, int yend,
                             float* pixels, std::atomic<int>* rows_done) {
    render_rows(&env, o, ybegin, yend, pixels, rows_done);
}

EnvironmentRows::EnvironmentRows(const EnvironmentMap& env, const EnvConvertOptions& opts,
                                 int band_rows)
    : env_(env), opts_(opts), shape_(output_shape(opts.filter ? opts.filter->nchannels() : env.nchannels(), opts, false)),
      band_rows_(std::max(1, band_rows)) {}

const float* EnvironmentRows::row(int y, std::vector<float>&) const {
    const int b = y / band_rows_;
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = bands_.find(b);
    if (it == bands_.end()) {
        // Rendered once, when a row of it is first asked for (the writer
        // compresses the band before meanwhile).
        const int y0 = b * band_rows_, y1 = std::min(shape_.height, y0 + band_rows_);
        std::vector<float> band(size_t(y1 - y0) * shape_.width * shape_.nchannels);
        render_environment_rows(env_, opts_, y0, y1, band.data(), &rows_done_);
        it = bands_.emplace(b, std::move(band)).first;
    }
    return it->second.data() + size_t(y - b * band_rows_) * shape_.width * shape_.nchannels;
}

void EnvironmentRows::prepare(int y0, int y1) const {
    std::vector<float> unused;
    for (int y = y0 - y0 % band_rows_; y < y1; y += band_rows_)
        row(y, unused);
}

void EnvironmentRows::done_before(int y, Consumer who) const {
    if (who != kWriter)
        return;
    std::lock_guard<std::mutex> lock(mutex_);
    while (!bands_.empty() && (bands_.begin()->first + 1) * band_rows_ <= y)
        bands_.erase(bands_.begin());
}

}  // namespace texkit
