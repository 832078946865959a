// The supersampled truth of a mirror sphere's environment reflection, for
// texrender's and OpenGL's images to be measured against (tests/unit/
// test_shading.cpp, tests/reference/reflection_truth.cpp).
//
// Per pixel, k x k stratified sub-pixel rays from the camera are intersected
// analytically with the sphere (exact normal, no tessellation), reflected
// (R = V - 2 N (N.V)), and each R is looked up bilinearly in level 0 of the
// environment file by the OpenGL reference's own mappings
// (plain_environment.h: GL_SPHERE_MAP's s and t of the eye-space R for a
// sphere map, OpenEXR's LatLongMap and CubeMap of the world-space R for the
// others), not by texkit's EnvironmentMap; the pixel is their mean. The rays
// and the eye frame are made here too, from the scene's camera (gluLookAt's
// frame, the vertical field of view), not by texkit's Camera. Only the scene
// reader and the environment reader (read_environment, as texkit_glref's)
// are texkit's. Sub-rays that miss the sphere see the background.
//
// Regions: the disc is the pixels whose k x k sub-rays all hit the sphere
// (silhouette pixels, whose coverage is an antialiasing matter, are left
// out); the rim band is the disc's pixels whose centre ray meets the sphere
// with an impact parameter of at least rim x radius (the outer 10% of the
// apparent radius by default: normals more than 64 degrees from the view).
#pragma once

#include "plain_environment.h"

#include "texkit/imaging/color.h"
#include "texkit/env/envinput.h"
#include "texkit/core/error.h"
#include "texkit/core/image.h"
#include "texkit/io/imageio.h"
#include "texkit/scene/scene.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace texkit_ref {

struct ReflectionTruth {
    texkit::Image image;          // RGB, linear
    std::vector<uint8_t> region;  // per pixel: 0 outside the disc, 1 disc, 2 disc and rim band
};

struct RegionRms {
    double disc = 0, rim = 0;  // RMS over the region's pixels and the RGB channels
    long long disc_pixels = 0, rim_pixels = 0;
};

// The truth for the scene's object `index`, a sphere (uniform scale): k x k
// sub-rays a pixel, each that hits it shaded by shade(n, dir) (the unit
// normal there and the ray's unit direction, world space), each that misses
// the background.
template <class Shade>
ReflectionTruth sphere_truth(const texkit::Scene& scene, size_t index, int k, double rim, const Shade& shade) {
    using Imath::V3d;
    const texkit::SceneObject& o = scene.objects.at(index);
    if (o.kind != texkit::SceneObject::Kind::Sphere)
        throw texkit::Error(scene.path, "object " + std::to_string(index) + " is not a sphere");
    // (An orthographic camera's rays are parallel, but texrender and
    // GL_SPHERE_MAP reflect the direction from the eye point: not compared.)
    if (scene.camera.orthographic)
        throw texkit::Error(scene.path, "the truth is for perspective cameras");
    V3d centre, ax, ay, az;
    o.transform.multVecMatrix(V3d(0, 0, 0), centre);
    o.transform.multDirMatrix(V3d(1, 0, 0), ax);
    o.transform.multDirMatrix(V3d(0, 1, 0), ay);
    o.transform.multDirMatrix(V3d(0, 0, 1), az);
    const double radius = 0.5 * ax.length();  // make_mesh's sphere has radius 1/2
    if (std::abs(ay.length() - ax.length()) > 1e-9 * ax.length() ||
        std::abs(az.length() - ax.length()) > 1e-9 * ax.length())
        throw texkit::Error(scene.path, "the sphere's scale is not uniform");
    const int w = scene.image.width, h = scene.image.height;
    // The eye frame (gluLookAt's): -z along the view, x = up x z, y = z x x.
    const texkit::SceneCamera& sc = scene.camera;
    const V3d cz = (sc.position - sc.look_at).normalized();
    const V3d cx = sc.up.cross(cz).normalized();
    const V3d cy = cz.cross(cx);
    const double th = std::tan(sc.fov * M_PI / 360.0), aspect = double(w) / h;
    const V3d bg(scene.image.background.x, scene.image.background.y, scene.image.background.z);

    ReflectionTruth t;
    t.image = texkit::Image(w, h, 3);
    t.region.assign(size_t(w) * size_t(h), 0);
    // The ray through screen point (sx, sy) (pixels, y down): its origin and
    // unit direction.
    auto ray = [&](double sx, double sy, V3d& org, V3d& dir) {
        const double xn = 2 * sx / w - 1, yn = 1 - 2 * sy / h;
        org = sc.position;
        dir = (cx * (xn * th * aspect) + cy * (yn * th) - cz).normalized();
    };
    // The nearest hit's distance along the ray (false: a miss).
    auto hit = [&](const V3d& org, const V3d& dir, double& dist) {
        const V3d oc = org - centre;
        const double b = oc.dot(dir), c = oc.dot(oc) - radius * radius, disc = b * b - c;
        if (disc < 0)
            return false;
        dist = -b - std::sqrt(disc);
        return dist > 0;
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            V3d sum(0, 0, 0);
            int hits = 0;
            for (int j = 0; j < k; ++j)
                for (int i = 0; i < k; ++i) {
                    V3d org, dir;
                    ray(x + (i + 0.5) / k, y + (j + 0.5) / k, org, dir);
                    double dist = 0;
                    if (!hit(org, dir, dist)) {
                        sum += bg;
                        continue;
                    }
                    ++hits;
                    sum += shade((org + dir * dist - centre).normalized(), dir);
                }
            sum /= double(k * k);
            float* p = t.image.at(x, y);
            p[0] = float(sum.x), p[1] = float(sum.y), p[2] = float(sum.z);
            if (hits == k * k) {
                V3d org, dir;
                ray(x + 0.5, y + 0.5, org, dir);
                const V3d oc = centre - org;
                const double impact = (oc - dir * oc.dot(dir)).length();
                t.region[size_t(y) * size_t(w) + size_t(x)] = impact >= rim * radius ? 2 : 1;
            }
        }
    return t;
}

// The mirror's truth for the scene's object `index`, a sphere with an
// environment; k x k sub-rays a pixel.
inline ReflectionTruth reflection_truth(const texkit::Scene& scene, size_t index, const texkit::ColorConfig& config,
                                        int k = 16, double rim = 0.9) {
    using Imath::V3d;
    const texkit::SceneObject& o = scene.objects.at(index);
    if (o.kind != texkit::SceneObject::Kind::Sphere || o.material.environment.empty())
        throw texkit::Error(scene.path, "object " + std::to_string(index) + " is not a sphere with an environment");
    // The environment's level 0, read as texkit_glref reads it.
    const texkit::EnvironmentInput in =
        texkit::read_environment(o.material.environment, "", false, config, texkit::ReadOptions{});
    const PlainEnvironment env(rgb_of(in.image), in.layout);
    const bool eye_space = in.layout == texkit::EnvLayout::Sphere;
    const texkit::SceneCamera& sc = scene.camera;
    const V3d cz = (sc.position - sc.look_at).normalized();
    const V3d cx = sc.up.cross(cz).normalized();
    const V3d cy = cz.cross(cx);
    return sphere_truth(scene, index, k, rim, [&](const V3d& n, const V3d& dir) {
        const V3d r = dir - n * (2 * n.dot(dir));
        const V3d d = eye_space ? V3d(r.dot(cx), r.dot(cy), r.dot(cz)) : r;
        float ev[3];
        env.lookup(Imath::V3f(float(d.x), float(d.y), float(d.z)), ev);
        return V3d(ev[0], ev[1], ev[2]);
    });
}

// The RMS error of img (RGB or more, the first three channels) against the
// truth over the disc and over the rim band.
inline RegionRms region_rms(const ReflectionTruth& t, const texkit::Image& img) {
    if (img.width != t.image.width || img.height != t.image.height || img.nchannels < 3)
        throw texkit::Error("", "the image is not the truth's size, or not RGB");
    double sd = 0, sr = 0;
    RegionRms r;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const uint8_t g = t.region[size_t(y) * size_t(img.width) + size_t(x)];
            if (!g)
                continue;
            double e = 0;
            for (int c = 0; c < 3; ++c) {
                const double d = double(img.at(x, y)[c]) - double(t.image.at(x, y)[c]);
                e += d * d;
            }
            sd += e;
            ++r.disc_pixels;
            if (g == 2) {
                sr += e;
                ++r.rim_pixels;
            }
        }
    r.disc = r.disc_pixels ? std::sqrt(sd / (3.0 * double(r.disc_pixels))) : 0;
    r.rim = r.rim_pixels ? std::sqrt(sr / (3.0 * double(r.rim_pixels))) : 0;
    return r;
}

}  // namespace texkit_ref
