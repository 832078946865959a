// texrender: renders a JSON scene (texrender(5)) with the scanline z-buffer
// pipeline of texkit/render.h. This file only parses the command line and
// writes the image.
#include "texkit/atomic.h"
#include "texkit/envinput.h"
#include "texkit/cli.h"
#include "texkit/files.h"
#include "texkit/imageio.h"
#include "texkit/progress.h"
#include "texkit/provenance.h"
#include "texkit/version.h"
#include "texkit/render.h"
#include "texkit/scene.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>


int main(int argc, char** argv) {
    using namespace texkit;
    std::string scene_path, output, aov = "beauty", sampling = "trilinear", datatype, cubemap_at;
    std::vector<std::string> exclude;
    int face_size = 0;
    CommonOptions common;
    CLI::App app{"Renders the JSON scene SCENE (see texrender(5)) with a scanline z-buffer "
                 "rasteriser: perspective-correct texture coordinates, Williams' MIP level "
                 "selection from mipgen's files, OpenGL's texture environments, Gouraud and "
                 "Phong shading.",
                 "texrender"};
    app.footer("Examples:\n"
               "  texrender scene.json -o scene.png\n"
               "  texrender scene.json -o levels.exr --aov miplevel\n"
               "See texrender(1) and texrender(5).");
    app.add_option("SCENE", scene_path, "The scene: a JSON file (texrender(5))")->required();
    app.add_option("-o,--output", output, "Image to write: .png, .tif, .tiff or .exr")->required();
    app.add_option("--aov", aov,
                   "What to write: beauty (default), depth, normal, uv or miplevel (the level "
                   "Williams' selection chose)")
        ->check(CLI::IsMember(words_of(kAovWords)));
    app.add_option("--sampling", sampling, "Texture filter: nearest, bilinear, trilinear (default), anisotropic")
        ->check(CLI::IsMember(words_of(kSampleModeWords)));
    app.add_option("-d,--datatype", datatype,
                   "Pixel type: uint8, uint16, half, float (default uint8 for .png, half for .exr, "
                   "float for .tif)")
        ->check(CLI::IsMember({"uint8", "uint16", "half", "float"}));
    app.add_option("--cubemap-at", cubemap_at,
                   "Render the six 90-degree views from the point X,Y,Z as a cube map (OpenEXR's "
                   "faces): one W x 6W file, or six files when OUTPUT has a %")
        ->group("Cube maps");
    app.add_option("--exclude", exclude, "Leave out the object of this name (repeatable)")
        ->group("Cube maps");
    app.add_option("--size", face_size, "Cube faces of SIZE x SIZE (default: the scene's image height)")
        ->check(CLI::Range(2, 65536))
        ->group("Cube maps");
    add_common_options(app, common);
    return run_tool("texrender", app, argc, argv, [&] {
        const Log log("texrender", common.quiet, common.verbose);
        check_flat_format(output);
        const OIIO::TypeDesc type = flat_output_type(output, datatype);
        const bool int_type = is_integer_type(type);
        if (is_face_pattern(output) && cubemap_at.empty())
            throw UsageError("-o", "a % pattern names six cube faces; use it with --cubemap-at");
        const std::vector<std::string> outputs =
            is_face_pattern(output) ? cube_face_files(output) : std::vector<std::string>{output};
        refuse_overwriting_inputs(outputs, {scene_path});
        if (cubemap_at.empty() && (!exclude.empty() || face_size))
            throw UsageError(exclude.empty() ? "--size" : "--exclude", "goes with --cubemap-at");
        if (!cubemap_at.empty() && face_size < 0)
            throw UsageError("--size", "must be at least 2");
        const Imath::V3d at = cubemap_at.empty() ? Imath::V3d(0, 0, 0) : parse_vec3(cubemap_at, "--cubemap-at", "X,Y,Z");
        const Scene scene = load_scene(scene_path);
        const Aov aov_kind = parse_word(kAovWords, aov, "--aov");
        if (int_type && (aov_kind == Aov::Depth || aov_kind == Aov::Normal || aov_kind == Aov::Uv))
            throw UsageError("--aov", aov + " is data that 8- and 16-bit files would clip; write it to .exr or "
                                           "a float .tif");
        // Every file the scene reads is an input: never overwritten, and
        // what -u and the depfile look at.
        ColorConfig config(common.colorconfig);
        std::vector<std::string> deps = scene_files(scene);
        if (config.source() != "built-in")
            deps.push_back(config.source());
        std::vector<std::string> targets = outputs;
        targets.push_back(common.depfile);
        refuse_overwriting_inputs(targets, deps);
        std::string options = "aov=" + aov + " sampling=" + sampling + " type=" +
                              (datatype.empty() ? "auto" : datatype) + " cubemap=" + cubemap_at +
                              " size=" + std::to_string(face_size) + " exclude=";
        for (const auto& e : exclude)
            options += e + ";";
        options += " ocio=" + hash_string(config.source() + "\n" + config.cache_id());
        const Provenance prov{"texrender", kVersion, options, hash_files(deps)};
        if (skip_when_up_to_date(common.update, outputs, deps, prov, common.depfile)) {
            log.info(output + ": up to date");
            return;
        }
        RenderOptions ro;
        ro.limits = common.limits;
        ro.aov = aov_kind;
        ro.sampling = parse_word(kSampleModeWords, sampling, "--sampling");
        ro.threads = common.threads;
        Progress progress("texrender", common.progress || Progress::stderr_is_terminal());
        int shown = -1;
        ro.progress = [&](int done, int rows) {
            const int tenth = int(10LL * done / rows);
            if (tenth != shown || Progress::stderr_is_terminal()) {
                shown = tenth;
                progress.update("rendering rows", done, rows);
            }
        };
        std::vector<std::string> warnings;
        RenderStats stats;
        ro.stats = &stats;
        const auto t0 = std::chrono::steady_clock::now();
        const bool cube = !cubemap_at.empty();
        Image img = cube ? render_cube_faces(scene, at, face_size ? face_size : scene.image.height,
                                                   exclude, config, ro, &warnings)
                               : render_scene(scene, config, ro, &warnings);
        progress.finish();
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        for (const auto& w : warnings)
            log.warn(w);
        {
            std::ostringstream s;
            s << stats.triangles << " triangles, " << stats.fragments << " fragments shaded ("
              << stats.textured << " textured) in " << std::fixed << std::setprecision(3) << secs
              << " s (assets, geometry and shading; not the write)";
            log.info(s.str());
        }
        // An integer file of the level AOV gets the heat map, in colour.
        const bool heat = ro.aov == Aov::MipLevel && int_type;
        if (heat)
            img = miplevel_heatmap(img);
        // Colour: 8/16-bit files get the sRGB display encoding; float files
        // stay linear. AOVs are data.
        const bool data = ro.aov != Aov::Beauty && !heat;
        // Pictures in 8/16-bit files go through the config's default display
        // and view (the built-in config's: sRGB, Standard); float files stay
        // linear.
        std::string view_cs = config.default_view_colorspace();
        if (view_cs.empty())
            view_cs = config.resolve("sRGB");
        const std::string cs = data ? "" : int_type ? view_cs : config.linear();
        OIIO::ParamValueList attrs;
        prov.add_to(attrs);
        attrs.attribute("texkit:aov", aov);
        attrs.attribute("DateTime", file_datetime(scene_path));  // the same bytes every run
        if (!cube) {
            add_camera_attributes(scene.camera, img.width, img.height, attrs);
            if (ro.aov == Aov::Depth)
                attrs.attribute("textureformat", "Shadow");  // a depth render is a shadow map
        }
        if (cube) {
            write_cube(img, output, config, type, cs, attrs, common.depfile, deps);
            log.info(output + ": a cube map of faces " + std::to_string(img.width) + "x" +
                     std::to_string(img.width) + " from " + cubemap_at);
            return;
        }
        AtomicFile out(output);
        write_flat(out.temp_path(), output, img, config, type, cs, data, attrs);
        commit_with_depfile(out, common.depfile, deps);
        log.info(output + ": " + std::to_string(img.width) + "x" + std::to_string(img.height) + " " + aov);
    });
}
