// A parallel PNG encoder (issue 10), pigz-style.
//
// Each row is filtered the way libpng's default heuristic filters it (of
// None, Sub, Up, Average and Paeth, the one whose bytes have the smallest sum
// of absolute values as signed bytes, ties to the first), so the filtered
// stream is the one OpenImageIO's PNG writer (libpng) deflates today. That
// stream is cut into bands of a fixed number of rows, chosen from the row
// size alone (never from the thread count), and every band is deflated on its
// own thread by libdeflate at OpenImageIO's level (6): raw DEFLATE with no
// dictionary (a 256 KiB band loses nothing measurable by it), whose last
// block is then made non-final and followed by an empty stored block, so
// that the band ends on a byte boundary (deflate.h deflate_band; the last
// band ends the stream). The bands' adler32s are combined (adler32_combine),
// so the concatenation behind one zlib header is ONE valid zlib stream,
// written one IDAT chunk a band. The file is the same bytes whatever the
// thread count. libdeflate takes 0.37 of zlib's time for the same size
// (bench/pngfloor.cpp).
//
// The chunks before IDAT are those that OpenImageIO 2.4 writes for the same
// ImageSpec: IHDR; gAMA, sRGB and cHRM from oiio:ColorSpace ("linear",
// "sRGB", "Gamma<g>"/"GammaCorrected<g>"); oFFs; tIME from DateTime; one
// tEXt for every other string attribute, in the spec's order, under
// libpng's keyword rules. Specs with attributes it does not reproduce (an
// ICC profile, resolutions) are for OpenImageIO (png_spec_supported()).
//
// Every write is checked: fwrite, fflush, fsync and fclose failures (a full
// disk among them) throw Error(final_path, ...), one line naming the file.
#pragma once

#include "texkit/core/spec.h"

#include <cstdint>
#include <memory>
#include <string>

namespace texkit {

struct PngWriteOptions {
    int level = 6;      // deflate level: OpenImageIO's png:compressionLevel default
    int threads = 0;    // 0: every thread of OpenImageIO's pool
    int band_rows = 0;  // rows a band; 0 picks ~256 KiB of filtered bytes a band
};

// True when PngWriter writes this spec as OpenImageIO would: 1-4 channels of
// uint8 or uint16, and no attribute it does not reproduce.
bool png_spec_supported(const ImageSpec& spec);

// The rows of a band for an image of this row size when none is asked for.
int default_png_band_rows(int width, int nchannels, TypeDesc type);

class PngWriter {
public:
    // Creates path (a temporary: callers rename it into place) and writes the
    // header chunks. Errors name final_path. Throws Error for a spec that
    // png_spec_supported() refuses.
    PngWriter(const std::string& path, const std::string& final_path, const ImageSpec& spec,
              const PngWriteOptions& opts = {});
    ~PngWriter();
    PngWriter(const PngWriter&) = delete;
    PngWriter& operator=(const PngWriter&) = delete;

    // The next nrows rows, top to bottom: interleaved codes of the spec's
    // type in native byte order, unassociated alpha. Bands are compressed
    // and written as they complete.
    void write_rows(int nrows, const void* codes);
    // Writes the last band and IEND, then flushes and fsyncs the file.
    // Throws Error(final_path, ...) unless every row was given and written.
    void finish();

    // How many rows a write_rows() call best holds (whole bands, enough of
    // them to keep the threads busy); any count works.
    int rows_per_call() const;
    int band_rows() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The whole image at once: height rows of codes as write_rows() takes them.
void write_png(const std::string& path, const std::string& final_path, const ImageSpec& spec,
               const void* codes, const PngWriteOptions& opts = {});

}  // namespace texkit
