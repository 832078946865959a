// A shadow texture (shadowbake --bake-object): the object's texels, the
// light's maps looked up at each texel's surface point, the padding.
#include "texkit/bake/shadowtexture.h"

#include "texkit/render/geometry.h"
#include "texkit/core/parallel.h"
#include "texkit/render/raster.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace texkit {

using Imath::V3d;

namespace {

// An object's triangle in texture space: texel positions (memory rows, y
// down) and world positions.
struct BakeTriangle {
    double x[3], y[3];
    V3d world[3];
    V3d normal;  // geometric, unit, on the side of the vertex normals
};

std::vector<BakeTriangle> bake_triangles(const Scene& scene, const std::vector<size_t>& objects, int w, int h) {
    std::vector<BakeTriangle> tris;
    for (size_t oi : objects) {
        const SceneObject& o = scene.objects[oi];
        const Mesh m = make_mesh(o);
        const Imath::M44d N = o.transform.inverse().transposed();
        for (size_t k = 0; k + 2 < m.tri.size(); k += 3) {
            BakeTriangle t;
            V3d nsum(0, 0, 0);
            for (int v = 0; v < 3; ++v) {
                const size_t i = size_t(m.tri[k + size_t(v)]);
                const V3d& stq = m.stq[i];  // the object's own texture space: no repeat
                t.x[v] = stq.x / stq.z * w;
                t.y[v] = (1 - stq.y / stq.z) * h;
                o.transform.multVecMatrix(m.p[i], t.world[v]);
                V3d n;
                N.multDirMatrix(m.n[i], n);
                nsum += n;
            }
            V3d fn = (t.world[1] - t.world[0]).cross(t.world[2] - t.world[0]);
            fn = fn.length() > 0 ? fn.normalized() : nsum.normalized();
            t.normal = fn.dot(nsum) < 0 ? -fn : fn;
            tris.push_back(t);
        }
    }
    return tris;
}

// Which triangle each texel takes (the nearest; the first on ties), and
// where on it.
struct Coverage {
    std::vector<int> tri;  // -1: not covered
    std::vector<std::array<double, 3>> l;
    std::vector<double> distance;
    long long covered = 0, overlapping = 0;
};

Coverage cover_texels(const std::vector<BakeTriangle>& tris, int w, int h) {
    Coverage c;
    const size_t n = size_t(w) * size_t(h);
    c.tri.assign(n, -1);
    c.l.resize(n);
    c.distance.assign(n, std::numeric_limits<double>::infinity());
    std::vector<unsigned char> inside(n, 0);
    for (size_t ti = 0; ti < tris.size(); ++ti)
        rasterize_conservative(tris[ti].x, tris[ti].y, w, h, [&](int i, int j, const TexelHit& hit) {
            const size_t k = size_t(j) * size_t(w) + size_t(i);
            if (hit.interior && inside[k] < 2)
                ++inside[k];
            if (hit.distance < c.distance[k]) {
                c.distance[k] = hit.distance;
                c.tri[k] = int(ti);
                c.l[k] = {hit.l[0], hit.l[1], hit.l[2]};
            }
        });
    for (size_t k = 0; k < n; ++k) {
        c.covered += c.tri[k] >= 0;
        c.overlapping += inside[k] > 1;
    }
    return c;
}

// An area light's lookups: each map's filter is the share of the light that
// its point stands for (a disc of radius / sqrt(maps) on the light; a
// square of 2 softness texels at least), projected through the blockers
// onto the receiver, PCSS-style: the blockers' mean depth from a search of
// the first map over the light's reach. The maps' edges then merge into
// one penumbra instead of showing as many hard edges as there are maps.
// A point that nothing in the reach blocks is lit without looking at the
// maps (clear_of_blockers is a bound). The taps over all maps are about as
// many as a point light's 16 maps of the same softness take, at least one
// a map; each map's disc turned by the golden angle from the last.
// The receiver's plane (through p, along e1 and e2) in the view of at: its
// change in depth per texel in x and y (0, 0 when it is edge-on to the
// light, or leaves the view).
Imath::V2d plane_gradient(const ShadowMap& map, const MapPoint& at, const V3d& p, const V3d& e1, const V3d& e2) {
    const MapPoint a = locate(map, p + e1 * (at.texel / std::max(e1.length(), 1e-300)), false);
    const MapPoint b = locate(map, p + e2 * (at.texel / std::max(e2.length(), 1e-300)), false);
    if (a.view != at.view || b.view != at.view)
        return {0, 0};
    const double ax = a.x - at.x, ay = a.y - at.y, bx = b.x - at.x, by = b.y - at.y;
    const double det = ax * by - ay * bx;
    if (!(std::abs(det) > 1e-3))
        return {0, 0};
    const double az = a.depth - at.depth, bz = b.depth - at.depth;
    return {(az * by - bz * ay) / det, (bz * ax - az * bx) / det};
}

double area_visibility(const V3d& p, const V3d& e1, const V3d& e2, double tan_theta,
                       const std::vector<ShadowMap>& maps, const BakeOptions& opts, bool directional) {
    const MapPoint at = locate(maps[0], p);
    const double n = double(maps.size());
    const double slope = std::min(tan_theta, 10.0);
    const int grid = int(std::ceil(2 * opts.softness)) + 1;
    const int taps = std::max(1, int(std::lround(grid * grid * 16 / n)));
    double radius = opts.softness;
    if (at.view) {
        const double d = at.depth, nearest_caster = at.view->min_depths.back().pixels[0];
        const double t = directional ? std::tan(opts.light_radius * M_PI / 180) : opts.light_radius;
        // The reach: where a blocker of any point of the light can be.
        auto spread = [&](double z) { return directional ? t * (d - z) : t * (d - z) / std::max(z, 1e-9); };
        const double reach = std::min(spread(nearest_caster) / at.texel, 256.0);
        // The receiver's own plane is no blocker (nor is it, one texel on,
        // at a map's filter's reach).
        // The blockers: what is nearer than the receiver's own plane (but
        // the bias); with none in the reach, p is lit.
        const double below = d - opts.bias - 1.5 * at.texel * slope;
        const Imath::V2d gradient = plane_gradient(maps[0], at, p, e1, e2);
        if (clear_of_blockers(at, reach, below, gradient))
            return 1;
        const double blocker = mean_blocker_depth(at, below, gradient, reach, 6);
        if (blocker > 0)
            radius = std::max(radius, spread(blocker) / std::sqrt(n) / at.texel);
    }
    const double golden = M_PI * (3 - std::sqrt(5.0));
    double sum = 0;
    for (size_t k = 0; k < maps.size(); ++k) {
        const MapPoint mk = locate(maps[k], p, false);
        if (!mk.view) {
            sum += 1;
            continue;
        }
        // shadowmap.cpp's bias, over the wider filter.
        const double texel = at.view ? at.texel : locate(maps[k], p).texel;
        sum += disc_pcf(mk, opts.bias + (1.5 + radius) * texel * slope, radius, taps, double(k) * golden);
    }
    return sum / n;
}

// The mean visibility of a surface point over the maps of the light's points.
double texel_visibility(const BakeTriangle& t, const std::array<double, 3>& l, const SceneLight& light,
                        const std::vector<ShadowMap>& maps, const BakeOptions& opts) {
    const V3d p = t.world[0] * l[0] + t.world[1] * l[1] + t.world[2] * l[2];
    const V3d L = light.kind == SceneLight::Kind::Directional ? -light.direction.normalized()
                                                              : (light.position - p).normalized();
    const double ndl = std::clamp(std::abs(t.normal.dot(L)), 1e-6, 1.0);
    const double tan_theta = std::sqrt(std::max(0.0, 1 - ndl * ndl)) / ndl;
    if (opts.light_radius > 0 && maps.size() > 1)
        return area_visibility(p, t.world[1] - t.world[0], t.world[2] - t.world[0], tan_theta, maps, opts,
                               light.kind == SceneLight::Kind::Directional);
    ShadowQuery q;
    q.p = p;
    q.bias = opts.bias;
    q.softness = opts.softness;
    q.tan_theta = tan_theta;
    double sum = 0;
    for (const ShadowMap& m : maps)
        sum += m.visibility(q);
    return sum / double(maps.size());
}

// Padding: each pass gives the uncovered texels beside covered ones the
// mean of those neighbours; what is left gets the mean of all covered
// texels, so that coarse MIP levels do not pull in a made-up value.
void dilate(Image& img, std::vector<int>& covered, int passes) {
    const int w = img.width, h = img.height;
    for (int pass = 0; pass < passes; ++pass) {
        std::vector<int> next = covered;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const size_t k = size_t(y) * size_t(w) + size_t(x);
                if (covered[k] >= 0)
                    continue;
                double sum = 0;
                int count = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int xx = x + dx, yy = y + dy;
                        if (xx < 0 || yy < 0 || xx >= w || yy >= h)
                            continue;
                        const size_t kk = size_t(yy) * size_t(w) + size_t(xx);
                        if (covered[kk] >= 0)
                            sum += img.pixels[kk], ++count;
                    }
                if (count) {
                    img.pixels[k] = float(sum / count);
                    next[k] = 0;
                }
            }
        covered.swap(next);
    }
    double sum = 0;
    long long count = 0;
    for (size_t k = 0; k < covered.size(); ++k)
        if (covered[k] >= 0)
            sum += img.pixels[k], ++count;
    const float rest = count ? float(sum / double(count)) : 1.0f;
    for (size_t k = 0; k < covered.size(); ++k)
        if (covered[k] < 0)
            img.pixels[k] = rest;
}

}  // namespace

ShadowTexture bake_shadow_texture(const Scene& scene, const std::vector<size_t>& objects, const SceneLight& light,
                                  const std::vector<ShadowMap>& maps, const BakeOptions& opts) {
    const int w = opts.width, h = opts.height;
    if (opts.light_radius > 0 && maps.size() > 1 && !maps[0].views.empty() && maps[0].views[0].min_depths.empty())
        throw std::invalid_argument("bake_shadow_texture: an area light's first map needs its min_depths");
    const std::vector<BakeTriangle> tris = bake_triangles(scene, objects, w, h);
    const Coverage cov = cover_texels(tris, w, h);
    ShadowTexture out;
    out.visibility = Image(w, h, 1);
    out.visibility.channelnames = {"Y"};
    out.visibility.alpha_channel = -1;
    std::atomic<int> rows{0};
    std::mutex progress_mutex;
    texkit::parallel_for_chunked(
        0, h, 16,
        [&](int64_t y0, int64_t y1) {
            for (int64_t y = y0; y < y1; ++y) {
                for (int x = 0; x < w; ++x) {
                    const size_t k = size_t(y) * size_t(w) + size_t(x);
                    if (cov.tri[k] >= 0)
                        out.visibility.pixels[k] =
                            float(texel_visibility(tris[size_t(cov.tri[k])], cov.l[k], light, maps, opts));
                }
            }
            const int done = rows += int(y1 - y0);
            if (opts.progress) {
                std::lock_guard<std::mutex> lock(progress_mutex);
                opts.progress(done, h);
            }
        },
        parallel_options(opts.threads));
    std::vector<int> covered = cov.tri;
    dilate(out.visibility, covered, opts.padding);
    out.covered = double(cov.covered) / (double(w) * h);
    out.overlapping = cov.covered ? double(cov.overlapping) / double(cov.covered) : 0;
    return out;
}

}  // namespace texkit
