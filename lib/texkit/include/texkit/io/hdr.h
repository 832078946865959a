// Radiance HDR (RGBE), read and written by texkit itself (issue 20): the
// common format of HDRIs. Pixels and header as OpenImageIO 2.4 gives and
// writes them: three float channels R G B (a mantissa byte times
// 2^(e - 136), 0 for e = 0), "Orientation" from the resolution string
// (-Y H +X W is 1), oiio:ColorSpace "linear"; flat and run-length encoded
// scanlines read, run-length encoded ones written (Walter's RGBE rules,
// flat for widths under 8 or over 32767).
#pragma once

#include "texkit/io/codec.h"

#include <memory>
#include <string>

namespace texkit {

// Null when the file does not start with "#?" (not a Radiance file).
// Throws Error(path, ...) for a broken header.
std::unique_ptr<ImageInput> open_hdr_input(const std::string& path);

// Writes a width x height image of 3-channel floats (rows top first) at
// path; errors name final_path.
void write_hdr(const std::string& path, const std::string& final_path, int width, int height,
               const float* rgb);

}  // namespace texkit
