// Private to exrwrite.cpp and exrzip.cpp: a chunk's packed pixels
// compressed as OpenEXR's ZIP and ZIPS compress them (exrzip.cpp).
#pragma once

#include <OpenEXR/openexr.h>

#include <vector>

namespace texkit::exrwrite {

// A chunk's packed pixels as the file stores them (zip and zips deflated).
void compress_chunk(exr_compression_t comp, std::vector<unsigned char>& bytes);

}  // namespace texkit::exrwrite
