// spheremap: sphere maps (and lat-long and cube maps) from any environment.
// All the work is in the library (texkit/cli/spheremap_options.h); this file only
// parses the command line.
#include "texkit/cli/cli.h"
#include "texkit/sys/pipes.h"
#include "texkit/cli/spheremap_options.h"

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
    app.add_option("INPUT", o.input,
                   "Environment: a lat-long, cube (W x 6W, a cross, or six files named by a % "
                   "pattern) or sphere map (or --scene); - for standard input");
    add_spheremap_options(app, o, layout);

    return spheremap_main("spheremap", app, argc, argv, o, layout);
}
