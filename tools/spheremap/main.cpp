// spheremap: sphere maps (and lat-long and cube maps) from any environment.
// All the work is in the library (texkit/spheremap.h); this file only
// parses the command line.
#include "texkit/cli.h"
#include "texkit/spheremap.h"

int main(int argc, char** argv) {
    using namespace texkit;
    SpheremapOptions o;
    std::string layout = "sphere";

    CLI::App app{"Builds a sphere map (GL_SPHERE_MAP) of the environment INPUT for one view: each "
                 "texel holds the environment seen along its reflection ray. INPUT is a lat-long, "
                 "cube or sphere map; --layout also writes lat-long and cube maps.",
                 "spheremap"};
    app.footer("Examples:\n"
               "  spheremap studio_latlong.exr -o studio_sphere.exr --size 1024\n"
               "  spheremap studio_latlong.exr -o studio_cube.exr --layout cube --size 512\n"
               "  spheremap cube.exr -o sphere.png --view 1,0,0:0,1,0\n"
               "See spheremap(1) for the details.");
    app.add_option("INPUT", o.input, "Environment: a lat-long, cube (W x 6W) or sphere map")
        ->required();
    app.add_option("-o,--output", o.output, "Output map: .exr, .tif, .tiff or .png")->required();
    app.add_option("--layout", layout, "What to write: sphere (default), latlong, cube")
        ->check(CLI::IsMember(words_of(kEnvLayoutWords)))
        ->group("Mapping");
    app.add_option("--input-layout", o.input_layout,
                   "What INPUT is, when neither its envmap attribute nor its aspect ratio says: "
                   "latlong, cube, sphere")
        ->check(CLI::IsMember(words_of(kEnvLayoutWords)))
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
    app.add_option("-d,--datatype", o.datatype,
                   "Pixel type: uint8, uint16, half, float (default half for .exr, uint8 for "
                   ".png, float for .tif)")
        ->check(CLI::IsMember({"uint8", "uint16", "half", "float"}))
        ->group("Output");
    app.add_option("--colorspace", o.colorspace,
                   "Colour space of INPUT, overriding what its file says")
        ->group("Output");
    app.add_option("--out-colorspace", o.out_colorspace,
                   "Colour space to write (default: linear for half/float, sRGB for uint8/uint16)")
        ->group("Output");
    add_common_options(app, o.common);

    return run_tool("spheremap", app, argc, argv, [&] {
        o.layout = parse_word(kEnvLayoutWords, layout, "--layout");
        run_spheremap(o, Log("spheremap", o.common.quiet, o.common.verbose));
    });
}
