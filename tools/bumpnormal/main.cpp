// bumpnormal: Blinn bump-mapping assets (normal maps, slopes, heights) from a
// height image or procedural noise. All the work is in the library
// (texkit/bumpnormal.h); this file only parses the command line.
#include "texkit/ops/bumpnormal.h"
#include "texkit/cli/cli.h"
#include "texkit/io/imageio.h"  // compression_words
#include "texkit/sys/pipes.h"

int main(int argc, char** argv) {
    using namespace texkit;
    BumpnormalOptions o;
    std::string kind = "normal", channel = "luminance", kernel = word_of(kKernelWords, kDefaultKernel);
    std::string wrap = "clamp", swrap, twrap, size;
    std::vector<int> tile = {64, 64};

    CLI::App app{"Turns a height field (a channel of INPUT, or procedural noise) into the assets of "
                 "Blinn's bump mapping: a tangent-space normal map, bump slopes, or the height.",
                 "bumpnormal"};
    app.footer("Examples:\n"
               "  bumpnormal rock_height.png -o rock_normal.png --scale 0.05 --wrap periodic\n"
               "  bumpnormal --procedural fbm:freq=8:periodic=1 --size 1024x1024 -o n.png --wrap periodic --scale 0.02\n"
               "  bumpnormal h.exr -o h_slopes.exr --kind slopes --mip\n"
               "See bumpnormal(1) for the details.\n\n" + procedural_help());
    app.add_option("INPUT", o.input, "Height image (any format OpenImageIO reads), read as data; - for standard input");
    app.add_option("-o,--output", o.output, "Output image (.png, .tif, .exr; a tiled MIP texture with --mip); - for standard output")->required();
    app.add_option("--procedural", o.procedural,
                   "Compute the height instead of reading it: KIND[:key=value...], KIND one of " +
                       std::string(procedural_kind_words()) + " (see bumpnormal(1))")
        ->check(one_of(words_of(kProceduralWords), ':'))
        ->type_name("KIND[:key=value...]")
        ->group("Height");
    app.add_option("--size", size, "Size of a procedural height field, WIDTHxHEIGHT")->group("Height");
    app.add_option("--channel", channel,
                   "Channel of INPUT that holds the height: R, G, B, A, luminance (default)")
        ->check(one_of(words_of(kHeightChannelWords)))
        ->group("Height");
    app.add_option("--scale", o.slopes.scale,
                   "Height units per texture unit: a height rising by 1 across the image is a "
                   "slope of --scale, at any resolution (default 1)")
        ->group("Height");
    app.add_flag("--invert", o.slopes.invert, "Flip the sense of the height (dents for bumps)")
        ->group("Height");
    app.add_option("--kind", kind,
                   "What to write: normal (RGB = N/2+1/2, default), slopes (maketx --bumpslopes "
                   "channels), height")
        ->check(one_of(words_of(kBumpKindWords)))
        ->group("Output");
    app.add_option("--kernel", kernel,
                   "Derivative kernel: forward (the chapter's), central (default: centred and "
                   "sharp), sobel, scharr (smoother)")
        ->check(one_of(words_of(kKernelWords)))
        ->group("Output");
    add_wrap_options(app, wrap, swrap, twrap, {"clamp", "periodic", "mirror"},
                     {"What lies past the edges for the derivatives: clamp (default), periodic "
                      "(tiling), mirror",
                      "Wrap of s (horizontal), overriding --wrap",
                      "Wrap of t (vertical), overriding --wrap"},
                     "Output");
    app.add_flag("--directx", o.directx, "Flip green (+Y down), as DirectX engines want")
        ->group("Output");
    add_datatype_option(app, o.datatype,
                        "Pixel type: uint8, uint16, half, float (default: uint8 for normal, half for a "
                        "normal map in .exr, float for slopes and height)")
        ->group("Output");
    app.add_flag("--mip", o.mip,
                 "Write a tiled MIP texture (.exr, .tif, .tx), normals renormalised per level")
        ->group("Output");
    app.add_option("--tile", tile, "With --mip: tile width and height (default 64 64)")
        ->expected(2)
        ->check(whole_number(16, 4096))
        ->group("Output");
    app.add_option("--encode", o.encode,
                   "GPU blocks of a .ktx2 or .dds normal map (with --mip): bc5 (the default there: x and y, "
                   "z rebuilt by the reader), bc1, bc3, bc7, astc:WxH[:PRESET] (.ktx2 only)")
        ->group("Output");
    app.add_option("--compression", o.compression,
                   "Compression of a TIFF or OpenEXR output, e.g. none, zip (default), piz")
        ->check(one_of(compression_words()))
        ->group("Output");
    add_common_options(app, o.common, /*colour=*/false);  // heights are data

    const auto words = [&] {
        o.kind = parse_word(kBumpKindWords, kind, "--kind");
        o.channel = parse_word(kHeightChannelWords, channel, "--channel");
        o.slopes.kernel = parse_word(kKernelWords, kernel, "--kernel");
        o.slopes.wrap = parse_wrapmodes(wrap);
        if (!swrap.empty())
            o.slopes.wrap.s = parse_wrap(swrap);
        if (!twrap.empty())
            o.slopes.wrap.t = parse_wrap(twrap);
        o.tile_w = tile[0];
        o.tile_h = tile[1];
        if (!size.empty()) {
            const LevelSize s = parse_size(size);
            o.width = s.width;
            o.height = s.height;
        }
    };
    const auto stdout_ext = [&] { return o.mip ? "tx" : extension_among(o.input, {"png", "tif", "tiff", "exr"}); };
    return run_tool(
        "bumpnormal", app, argc, argv,
        [&] {
            words();
            name_stdout_if_dash(o.output, o.common, stdout_ext());
            check_bumpnormal_options(o);
        },
        [&] {
            words();
            read_stdin_if_dash(o.input);
            write_stdout_if_dash(o.output, o.common, stdout_ext());
            run_bumpnormal(o, Log("bumpnormal", o.common.quiet, o.common.verbose));
        });
}
