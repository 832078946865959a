// shadowbake: shadow maps and shadow textures of a texrender scene (chapter
// 12.1.2), by imaging the scene from a light (texkit/shadowbake.h). This
// file only parses the command line.
#include "texkit/cli/cli.h"
#include "texkit/sys/pipes.h"
#include "texkit/ops/shadowbake.h"

#include <cstdio>

int main(int argc, char** argv) {
    using namespace texkit;
    ShadowbakeOptions o;
    std::string kind = "depth";
    CLI::App app{"Images the scene SCENE (texrender(5)) from one of its lights: a shadow map (depth along "
                 "the light's axis, the convention of OpenImageIO, maketx --shadow and RenderMan's zfile; "
                 "six cube faces for a point light), a filterable EVSM moment map, or with --bake-object "
                 "the shadow texture of an object: the fraction of the light that reaches each texel "
                 "(1 = fully lit).",
                 "shadowbake"};
    app.footer("Examples:\n"
               "  shadowbake scene.json --light sun -o sun_shadow.exr --size 2048\n"
               "  shadowbake scene.json --light bulb -o 'bulb_%.exr'\n"
               "  shadowbake scene.json --light key --kind moments -o key_evsm.exr\n"
               "  shadowbake scene.json --light key --bake-object floor -o floor_shadow.exr --softness 2\n"
               "See shadowbake(1) and texrender(5).");
    app.add_option("SCENE", o.scene, "The scene: a JSON file (texrender(5))")->required();
    app.add_option("--light", o.light, "The light: its name, or its index in lights (from 0)")->required();
    app.add_option("-o,--output", o.output,
                   "File to write: .exr or .tif (a shadow texture also .png); a point light's map in one "
                   ".exr as six subimages, or in six files when OUTPUT has a %; - for standard output")
        ->required();
    app.add_option("--size", o.size, "The map's side, or the shadow texture's, in texels (default 1024)")
        ->check(whole_number(2, 65536));
    app.add_option("--kind", kind,
                   "depth (default): depth along the light's axis, textureformat Shadow; moments: EVSM "
                   "moments (neg, neg2, pos, pos2) that mipgen --data can pyramid")
        ->check(one_of(words_of(kShadowKindWords)));
    app.add_option("--box", o.box,
                   "X0,Y0,Z0,X1,Y1,Z1: fit a directional light's map to this box instead of the casters' bounds");
    app.add_option("--bias", o.bias, "Depth bias in world units (default: the light's shadow_bias)")
        ->check(number(0.0, 1e12));
    add_datatype_option(app, o.datatype,
                        "Pixel type: half or float (default float); a shadow texture also uint8, uint16");
    app.add_option("--bake-object", o.bake_object,
                   "Bake the shadow texture of the object of this name, in its own texture space")
        ->group("Shadow textures");
    app.add_option("--map-size", o.map_size,
                   "With --bake-object: the side of the light's maps (default 2048; for N > 16 light samples "
                   "2048*sqrt(16/N), at least 256)")
        ->check(whole_number(2, 65536))
        ->group("Shadow textures");
    app.add_option("--softness", o.softness,
                   "Radius of the percentage-closer filter, in texels of the light's map (default 1)")
        ->check(number(0.0, 64.0))
        ->group("Shadow textures");
    app.add_option("--light-radius", o.light_radius,
                   "An area light: a disc of this radius (spot and point: world units; directional: degrees "
                   "of its angular radius), imaged from --light-samples points")
        ->check(number(0.0, 1e12))
        ->group("Shadow textures");
    app.add_option("--light-samples", o.light_samples, "Points of an area light (default 16)")
        ->check(whole_number(1, 1024))
        ->group("Shadow textures");
    app.add_option("--padding", o.padding,
                   "Texels to dilate the covered texels by, so lookups never pull in uncovered ones (default 4)")
        ->check(whole_number(0, 1024))
        ->group("Shadow textures");
    add_common_options(app, o.common, /*colour=*/false);  // depths and visibilities are data
    const auto check = [&] {
        o.kind = parse_word(kShadowKindWords, kind, "--kind");
        refuse_stdin_scene(o.scene);
        name_stdout_if_dash(o.output, o.common, "");
        check_shadowbake_options(o);
    };
    return run_tool("shadowbake", app, argc, argv, check, [&] {
        o.kind = parse_word(kShadowKindWords, kind, "--kind");
        refuse_stdin_scene(o.scene);
        write_stdout_if_dash(o.output, o.common, "");
        const Log log("shadowbake", o.common.quiet, o.common.verbose);
        const ShadowbakeResult r = run_shadowbake(o, log);
        if (!r.skipped) {
            // Where the time went (texrender -v prints the same kind of line).
            char buf[512];
            std::snprintf(buf, sizeof buf, "read %.3f s (the scene and its OBJ files), bounds and hash %.3f s",
                          r.read_seconds, r.prepare_seconds);
            log.info(buf);
            std::snprintf(buf, sizeof buf,
                          "%lld triangles, %lld fragments in %.3f s (geometry %.3f s, raster %.3f s)",
                          r.stats.triangles, r.stats.fragments, r.render_seconds, r.stats.geometry_seconds,
                          r.stats.raster_seconds);
            log.info(buf);
            if (!o.bake_object.empty()) {
                std::snprintf(buf, sizeof buf, "texels baked in %.3f s", r.bake_seconds);
                log.info(buf);
            }
            std::snprintf(buf, sizeof buf, "written in %.3f s", r.write_seconds);
            log.info(buf);
        }
        if (r.skipped)
            log.info(o.output + ": up to date");
        else if (!o.bake_object.empty())
            log.info(o.output + ": shadow texture of '" + o.bake_object + "', " +
                     std::to_string(int(r.covered * 100 + 0.5)) + "% of its texels covered");
        else
            log.info(o.output + ": " + std::to_string(r.views) + " view(s) of " + std::to_string(o.size) + "^2");
    });
}
