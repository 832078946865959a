#include "texkit/ops/spheremap.h"

#include "spheremap_prefilter.h"

#include "texkit/sys/atomic.h"
#include "texkit/core/parse.h"
#include "texkit/sys/pipes.h"
#include "texkit/env/envinput.h"
#include "texkit/env/envoutput.h"
#include "texkit/core/error.h"
#include "texkit/sys/files.h"
#include "texkit/io/imageio.h"
#include "texkit/ops/mipgen.h"
#include "texkit/sys/progress.h"
#include "texkit/render/render.h"
#include "texkit/scene/scene.h"
#include "texkit/io/outputs.h"
#include "texkit/io/provenance.h"
#include "texkit/scene/scenehash.h"
#include "texkit/version.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

namespace texkit {

std::string SpheremapOptions::canonical() const {
    std::ostringstream s;
    s << "layout=" << word_of(kEnvLayoutWords, layout)
      << " input=" << (input_layout.empty() ? "auto" : input_layout) << " size=" << size
      << " view=" << (view.empty() ? "default" : view) << " samples=" << samples
      << " type=" << (datatype.empty() ? "auto" : datatype)
      << " colorspace=" << (colorspace.empty() ? "auto" : colorspace);
    if (!scene.empty()) {
        s << " at=" << at << " exclude=";
        for (const auto& e : exclude)
            s << e << ";";
    }
    s
      << " outcolorspace=" << (out_colorspace.empty() ? "auto" : out_colorspace);
    if (mip)
        s << " mip=1";
    if (prefilter != EnvPrefilter::None)
        s << " prefilter=" << word_of(kEnvPrefilterWords, prefilter);
    if (!sh.empty())
        s << " sh=1";
    if (!encode.empty())
        s << " encode=" << parse_block_format(encode).word();
    return s.str();
}

namespace {

// What the checks settle before any work.
struct SpheremapPlan {
    Imath::V3d at;                     // --at (0,0,0 without a scene)
    bool six = false;                  // a cube to six face files (a % pattern)
    RunOutputs out;                    // the map, or its six faces; their inputs and provenance
    ViewFrame view;                    // the sphere map's frame
    TypeDesc type;
    std::string out_cs;
    std::unique_ptr<Scene> scene;      // --scene, loaded
    std::vector<std::string> inputs;   // the files read: INPUT's, or the scene's
};

// 1. The options on their own, up to the output type.
SpheremapPlan check_options(const SpheremapOptions& o) {
    check_prefilter_options(o);
    if (o.input.empty() && o.scene.empty())
        throw UsageError("INPUT", "no input environment named (or a --scene)");
    if (!o.input.empty() && !o.scene.empty())
        throw UsageError("--scene", "give INPUT or --scene, not both");
    if (!o.scene.empty() && o.at.empty())
        throw UsageError("--at", "--scene needs --at X,Y,Z, the point the map is seen from");
    if (o.scene.empty() && (!o.at.empty() || !o.exclude.empty()))
        throw UsageError(o.at.empty() ? "--exclude" : "--at", "goes with --scene");
    if (!o.scene.empty() && (!o.input_layout.empty() || !o.colorspace.empty()))
        throw UsageError(o.input_layout.empty() ? "--colorspace" : "--input-layout",
                         "describes INPUT; a --scene has none");
    SpheremapPlan plan;
    plan.at = o.at.empty() ? Imath::V3d(0, 0, 0) : parse_vec3(o.at, "--at", "X,Y,Z");
    if (o.output.empty())
        throw UsageError("-o", "no output named");
    // Six face files when a cube goes to a % pattern, as exrenvmap writes them.
    plan.six = o.layout == EnvLayout::Cube && is_face_pattern(o.output);
    std::vector<std::string> files = plan.six ? cube_face_files(o.output) : std::vector<std::string>{o.output};
    if (!o.sh.empty())
        files.push_back(o.sh);
    plan.out = RunOutputs(files, o.common.depfile);
    if (is_face_pattern(o.output) && !plan.six)
        throw UsageError("-o", "a % pattern names six cube faces; use it with --layout cube");
    if (o.mip && plan.six)
        throw UsageError("--mip", "writes one texture; a % pattern names six face files");
    const bool gpu = !plan.six && (has_extension(o.output, {"ktx2", "dds"}) || !o.encode.empty());
    if (gpu)
        check_gpu_map(o);
    else if (o.prefilter != EnvPrefilter::Ggx) {  // (a chain's texture: check_prefilter_options)
        if (o.mip)
            texture_format_for(o.output);
        else
            check_flat_format(o.output);
    }
    if (o.size < 1 || o.size > 16384)
        throw UsageError("--size", "must be between 1 and 16384");
    if (o.samples < 1 || o.samples > 16)
        throw UsageError("--samples", "must be between 1 and 16");
    plan.view = parse_view(o.view);
    plan.type = gpu ? gpu_map_type(o) : flat_output_type(o.output, o.datatype);
    return plan;
}

// 1. (cont.) The colour space to write, in the config.
std::string output_colorspace(const SpheremapOptions& o, const ColorConfig& config,
                              TypeDesc type) {
    const bool int_type = is_integer_type(type);
    std::string out_cs = o.out_colorspace.empty() ? (int_type ? config.resolve("sRGB") : config.linear())
                                                  : config.resolve(o.out_colorspace);
    if (out_cs.empty())
        throw UsageError("--out-colorspace", "'" + o.out_colorspace +
                                                 "' is not a colour space of the OCIO config");
    // GPU blocks hold sRGB codes (8-bit) or linear halves, as mipgen's.
    const std::string gpu = int_type ? config.resolve("sRGB") : config.linear();
    if (!o.encode.empty() && out_cs != gpu)
        throw UsageError("--out-colorspace", o.encode + " blocks hold " + (int_type ? "sRGB" : "linear") +
                                                 " values: drop --out-colorspace or name " + gpu);
    return out_cs;
}

// 1. (cont.) The scene loaded (its camera is the default view) and the
// files to read, none of them an output.
void find_inputs(const SpheremapOptions& o, SpheremapPlan& plan) {
    if (!o.scene.empty()) {
        // What the six views read: without the excluded objects (the
        // mirror, whose map this run makes).
        SceneReadOptions read;
        read.limits = o.common.limits;
        read.threads = o.common.threads;
        plan.scene = std::make_unique<Scene>(load_scene_for_render(o.scene, Aov::Beauty, o.exclude, read));
        if (o.view.empty()) {
            // The scene's own camera frame: the map is for that viewer.
            plan.view.look = plan.scene->camera.look_at - plan.scene->camera.position;
            plan.view.up = plan.scene->camera.up;
        }
    }
    plan.inputs = plan.scene ? scene_files(*plan.scene)
                  : is_face_pattern(o.input) ? cube_face_files(o.input)
                                             : std::vector<std::string>{o.input};
    plan.out.set_inputs(plan.inputs);
}

// 1. (cont.) The output's size against --max-gib, before any work.
void check_output_size(const SpheremapOptions& o) {
    const int64_t side = o.size, w = o.layout == EnvLayout::LatLong ? 2 * side : side;
    const int64_t h = o.layout == EnvLayout::Cube ? 6 * side : side;
    const int64_t bytes = w * h * 5 * int64_t(sizeof(float));  // up to 4 channels + coverage
    if (bytes > o.common.limits.max_bytes)
        throw UsageError("--size", std::to_string(o.size) + " makes a " + std::to_string(w) + "x" +
                                       std::to_string(h) + " map, over the --max-gib limit");
}

// The file that records the provenance for -u: every map does ("");
// with --sh, the first (the JSON records none).
std::string recorder(const SpheremapOptions& o, const SpheremapPlan& plan) {
    return o.sh.empty() ? "" : plan.out.files()[0];
}

std::vector<std::string> dependencies(const std::vector<std::string>& files,
                                      const ColorConfig& config) {
    std::vector<std::string> deps = files;
    add_config_dependency(deps, config);
    return deps;
}

// -u for a scene: the scene's files (its bytes and its assets') are what it
// is made from, checked before the six views are rendered.
bool scene_up_to_date(const SpheremapOptions& o, const ColorConfig& config,
                      SpheremapPlan& plan, const std::string& options,
                      const std::string& scene_hash) {
    plan.out.set_inputs(dependencies(plan.inputs, config));
    plan.out.set_provenance(Provenance{o.tool, kVersion, options, scene_hash}, recorder(o, plan));
    return plan.out.up_to_date(o.common.update);
}

// What the six views read of the scene (scenehash.h): of the camera only
// near and far (and its frame without --view), not the image's size.
std::string scene_inputs_hash(const SpheremapOptions& o, const Scene& scene) {
    SceneReads reads;
    reads.camera = o.view.empty() ? SceneReads::Camera::DepthRangeAndFrame : SceneReads::Camera::DepthRange;
    reads.image_size = false;
    return render_inputs_hash(scene, reads);
}

// What the log and errors call the source.
std::string source_name(const SpheremapOptions& o) {
    return o.scene.empty() ? o.input : o.scene + " from " + o.at;
}

// 2. The environment: INPUT read in any form, or the scene's six views from
// the point, as a cube (texrender's pipeline).
EnvironmentInput read_source(const SpheremapOptions& o, const ColorConfig& config,
                             const SpheremapPlan& plan, const Log& log) {
    if (!plan.scene) {
        ReadOptions ro;
        ro.limits = o.common.limits;
        ro.colorspace = o.colorspace;
        ro.threads = o.common.threads;
        EnvironmentInput in = read_environment(o.input, o.input_layout, o.cube_only, config, ro);
        for (const std::string& w : in.warnings)
            log.warn(w);
        return in;
    }
    EnvironmentInput in;
    RenderOptions rr;
    rr.threads = o.common.threads;
    std::vector<std::string> warnings;
    const int face = o.layout == EnvLayout::Cube ? o.size : std::max(16, o.size / 2);
    in.image = render_cube_faces(*plan.scene, plan.at, face, {}, config, rr, &warnings);  // (excluded already)
    for (const auto& w : warnings)
        log.warn(w);
    in.layout = EnvLayout::Cube;
    in.form = EnvForm::Cube;
    in.files = plan.inputs;
    return in;
}

// The frame a sphere-map input was made for (its texkit:view).
ViewFrame input_view(const SpheremapOptions& o, const EnvironmentInput& in) {
    ViewFrame in_view;
    if (!in.view.empty()) {
        try {
            in_view = parse_view(in.view);
        } catch (const Error& e) {
            throw Error(o.input, "has a texkit:view attribute that is not a view ('" + in.view + "')");
        }
    }
    return in_view;
}

// NaN and Inf are refused, at their file and face when the input has them.
void refuse_nonfinite(const SpheremapOptions& o, const EnvironmentInput& in) {
    const Image& img = in.image;
    NonFinite bad = find_nonfinite(img);
    if (bad.count) {
        std::string where = "pixel (" + std::to_string(bad.x) + ", " + std::to_string(bad.y) + ")";
        std::string file = source_name(o);
        if (in.layout == EnvLayout::Cube && (in.form != EnvForm::Cube || in.files.size() == 6)) {
            const int f = bad.y / img.width;
            where = "pixel (" + std::to_string(bad.x) + ", " + std::to_string(bad.y % img.width) +
                    ") of face " + std::string(word_of(kCubeFaceWords, CubeFace(f)));
            if (in.files.size() == 6)
                file = in.files[size_t(f)];
        }
        throw Error(file, "has " + std::to_string(bad.count) +
                              " NaN or infinite value(s), the first at " + where);
    }
}

// 3. The environment as its pyramid (taking the input's memory: level 0 is
// the input image itself).
EnvironmentMap make_environment(const SpheremapOptions& o, EnvironmentInput& in,
                                const ViewFrame& in_view) {
    MipOptions mo;
    mo.filter = FilterKind::Box;  // HDR: no negative lobes around the sun
    mo.threads = o.common.threads;
    EnvironmentMap env(std::move(in.image), in.layout, mo);
    if (in.layout == EnvLayout::Sphere)
        env.set_sphere_frame(in_view.to_world({1, 0, 0}), in_view.to_world({0, 1, 0}),
                             in_view.to_world({0, 0, 1}));
    return env;
}

// 3. (cont.) The map: every output texel integrating its footprint of the
// environment, rendered a band at a time as the writer takes the rows, so
// that a band is rendered while the one before is compressed.
EnvConvertOptions map_options(const SpheremapOptions& o, const ViewFrame& view,
                              Progress& progress) {
    EnvConvertOptions co;
    co.layout = o.layout;
    co.size = o.size;
    co.view = view;
    co.samples = o.samples;
    co.threads = o.common.threads;
    co.progress = [&progress](int done, int rows) { progress.update("mapping rows", done, rows); };
    return co;
}

// 4. What a reader needs to know: the layout, the view, the wrap modes, the
// colour space and the provenance.
ParamValueList map_attributes(const SpheremapOptions& o, const SpheremapPlan& plan,
                                    const EnvironmentInput& in, const Provenance& prov) {
    const ViewFrame& view = plan.view;
    ParamValueList attrs;
    // A scene records no date; an image may (a cube's first face speaks for it).
    add_datetime(attrs, o.output, in.datetime);
    if (o.layout == EnvLayout::LatLong)
        attrs.attribute("textureformat", "LatLong Environment");
    else if (o.layout == EnvLayout::Cube)
        attrs.attribute("textureformat", "CubeFace Environment");
    else
        attrs.attribute("textureformat", "Plain Texture");
    attrs.attribute("texkit:envmap", word_of(kEnvLayoutWords, o.layout));
    if (o.layout == EnvLayout::Sphere) {
        std::ostringstream v;
        v << std::setprecision(9) << view.look.x << "," << view.look.y << "," << view.look.z << ":"
          << view.up.x << "," << view.up.y << "," << view.up.z;
        attrs.attribute("texkit:view", v.str());
    }
    // How a texture lookup should wrap it: longitude around, latitude and
    // faces clamped.
    attrs.attribute("wrapmodes", o.layout == EnvLayout::LatLong ? "periodic,clamp" : "clamp,clamp");
    attrs.attribute("texkit:colorspace", plan.out_cs);
    prov.add_to(attrs);
    return attrs;
}

// 4. (cont.) --mip: the map rendered whole, then its levels as mipgen makes
// an environment's (mipgen.h), written as one tiled texture.
void write_pyramid(const std::string& temp, const SpheremapOptions& o, const ColorConfig& config,
                   const SpheremapPlan& plan, const RowSource& out, ParamValueList attrs) {
    Image level0 = Image::uninitialized(out.width(), out.height(), out.nchannels());
    level0.channelnames = out.channelnames();
    level0.alpha_channel = out.alpha_channel();
    std::vector<float> scratch;
    for (int y0 = 0; y0 < out.height(); y0 += 64) {
        const int y1 = std::min(out.height(), y0 + 64);
        out.prepare(y0, y1);
        for (int y = y0; y < y1; ++y) {
            const float* r = out.row(y, scratch);
            std::copy(r, r + size_t(out.width()) * size_t(out.nchannels()), level0.row(y));
        }
    }
    // (TextureLayout's defaults, mipgen's: 64 x 64 tiles, zip)
    TextureWriteOptions wo = texture_write_options({texture_format_for(o.output)}, plan.type, plan.out_cs,
                                                   false, o.common.threads);
    set_gpu_blocks(o, plan.type, wo);
    const std::vector<Image> levels = environment_pyramid(std::move(level0), o.layout, o.common.threads, attrs);
    wo.attributes = attrs;
    TextureWriter writer(temp, o.output, config, wo);
    for (const Image& l : levels)
        writer.add_level(ImageRows(l));
    writer.close();
}

// 4. (cont.) Write the map (a cube as one file or six), committed with the
// depfile.
void write_map(const SpheremapOptions& o, const ColorConfig& config, SpheremapPlan& plan,
               const RowSource& out, const ParamValueList& attrs, const Log& log) {
    if (o.layout == EnvLayout::Cube && !o.mip) {
        write_cube(out, o.output, config, plan.type, plan.out_cs, attrs, plan.out, o.common.threads);
        plan.out.commit();
        log.info(plan.six ? o.output + ": six cube faces of " + std::to_string(out.width()) + "x" +
                                std::to_string(out.width())
                          : o.output + ": a cube map, " + std::to_string(out.width()) + "x" +
                                std::to_string(out.height()));
        return;
    }
    AtomicFile& main = plan.out.open(o.output);
    if (o.mip)
        write_pyramid(main.temp_path(), o, config, plan, out, attrs);
    else
        write_flat(main.temp_path(), o.output, out, config, plan.type, plan.out_cs, false, attrs,
                   o.common.threads);
    plan.out.commit();
    log.info(o.output + ": a " + word_of(kEnvLayoutWords, o.layout) + " map, " +
             std::to_string(out.width()) + "x" + std::to_string(out.height()));
}

}  // namespace

void run_spheremap(const SpheremapOptions& o, const Log& log) {
    if (o.dfg_table) {
        check_prefilter_options(o);
        run_dfg_table(o, log);
        return;
    }
    // 1. Checks before any work.
    SpheremapPlan plan = check_options(o);
    ColorConfig config(o.common.colorconfig);
    plan.out_cs = output_colorspace(o, config, plan.type);
    find_inputs(o, plan);
    check_output_size(o);

    // 2. The environment (a scene's -u check comes before its views are
    // rendered), then -u, then NaN and Inf refused.
    Progress progress(o.tool, o.common);
    progress.update("reading", 0, 1);
    const std::string options =
        o.canonical() + " ocio=" + config_identity(config);
    const std::string scene_hash = plan.scene ? scene_inputs_hash(o, *plan.scene) : std::string();
    if (plan.scene && scene_up_to_date(o, config, plan, options, scene_hash)) {
        log.info(o.output + ": up to date");
        return;
    }
    EnvironmentInput in = read_source(o, config, plan, log);
    progress.update("reading", 1, 1);
    log.info(source_name(o) + ": a " + word_of(kEnvFormWords, in.form) + " map, " +
             std::to_string(in.image.width) + "x" + std::to_string(in.image.height) +
             (in.layout == EnvLayout::Cube ? " as a cube" : ""));
    plan.out.set_inputs(dependencies(in.files, config));
    const ViewFrame in_view = input_view(o, in);
    const Provenance prov{o.tool, kVersion, options + (in.view.empty() ? "" : " inview=" + in.view),
                          plan.scene ? scene_hash : hash_pixels(in.image)};
    plan.out.set_provenance(prov, recorder(o, plan));
    if (plan.out.up_to_date(o.common.update)) {
        log.info(o.output + ": up to date");
        return;
    }
    refuse_nonfinite(o, in);

    // 3. The map, rendered as it is written (4), with what a reader needs
    // to know.
    ParamValueList attrs = map_attributes(o, plan, in, prov);
    auto env = std::make_unique<EnvironmentMap>(make_environment(o, in, in_view));
    EnvConvertOptions co = map_options(o, plan.view, progress);
    std::unique_ptr<SphereCells> cells;
    if (!o.sh.empty() || o.prefilter == EnvPrefilter::Lambert)
        cells = prefilter_cells(o, *env);
    if (!o.sh.empty())
        write_sh(o, *cells, plan.out, attrs);
    if (o.prefilter == EnvPrefilter::Ggx) {
        write_ggx_chain(o, config, std::move(env), std::move(cells), co, plan.type, plan.out_cs, attrs, plan.out,
                        log);
        plan.out.commit();
        log.info(o.output + ": a GGX chain of " + word_of(kEnvLayoutWords, o.layout) + " maps from " +
                 std::to_string(o.size));
        return;
    }
    std::unique_ptr<ZonalFilter> irradiance;
    if (o.prefilter == EnvPrefilter::Lambert) {
        irradiance = std::make_unique<ZonalFilter>(*cells, ZonalLobe::Lambert);
        co.filter = irradiance.get();
        attrs.attribute("texkit:prefilter", "lambert");
    }
    write_map(o, config, plan, EnvironmentRows(*env, co), attrs, log);
}

void check_spheremap_options(const SpheremapOptions& o) {
    if (o.dfg_table)
        return check_prefilter_options(o);
    check_options(o);
    check_output_size(o);
}

}  // namespace texkit
