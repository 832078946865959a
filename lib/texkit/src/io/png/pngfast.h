// PNG's image data decoded by texkit itself (issue 20's serial part): the
// IDAT chunks' CRCs checked, their zlib stream inflated by Intel ISA-L
// (checked against its adler32) and the scanlines unfiltered, for the plain
// layouts (8 or 16 bits, grey, grey and alpha, RGB, RGBA, no tRNS, not
// interlaced). libspng still reads the header and the chunks before the
// image (pngread.cpp), and everything else. The rows are libspng's, byte for
// byte: tests/unit/test_pngfast.cpp decodes every layout both ways.
#pragma once

#include "texkit/io/pngread.h"

#include <cstdio>
#include <memory>
#include <string>

namespace texkit {

class PngFastRows {
public:
    // Whether this decoder takes the file's layout.
    static bool takes(const PngHeader& h);
    // The rows of path, whose header says width x height of channels
    // samples of bit_depth bits.
    PngFastRows(const std::string& path, int width, int height, int channels, int bit_depth);
    ~PngFastRows();
    PngFastRows(const PngFastRows&) = delete;
    PngFastRows& operator=(const PngFastRows&) = delete;
    // The next row, as libspng gives it (16-bit samples in host order).
    // Throws Error(path, "truncated or corrupt: ...").
    void read_row(unsigned char* out);
    // After the last row: the rest of the zlib stream (its adler32) and the
    // chunks up to IEND, their CRCs checked.
    void finish();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace texkit
