// The truth of a rough sphere lit by its environment (issue 23), and the
// error of rendered images against it:
//   texkit_ibl_truth SCENE.json SKY.exr TRUTH.exr [IMAGE.exr ...]
// For the scene's first sphere with a physical material (roughness,
// specular_color, diffuse), each pixel's centre ray that meets the sphere
// (analytically: no tessellation) gets
//     Int L(l) f(v, l) (n.l) dw,  f = D(h) Vis(n.v, n.l) F(v.h) + diffuse / pi,
// GGX's D with alpha = roughness^2, Smith's height-correlated visibility
// and Schlick's Fresnel from F0 = specular_color, summed over every texel of
// the lat-long SKY.exr (OpenEXR's layout: the last column is the first
// meridian again, and left out), each weighted by its solid angle; a texel
// near the specular lobe (within 6 alpha + 2 texels of the mirror
// direction) is summed as 4 x 4 sub-points of the sky's bilinear
// reconstruction when the lobe is narrower than 8 texels, so that it is not
// sampled at their centres alone. No split sum, no prefiltering, no MIP level: only
// the sky. Then
// one line per image:  IMAGE disc_psnr P disc_pixels N
// (the PSNR, peak 1, over the pixels whose ray meets the sphere).
#include "reflection_truth.h"

#include "texkit/env/envmap.h"
#include "texkit/env/prefilter.h"
#include "texkit/io/imageio.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace texkit;
using Imath::V3d;

namespace {

constexpr int kSub = 4;

struct Points {
    std::vector<V3d> dir, radiance;
    std::vector<double> omega;
};
struct SkyTexels {
    Points centre, sub;  // sub: kSub x kSub a texel, in the texels' order
    double texel_angle = 0;
};

SkyTexels sky_texels(const Image& sky) {
    const int w = sky.width, h = sky.height;
    SkyTexels s;
    const double dlon = 2 * M_PI / (w - 1), dlat = M_PI / (h - 1);
    s.texel_angle = dlat;
    auto texel = [&](int x, int y) {
        x = ((x % (w - 1)) + (w - 1)) % (w - 1);
        const float* p = sky.at(x, std::clamp(y, 0, h - 1));
        return V3d(p[0], p[1], p[2]);
    };
    auto add = [&](Points& p, double px, double py, double omega) {
        const V3d d = latlong_direction(Imath::V2d(px, py), w, h);
        const int x0 = int(std::floor(px)), y0 = int(std::floor(py));
        const double ax = px - x0, ay = py - y0;
        p.dir.push_back(d);
        p.omega.push_back(std::sqrt(std::max(0.0, 1 - d.y * d.y)) * omega);
        p.radiance.push_back((texel(x0, y0) * (1 - ax) + texel(x0 + 1, y0) * ax) * (1 - ay) +
                             (texel(x0, y0 + 1) * (1 - ax) + texel(x0 + 1, y0 + 1) * ax) * ay);
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x + 1 < w; ++x) {
            const double band = (y == 0 || y == h - 1) ? 0.5 : 1.0;  // the poles' rows are half texels
            add(s.centre, x, y, dlon * dlat * band);
            for (int j = 0; j < kSub; ++j)
                for (int i = 0; i < kSub; ++i) {
                    const double py = std::clamp(y - 0.5 + (j + 0.5) / kSub, 0.0, double(h - 1));
                    add(s.sub, x - 0.5 + (i + 0.5) / kSub, py, dlon * dlat * band / (kSub * kSub));
                }
        }
    return s;
}

V3d shade(const SkyTexels& sky, const SceneMaterial& m, const V3d& n, const V3d& dir) {
    const V3d v = -dir;
    const double nov = std::max(1e-6, n.dot(v));
    const double alpha = m.roughness * m.roughness, a2 = alpha * alpha;
    const V3d f0(m.specular_color.x, m.specular_color.y, m.specular_color.z);
    const V3d kd = V3d(m.diffuse.x, m.diffuse.y, m.diffuse.z) / M_PI;
    const V3d r = n * (2 * nov) - v;  // the mirror direction
    // (A lobe wider than 8 texels is smooth at their scale: centres suffice.)
    const double near = 2 * alpha < 8 * sky.texel_angle ? std::cos(std::min(M_PI, 6 * alpha + 2 * sky.texel_angle)) : 2;
    auto point = [&](const Points& p, size_t j) {
        const V3d& l = p.dir[j];
        const double nol = n.dot(l);
        if (nol <= 0)
            return V3d(0, 0, 0);
        const V3d hv = (l + v).normalized();
        const double voh = std::max(0.0, v.dot(hv));
        const double vis =
            0.5 / (nol * std::sqrt(nov * nov * (1 - a2) + a2) + nov * std::sqrt(nol * nol * (1 - a2) + a2));
        const double fc = std::pow(1 - voh, 5);
        const V3d spec = (f0 + (V3d(1, 1, 1) - f0) * fc) * (ggx_d(n.dot(hv), alpha) * vis);
        const V3d f = spec + kd;
        const V3d& L = p.radiance[j];
        return V3d(L.x * f.x, L.y * f.y, L.z * f.z) * (nol * p.omega[j]);
    };
    V3d sum(0, 0, 0);
    for (size_t j = 0; j < sky.centre.dir.size(); ++j) {
        if (r.dot(sky.centre.dir[j]) < near) {
            sum += point(sky.centre, j);
            continue;
        }
        for (size_t k = j * kSub * kSub; k < (j + 1) * kSub * kSub; ++k)
            sum += point(sky.sub, k);
    }
    return sum;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: texkit_ibl_truth SCENE.json SKY.exr TRUTH.exr [IMAGE.exr ...]\n");
        return 2;
    }
    try {
        const Scene sc = load_scene(argv[1]);
        size_t index = sc.objects.size();
        for (size_t i = 0; i < sc.objects.size() && index == sc.objects.size(); ++i)
            if (sc.objects[i].kind == SceneObject::Kind::Sphere && sc.objects[i].material.physical)
                index = i;
        if (index == sc.objects.size())
            throw Error(argv[1], "no sphere with a physical material");
        const ColorConfig config;
        const SkyTexels sky = sky_texels(read_image(argv[2], config, ReadOptions{}));
        const SceneMaterial& m = sc.objects[index].material;
        const texkit_ref::ReflectionTruth t = texkit_ref::sphere_truth(
            sc, index, 1, 0.9, [&](const V3d& n, const V3d& dir) { return shade(sky, m, n, dir); });
        OIIO::ImageSpec spec(t.image.width, t.image.height, 3, OIIO::TypeDesc::FLOAT);
        auto out = OIIO::ImageOutput::create(argv[3]);
        if (!out || !out->open(argv[3], spec) || !out->write_image(OIIO::TypeDesc::FLOAT, t.image.pixels.data()) ||
            !out->close())
            throw Error(argv[3], "cannot write");
        for (int i = 4; i < argc; ++i) {
            const Image img = read_image(argv[i], config, ReadOptions{});
            const texkit_ref::RegionRms r = texkit_ref::region_rms(t, img);
            std::printf("%s disc_psnr %.2f disc_pixels %lld\n", argv[i], 20 * std::log10(1 / r.disc),
                        r.disc_pixels);
        }
    } catch (const Error& e) {
        std::fprintf(stderr, "texkit_ibl_truth: %s\n", e.message().c_str());
        return 1;
    }
    return 0;
}
