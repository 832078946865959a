// mipgen: a source image in, one tiled multi-resolution texture out.
//
// run_mipgen() is the whole operation; the mipgen tool only parses its
// command line into MipgenOptions and calls it. Steps:
//   read (limits, colour space -> linear, premultiply; 8/16-bit level 0 kept
//   in its codes) -> NaN check/repair -> optional power-of-two resize ->
//   filter each level and write the one before meanwhile (TextureWriter:
//   linear -> output colour space, type, tiles, compression, provenance)
//   -> optional per-level files and contact sheet -> depfile
// All outputs are written to temporaries and committed together.
#pragma once

#include "texkit/core/options.h"
#include "texkit/sys/log.h"
#include "texkit/env/envmap.h"
#include "texkit/imaging/mipmap.h"

#include <string>
#include <vector>

namespace texkit {

enum class ResizeMode { None, Up, Down, Nearest };
inline constexpr Word<ResizeMode> kResizeWords[] = {{ResizeMode::None, "none"},
                                                    {ResizeMode::Up, "up"},
                                                    {ResizeMode::Down, "down"},
                                                    {ResizeMode::Nearest, "nearest"}};
ResizeMode parse_resize(const std::string& word);  // "none|up|down|nearest"
const char* to_string(ResizeMode r);
// The power-of-two size for w x h under mode (per axis; None keeps it).
LevelSize power_of_two_size(int w, int h, ResizeMode mode);

struct MipgenOptions {
    std::string input;
    std::string output;
    MipOptions mip;               // filter, source, wrap, normal map
    std::string colorspace;       // input space; "" = from the file
    std::string out_colorspace;   // "" = input's for 8/16-bit, linear for half/float
    bool data = false;            // no colour conversion at all
    std::string datatype;         // uint8|uint16|half|float; "" = the input's
    int tile_w = 64, tile_h = 64;
    std::string compression = "zip";
    std::string encode;           // a GPU texture's blocks (.ktx2, .dds): blockformat.h's word
    int zstd = 0;                 // KTX2's Zstandard level, 0 none
    ResizeMode resize = ResizeMode::None;
    FixNan fixnan = FixNan::None;
    std::string levels_out;       // pattern with %d (or %0Nd) for the level
    std::string contact_sheet;    // one picture of all levels
    // An environment's layout: "latlong" (--envlatl), "cube" (--envcube),
    // "sphere"; "" = what INPUT records (none: a plain texture). Its wraps
    // are the layout's (periodic,clamp; clamp,clamp) unless wrap_given.
    std::string env;
    // maketx's detections (issue 25), off by default as in maketx:
    bool constant_color_detect = false;  // one colour: a small texture of it
    bool monochrome_detect = false;      // R = G = B everywhere: one channel (and alpha)
    bool opaque_detect = false;          // alpha 1 everywhere: alpha dropped
    // --alpha-coverage CUTOFF: every level's alpha scaled so that the
    // fraction of texels above CUTOFF is level 0's (Castano 2010); < 0 none.
    float alpha_coverage = -1.0f;
    std::vector<std::string> mipimages;  // --mipimage: levels 1, 2, ... as the artist made them
    bool wrap_given = false;      // --wrap, --swrap or --twrap was given
    bool layout_given = false;    // --tile or --compression was given (a GPU texture has neither)
    CommonOptions common;

    // The options that shape the output's pixels and layout, in a canonical
    // printable form (recorded as texkit:options, compared by -u).
    std::string canonical() const;
};

struct MipgenResult {
    bool skipped = false;  // -u found the output up to date
    int nlevels = 0;
    int width = 0, height = 0;  // level 0 as written
};

MipgenResult run_mipgen(const MipgenOptions& opts, const Log& log);
// What run_mipgen() checks before reading INPUT (--check-args): throws its UsageError.
void check_mipgen_options(const MipgenOptions& opts);

// The MIP levels of an environment map (layout latlong or cube, level0 its
// first) as mipgen makes them: the default filter, the layout's wraps, a
// cube face by face, every level clamped to level 0's range. attrs gets
// what mipgen records of them (texkit:filter, texkit:mipsource,
// texkit:clamp). For spheremap --mip.
std::vector<Image> environment_pyramid(Image level0, EnvLayout layout, int threads, ParamValueList& attrs);

// The file name for level k under a --levels-out pattern ("%d", "%02d").
std::string level_filename(const std::string& pattern, int level);

}  // namespace texkit
