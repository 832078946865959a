#include "texkit/render/render.h"

#include "texkit/render/assets.h"
#include "texkit/env/envmap.h"
#include "texkit/core/error.h"
#include "texkit/render/raster.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

namespace texkit {

using Imath::V3d;

namespace {

// The image against the limits, before any work: samples, depth and the
// colour (the largest AOV) in memory.
void check_image_limits(const Scene& sc, const RenderOptions& opts) {
    const int ns = sc.image.samples;
    const int64_t bytes = int64_t(sc.image.width) * ns * sc.image.height * ns * int64_t(4 + 3 * 4);
    const std::string size = std::to_string(sc.image.width) + "x" + std::to_string(sc.image.height);
    if (sc.image.width > opts.limits.max_side || sc.image.height > opts.limits.max_side)
        throw UsageError(sc.path, "image: " + size + " is wider or taller than --max-side");
    if (bytes > opts.limits.max_bytes)
        throw UsageError(sc.path, "image: " + size + " at " + std::to_string(ns) + "x" + std::to_string(ns) +
                                      " samples needs " + std::to_string(bytes >> 20) + " MiB, over --max-gib");
}

// Progress and statistics of the bands, from any thread.
struct BandReport {
    const RenderOptions& opts;
    int rows, ns;
    std::atomic<int> rows_done{0};
    std::atomic<long long> fragments{0}, textured{0};
    std::mutex mutex;

    BandReport(const RenderOptions& o, int r, int n) : opts(o), rows(r), ns(n) {}
    void band_done(int y0, int y1, const FragmentCounts& c) {
        fragments += c.fragments;
        textured += c.textured;
        const int done = rows_done += (y1 - y0 + 1);
        if (opts.progress) {
            std::lock_guard<std::mutex> lock(mutex);
            opts.progress(done / ns, rows / ns);  // image rows, not sample rows
        }
    }
    void add_to_stats(size_t triangles) const {
        if (!opts.stats)
            return;
        opts.stats->triangles += (long long)triangles;
        opts.stats->fragments += fragments;
        opts.stats->textured += textured;
    }
};

// Draws every band: coverage, the depth test (window depth is affine in
// screen space: the screen barycentrics, not the perspective weights), then
// shade(triangle, batch) for the samples that pass, simd::kLanes at a time
// (the pixels of one triangle are distinct, so batching changes no value).
template <class Shade>
void draw_bins(const DrawList& list, const Bins& bins, SampleBuffer& buf, BandReport& report, Shade&& shade) {
    for_each_band(bins, report.opts.threads, [&](int band) {
        const int y0 = bins.first_row(band), y1 = bins.last_row(band);
        buf.clear_rows(y0, y1);
        FragmentCounts counts;
        for (const uint32_t ti : bins.band[size_t(band)]) {
            const DrawTriangle& d = list.triangles[ti];
            const TriangleSetup& t = d.setup;
            FragmentBatch batch;
            rasterize_rows(t, y0, y1, [&](int x, int y, const double* l) {
                const double z = l[0] * t.z[0] + l[1] * t.z[1] + l[2] * t.z[2];
                float& zb = buf.depth(x, y);
                if (!(float(z) < zb))
                    return;
                zb = float(z);
                batch.add(l, buf.samples.at(x, y));
                if (batch.full()) {
                    shade(d, batch, counts);
                    batch.n = 0;
                }
            });
            if (batch.n > 0)
                shade(d, batch, counts);
        }
        report.band_done(y0, y1, counts);
    });
}

// A triangle of the depth-only pass: its edges and its corners' depths.
struct DepthTriangle {
    TriangleSetup setup;
    std::array<float, 3> eye_depth{};
};

// The depth pass draws the triangles a chunk at a time, as the geometry
// stage makes them: each chunk is binned and its bands drawn in parallel,
// then the chunk's storage is reused (a million set-up triangles would
// otherwise take 300 MB, and their page faults most of the time). Each
// band still draws its triangles in scene order.
constexpr size_t kDepthChunk = size_t(1) << 14;

}  // namespace

Image render_scene(const Scene& sc, const ColorConfig& config, const RenderOptions& opts,
                   std::vector<std::string>* warnings) {
    check_image_limits(sc, opts);
    const int ns = sc.image.samples;
    const int W = sc.image.width * ns, H = sc.image.height * ns;
    const Camera cam(sc.camera, W, H);
    const SceneAssets assets(sc, config, AssetOptions{opts.threads, opts.limits, opts.sampling});
    if (warnings)
        for (const auto* list : {&sc.warnings, &assets.warnings()})
            for (const std::string& w : *list)
                if (std::find(warnings->begin(), warnings->end(), w) == warnings->end())
                    warnings->push_back(w);
    const FragmentShader shader(sc, cam, assets, opts.aov, opts.sampling);

    DrawList list;
    const size_t n = count_triangles(sc);
    list.triangles.reserve(n + n / 8);  // clipping may split a few
    GeometryOptions go;
    go.shade_vertex = [&](const SceneObject& o, const Vertex& v) { return shader.shade_vertex(o, v); };
    build_geometry(sc, cam, W, H, go, [&](const GeometryTriangle& t) { shader.add_triangle(t, list); });

    const std::vector<DrawTriangle>& tris = list.triangles;
    const Bins bins = bin_triangles(tris.size(), H, [&](size_t i) -> const TriangleSetup& { return tris[i].setup; });
    SampleBuffer buf(W, H, opts.aov, sc.image.background);
    BandReport report(opts, H, ns);
    draw_bins(list, bins, buf, report, [&](const DrawTriangle& d, const FragmentBatch& batch, FragmentCounts& counts) {
        shader.shade(list, d, batch, counts);
    });
    report.add_to_stats(tris.size());
    if (!opts.alpha || opts.aov != Aov::Beauty)
        return resolve(std::move(buf.samples), ns, opts.aov);
    Image coverage = sample_coverage(buf, sc.image.has_background, opts.threads);
    return with_alpha(resolve(std::move(buf.samples), ns, opts.aov), resolve(std::move(coverage), ns, Aov::Beauty),
                      opts.threads);
}

Image render_depth(const Scene& sc, const SceneCamera& camera, int width, int height,
                   const std::function<bool(const SceneObject&)>& include, const RenderOptions& opts) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    const Camera cam(camera, width, height);
    SampleBuffer buf(width, height, Aov::Depth, Imath::V3f(0, 0, 0));
    Bins bins;
    bins.height = height;
    bins.band.resize(size_t((height + kBandRows - 1) / kBandRows));
    for_each_band(bins, opts.threads, [&](int band) { buf.clear_rows(bins.first_row(band), bins.last_row(band)); });
    double raster_seconds = std::chrono::duration<double>(clock::now() - t0).count();  // (the clear)
    const size_t expected = std::max<size_t>(1, count_triangles(sc));
    std::vector<DepthTriangle> tris;
    tris.reserve(kDepthChunk);
    std::atomic<long long> fragments{0};
    size_t drawn = 0, seen = 0;
    auto draw_chunk = [&] {
        const auto r0 = clock::now();
        for (auto& b : bins.band)
            b.clear();
        for (size_t i = 0; i < tris.size(); ++i) {
            const TriangleSetup& t = tris[i].setup;
            for (int b = t.y0 / kBandRows; b <= t.y1 / kBandRows && b < bins.count(); ++b)
                bins.band[size_t(b)].push_back(uint32_t(i));
        }
        for_each_band(bins, opts.threads, [&](int band) {
            const int y0 = bins.first_row(band), y1 = bins.last_row(band);
            long long count = 0;
            for (const uint32_t ti : bins.band[size_t(band)]) {
                const DepthTriangle& d = tris[ti];
                const TriangleSetup& t = d.setup;
                rasterize_rows(t, y0, y1, [&](int x, int y, const double* l) {
                    const double z = l[0] * t.z[0] + l[1] * t.z[1] + l[2] * t.z[2];
                    float& zb = buf.depth(x, y);
                    if (!(float(z) < zb))
                        return;
                    zb = float(z);
                    const auto w = PerspectiveInterpolator(t, l).weights();
                    buf.samples.at(x, y)[0] = float(double(d.eye_depth[0]) * w[0] + double(d.eye_depth[1]) * w[1] +
                                                    double(d.eye_depth[2]) * w[2]);
                    ++count;
                });
            }
            fragments += count;
        });
        drawn += tris.size();
        tris.clear();
        if (opts.progress)
            opts.progress(int(std::min<size_t>(size_t(height) - 1, size_t(height) * seen / expected)), height);
        raster_seconds += std::chrono::duration<double>(clock::now() - r0).count();
    };
    GeometryOptions go;
    go.include = include;
    go.positions_only = true;
    build_geometry(sc, cam, width, height, go, [&](const GeometryTriangle& t) {
        ++seen;
        for (const TrianglePiece& p : *t.pieces) {
            tris.push_back({p.setup, {float(p.v[0]->eye_depth), float(p.v[1]->eye_depth), float(p.v[2]->eye_depth)}});
            if (tris.size() == kDepthChunk)
                draw_chunk();
        }
    });
    if (!tris.empty())
        draw_chunk();
    if (opts.progress)
        opts.progress(height, height);
    if (opts.stats) {
        opts.stats->triangles += (long long)drawn;
        opts.stats->fragments += fragments;
        const double total = std::chrono::duration<double>(clock::now() - t0).count();
        opts.stats->geometry_seconds += total - raster_seconds;
        opts.stats->raster_seconds += raster_seconds;
    }
    return std::move(buf.samples);
}

Image render_cube_faces(const Scene& scene, const Imath::V3d& at, int size,
                        const std::vector<std::string>& exclude, const ColorConfig& config,
                        const RenderOptions& opts, std::vector<std::string>* warnings) {
    if (size < 2)
        throw UsageError("--size", "a cube face needs at least 2x2 pixels");
    Scene sc = scene_for_render(scene, opts.aov, exclude);
    const int n = size;
    // The six faces against the limits before any allocation.
    if (int64_t(n) > opts.limits.max_side || int64_t(n) * n * 6 * 16 > opts.limits.max_bytes)
        throw UsageError("--size", std::to_string(n) + "x" + std::to_string(n) +
                                       " faces are over the --max-side or --max-gib limit");
    Image cube(n, 6 * n, opts.aov == Aov::Depth || opts.aov == Aov::MipLevel ? 1
                         : opts.aov == Aov::Uv                             ? 2
                                                                           : 3);
    for (int f = 0; f < 6; ++f) {
        // The face's pixel -> direction map is affine (envmap.h): the
        // centre c, b per row down.
        V3d origin, a, b;
        cube_face_affine(CubeFace(f), n, origin, a, b);
        const V3d c = origin + a * ((n - 1) / 2.0) + b * ((n - 1) / 2.0);
        sc.camera.position = at;
        sc.camera.look_at = at + c;
        sc.camera.up = -b;
        sc.camera.orthographic = false;
        sc.camera.fov = 2 * std::atan(double(n) / (n - 1)) * 180.0 / M_PI;
        sc.image.width = sc.image.height = n;
        const Image face = render_scene(sc, config, opts, f == 0 ? warnings : nullptr);
        std::copy(face.pixels.begin(), face.pixels.end(), cube.row(f * n));
    }
    cube.channelnames = default_channel_names(cube.nchannels);
    return cube;
}

}  // namespace texkit
