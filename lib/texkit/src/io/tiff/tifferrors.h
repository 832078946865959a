// libtiff's errors kept, not printed (private to io/tiff): a tool's error is
// one line, made from the first message libtiff gave.
#pragma once

#include <tiffio.h>

#include <string>

namespace texkit {

// TIFFOpenExt(path, mode) with an error handler that keeps libtiff's first
// message in *first_error (for the handle's whole life: reads report there
// too) and drops its warnings. nullptr when libtiff cannot open it.
TIFF* open_tiff_quietly(const std::string& path, const char* mode, std::string* first_error);

}  // namespace texkit
