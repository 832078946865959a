// texrender: renders a JSON scene (texrender(5)) with the scanline z-buffer
// pipeline of texkit/render.h. All the work is in the library
// (texkit/texrender.h); this file only parses the command line.
#include "texkit/cli/cli.h"
#include "texkit/sys/pipes.h"
#include "texkit/render/render.h"
#include "texkit/imaging/sampler.h"
#include "texkit/ops/texrender.h"

int main(int argc, char** argv) {
    using namespace texkit;
    TexrenderOptions o;
    CLI::App app{"Renders the JSON scene SCENE (see texrender(5)) with a scanline z-buffer "
                 "rasteriser: perspective-correct texture coordinates, Williams' MIP level "
                 "selection from mipgen's files, OpenGL's texture environments, Gouraud and "
                 "Phong shading.",
                 "texrender"};
    app.footer("Examples:\n"
               "  texrender scene.json -o scene.png\n"
               "  texrender scene.json -o levels.exr --aov miplevel\n"
               "See texrender(1) and texrender(5).");
    app.add_option("SCENE", o.scene, "The scene: a JSON file (texrender(5))")->required();
    app.add_option("-o,--output", o.output, "Image to write: .png, .tif, .tiff or .exr; - for standard output")->required();
    app.add_option("--aov", o.aov,
                   "What to write: beauty (default), depth, normal, uv or miplevel (the level "
                   "Williams' selection chose)")
        ->check(one_of(words_of(kAovWords)));
    app.add_option("--sampling", o.sampling, "Texture filter: nearest, bilinear, trilinear (default), anisotropic, ewa (elliptical)")
        ->check(one_of(words_of(kSampleModeWords)));
    add_datatype_option(app, o.datatype,
                        "Pixel type: uint8, uint16, half, float (default uint8 for .png, half for .exr, "
                        "float for .tif)");
    app.add_option("--cubemap-at", o.cubemap_at,
                   "Render the six 90-degree views from the point X,Y,Z as a cube map (OpenEXR's "
                   "faces): one W x 6W file, or six files when OUTPUT has a %")
        ->group("Cube maps");
    app.add_option("--exclude", o.exclude, "Leave out the object of this name (repeatable)")
        ->group("Cube maps");
    app.add_option("--size", o.face_size, "Cube faces of SIZE x SIZE (default: the scene's image height)")
        ->check(whole_number(2, 65536))
        ->group("Cube maps");
    add_common_options(app, o.common);
    return run_tool(
        "texrender", app, argc, argv,
        [&] {
            refuse_stdin_scene(o.scene);
            name_stdout_if_dash(o.output, o.common, "");
            check_texrender_options(o);
        },
        [&] {
            refuse_stdin_scene(o.scene);
            write_stdout_if_dash(o.output, o.common, "");
            run_texrender(o, Log("texrender", o.common.quiet, o.common.verbose));
        });
}
