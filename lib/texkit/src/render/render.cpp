#include "texkit/render/render.h"

#include "texkit/render/assets.h"
#include "texkit/env/envmap.h"
#include "texkit/core/error.h"
#include "texkit/render/draw.h"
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

// render_scene's progress as its bands are done, from any thread: image
// rows, not sample rows.
struct BandProgress {
    const RenderOptions& opts;
    int rows, ns;
    std::atomic<int> rows_done{0};
    std::mutex mutex;

    BandProgress(const RenderOptions& o, int r, int n) : opts(o), rows(r), ns(n) {}
    void band_done(int y0, int y1) {
        const int done = rows_done += (y1 - y0 + 1);
        std::lock_guard<std::mutex> lock(mutex);
        opts.progress(done / ns, rows / ns);
    }
};

void add_to_stats(const RenderOptions& opts, size_t triangles, const FragmentCounts& counts) {
    if (!opts.stats)
        return;
    opts.stats->triangles += (long long)triangles;
    opts.stats->fragments += counts.fragments;
    opts.stats->textured += counts.textured;
}

// The depth pass draws the triangles a chunk at a time, as the geometry
// stage makes them: each chunk is binned and its bands drawn in parallel
// (draw_bins with DepthShader: no colour), then the chunk's storage is
// reused (a million set-up triangles would otherwise take 300 MB, and
// their page faults most of the time). Each band still draws its
// triangles in scene order, so the depths are those of one draw of all.
constexpr size_t kDepthChunk = size_t(1) << 14;

class DepthChunks {
public:
    // Clears buf: the loop over no triangles yet.
    DepthChunks(SampleBuffer& buf, const RenderOptions& opts, size_t expected)
        : buf_(buf), opts_(opts), height_(buf.samples.height), expected_(std::max<size_t>(1, expected)) {
        tris_.reserve(kDepthChunk);
        const auto t0 = clock::now();
        bin();
        draw_bins(bins_, DepthShader{tris_}, buf_, DrawOptions{opts_.threads, true, nullptr});
        raster_seconds_ = seconds_since(t0);
    }
    void add(const GeometryTriangle& t) {
        ++seen_;
        for (const TrianglePiece& p : *t.pieces) {
            tris_.push_back({p.setup, {float(p.v[0]->eye_depth), float(p.v[1]->eye_depth), float(p.v[2]->eye_depth)}});
            if (tris_.size() == kDepthChunk)
                draw();
        }
    }
    // Draws the chunk so far.
    void draw() {
        if (tris_.empty())
            return;
        const auto t0 = clock::now();
        bin();
        fragments_ += draw_bins(bins_, DepthShader{tris_}, buf_, DrawOptions{opts_.threads, false, nullptr}).fragments;
        drawn_ += tris_.size();
        tris_.clear();
        if (opts_.progress)
            opts_.progress(int(std::min<size_t>(size_t(height_) - 1, size_t(height_) * seen_ / expected_)), height_);
        raster_seconds_ += seconds_since(t0);
    }
    size_t drawn() const { return drawn_; }
    long long fragments() const { return fragments_; }
    double raster_seconds() const { return raster_seconds_; }

private:
    using clock = std::chrono::steady_clock;
    static double seconds_since(clock::time_point t0) {
        return std::chrono::duration<double>(clock::now() - t0).count();
    }
    void bin() {
        auto setup = [this](size_t i) -> const TriangleSetup& { return tris_[i].setup; };
        bin_triangles(tris_.size(), height_, setup, bins_);
    }

    SampleBuffer& buf_;
    const RenderOptions& opts_;
    int height_;
    size_t expected_, seen_ = 0, drawn_ = 0;
    std::vector<DepthTriangle> tris_;
    Bins bins_;
    long long fragments_ = 0;
    double raster_seconds_ = 0;
};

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
    const bool rgba = opts.alpha && opts.aov == Aov::Beauty;
    SampleBuffer buf(W, H, opts.aov, sc.image.background, rgba);
    BandProgress progress(opts, H, ns);
    DrawOptions draw;
    draw.threads = opts.threads;
    if (opts.progress)
        draw.band_done = [&](int y0, int y1, const FragmentCounts&) { progress.band_done(y0, y1); };
    add_to_stats(opts, tris.size(), draw_bins(bins, FrameShader{shader, list}, buf, draw));
    if (!rgba)
        return resolve(std::move(buf.samples), ns, opts.aov);
    // The coverage into the samples' alpha slot, then resolved with the
    // colour (each channel by itself: the values with_alpha made of the two).
    fill_coverage(buf, sc.image.has_background, opts.threads);
    Image out = resolve(std::move(buf.samples), ns, opts.aov);
    out.alpha_channel = 3;
    return out;
}

Image render_depth(const Scene& sc, const SceneCamera& camera, int width, int height,
                   const std::function<bool(const SceneObject&)>& include, const RenderOptions& opts) {
    const auto t0 = std::chrono::steady_clock::now();
    const Camera cam(camera, width, height);
    SampleBuffer buf(width, height, Aov::Depth, Imath::V3f(0, 0, 0));
    DepthChunks chunks(buf, opts, count_triangles(sc));
    GeometryOptions go;
    go.include = include;
    go.positions_only = true;
    build_geometry(sc, cam, width, height, go, [&](const GeometryTriangle& t) { chunks.add(t); });
    chunks.draw();
    if (opts.progress)
        opts.progress(height, height);
    if (opts.stats) {
        opts.stats->triangles += (long long)chunks.drawn();
        opts.stats->fragments += chunks.fragments();
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        opts.stats->geometry_seconds += total - chunks.raster_seconds();
        opts.stats->raster_seconds += chunks.raster_seconds();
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
