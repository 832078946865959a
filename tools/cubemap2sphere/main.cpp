// cubemap2sphere: sphere maps (and lat-long and cube maps) from cube maps:
// six files, one OpenEXR cube-face image, or a cross. All the work is in the
// library (texkit/cli/spheremap_options.h); this file only parses the command line.
#include "texkit/cli/cli.h"
#include "texkit/sys/pipes.h"
#include "texkit/cli/spheremap_options.h"

int main(int argc, char** argv) {
    using namespace texkit;
    SpheremapOptions o;
    o.tool = "cubemap2sphere";
    o.cube_only = true;
    std::string layout = "sphere";

    CLI::App app{"Turns the cube map INPUT into a sphere map (GL_SPHERE_MAP) for one view: each "
                 "texel holds the environment seen along its reflection ray. INPUT is six files "
                 "named by a % pattern (+X, -X, +Y, -Y, +Z, -Z, as exrenvmap names them), one "
                 "OpenEXR cube-face image (W x 6W), or a horizontal or vertical cross; --layout "
                 "also writes lat-long and cube maps.",
                 "cubemap2sphere"};
    app.footer("Examples:\n"
               "  cubemap2sphere 'room_%.exr' -o room_sphere.exr --size 1024\n"
               "  cubemap2sphere room_cube.exr -o room_sphere.png\n"
               "  cubemap2sphere room_cross.hdr -o room_latlong.exr --layout latlong --size 1024\n"
               "See cubemap2sphere(1) for the details.");
    app.add_option("INPUT", o.input,
                   "Cube map: a pattern with % for the six faces, a W x 6W cube-face image, or a "
                   "4:3 / 3:4 cross; - for standard input")
        ->required();
    add_spheremap_options(app, o, layout);

    return spheremap_main("cubemap2sphere", app, argc, argv, o, layout);
}
