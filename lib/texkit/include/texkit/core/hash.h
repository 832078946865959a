// Hashes for provenance and -u: farmhash's 64-bit fingerprint, as hex, over
// pixels, bytes, strings and files. The ground floor: a codec that records a
// source hash and the provenance above it use the same functions.
#pragma once

#include "texkit/core/image.h"

#include <cstddef>
#include <string>
#include <vector>

namespace texkit {

// Every hash below is this many hex digits (64 bits).
constexpr size_t kHashDigits = 16;

// Hash of the pixel values and layout of img (farmhash over the floats), hex.
std::string hash_pixels(const Image& img);
// Hash of raw bytes plus a layout string, hex (fixed chunks: thread-proof).
std::string hash_bytes(const void* data, size_t size, const std::string& layout);
// Hash of a string (for combining several sources), hex.
std::string hash_string(const std::string& s);
// A file's bytes (a scene and its assets, for texrender's -u). Throws
// Error(path) when it cannot be read.
std::string hash_file(const std::string& path);
// Names and bytes of several files together (a scene and its assets).
std::string hash_files(const std::vector<std::string>& paths);

}  // namespace texkit
