// Writing an environment (issue 4): a cube map as one image N x 6N
// (OpenEXR's) or as six face files named by a % pattern (exrenvmap's), the
// counterpart of envinput.h's reading.
#pragma once

#include "texkit/core/image.h"
#include "texkit/core/rows.h"
#include "texkit/core/spec.h"
#include "texkit/imaging/color.h"
#include "texkit/io/outputs.h"

#include <string>
#include <vector>

namespace texkit {

// Writes a cube image (N x 6N) to output: one OpenEXR-style cube file, or,
// when output is a % pattern, six face files (as exrenvmap writes them),
// with attrs (textureformat "CubeFace Environment" on the one file), into
// temporaries of out (io/outputs.h), whose commit() puts them in place with
// the depfile. Outputs go through write_flat, on threads threads (0: all of
// them; the bytes are the same either way).
void write_cube(const Image& cube, const std::string& output, const ColorConfig& config,
                TypeDesc type, const std::string& colorspace, ParamValueList attrs,
                RunOutputs& out, int threads = 0);
// The same from rows that may be rendered as the writer asks for them.
void write_cube(const RowSource& cube, const std::string& output, const ColorConfig& config,
                TypeDesc type, const std::string& colorspace, ParamValueList attrs,
                RunOutputs& out, int threads = 0);

}  // namespace texkit
