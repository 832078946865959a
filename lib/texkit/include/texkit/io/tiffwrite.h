// Tiled TIFF written through libtiff, its tiles deflated in parallel.
//
// OpenImageIO 2.4 hands TIFF tiles to libtiff one at a time, and libtiff
// deflates each in the calling thread: one codec stream for the whole
// pyramid. TiledTiffWriter keeps OpenImageIO's file layout and tags (the
// same directories, the same Pixar texture tags, the texkit provenance in
// ImageDescription, the EXIF colour space, BigTIFF when needed) but applies
// the predictor and deflates the tiles of a band on the tool's threads with
// libdeflate, then hands libtiff the finished bytes in tile order
// (TIFFWriteRawTile). With the same zip level libtiff uses for OpenImageIO
// (libdeflate level 7), the tiles are the very bytes OpenImageIO writes;
// tests/unit/test_tiffwrite.cpp checks that.
//
//   band of rows [y0, y1) ──► tiles ──► predictor ──► deflate ──► raw tiles
//   (whole tile rows)          (parallel, one tile per task)       (in order)
//
// The output does not depend on the thread count: every tile is compressed
// on its own and written in the same place.
#pragma once

#include "texkit/core/spec.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace texkit {

// Whether TiledTiffWriter can write this spec exactly as OpenImageIO would:
// 8/16-bit unsigned or 32-bit float pixels, zip or no compression, and only
// attributes it knows how to carry. Others go through OpenImageIO.
bool tiled_tiff_supports(const ImageSpec& spec);

class TiledTiffWriter {
public:
    // Creates path (a temporary: atomic.h); errors name final_path. BigTIFF
    // when the spec says "tiff:bigtiff" on the first level.
    TiledTiffWriter(const std::string& path, const std::string& final_path, int threads);
    ~TiledTiffWriter();
    TiledTiffWriter(const TiledTiffWriter&) = delete;
    TiledTiffWriter& operator=(const TiledTiffWriter&) = delete;

    // Starts the next directory (a MIP level) with the spec's size, tiles,
    // type and attributes. The spec must pass tiled_tiff_supports().
    void begin_level(const ImageSpec& spec);
    // Rows [y0, y1) of the level as contiguous pixels of the spec's type;
    // y0 is the first row after the previous band and a multiple of the tile
    // height, and y1 too unless it is the last row.
    void write_band(int y0, int y1, const void* pixels);
    // The two halves of write_band, for a writer that holds the tiles of
    // later levels until their directory comes (mipgen's cascade):
    // compress_band() needs no file and may run for any level, in any
    // order; write_tiles() writes the current level's next band.
    using Tiles = std::vector<std::vector<unsigned char>>;
    Tiles compress_band(const ImageSpec& spec, int y0, int y1, const void* pixels) const;
    void write_tiles(int y0, int y1, const Tiles& tiles);
    // Sets the current directory's text and matrix tags again from spec,
    // before end_level(): attributes known only once the rows are in (the
    // source's hash).
    void update_tags(const ImageSpec& spec);
    // Writes the level's directory. Every row must have been written.
    void end_level();
    // Ends the file. Throws Error on failure (a full disk among them).
    void close();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace texkit
