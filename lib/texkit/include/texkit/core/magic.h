// What a file is, from its first bytes: the one table of magic numbers, for
// a piped input's name (pipes.h) and for choosing a reader (codecs.h).
#pragma once

#include <cstddef>
#include <string>

namespace texkit {

// The format a file's first bytes say it is, as an extension ("png", "exr",
// "tif", "jpg", "hdr", "pfm", "bmp", "gif", "pnm", "psd", "dds", "ktx2", "webp"),
// else "".
std::string format_by_magic(const unsigned char* bytes, size_t n);

// format_by_magic of a file's first bytes ("" when it cannot be read).
std::string file_format(const std::string& path);

}  // namespace texkit
