#include "texkit/envconvert.h"

#include "texkit/error.h"

#include <OpenImageIO/parallel.h>

#include <algorithm>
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

namespace {

// Direction of point (u, v) in [0,1]^2 of output texel (x, y) of the layout;
// false where the layout has no direction (outside the sphere map's disc).
bool texel_direction(const EnvConvertOptions& o, int w, int h, int x, int y, double u, double v,
                     Imath::V3d& dir) {
    const double px = x + u - 0.5, py = y + v - 0.5;  // pixel-centre coordinates
    switch (o.layout) {
    case EnvLayout::Sphere: {
        // Memory row y is t = 1 - (y + 0.5)/h at its centre (texspace.h).
        const double s = (px + 0.5) / w, t = 1.0 - (py + 0.5) / h;
        Imath::V3d eye;
        if (!sphere_direction(s, t, eye))
            return false;
        dir = o.view.to_world(eye);
        return true;
    }
    case EnvLayout::LatLong:
        dir = latlong_direction(Imath::V2d(std::clamp(px, 0.0, double(w - 1)),
                                           std::clamp(py, 0.0, double(h - 1))),
                                w, h);
        return true;
    case EnvLayout::Cube: {
        // Sub-texel points stay on the texel's own face of the stacked image.
        const int n = w, f = std::clamp(y / n, 0, 5);
        const Imath::V2d p(px, std::clamp(py, f * n - 0.5 + 1e-9, f * n + n - 0.5 - 1e-9));
        CubeFace face;
        Imath::V2d pos;
        cube_face_of_pixel(p, n, face, pos);
        dir = cube_direction(face, pos, n).normalized();
        return true;
    }
    }
    return false;
}

double angle_between(const Imath::V3d& a, const Imath::V3d& b) {
    return std::atan2(a.cross(b).length(), a.dot(b));
}

}  // namespace

Image render_environment(const EnvironmentMap& env, const EnvConvertOptions& o) {
    if (o.size < 1)
        throw UsageError("--size", "must be at least 1");
    const int w = o.layout == EnvLayout::LatLong ? 2 * o.size : o.size;
    const int h = o.layout == EnvLayout::Cube ? 6 * o.size : o.size;
    const bool alpha = o.layout == EnvLayout::Sphere;
    const int nc = env.nchannels() + (alpha ? 1 : 0);
    Image out(w, h, nc);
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
    const int n = std::max(1, o.samples);
    OIIO::parallel_for_chunked(
        0, h, 0,
        [&](int64_t y0, int64_t y1) {
            std::vector<float> v(size_t(env.nchannels()));
            for (int64_t yy = y0; yy < y1; ++yy)
                for (int x = 0; x < w; ++x) {
                    const int y = int(yy);
                    // The texel's angular size, from the mapping itself.
                    Imath::V3d c, cx, cy;
                    double fp = 0;
                    if (texel_direction(o, w, h, x, y, 0.5, 0.5, c)) {
                        if (texel_direction(o, w, h, x, y, 1.0, 0.5, cx))
                            fp = std::max(fp, 2 * angle_between(c, cx));
                        if (texel_direction(o, w, h, x, y, 0.5, 1.0, cy))
                            fp = std::max(fp, 2 * angle_between(c, cy));
                    }
                    float* dst = out.at(x, y);
                    std::vector<double> sum(size_t(env.nchannels()), 0.0);
                    int inside = 0;
                    for (int j = 0; j < n; ++j)
                        for (int i = 0; i < n; ++i) {
                            Imath::V3d d;
                            if (!texel_direction(o, w, h, x, y, (i + 0.5) / n, (j + 0.5) / n, d))
                                continue;
                            ++inside;
                            env.lookup(d, fp / n, v.data());
                            for (size_t k = 0; k < v.size(); ++k)
                                sum[k] += v[k];
                        }
                    const double total = double(n) * n;
                    for (size_t k = 0; k < sum.size(); ++k)
                        dst[k] = float(sum[k] / total);  // premultiplied by coverage
                    if (alpha)
                        dst[nc - 1] = float(inside / total);
                }
        },
        OIIO::paropt(o.threads));
    return out;
}

}  // namespace texkit
