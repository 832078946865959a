// Private to pngwrite.cpp, pngchunks.cpp and pngbands.cpp: PNG's chunks,
// and the ones before IDAT as OpenImageIO 2.4 writes them (pngchunks.cpp).
#pragma once

#include "texkit/core/spec.h"

#include <cstdint>
#include <vector>

namespace texkit::pngwrite {

using Bytes = std::vector<unsigned char>;

// v as four bytes, most significant first, after b's.
void put_u32(Bytes& b, uint32_t v);

// A chunk: length, type, data, CRC of type and data.
void append_chunk(Bytes& out, const char* type, const Bytes& data);

// Signature and every chunk before IDAT, in libpng's order.
Bytes header_bytes(const ImageSpec& spec);

}  // namespace texkit::pngwrite
