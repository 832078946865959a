// OpenEXR's ZIP (and ZIPS) compression of a chunk, by libdeflate.
#include "exrzip.h"

#include "texkit/io/deflate.h"

#include <libdeflate.h>

#include <cstddef>

namespace texkit::exrwrite {

namespace {

// OpenEXR's C++ library (which OpenImageIO writes through) deflates at zlib
// level 4 by default (Imf::Header::zipCompressionLevel). libdeflate's level
// 3 keeps every texkit output within +0.7% of that size (19 kinds of output
// compared, bench/README.md; level 2 made a small render 4.2% larger, level
// 4 a shadow texture 1.2% larger), at 2-3 times zlib's speed.
constexpr int kDeflateLevel = 3;

// OpenEXR's ZIP: the bytes split into even and odd halves, then each byte
// replaced by its difference from the one before (plus 128), then zlib.
// When that does not shrink the chunk, the chunk is stored as it is
// (readers tell by the size), as OpenEXR does.
void zip_chunk(const std::vector<unsigned char>& raw, std::vector<unsigned char>& out) {
    libdeflate_compressor* deflater = thread_deflater(kDeflateLevel);
    // This thread's scratch, reused chunk after chunk: fresh buffers cost
    // a page fault a page (a fifth of a slopes texture's time).
    thread_local std::vector<unsigned char> split, shuffled, packed;
    const size_t n = raw.size(), half = (n + 1) / 2;
    split.resize(n);
    shuffled.resize(n);
    for (size_t i = 0; i < half; ++i)
        split[i] = raw[2 * i];
    for (size_t i = 0; i + half < n; ++i)
        split[half + i] = raw[2 * i + 1];
    if (n)
        shuffled[0] = split[0];
    for (size_t i = 1; i < n; ++i)
        shuffled[i] = (unsigned char)(int(split[i]) - int(split[i - 1]) + (128 + 256));
    packed.resize(libdeflate_zlib_compress_bound(deflater, n));
    const size_t z = deflater ? libdeflate_zlib_compress(deflater, shuffled.data(), n,
                                                         packed.data(), packed.size())
                              : 0;
    if (z == 0 || z >= n)
        out = raw;
    else
        out.assign(packed.begin(), packed.begin() + ptrdiff_t(z));
}

}  // namespace

// A chunk's packed pixels as the file stores them (zip and zips deflated).
void compress_chunk(exr_compression_t comp, std::vector<unsigned char>& bytes) {
    if (comp == EXR_COMPRESSION_NONE)
        return;
    std::vector<unsigned char> packed;
    packed.swap(bytes);
    zip_chunk(packed, bytes);
}

}  // namespace texkit::exrwrite
