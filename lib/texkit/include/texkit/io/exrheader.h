// The header of an OpenEXR file as OpenImageIO 2.4's writer makes it, made
// without OpenImageIO: the same bytes, so that writing an OpenEXR file
// needs no plugin (exrwrite.h starts its files with these bytes).
//
// OpenImageIO's exroutput.cpp turns an ImageSpec into an Imf::Header by
// rules of its own, and OpenEXR's C++ library writes it. Here texkit's
// ImageSpec goes through the same rules and the same library (Imf, on an
// in-memory stream):
//   - channels: each channel's type (uint32 -> UINT, float and double ->
//     FLOAT, anything else HALF), empty names R, G, B, A, "unknown N",
//     and, in a one-part file, a repeated name made "channelN";
//   - "compression": none, rle, zip (and deflate), zips, piz, pxr24, b44,
//     b44a, dwaa, dwab, anything else zip; "name:quality" and
//     CompressionQuality (dwa records its level, 45 unless given, as
//     dwaCompressionLevel); dwa of one channel in scanlines, in tiles
//     smaller than 16 or not powers of two, becomes zip;
//   - openexr:lineOrder (increasingY by default; randomY for tiles only);
//   - tiles with openexr:levelmode (MIP levels for a "Plain Texture",
//     "CubeFace Environment" or "LatLong Environment", one level for
//     anything else) and openexr:roundingmode; envmap from textureformat;
//   - DateTime (the local time when the spec has none) -> capDate,
//     ImageDescription -> comments, worldtocamera -> worldToCamera,
//     worldtoscreen -> worldToScreen, worldtoNDC -> worldToNDC,
//     PixelAspectRatio (or XResolution / YResolution) and the rest of
//     OpenImageIO's table; oiio:* dropped but for ConstantColor,
//     AverageColor and SHA-1; attributes named for another format
//     ("tiff:...") dropped; every other attribute by its type (ints,
//     floats, doubles, strings, vectors, matrices, boxes, rationals,
//     chromaticities, time and key codes, string and float arrays);
//   - several parts: each part's type, and its name ("subimage00", ... when
//     oiio:subimagename does not give one).
#pragma once

#include "texkit/core/spec.h"

#include <vector>

namespace texkit {

// The bytes OpenImageIO 2.4's OpenEXR writer puts before the first chunk
// of a file of these parts (one spec a part; a MIP file is one part, given
// its level 0): the magic number and version, the headers, the chunk
// tables (zeros). Empty when these rules do not cover the specs (deep
// data, a compression word other than "word" or "word:number") or when
// OpenEXR refuses the headers; the caller then asks OpenImageIO's plugin.
std::vector<unsigned char> native_exr_header(const std::vector<ImageSpec>& parts);

}  // namespace texkit
