#include "texkit/cli/spheremap_options.h"

#include "texkit/cli/cli.h"
#include "texkit/env/envinput.h"  // kEnvFormWords
#include "texkit/sys/pipes.h"

#include <vector>

namespace texkit {

namespace {

// --prefilter, --sh, --dfg-table (env/prefilter.h).
void add_prefilter_options(CLI::App& app, SpheremapOptions& o) {
    app.add_option_function<std::string>(
           "--prefilter",
           [&o](const std::string& w) { o.prefilter = parse_word(kEnvPrefilterWords, w, "--prefilter"); },
                   "For rough materials: ggx, a MIP chain whose level k is the environment under the "
                   "GGX lobe of roughness k/(L-1) over its L levels of 8 texels or more, level 0 the mirror (a tiled .exr, .tif or .tx; "
                   "--size a power of two); lambert, the irradiance E(n); none (default)")
        ->check(one_of(words_of(kEnvPrefilterWords)))
        ->group("Prefilter");
    app.add_option("--sh", o.sh,
                   "Also write the 9 spherical-harmonic coefficients of each channel (bands 0-2) to "
                   "this .json file, and into the map as texkit:sh")
        ->group("Prefilter");
    app.add_option("--dfg-table", o.dfg_table,
                   "Instead of a map: the split sum's DFG table, N x N texels (n.v across, roughness "
                   "down; R the scale and G the bias on F0), to -o (.exr or .tif); no INPUT")
        ->group("Prefilter");
}

}  // namespace

void add_spheremap_options(CLI::App& app, SpheremapOptions& o, std::string& layout) {
    app.add_option("-o,--output", o.output, "Output map: .exr, .tif, .tiff or .png; - for standard output")->required();
    app.add_option("--layout", layout, "What to write: sphere (default), latlong, cube")
        ->check(one_of(words_of(kEnvLayoutWords)))
        ->group("Mapping");
    const std::vector<std::string> forms =
        o.cube_only ? std::vector<std::string>{"cube", "hcross", "vcross"} : words_of(kEnvFormWords);
    std::string form_list;
    for (const auto& f : forms)
        form_list += (form_list.empty() ? "" : ", ") + f;
    app.add_option("--input-layout", o.input_layout,
                   "What INPUT is, when its name, envmap attribute and aspect ratio do not say: " +
                       form_list)
        ->check(one_of(forms))
        ->group("Mapping");
    app.add_option("--size", o.size,
                   "Sphere: SIZE x SIZE; lat-long: 2 SIZE x SIZE; cube: faces of SIZE x SIZE "
                   "(default 512)")
        ->group("Mapping");
    app.add_option("--view", o.view,
                   "The eye-space frame of a sphere map: viewing direction DX,DY,DZ, optionally "
                   ":UX,UY,UZ the up vector (default 0,0,-1:0,1,0)")
        ->group("Mapping");
    app.add_option("--samples", o.samples,
                   "Quality: N x N samples per output texel, each filtered over its share of the "
                   "texel (default 2)")
        ->group("Mapping");
    add_datatype_option(app, o.datatype,
                        "Pixel type: uint8, uint16, half, float (default half for .exr, uint8 for "
                        ".png, float for .tif)")
        ->group("Output");
    app.add_flag("--mip", o.mip,
                 "Write the map as a tiled MIP-mapped texture (.exr, .tif, .tx), "
                 "its levels made as mipgen makes an environment's")
        ->group("Output");
    app.add_option("--encode", o.encode,
                   "GPU blocks of a .ktx2 or .dds map with its levels (a MIP map or a GGX chain): bc6h (HDR), "
                   "astc:WxH[:PRESET] (HDR ASTC, .ktx2 only), or an 8-bit one (bc1, bc3, bc7; sRGB)")
        ->group("Output");
    app.add_option("--colorspace", o.colorspace,
                   "Colour space of INPUT, overriding what its file says")
        ->check(colour_space())
        ->group("Output");
    app.add_option("--out-colorspace", o.out_colorspace,
                   "Colour space to write (default: linear for half/float, sRGB for uint8/uint16)")
        ->check(colour_space())
        ->group("Output");
    if (!o.cube_only)
        add_prefilter_options(app, o);
    if (!o.cube_only) {
        app.add_option("--scene", o.scene,
                       "Instead of INPUT: a texrender scene (texrender(5)), seen from --at: the map "
                       "a mirror placed there reflects")
            ->group("Scene");
        app.add_option("--at", o.at, "With --scene: the point X,Y,Z the environment is seen from")
            ->group("Scene");
        app.add_option("--exclude", o.exclude,
                       "With --scene: leave out the object of this name, the mirror itself "
                       "(repeatable)")
            ->group("Scene");
    }
    add_common_options(app, o.common);
}

int spheremap_main(const std::string& tool, CLI::App& app, int argc, char** argv, SpheremapOptions& o,
                   const std::string& layout) {
    const auto stdout_ext = [&] { return extension_among(o.input, {"png", "tif", "tiff", "exr"}); };
    return run_tool(
        tool, app, argc, argv,
        [&] {
            o.layout = parse_word(kEnvLayoutWords, layout, "--layout");
            name_stdout_if_dash(o.output, o.common, stdout_ext());
            check_spheremap_options(o);
        },
        [&] {
            o.layout = parse_word(kEnvLayoutWords, layout, "--layout");
            read_stdin_if_dash(o.input);
            write_stdout_if_dash(o.output, o.common, stdout_ext());
            run_spheremap(o, Log(tool, o.common.quiet, o.common.verbose));
        });
}

}  // namespace texkit
