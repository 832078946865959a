// Small file helpers every tool shares: existence, extensions, and text
// outputs written atomically. (An output's DateTime: provenance.h.)
#pragma once

#include <initializer_list>
#include <string>

namespace texkit {

bool file_exists(const std::string& path);
// True when path is a folder.
bool is_directory(const std::string& path);
// True when path ends in ".EXT" for one of exts (case-insensitive).
bool has_extension(const std::string& path, std::initializer_list<const char*> exts);
// True for formats that hold half and float pixels (exr, tif, tiff, tx, hdr, pfm).
bool holds_float(const std::string& path);
// Throws UsageError(path, ...) unless path names a format that texkit writes
// flat images in: PNG, TIFF or OpenEXR (exact values, metadata kept, write
// errors reported).
void check_flat_format(const std::string& path);

// Writes text to path (a temporary); errors name final_path.
void write_text_file(const std::string& path, const std::string& final_path,
                     const std::string& text);

}  // namespace texkit
