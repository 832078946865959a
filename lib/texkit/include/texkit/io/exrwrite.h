// Writing OpenEXR files with their chunks compressed in parallel (issue 10).
//
// OpenImageIO 2.4 compresses an OpenEXR file one chunk after another, in
// bands of the caller's size. ExrChunkWriter starts the file with the
// header OpenImageIO writes for the same specs (so every attribute is
// exactly what it writes: envmap, wrapmodes, worldtocamera, texkit:*, the
// tile description, the part names): native_exr_header() (exrheader.h)
// makes those bytes with OpenEXR's C++ library and OpenImageIO's rules, and
// only a spec it leaves alone asks OpenImageIO's plugin for them.
// OpenEXR's C core (openexr.h) reads the header back and starts the file
// with a copy of it. The pixels are packed, predicted and deflated (libdeflate, zlib
// format, as OpenEXR's ZIP) on the tool's threads, and the chunks are
// written in the file's own order (level by level, tile rows top to bottom,
// tiles left to right), so the bytes do not depend on the thread count.
//
// Covered: scanline and tiled parts (ONE_LEVEL or MIPMAP_LEVELS), half and
// float channels, compression none, zip and zips, data windows at (0,0).
// Anything else (rle, piz, pxr24, b44, dwa, ripmaps, uint channels, deep
// data) makes create() return null, and the caller writes through
// OpenImageIO.
#pragma once

#include "texkit/core/spec.h"

#include <memory>
#include <string>
#include <vector>

namespace texkit {

class ExrChunkWriter {
public:
    // parts: the specs as OpenImageIO would be given them, one per part (a
    // MIP file is one part: give level 0's spec). Creates path (a temporary;
    // errors name final_path), or returns null when the fast path does not
    // cover the specs. threads: 0 = every core, 1 = compress in the caller.
    static std::unique_ptr<ExrChunkWriter> create(const std::string& path,
                                                  const std::string& final_path,
                                                  const std::vector<ImageSpec>& parts,
                                                  int threads);
    ~ExrChunkWriter();
    ExrChunkWriter(const ExrChunkWriter&) = delete;
    ExrChunkWriter& operator=(const ExrChunkWriter&) = delete;

    // Rows [y0, y1) of one level of one part, as floats, the spec's channels
    // interleaved, row after row. Parts, levels and rows must come in file
    // order; y0 and y1 fall on chunk boundaries (multiples of the tile
    // height or of the rows a chunk holds: 16 for zip, 1 for zips and none),
    // except that y1 may be the level's height. The rows are copied before
    // the call returns; their chunks are compressed meanwhile (overlapping
    // the caller's next band) and written in order.
    void add_rows(int part, int level, int y0, int y1, const float* rows);
    // Rows a band should be a multiple of: the chunk or tile height.
    int chunk_rows(int part) const;

    // For callers that make a tiled part's levels out of file order
    // (mipgen's cascade, which holds the smaller levels' tiles until level
    // 0 is written): whole tile rows [y0, y1) of a level, packed and
    // compressed now on the tool's threads (the same bytes add_rows() would
    // write), to be written later by add_compressed(), which takes them in
    // file order as add_rows() takes rows.
    using Tiles = std::vector<std::vector<unsigned char>>;
    Tiles compress_tiles(int part, int level, int y0, int y1, const float* rows) const;
    void add_compressed(int part, int level, int y0, int y1, Tiles&& tiles);

    // Writes what is left and the chunk tables. Throws Error(final_path, ...).
    void finish();
    // After finish(): replaces the one occurrence of from in the header by
    // to, of the same length (an attribute known only once every pixel was
    // written: mipgen's source hash). Throws Error(final_path, ...) unless
    // from is found exactly once.
    void patch_header(const std::string& from, const std::string& to);
    // Whether create() would take these parts (no file is made).
    static bool covers(const std::vector<ImageSpec>& parts);

private:
    struct Impl;
    explicit ExrChunkWriter(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

// The header OpenImageIO writes for these parts, as bytes (the start of the
// file it would write), from OpenImageIO's plugin (loaded for it). A file of
// several parts is made at scratch_path (and left there), one part in
// memory. Empty when OpenImageIO fails. native_exr_header() makes the same
// bytes without the plugin; this is the fallback for what it leaves.
std::vector<unsigned char> oiio_exr_header(const std::vector<ImageSpec>& parts,
                                           const std::string& scratch_path);

}  // namespace texkit
