// texrender: renders a JSON scene (texrender(5)) with the pipeline of
// render.h and writes the image, or the six faces of a cube map from a
// point. run_texrender is the whole operation; tools/texrender only parses.
//   check the output and options -> load the scene -> inputs and provenance
//   (-u) -> render (render_scene | render_cube_faces) -> the picture's colour
//   or the data AOV -> write (one file, or cube faces) with the depfile
#pragma once

#include "texkit/core/options.h"
#include "texkit/sys/log.h"
#include "texkit/render/render.h"

#include <string>
#include <vector>

namespace texkit {

struct TexrenderOptions {
    std::string scene, output;
    std::string aov = "beauty", sampling = "trilinear", datatype;
    std::string cubemap_at;  // "X,Y,Z": six views from there
    std::vector<std::string> exclude;
    int face_size = 0;  // cube faces; 0: the scene's image height
    CommonOptions common;

    // What shapes the output (texkit:options, compared by -u).
    std::string canonical(const std::string& ocio_hash) const;
};

void run_texrender(const TexrenderOptions& opts, const Log& log);
// What run_texrender() checks before reading the scene (--check-args).
void check_texrender_options(const TexrenderOptions& opts);

}  // namespace texkit
