// Private to pngwrite.cpp and pngbands.cpp: the image data of a PNG in
// bands, each filtered as libpng's heuristic filters it and deflated into
// one IDAT chunk on its own (pngbands.cpp).
#pragma once

#include "pngchunks.h"

#include <cstddef>
#include <cstdint>

namespace texkit::pngwrite {

struct Band {
    Bytes chunk;         // the IDAT chunk, whole (the last band's lacks adler32)
    uint32_t adler = 1;  // of the band's filtered bytes
    size_t length = 0;   // filtered bytes
    uint32_t crc = 0;    // running CRC of type and data (the last band's, unfinished)
};

// What every band needs to know about the image.
struct Layout {
    int width = 0, height = 0;
    size_t row_bytes = 0;  // unfiltered, in file order
    size_t bpp = 0;        // bytes a pixel
    unsigned filters = 0x1f;
    int level = 6;
};

// Which filters libpng tries: all of them, except those that a one-row or
// one-column image cannot use (png_write_start_row).
unsigned allowed_filters(int width, int height);

// Rows [y0, y1) of the image, whose codes (file byte order) start at row
// codes_y0 in codes (which holds row y0 - 1 too, for the filters), filtered
// and deflated into one IDAT chunk.
Band encode_band(const Layout& L, const unsigned char* codes, int codes_y0, int y0, int y1);

// Closes a chunk whose bytes after the length are all in place: length, CRC.
void seal_chunk(Band& b);

}  // namespace texkit::pngwrite
