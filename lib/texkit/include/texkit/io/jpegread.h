// JPEG read by libjpeg-turbo itself (issue 20), as OpenImageIO 2.4 gives
// it: 8-bit grey (Y) or RGB, decoded with libjpeg's defaults (the library
// OpenImageIO decodes with), oiio:ColorSpace "sRGB", and from the EXIF
// block the attributes texkit reads (DateTime, ImageDescription,
// Orientation, reported and not applied, as OpenImageIO does); a comment
// marker is the ImageDescription when EXIF has none.
//
// A truncated or corrupt file is an error from the first sign: libjpeg's
// warnings (premature end of data, corrupt data) end the read, where
// libjpeg alone would fill the rest with grey and go on.
#pragma once

#include "texkit/io/codec.h"

#include <memory>
#include <string>

namespace texkit {

// Null when the file is no JPEG, or one that texkit leaves to the plugin
// (CMYK, YCCK). Throws Error(path, ...) when its header cannot be read.
std::unique_ptr<ImageInput> open_jpeg_input(const std::string& path);

}  // namespace texkit
