// spheremap: an environment in (lat-long, cube or sphere map), an
// environment map out: a sphere map for one view (chapter 12.1.4's third way:
// each texel gets the environment seen along its reflection ray), or a
// lat-long or cube map (--layout), so every layout converts to every other.
//
// run_spheremap() is the whole operation; the tool parses into
// SpheremapOptions and calls it. Steps:
//   read_environment (envinput.h: any form, colour -> linear) ->
//   EnvironmentMap -> render_environment ->
//   one image (with the envmap attribute for lat-long and cube) -> depfile
#pragma once

#include "texkit/core/options.h"
#include "texkit/sys/log.h"
#include "texkit/env/envconvert.h"
#include "texkit/env/prefilter.h"

#include "texkit/core/spec.h"

#include <string>

namespace texkit {

struct SpheremapOptions {
    std::string tool = "spheremap";  // or cubemap2sphere
    bool cube_only = false;          // cubemap2sphere: INPUT must be a cube map
    std::string input;               // a file, or a % pattern of six cube faces
    std::string scene;               // or a texrender scene, seen from at (spheremap)
    std::string at;                  // "X,Y,Z"
    std::vector<std::string> exclude;  // objects left out of the scene's views
    std::string output;
    std::string input_layout;    // "" = from the name and file (envinput.h); kEnvFormWords
    EnvLayout layout = EnvLayout::Sphere;
    int size = 512;
    std::string view;            // "DX,DY,DZ" or "DX,DY,DZ:UX,UY,UZ"; "" = down -z, +y up
    int samples = 2;             // n x n per texel
    std::string datatype;        // "" = half for .exr, uint8 for .png, float for .tif
    std::string colorspace;      // the input's, overriding its file
    std::string out_colorspace;  // "" = linear for half/float, sRGB for integers
    bool mip = false;            // a lat-long or cube map as a tiled MIP-mapped texture, as mipgen makes it
    std::string encode;          // a GPU texture's blocks (.ktx2, .dds; with --mip or --prefilter ggx)
    // Prefiltered for rough materials (env/prefilter.h): a GGX chain (level
    // k at roughness k / (levels - 1), a tiled texture), or irradiance.
    EnvPrefilter prefilter = EnvPrefilter::None;
    std::string sh;              // the 9 SH coefficients a channel, as JSON (and texkit:sh in the map)
    int dfg_table = 0;           // > 0: no environment; the DFG table of this size to -o
    CommonOptions common;
    std::string canonical() const;
};


// The whole tool, for spheremap and cubemap2sphere (which differ in
// opts.tool and opts.cube_only).
void run_spheremap(const SpheremapOptions& opts, const Log& log);
// What run_spheremap() checks before reading INPUT or --scene (--check-args).
void check_spheremap_options(const SpheremapOptions& opts);

}  // namespace texkit
