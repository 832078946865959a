// Private to exrwrite.cpp and exrlayout.cpp: the C core's errors, the parts'
// header (OpenImageIO's bytes, exrheader.h) read back by the C core, and
// how each part is laid out in the file (exrlayout.cpp).
#pragma once

#include "texkit/core/spec.h"

#include <OpenEXR/openexr.h>

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace texkit::exrwrite {

// The C core reports errors through a callback; the last one on this thread
// becomes our message (every C core call is made on the writing thread).
void keep_exr_error(exr_const_context_t, exr_result_t code, const char* msg);
// The last error kept on this thread (its first line), else rv's own.
std::string exr_message(exr_result_t rv);

// Reading the header bytes back from memory.
struct MemoryStream {
    const std::vector<unsigned char>* bytes;
};

struct ContextCloser {
    void operator()(exr_context_t c) const { exr_finish(&c); }
};
using Context = std::unique_ptr<std::remove_pointer_t<exr_context_t>, ContextCloser>;

// How one part is laid out in the file.
struct PartLayout {
    exr_storage_t storage = EXR_STORAGE_SCANLINE;
    exr_compression_t compression = EXR_COMPRESSION_NONE;
    int chunk_rows = 1;          // scanlines per chunk, or the tile height
    int tile_w = 0;              // tiled parts
    int nchannels = 0;           // in the spec
    std::vector<int> source;     // per file channel (sorted by name): its spec index
    std::vector<int> bytes;      // per file channel: 2 (half) or 4 (float)
    size_t pixel_bytes = 0;      // all file channels of one pixel
    std::vector<std::pair<int, int>> levels;  // level sizes, level 0 first
};

// The parts' header (header, as exr_header() makes it), read back by the
// C core (src, reading from stream), and their layouts; false when the
// fast path does not cover them.
bool describe_parts(const std::vector<ImageSpec>& specs, const std::string& scratch_path,
                    std::vector<unsigned char>& header, MemoryStream& stream, Context& src,
                    std::vector<PartLayout>& parts);

}  // namespace texkit::exrwrite
