// A streaming PNG reader on libspng (issue 10): rows come out top to bottom
// in the file's own codes, a band at a time, without the whole image in
// memory. bench/pngdecode.cpp measures it against OpenImageIO's reader.
//
// The pixels are those OpenImageIO gives: palettes and grey below 8 bits
// expanded to 8 bits, a tRNS chunk turned into an alpha channel, 16-bit
// codes in host byte order, alpha unassociated (as PNG stores it). Adam7
// interlaced files are decoded whole on the first read_rows() (as
// OpenImageIO does); the others row by row.
//
// spec() says what OpenImageIO's ImageSpec would say about the file for the
// choice of colour space (imageio.h file_colorspace()): the channel names,
// oiio:ColorSpace and oiio:Gamma from sRGB/gAMA (sRGB without either), then the tEXt/zTXt/iTXt
// chunks as attributes (texkit's own oiio:ColorSpace among them), DateTime
// from tIME; header() keeps the raw facts (bit depth, sRGB, gAMA, iCCP).
#pragma once

#include "texkit/core/spec.h"

#include <memory>
#include <string>

namespace texkit {

struct PngHeader {
    int bit_depth = 8;        // as stored: 1, 2, 4, 8 or 16
    int color_type = 0;       // as stored: 0 grey, 2 RGB, 3 palette, 4 grey+alpha, 6 RGBA
    bool interlaced = false;
    bool has_trns = false;
    bool has_srgb = false;
    bool has_gama = false;
    double gama = 0;          // the gAMA value (1/2.2 for a 2.2 gamma), when has_gama
    bool has_iccp = false;
};

class PngRowReader {
public:
    // Opens path and reads everything up to the first IDAT. Throws
    // Error(path, ...) when it is not a PNG or its header is broken.
    static std::unique_ptr<PngRowReader> open(const std::string& path);
    ~PngRowReader();
    PngRowReader(const PngRowReader&) = delete;
    PngRowReader& operator=(const PngRowReader&) = delete;

    int width() const;
    int height() const;
    int nchannels() const;
    TypeDesc type() const;  // UINT8 or UINT16
    const PngHeader& header() const;
    const ImageSpec& spec() const;

    // Rows [y0, y1) into dst (interleaved, scanline after scanline). Rows
    // are read in order: y0 is the row after the last one read. Throws
    // Error(path, ...) on a truncated or corrupt file.
    void read_rows(int y0, int y1, void* dst);

private:
    PngRowReader();
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace texkit
