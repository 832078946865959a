// spheremap: an environment in (lat-long, cube or sphere map), an
// environment map out: a sphere map for one view (chapter 12.1.4's third way:
// each texel gets the environment seen along its reflection ray), or a
// lat-long or cube map (--layout), so every layout converts to every other.
//
// run_spheremap() is the whole operation; the tool parses into
// SpheremapOptions and calls it. Steps:
//   read (colour -> linear) -> layout from the file's envmap attribute
//   (OpenImageIO's textureformat "LatLong Environment" / "CubeFace
//   Environment"), else the aspect ratio (2:1 lat-long, 1:6 cube, 1:1
//   sphere), or --input-layout -> EnvironmentMap -> render_environment ->
//   one image (with the envmap attribute for lat-long and cube) -> depfile
#pragma once

#include "texkit/cli.h"
#include "texkit/envconvert.h"

#include <OpenImageIO/imageio.h>

#include <string>

namespace texkit {

struct SpheremapOptions {
    std::string input;
    std::string output;
    std::string input_layout;    // "" = from the file
    EnvLayout layout = EnvLayout::Sphere;
    int size = 512;
    std::string view;            // "DX,DY,DZ" or "DX,DY,DZ:UX,UY,UZ"; "" = down -z, +y up
    int samples = 2;             // n x n per texel
    std::string datatype;        // "" = half for .exr, uint8 for .png, float for .tif
    std::string colorspace;      // the input's, overriding its file
    std::string out_colorspace;  // "" = linear for half/float, sRGB for integers
    CommonOptions common;
    std::string canonical() const;
};

// "0,0,-1" or "0,0,-1:0,1,0" -> a ViewFrame. Throws UsageError("--view").
ViewFrame parse_view(const std::string& spec);

// The layout a file holds: its envmap attribute, else its aspect ratio.
// Throws Error(path, ...) when neither says.
EnvLayout detect_layout(const OIIO::ImageSpec& spec, const std::string& path);

void run_spheremap(const SpheremapOptions& opts, const Log& log);

}  // namespace texkit
