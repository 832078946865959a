#include "texkit/bake/lightview.h"

#include "texkit/core/error.h"
#include "texkit/core/parallel.h"
#include "texkit/core/suggest.h"
#include "texkit/env/envmap.h"
#include "texkit/render/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace texkit {

using Imath::V2d;
using Imath::V3d;

Imath::Box3d caster_bounds(const Scene& scene) {
    Imath::Box3d box;
    for (const SceneObject& o : scene.objects) {
        if (o.casts_shadows)
            box.extendBy(world_bounds(o));
    }
    return box;
}

size_t find_scene_light(const Scene& scene, const std::string& name) {
    if (const int k = find_light(scene.lights, name); k >= 0)
        return size_t(k);
    const std::vector<std::string> all = light_names(scene.lights);
    std::string names;
    for (const std::string& n : all)
        names += (names.empty() ? "" : ", ") + n;
    const std::string hint = did_you_mean(name, all);
    throw UsageError("--light", "'" + name + "' is no light of " + scene.path +
                                    (!hint.empty() ? hint : names.empty() ? " (it has none)" : " (its lights: " + names + ")"));
}

namespace {

std::array<V3d, 8> corners(const Imath::Box3d& b) {
    std::array<V3d, 8> c;
    for (int i = 0; i < 8; ++i)
        c[size_t(i)] = V3d(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z);
    return c;
}

V3d up_for(const V3d& dir) { return std::abs(dir.normalized().y) < 0.99 ? V3d(0, 1, 0) : V3d(1, 0, 0); }

// Near and far of a perspective view from p over the casters: far just past
// the farthest corner, near just before the nearest (a thousandth of far
// when p is inside the bounds), for depth precision.
void fit_depth(SceneCamera& cam, double nearest, double farthest) {
    if (!(farthest > 0))
        throw Error("", "nothing that casts shadows is in front of the light");
    cam.far = farthest * 1.001 + 1e-9;
    cam.near = std::max(nearest * 0.999, cam.far * 1e-3);
}

SceneCamera spot_camera(const SceneLight& l, const Imath::Box3d& casters) {
    SceneCamera cam;
    const V3d dir = l.direction.normalized();
    cam.position = l.position;
    cam.look_at = l.position + dir;
    cam.up = up_for(dir);
    cam.fov = std::min(179.0, 2 * l.cone);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const V3d& c : corners(casters)) {
        const double d = (c - l.position).dot(dir);
        lo = std::min(lo, d), hi = std::max(hi, d);
    }
    fit_depth(cam, casters.intersects(l.position) ? 0 : lo, hi);
    return cam;
}

SceneCamera directional_camera(const SceneLight& l, const Imath::Box3d& casters, int size) {
    const V3d dir = l.direction.normalized();
    const V3d z = -dir, x = up_for(dir).cross(z).normalized(), y = z.cross(x);
    Imath::Box3d box;  // the casters in the light's frame
    for (const V3d& c : corners(casters))
        box.extendBy(V3d(c.dot(x), c.dot(y), c.dot(dir)));
    const V3d mid = (box.min + box.max) / 2.0, half = (box.max - box.min) / 2.0;
    // One texel more on each side, so the bounds lie inside the texel centres.
    const double h = std::max({half.x, half.y, 1e-9}) * (1 + 2.0 / size);
    const double margin = std::max({(box.max.z - box.min.z) * 0.01, h * 1e-3, 1e-6});
    SceneCamera cam;
    cam.orthographic = true;
    cam.height = 2 * h;
    cam.position = x * mid.x + y * mid.y + dir * (box.min.z - margin);
    cam.look_at = cam.position + dir;
    cam.up = y;
    cam.near = margin * 0.5;
    cam.far = box.max.z - box.min.z + margin * 1.5;
    return cam;
}

std::vector<SceneCamera> point_cameras(const SceneLight& l, const Imath::Box3d& casters, int n) {
    double farthest = 0;
    for (const V3d& c : corners(casters))
        farthest = std::max(farthest, (c - l.position).length());
    const V3d nearest_point(std::clamp(l.position.x, casters.min.x, casters.max.x),
                            std::clamp(l.position.y, casters.min.y, casters.max.y),
                            std::clamp(l.position.z, casters.min.z, casters.max.z));
    std::vector<SceneCamera> cams;
    for (int f = 0; f < 6; ++f) {
        // OpenEXR's face frames (envmap.h), as texrender --cubemap-at.
        V3d origin, a, b;
        cube_face_affine(CubeFace(f), n, origin, a, b);
        SceneCamera cam;
        cam.position = l.position;
        cam.look_at = l.position + origin + a * ((n - 1) / 2.0) + b * ((n - 1) / 2.0);
        cam.up = -b;
        cam.fov = 2 * std::atan(double(n) / (n - 1)) * 180.0 / M_PI;
        fit_depth(cam, (nearest_point - l.position).length() / std::sqrt(3.0), farthest);
        cams.push_back(cam);
    }
    return cams;
}

}  // namespace

std::vector<SceneCamera> light_cameras(const SceneLight& light, const Imath::Box3d& casters, int size) {
    if (casters.isEmpty())
        throw Error("", "no object casts shadows (the scene has none, or casts_shadows is false for all)");
    switch (light.kind) {
    case SceneLight::Kind::Spot: return {spot_camera(light, casters)};
    case SceneLight::Kind::Directional: return {directional_camera(light, casters, size)};
    case SceneLight::Kind::Point: break;
    }
    return point_cameras(light, casters, size);
}

ShadowMap render_shadow_map(const Scene& scene, const std::vector<SceneCamera>& cameras, int size,
                            const RenderOptions& opts) {
    ShadowMap map;
    for (const SceneCamera& cam : cameras) {
        ShadowView v;
        v.depth = render_depth(scene, cam, size, size, [](const SceneObject& o) { return o.casts_shadows; }, opts);
        // The matrices as the file stores them (floats), so that a baked
        // texture and a live lookup of the file agree to the bit.
        ParamValueList attrs;
        add_camera_attributes(cam, size, size, attrs);
        for (int k = 0; k < 2; ++k) {
            const float* m = static_cast<const float*>(attrs[k].data());
            Imath::M44d& to = k == 0 ? v.to_camera : v.to_screen;
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j)
                    to[i][j] = m[i * 4 + j];
        }
        v.from_screen = v.to_screen.inverse();
        map.views.push_back(std::move(v));
    }
    return map;
}

Image depth_to_moments(const Image& depth, const EvsmParams& params) {
    Image m(depth.width, depth.height, 4);
    m.channelnames = {"neg", "neg2", "pos", "pos2"};
    m.alpha_channel = -1;
    for (size_t i = 0; i < depth.npixels(); ++i)
        evsm_moments(double(depth.pixels[i]), params, &m.pixels[4 * i]);
    return m;
}

std::vector<SceneLight> area_light_points(const SceneLight& light, double radius, int n, const V3d& target) {
    if (radius <= 0 || n <= 1)
        return {light};
    // Vogel's spiral: n points spread evenly over the unit disc.
    const double golden = M_PI * (3 - std::sqrt(5.0));
    const V3d axis = light.kind == SceneLight::Kind::Point ? (target - light.position).normalized()
                                                           : light.direction.normalized();
    const V3d u = up_for(axis).cross(axis).normalized(), w = axis.cross(u);
    std::vector<SceneLight> points;
    for (int i = 0; i < n; ++i) {
        const double r = std::sqrt((i + 0.5) / n), a = i * golden;
        const V2d d(r * std::cos(a), r * std::sin(a));
        SceneLight p = light;
        if (light.kind == SceneLight::Kind::Directional) {
            const double t = std::tan(radius * M_PI / 180.0);  // the cone's half-angle
            p.direction = (axis + (u * d.x + w * d.y) * t).normalized();
        } else {
            p.position = light.position + (u * d.x + w * d.y) * radius;
        }
        points.push_back(p);
    }
    return points;
}
}  // namespace texkit
