#include "texkit/ops/texrender.h"

#include "texkit/sys/atomic.h"
#include "texkit/env/envinput.h"
#include "texkit/env/envoutput.h"
#include "texkit/core/error.h"
#include "texkit/core/parse.h"
#include "texkit/sys/files.h"
#include "texkit/render/geometry.h"
#include "texkit/io/imageio.h"
#include "texkit/sys/progress.h"
#include "texkit/io/outputs.h"
#include "texkit/io/provenance.h"
#include "texkit/scene/scene.h"
#include "texkit/scene/scenehash.h"
#include "texkit/version.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace texkit {

std::string TexrenderOptions::canonical(const std::string& ocio_hash) const {
    std::string s = "aov=" + aov + " sampling=" + sampling + " type=" + (datatype.empty() ? "auto" : datatype) +
                    " cubemap=" + cubemap_at + " size=" + std::to_string(face_size) + " exclude=";
    for (const auto& e : exclude)
        s += e + ";";
    return s + " ocio=" + ocio_hash;
}

namespace {

// What a run works from, checked before any rendering.
struct RenderJob {
    Scene scene;
    Aov aov = Aov::Beauty;
    TypeDesc type;
    bool cube = false;
    Imath::V3d at{0, 0, 0};
    RunOutputs out;  // the image (or its six faces), its inputs and provenance
};

// The output and the options, in the order a user meets them.
RenderJob check_options(const TexrenderOptions& o) {
    RenderJob job;
    check_flat_format(o.output);
    job.type = flat_output_type(o.output, o.datatype);
    if (is_face_pattern(o.output) && o.cubemap_at.empty())
        throw UsageError("-o", "a % pattern names six cube faces; use it with --cubemap-at");
    job.out = RunOutputs(files_of_name(o.output), o.common.depfile);
    job.out.set_inputs({o.scene});
    if (o.cubemap_at.empty() && (!o.exclude.empty() || o.face_size))
        throw UsageError(o.exclude.empty() ? "--size" : "--exclude", "goes with --cubemap-at");
    if (!o.cubemap_at.empty() && o.face_size < 0)
        throw UsageError("--size", "must be at least 2");
    job.cube = !o.cubemap_at.empty();
    if (job.cube)
        job.at = parse_vec3(o.cubemap_at, "--cubemap-at", "X,Y,Z");
    job.aov = parse_word(kAovWords, o.aov, "--aov");
    if (is_integer_type(job.type) && (job.aov == Aov::Depth || job.aov == Aov::Normal || job.aov == Aov::Uv))
        throw UsageError("--aov", o.aov + " is data that 8- and 16-bit files would clip; write it to .exr or "
                                          "a float .tif");
    return job;
}

// The options, then the scene.
RenderJob check_inputs(const TexrenderOptions& o) {
    RenderJob job = check_options(o);
    // Only what the render reads: without the excluded objects, and
    // without the assets that the AOV does not look at.
    Progress progress("texrender", o.common);
    SceneReadOptions read;
    read.progress = &progress;  // (big OBJ files)
    read.limits = o.common.limits;
    read.threads = o.common.threads;
    job.scene = load_scene_for_render(o.scene, job.aov, o.exclude, read);
    return job;
}

// Every file the render reads is an input: never overwritten, and what -u
// and the depfile look at; the provenance covers them and the OCIO config.
void add_dependencies(const TexrenderOptions& o, const ColorConfig& config, RenderJob& job) {
    std::vector<std::string> deps = scene_files(job.scene);
    add_config_dependency(deps, config);
    job.out.set_inputs(deps);
    // -u compares what the render reads of the scene (scenehash.h), and
    // the config's bytes.
    SceneReads reads;
    if (job.cube)
        reads.camera = SceneReads::Camera::DepthRange;  // six views from --cubemap-at
    reads.image_size = !(job.cube && o.face_size);       // (the faces' size is --size, or the image's height)
    reads.shading = job.aov == Aov::Beauty || job.aov == Aov::MipLevel;
    std::string inputs = render_inputs_hash(job.scene, reads);
    if (config.source() != "built-in")
        inputs = hash_string(inputs + " ocio=" + hash_file(config.source()));
    job.out.set_provenance(Provenance{"texrender", kVersion, o.canonical(config_identity(config)), inputs});
}

// A render of a scene with objects that drew no fragment: where the
// objects are from the camera, for a model of another scale than the
// camera's near and far (an OBJ in millimetres, or a kilometre across).
std::string nothing_drawn(const Scene& scene) {
    Imath::Box3d box;
    for (const SceneObject& object : scene.objects)
        box.extendBy(world_bounds(object));
    if (box.isEmpty())
        return "";
    const SceneCamera& cam = scene.camera;
    double farthest = 0;
    const Imath::V3d c = box.center();
    for (int k = 0; k < 8; ++k) {
        const Imath::V3d corner((k & 1 ? box.max : box.min).x, (k & 2 ? box.max : box.min).y,
                                (k & 4 ? box.max : box.min).z);
        farthest = std::max(farthest, (corner - cam.position).length());
    }
    const Imath::V3d inside(std::clamp(cam.position.x, box.min.x, box.max.x),
                            std::clamp(cam.position.y, box.min.y, box.max.y),
                            std::clamp(cam.position.z, box.min.z, box.max.z));
    const double nearest = (inside - cam.position).length();
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "nothing drawn: the camera sees none of the scene's objects, which lie %.3g to %.3g from it and "
                  "span %.3g (centre %.3g %.3g %.3g); camera.near is %.3g and camera.far %.3g: aim camera.look_at "
                  "at them, move camera.position, or set near and far about them",
                  nearest, farthest, box.size().length(), c.x, c.y, c.z, cam.near, cam.far);
    return buf;
}

Image render(const TexrenderOptions& o, const RenderJob& job, const ColorConfig& config, const Log& log) {
    RenderOptions ro;
    ro.limits = o.common.limits;
    ro.aov = job.aov;
    ro.sampling = parse_word(kSampleModeWords, o.sampling, "--sampling");
    ro.threads = o.common.threads;
    Progress progress("texrender", o.common);
    ro.progress = [&](int done, int rows) { progress.update("rendering rows", done, rows); };
    ro.alpha = !job.cube;  // (a cube map is an environment: no alpha)
    std::vector<std::string> warnings;
    RenderStats stats;
    ro.stats = &stats;
    const auto t0 = std::chrono::steady_clock::now();
    Image img = job.cube ? render_cube_faces(job.scene, job.at, o.face_size ? o.face_size : job.scene.image.height,
                                             {}, config, ro, &warnings)  // (job.scene is without the excluded)
                         : render_scene(job.scene, config, ro, &warnings);
    progress.finish();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const auto& w : warnings)
        log.warn(w);
    if (!job.cube && stats.fragments == 0 && !job.scene.objects.empty() && job.aov == Aov::Beauty)
        if (const std::string w = nothing_drawn(job.scene); !w.empty())
            log.warn(w);
    std::ostringstream s;
    s << stats.triangles << " triangles, " << stats.fragments << " fragments shaded (" << stats.textured
      << " textured) in " << std::fixed << std::setprecision(3) << secs
      << " s (assets, geometry and shading; not the write)";
    log.info(s.str());
    return img;
}

// Writes the image: a picture in 8/16-bit files through the config's
// default display and view (the built-in config's: sRGB, Standard), linear
// in float files; AOVs as data, the level AOV as its heat map in 8/16 bits.
void write_image(const TexrenderOptions& o, RenderJob& job, Image img, const ColorConfig& config,
                 const Log& log) {
    const bool int_type = is_integer_type(job.type);
    const bool heat = job.aov == Aov::MipLevel && int_type;
    if (heat)
        img = miplevel_heatmap(img, !job.cube);
    const bool data = job.aov != Aov::Beauty && !heat;
    std::string view_cs = config.default_view_colorspace();
    if (view_cs.empty())
        view_cs = config.resolve("sRGB");
    const std::string cs = data ? "" : int_type ? view_cs : config.linear();
    ParamValueList attrs;
    job.out.provenance().add_to(attrs);
    attrs.attribute("texkit:aov", o.aov);
    add_datetime(attrs, o.output);  // a scene records no date
    if (job.cube) {
        write_cube(img, o.output, config, job.type, cs, attrs, job.out, o.common.threads);
        job.out.commit();
        log.info(o.output + ": a cube map of faces " + std::to_string(img.width) + "x" + std::to_string(img.width) +
                 " from " + o.cubemap_at);
        return;
    }
    add_camera_attributes(job.scene.camera, img.width, img.height, attrs);
    if (job.aov == Aov::Depth)
        attrs.attribute("textureformat", "Shadow");  // a depth render is a shadow map
    write_flat(job.out.open(o.output).temp_path(), o.output, img, config, job.type, cs, data, attrs,
               o.common.threads);
    job.out.commit();
    log.info(o.output + ": " + std::to_string(img.width) + "x" + std::to_string(img.height) + " " + o.aov);
}

}  // namespace

void run_texrender(const TexrenderOptions& o, const Log& log) {
    RenderJob job = check_inputs(o);
    const ColorConfig config(o.common.colorconfig);
    add_dependencies(o, config, job);
    if (job.out.up_to_date(o.common.update)) {
        log.info(o.output + ": up to date");
        return;
    }
    write_image(o, job, render(o, job, config, log), config, log);
}

void check_texrender_options(const TexrenderOptions& o) { check_options(o); }

}  // namespace texkit
