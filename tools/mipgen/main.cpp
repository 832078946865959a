// mipgen: Williams MIP pyramids, filtered in linear light, written as one
// tiled multi-resolution OpenEXR or TIFF file. All the work is in the library
// (texkit/mipgen.h); this file only parses the command line.
#include "texkit/cli/cli.h"
#include "texkit/io/imageio.h"  // compression_words
#include "texkit/ops/mipgen.h"
#include "texkit/sys/pipes.h"

int main(int argc, char** argv) {
    using namespace texkit;
    MipgenOptions o;
    std::string filter = to_string(kDefaultFilter), source = "previous", wrap = "black";
    std::string swrap, twrap, resize = "none", fixnan = "none";
    std::vector<int> tile = {64, 64};

    CLI::App app{
        "Builds the Williams MIP pyramid of INPUT, filtered in linear light, and writes it as "
        "one tiled multi-resolution file: OpenEXR for .exr, TIFF for .tif/.tiff/.tx.",
        "mipgen"};
    app.footer("Example:\n  mipgen brick.png -o brick.tx --wrap periodic\n"
               "See mipgen(1) for the details.");
    app.add_option("INPUT", o.input,
                   "Source image (any format OpenImageIO reads); - for standard input; a UDIM set's "
                   "tiles with <UDIM>, <UVTILE>, <U>/<V> or <u>/<v> in the name (quote it)")
        ->required();
    app.add_option("-o,--output", o.output,
                   "Output texture: .exr, .tif, .tiff or .tx, or a GPU texture .ktx2 or .dds (with --encode); "
                   "- for standard output; a UDIM set's with a tile token, one texture a tile")
        ->required();

    app.add_option("--filter", filter,
                   std::string("Filter for the levels: ") + filter_words() + " (default " +
                       to_string(kDefaultFilter) + ")")
        ->check(one_of(words_of(kFilterWords)))
        ->group("Filtering");
    app.add_option("--mip-source", source,
                   "previous: each level from the one above (Williams' pyramid, default); "
                   "level0: each level from level 0 (sharper, slower)")
        ->check(one_of(words_of(kMipSourceWords)))
        ->group("Filtering");
    add_wrap_options(app, wrap, swrap, twrap, words_of(kWrapWords),
                     {"Wrap mode of both axes: black, clamp, periodic, mirror "
                      "(default black)",
                      "Wrap mode of s (horizontal), overriding --wrap",
                      "Wrap mode of t (vertical), overriding --wrap"},
                     "Filtering");
    app.add_flag("--normal-map", o.mip.normal_map,
                 "INPUT is a tangent-space normal map (RGB = N/2 + 1/2): filter the vectors "
                 "and renormalise every level; implies --data")
        ->group("Filtering");
    bool envlatl = false, envcube = false;
    app.add_flag("--envlatl", envlatl,
                 "INPUT is a lat-long environment: tag the texture \"LatLong Environment\", wrap "
                 "periodic,clamp (what INPUT records says it without this)")
        ->group("Filtering");
    app.add_flag("--envcube", envcube,
                 "INPUT is a cube map (W x 6W, faces +X, -X, +Y, -Y, +Z, -Z from the top): tag it "
                 "\"CubeFace Environment\", filter each face on its own, wrap clamp")
        ->excludes("--envlatl")
        ->group("Filtering");
    app.add_option("--resize", resize,
                   "Resample to a power of two first: none (default), up, down, nearest")
        ->check(one_of(words_of(kResizeWords)))
        ->group("Filtering");
    app.add_option("--fixnan", fixnan,
                   "Repair NaN and Inf instead of refusing them: none (default), black, box3")
        ->check(one_of(words_of(kFixNanWords)))
        ->group("Filtering");

    app.add_option("--alpha-coverage", o.alpha_coverage,
                   "Scale every level's alpha so that the fraction of texels above this cut-off is level "
                   "0's (alpha-tested foliage and fences keep their coverage in the distance; e.g. 0.5)")
        ->group("Filtering");
    app.add_option("--mipimage", o.mipimages,
                   "Use this image as the next level instead of filtering it (repeatable: the first is "
                   "level 1); the levels below are made from it")
        ->expected(1)
        ->allow_extra_args(false)
        ->group("Filtering");
    app.add_flag("--constant-color-detect", o.constant_color_detect,
                 "If INPUT is one colour everywhere, write that colour as a texture of one tile's size (as maketx)")
        ->group("Filtering");
    app.add_flag("--monochrome-detect", o.monochrome_detect,
                 "If R = G = B everywhere, write one channel (and alpha) (as maketx)")
        ->group("Filtering");
    app.add_flag("--opaque-detect", o.opaque_detect, "If alpha is 1 everywhere, drop it (as maketx)")
        ->group("Filtering");

    app.add_option("--colorspace", o.colorspace,
                   "Colour space of INPUT, overriding what its file says (e.g. sRGB, linear)")
        ->check(colour_space())
        ->group("Colour");
    app.add_option("--out-colorspace", o.out_colorspace,
                   "Colour space to write (default: the input's when the output type is "
                   "uint8/uint16, linear when it is half/float)")
        ->check(colour_space())
        ->group("Colour");
    app.add_flag("--data", o.data,
                 "INPUT is data (heights, normals, masks): no colour conversion at all")
        ->group("Colour");

    add_datatype_option(app, o.datatype,
                        "Output pixel type: uint8, uint16, half, float (default: the input's; half "
                        "for an 8/16-bit input written as .exr)")
        ->group("Output");
    app.add_option("--tile", tile, "Tile width and height (default 64 64; multiples of 16 for TIFF)")
        ->expected(2)
        ->check(whole_number(1, 4096))
        ->group("Output");
    app.add_option("--compression", o.compression,
                   "TIFF: none, zip, lzw, packbits; OpenEXR: none, rle, zip, zips, piz, pxr24, "
                   "b44, b44a, dwaa, dwab (default zip)")
        ->check(one_of(compression_words()))
        ->group("Output");
    app.add_option("--encode", o.encode,
                   "GPU blocks of a .ktx2 or .dds output: bc1, bc3, bc7 (sRGB for colour), bc4, bc5 "
                   "(linear; bc5 keeps a normal map's x and y), bc6h (HDR), astc:WxH[:PRESET] "
                   "(.ktx2 only; PRESET fastest, fast, medium, thorough, exhaustive)")
        ->group("Output");
    app.add_option("--zstd", o.zstd, "Supercompress a .ktx2's levels with Zstandard at this level (1-22)")
        ->check(whole_number(1, 22))
        ->group("Output");
    app.add_option("--levels-out", o.levels_out,
                   "Also write each level as a file of its own; %d (or %0Nd) in the pattern is "
                   "the level number, e.g. brick_%d.png")
        ->group("Output");
    app.add_option("--contact-sheet", o.contact_sheet,
                   "Also write one picture of all the levels side by side, for review")
        ->group("Output");
    add_common_options(app, o.common);

    const auto words = [&] {
        o.mip.filter = parse_filter(filter);
        o.mip.source = parse_mipsource(source);
        o.env = envlatl ? "latlong" : envcube ? "cube" : "";
        o.wrap_given = app.count("--wrap") + app.count("--swrap") + app.count("--twrap") > 0;
        o.layout_given = app.count("--tile") + app.count("--compression") > 0;
        o.mip.wrap = parse_wrapmodes(wrap);
        if (!swrap.empty())
            o.mip.wrap.s = parse_wrap(swrap);
        if (!twrap.empty())
            o.mip.wrap.t = parse_wrap(twrap);
        o.resize = parse_resize(resize);
        o.fixnan = parse_fixnan(fixnan);
        o.tile_w = tile[0];
        o.tile_h = tile[1];
    };
    const auto stdout_ext = [&] { return extension_of(o.input) == "exr" ? "exr" : "tx"; };
    return run_tool(
        "mipgen", app, argc, argv,
        [&] {
            words();
            name_stdout_if_dash(o.output, o.common, stdout_ext());
            check_mipgen_options(o);
        },
        [&] {
            read_stdin_if_dash(o.input);
            write_stdout_if_dash(o.output, o.common, stdout_ext());
            words();
            run_mipgen(o, Log("mipgen", o.common.quiet, o.common.verbose));
        });
}
