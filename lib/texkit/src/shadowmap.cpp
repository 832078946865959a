#include "texkit/shadowmap.h"

#include "texkit/error.h"

#include <algorithm>
#include <cmath>

namespace texkit {

using Imath::V3d;
using Imath::V4d;

namespace {

V4d times(const V4d& p, const Imath::M44d& m) {
    V4d r(0, 0, 0, 0);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            r[j] += p[i] * m[i][j];
    return r;
}

double view_visibility(const ShadowView& v, const V3d& p, double bias, double tan_theta) {
    const V4d ph(p.x, p.y, p.z, 1);
    const V4d sp = times(ph, v.to_screen), cp = times(ph, v.to_camera);
    if (!(sp.w > 0))
        return 1;
    const double x = sp.x / sp.w, y = sp.y / sp.w;
    if (x < -1 || x > 1 || y < -1 || y > 1)
        return 1;
    const double d = -cp.z / cp.w;  // depth in front of the light
    const Image& depth = v.depth;
    {
        // One texel's width on the receiver: unproject a texel over.
        const V4d w = times(V4d((x + 2.0 / depth.width) * sp.w, y * sp.w, sp.z, sp.w), v.from_screen);
        const V3d pq(w.x / w.w, w.y / w.w, w.z / w.w);
        bias += 1.5 * (pq - p).length() * std::min(tan_theta, 10.0);
    }
    // Memory coordinates: screen y up is row 0 at the top.
    const double fx = (x + 1) / 2 * depth.width - 0.5, fy = (1 - y) / 2 * depth.height - 0.5;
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

Imath::M44d matrix_attribute(const OIIO::ImageSpec& spec, const char* name, const std::string& path) {
    const OIIO::ParamValue* a = spec.find_attribute(name, OIIO::TypeMatrix44);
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

}  // namespace

double ShadowMap::visibility(const V3d& p, double bias, double tan_theta) const {
    double lit = 1;
    for (const ShadowView& v : views)
        lit = std::min(lit, view_visibility(v, p, bias, tan_theta));
    return lit;
}

ShadowMap read_shadow_map(const std::string& path, const ColorConfig& config, const ReadOptions& ro) {
    ReadOptions o = ro;
    o.data = true;
    ShadowMap m;
    ShadowView v;
    v.depth = read_image(path, config, o);
    const OIIO::ImageSpec spec = read_spec(path);
    v.to_camera = matrix_attribute(spec, "worldtocamera", path);
    v.to_screen = matrix_attribute(spec, "worldtoscreen", path);
    v.from_screen = v.to_screen.inverse();
    m.views.push_back(std::move(v));
    return m;
}

}  // namespace texkit
