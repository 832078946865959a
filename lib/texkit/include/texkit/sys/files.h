// Small file helpers every tool shares: existence, extensions, and text
// outputs written atomically. (An output's DateTime: provenance.h.)
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>

namespace texkit {

bool file_exists(const std::string& path);
// True when path is a folder.
bool is_directory(const std::string& path);
// What keeps path from being read as an input file, "" when nothing does:
// "cannot open: No such file or directory", "is a folder, not a file", "is a FIFO, not a file", "is
// a character device, not a file", "is a block device, not a file", "is a
// socket, not a file". Every reader asks this before it opens an input (a
// FIFO would block it, /dev/zero would stream forever).
std::string input_file_problem(const std::string& path);
// The same for a file another file names (a scene's asset): "" or "no such
// file 'PATH'", "'PATH' is a FIFO, not a file", ...
std::string named_file_problem(const std::string& path);
// Throws Error(path, input_file_problem(path)) unless path is a regular file.
void check_regular_file(const std::string& path);
// The whole of a regular file, refused (Error naming the limit and how to
// raise it: "raise it with --limit KEY=N") when it holds more than max_bytes.
std::string read_bounded(const std::string& path, uint64_t max_bytes, const std::string& limit_key);

// The extension of path, lower case ("" when it has none).
std::string extension_of(const std::string& path);

// The folder a path names a file in: "." for a bare name, "/" at the root,
// else the path up to its last '/' (dirname). folder_prefix is what a name
// relative to that file's folder is joined to: "" for a bare name, else the
// path up to and with its last '/' (a scene's assets, an OBJ's MTL files).
std::string folder_of(const std::string& path);
std::string folder_prefix(const std::string& path);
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
