#include "texkit/ops/shadowbake.h"
#include "texkit/core/strutil.h"
#include "texkit/core/parallel.h"

#include "texkit/env/envmap.h"
#include "texkit/core/error.h"
#include "texkit/sys/atomic.h"
#include "texkit/env/envmap.h"  // files_of_name
#include "texkit/sys/files.h"
#include "texkit/render/geometry.h"
#include "texkit/sys/progress.h"
#include "texkit/io/outputs.h"
#include "texkit/io/provenance.h"
#include "texkit/scene/scenehash.h"
#include "texkit/version.h"


#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>

namespace texkit {

using Imath::V2d;
using Imath::V3d;

int map_side(const ShadowbakeOptions& o) {
    if (o.map_size > 0)
        return o.map_size;
    if (o.light_radius <= 0 || o.light_samples <= 16)
        return 2048;
    return std::max(256, int(std::lround(2048 * std::sqrt(16.0 / o.light_samples))));
}

std::string ShadowbakeOptions::canonical() const {
    return format_string("light=%s size=%d kind=%s box=%s bake=%s map=%d softness=%s radius=%s samples=%d "
                         "padding=%d bias=%s type=%s",
                         light.c_str(), size, word_of(kShadowKindWords, kind), box.c_str(), bake_object.c_str(),
                         bake_object.empty() ? 0 : map_side(*this), shortest(softness).c_str(),
                         shortest(light_radius).c_str(), light_samples, padding, shortest(bias).c_str(),
                         datatype.empty() ? "auto" : datatype.c_str());
}


namespace {

// What a run works from, checked before any rendering.
struct BakeJob {
    const ShadowbakeOptions& o;
    const Log& log;
    Scene scene;
    size_t light = 0;
    std::vector<size_t> objects;  // --bake-object's
    Imath::Box3d casters;
    RunOutputs out;  // the map (or its six faces) or the texture, its inputs and provenance
    TypeDesc type = TypeFloat;
};

Imath::Box3d parse_box(const std::string& text) {
    double v[6];
    char tail = 0;
    if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &tail) != 6)
        throw UsageError("--box", "'" + text + "' is not X0,Y0,Z0,X1,Y1,Z1");
    Imath::Box3d b(V3d(v[0], v[1], v[2]), V3d(v[3], v[4], v[5]));
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(v[k]) || !std::isfinite(v[k + 3]) || !(b.max[k] > b.min[k]))
            throw UsageError("--box", "'" + text + "' has no volume (each max must exceed its min)");
    return b;
}

// The options that go together, whatever the light.
void check_pairs(const ShadowbakeOptions& o) {
    const bool bake = !o.bake_object.empty();
    if (bake && o.kind == ShadowKind::Moments)
        throw UsageError("--kind", "moments make a shadow map; --bake-object makes a shadow texture");
    const char* bake_only = o.light_radius > 0 ? "--light-radius"
                            : o.padding != 4   ? "--padding"
                            : o.bias >= 0      ? "--bias"
                            : o.softness != 1  ? "--softness"
                            : o.map_size != 0  ? "--map-size"
                            : o.light_samples != 16 ? "--light-samples"
                                                    : nullptr;
    if (!bake && bake_only)
        throw UsageError(bake_only, "goes with --bake-object (a map's own softness and bias are its light's "
                                    "shadow_softness and shadow_bias in the scene)");
    if (bake && o.light_samples != 16 && o.light_radius <= 0)
        throw UsageError("--light-samples", "goes with --light-radius (a point light needs one map)");
}

void check_options(const ShadowbakeOptions& o, const SceneLight& light) {
    const bool bake = !o.bake_object.empty();
    const char* kinds[] = {"a point", "a directional", "a spot"};
    const std::string kind = kinds[int(light.kind)];
    if (!o.box.empty() && light.kind != SceneLight::Kind::Directional)
        throw UsageError("--box", "fits a directional light's map; '" + o.light + "' is " + kind + " light");
    check_pairs(o);
    const bool pattern = is_face_pattern(o.output);
    if (pattern && (bake || light.kind != SceneLight::Kind::Point))
        throw UsageError("-o", "a % pattern names six cube-face maps, a point light's; '" + o.light + "' is " +
                                   kind + " light (" + (bake ? "a shadow texture" : "its map") +
                                   " is one file: drop the %)");
    if (!bake && !pattern && light.kind == SceneLight::Kind::Point && !has_extension(o.output, {"exr"}))
        throw UsageError("-o", "a point light's six views go in one .exr (TIFF readers take subimages for MIP "
                                "levels), or in six files named by a %");
    if (!bake && light.kind == SceneLight::Kind::Spot && (light.cone < 1 || light.cone > 80))
        throw UsageError("--light", "'" + o.light + "' is a spot light of cone " + std::to_string(int(light.cone)) +
                                        " degrees: its map covers 2 x cone, so it takes cones of 1 to 80 "
                                        "(a wider light wants a point light's six faces)");
}

std::vector<size_t> objects_named(const Scene& scene, const std::string& name) {
    std::vector<size_t> found;
    for (size_t i = 0; i < scene.objects.size(); ++i)
        if (scene.objects[i].name == name)
            found.push_back(i);
    if (found.empty())
        throw UsageError("--bake-object", no_object_named(scene, name));
    for (size_t i : found) {
        const SceneObject& ob = scene.objects[i];
        if (ob.kind == SceneObject::Kind::Triangles && ob.stq.empty())
            throw Error(scene.path, "object '" + name +
                                        "' has no texture coordinates (stq, or an OBJ's vt) to bake a shadow texture in");
    }
    return found;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

BakeJob prepare(const ShadowbakeOptions& o, const Log& log, ShadowbakeResult& r) {
    auto t0 = std::chrono::steady_clock::now();
    BakeJob job{o, log, load_scene(o.scene, SceneReadOptions{false, nullptr, o.common.limits, o.common.threads}), 0, {}, {},
                RunOutputs(files_of_name(o.output), o.common.depfile), TypeFloat};
    r.read_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    job.light = find_scene_light(job.scene, o.light);
    check_options(o, job.scene.lights[job.light]);
    check_flat_format(files_of_name(o.output)[0]);
    // Depths and visibilities are float unless -d says otherwise (half
    // would round depths to 11 bits).
    job.type = flat_output_type(o.output, o.datatype.empty() && !is_face_pattern(o.output) &&
                                                  has_extension(o.output, {"png"}) ? "uint8"
                                              : o.datatype.empty() ? "float" : o.datatype);
    if (o.bake_object.empty() && is_integer_type(job.type))
        throw UsageError(o.datatype.empty() ? "-o" : "-d", "a shadow map holds depths: write half or float "
                                                           "(.exr or .tif)");
    {
        // The images against the limits, before any work: the maps' depths
        // (and moments), or the texture's texels with their coverage.
        const SceneLight& l = job.scene.lights[job.light];
        const int64_t views = l.kind == SceneLight::Kind::Point ? 6 : 1;
        // (An area light's maps are held at once, one a point.)
        const int map = map_side(o);
        const int64_t maps = views * (o.light_radius > 0 ? o.light_samples : 1);
        const int side = o.bake_object.empty() ? o.size : std::max(o.size, map);
        const int64_t bytes = o.bake_object.empty() ? int64_t(o.size) * o.size * views * 20
                                                    : int64_t(map) * map * maps * 8 + int64_t(o.size) * o.size * 48;
        if (side > o.common.limits.max_side)
            throw UsageError(o.size == side ? "--size" : "--map-size",
                             std::to_string(side) + " texels a side is over --max-side " +
                                 std::to_string(o.common.limits.max_side));
        if (bytes > o.common.limits.max_bytes)
            throw UsageError(o.size == side ? "--size" : "--map-size",
                             std::to_string(side) + " texels a side need " + std::to_string(bytes >> 20) +
                                 " MiB while baking (depths, moments and coverage), over --max-gib");
    }
    if (!o.bake_object.empty())
        job.objects = objects_named(job.scene, o.bake_object);
    job.casters = o.box.empty() ? caster_bounds(job.scene) : parse_box(o.box);
    // What a shadow depends on: what a depth render reads, the scene and its
    // meshes; not the materials, textures or maps it names (often this
    // very output).
    job.out.set_inputs(scene_geometry_files(job.scene));  // = scene_files of its Aov::Depth view, uncopied
    // -u compares only what the bake reads of them (scenehash.h): an edit
    // of the camera or of a material does not re-bake.
    job.out.set_provenance(
        Provenance{"shadowbake", kVersion, o.canonical(), shadow_inputs_hash(job.scene, job.light, job.objects)});
    r.prepare_seconds = seconds_since(t0);
    return job;
}

RenderOptions render_options(const ShadowbakeOptions& o) {
    RenderOptions ro;
    ro.threads = o.common.threads;
    ro.limits = o.common.limits;
    return ro;
}

std::string light_label(const BakeJob& job) {
    const SceneLight& l = job.scene.lights[job.light];
    return l.name.empty() ? std::to_string(job.light) : l.name;
}

ParamValueList base_attributes(const BakeJob& job) {
    ParamValueList attrs;
    job.out.provenance().add_to(attrs);
    attrs.attribute("texkit:light", light_label(job));
    attrs.attribute("wrapmodes", "clamp,clamp");
    add_datetime(attrs, job.o.output);  // a scene records no date
    return attrs;
}

// The light's map (depth or moments), one file or six.
void write_map(BakeJob& job, Progress& progress, ShadowbakeResult& r) {
    const ShadowbakeOptions& o = job.o;
    const SceneLight& light = job.scene.lights[job.light];
    std::vector<SceneCamera> cams;
    try {
        cams = light_cameras(light, job.casters, o.size);
    } catch (const Error& e) {
        throw Error(o.scene, "light '" + light_label(job) + "': " + e.message());
    }
    RenderOptions ro = render_options(o);
    ro.stats = &r.stats;
    auto t0 = std::chrono::steady_clock::now();
    int view = 0;
    // One stage for all the views (a tenth of it a line in a log).
    ro.progress = [&](int done, int total) {
        progress.update(cams.size() > 1 ? "rendering views" : "rendering rows", view * total + done,
                        int(cams.size()) * total);
    };
    std::vector<Image> images;
    std::vector<ParamValueList> attrs;
    for (const SceneCamera& cam : cams) {
        Image img = render_shadow_map(job.scene, {cam}, o.size, ro).views[0].depth;
        ParamValueList a = base_attributes(job);
        add_camera_attributes(cam, o.size, o.size, a);
        if (o.kind == ShadowKind::Moments) {
            EvsmParams p;
            p.near = cam.near, p.far = cam.far;
            img = depth_to_moments(img, p);
            a.attribute("texkit:shadow", p.canonical());
            a.attribute("textureformat", "Plain Texture");
        } else {
            img.channelnames = {"Z"};
            a.attribute("textureformat", "Shadow");
        }
        if (cams.size() == 6)
            a.attribute("texkit:face", word_of(kCubeFaceWords, CubeFace(view)));
        images.push_back(std::move(img));
        attrs.push_back(std::move(a));
        ++view;
    }
    progress.finish();
    r.render_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const std::vector<std::string>& files = job.out.files();
    for (size_t i = 0; i < files.size(); ++i) {
        std::vector<const Image*> mine;
        std::vector<ParamValueList> mine_attrs;
        for (size_t v = i; v < images.size(); v += files.size())  // six in one, or one a file
            mine.push_back(&images[v]), mine_attrs.push_back(attrs[v]);
        write_data_subimages(job.out.open(files[i]).temp_path(), files[i], mine, mine_attrs, job.type);
    }
    job.out.commit();
    r.write_seconds = seconds_since(t0);
}

// The object's shadow texture: the maps of the light (or of its points),
// then the texels.
void write_texture(BakeJob& job, Progress& progress, ShadowbakeResult& r) {
    const ShadowbakeOptions& o = job.o;
    const SceneLight& light = job.scene.lights[job.light];
    Imath::Box3d target;
    for (size_t i : job.objects)
        target.extendBy(world_bounds(job.scene.objects[i]));
    const std::vector<SceneLight> points = area_light_points(light, o.light_radius, o.light_samples, target.center());
    std::vector<ShadowMap> maps;
    RenderOptions ro = render_options(o);
    ro.stats = &r.stats;
    auto t0 = std::chrono::steady_clock::now();
    for (size_t k = 0; k < points.size(); ++k) {
        // One stage for all the maps, not one a map (a 64-point light wrote
        // 128 lines in a log).
        ro.progress = [&](int done, int total) {
            progress.update(points.size() > 1 ? "rendering maps" : "rendering rows", int(k) * total + done,
                            int(points.size()) * total);
        };
        try {
            const int side = map_side(o);
            maps.push_back(render_shadow_map(job.scene, light_cameras(points[k], job.casters, side), side, ro));
        } catch (const Error& e) {
            if (!e.subject().empty())
                throw;
            throw Error(o.scene, "light '" + light_label(job) + "': " + e.message());
        }
    }
    r.render_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    if (maps.size() > 1)
        build_min_depths(maps[0]);  // (the blocker search)
    BakeOptions bo;
    bo.light_radius = o.light_radius;
    bo.width = bo.height = o.size;
    bo.softness = o.softness;
    bo.bias = o.bias >= 0 ? o.bias : light.shadow_bias;
    bo.padding = o.padding;
    bo.threads = o.common.threads;
    bo.progress = [&](int done, int total) { progress.update("baking texel rows", done, total); };
    const ShadowTexture tex = bake_shadow_texture(job.scene, job.objects, light, maps, bo);
    progress.finish();
    r.bake_seconds = seconds_since(t0);
    if (tex.covered == 0)
        throw Error(o.scene, "object '" + o.bake_object + "': its texture coordinates cover no texel of [0,1]^2");
    if (tex.overlapping > 0) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%.2f%% of its covered texels", 100 * tex.overlapping);
        job.log.warn(o.scene + ": object '" + o.bake_object + "': its texture coordinates overlap (" + buf +
                     " lie in more than one triangle): those texels hold one triangle's shadow");
    }
    t0 = std::chrono::steady_clock::now();
    ParamValueList attrs = base_attributes(job);
    attrs.attribute("textureformat", "Plain Texture");
    attrs.attribute("texkit:object", o.bake_object);
    const bool round = job.scene.objects[job.objects[0]].kind == SceneObject::Kind::Sphere;
    attrs.attribute("wrapmodes", round ? "periodic,clamp" : "clamp,clamp");  // a sphere's s goes round
    write_flat(job.out.open(o.output).temp_path(), o.output, tex.visibility, ColorConfig(o.common.colorconfig),
               job.type, "", true, attrs, o.common.threads);
    job.out.commit();
    r.write_seconds = seconds_since(t0);
    r.covered = tex.covered;
    r.overlapping = tex.overlapping;
}

}  // namespace

ShadowbakeResult run_shadowbake(const ShadowbakeOptions& o, const Log& log) {
    ShadowbakeResult r;
    BakeJob job = prepare(o, log, r);
    if (job.out.up_to_date(o.common.update)) {
        r.skipped = true;
        return r;
    }
    Progress progress("shadowbake", o.common);
    if (!o.bake_object.empty()) {
        write_texture(job, progress, r);
        return r;
    }
    write_map(job, progress, r);
    r.views = job.scene.lights[job.light].kind == SceneLight::Kind::Point ? 6 : 1;
    return r;
}

void check_shadowbake_options(const ShadowbakeOptions& o) {
    check_pairs(o);
    if (!o.box.empty())
        parse_box(o.box);
    check_flat_format(files_of_name(o.output)[0]);
}

}  // namespace texkit
