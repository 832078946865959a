// libdeflate for the parallel writers (TIFF tiles, OpenEXR chunks, PNG
// bands): one compressor per thread and level, since a compressor is not
// safe to share between threads and costs a few hundred KiB to make.
#pragma once

#include <cstddef>
#include <vector>

struct libdeflate_compressor;

namespace texkit {

// This thread's compressor at level (0-12, libdeflate's scale), made on the
// first call; nullptr when libdeflate cannot make one (out of memory, or a
// level outside 0-12).
libdeflate_compressor* thread_deflater(int level);

// Raw DEFLATE of in[0, n) at level, appended to out, as a stream that does
// NOT end the whole: its last block is made non-final and an empty stored
// block brings it to a byte boundary, so that another band's blocks can
// follow (pigz's bands, with libdeflate instead of zlib's sync flush). With
// final, the stream ends as libdeflate ends it. Throws std::runtime_error
// when the compressor cannot be made or the result does not inflate back to
// the input.
void deflate_band(const unsigned char* in, size_t n, int level, bool final,
                  std::vector<unsigned char>& out);

}  // namespace texkit
