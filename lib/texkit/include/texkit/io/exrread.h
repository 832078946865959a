// texkit's own OpenEXR reader (issue 20): OpenEXR's C core (openexr.h)
// parses the header and decodes the chunks, in parallel on texkit's threads
// (parallel.h), and the file is described as OpenImageIO 2.4's OpenEXR
// reader describes it, so that every tool reads the same spec, attributes
// and pixels, to the bit, whichever reader opened the file:
//
//   - subimages are the parts, MIP levels those of a MIPMAP_LEVELS part
//     (seek_subimage(part, level)), with OpenImageIO's level sizes and its
//     display windows (level 0's; a smaller level's is its data window; a
//     cube face map's is one face);
//   - channels in OpenImageIO's order (layer by layer; R G B, Y, A, Z, ...
//     first within a layer, or X Y Z when a layer has X and Y or Z), its
//     alpha and z channels, its per-channel formats and its spec.format
//     (the widest: half and float give float, uint and half float);
//   - the header attributes under OpenImageIO's names and types
//     (capDate -> DateTime, comments -> ImageDescription, owner ->
//     Copyright, envmap -> textureformat "LatLong Environment" or "CubeFace
//     Environment", compression as its word, chromaticities as float[8],
//     matrices, vectors, boxes, rationals, timecodes, string vectors, ...),
//     "oiio:ColorSpace" "Linear", "oiio:subimages", "oiio:subimagename".
//     OpenImageIO's OpenEXR reader sets no "oiio:UnassociatedAlpha", hint
//     or not: OpenEXR's colour is associated with its alpha.
//
// Reads convert as codecs.h's convert_values(): the file's own types
// copied, half to float exactly, uint to float as code * (1 / 4294967295).
#pragma once

#include "texkit/io/codec.h"

#include <memory>
#include <string>

namespace texkit {

// True if the file starts with OpenEXR's magic number (76 2f 31 01).
bool has_exr_magic(const std::string& path);

// The file opened by texkit's reader, or null when it declines it, for
// OpenImageIO's plugin to read: a header the core does not parse or that
// OpenImageIO's reader (OpenEXR's C++ library) would read otherwise (an
// attribute it reads differently, a required attribute missing), deep
// parts, subsampled channels (OpenImageIO refuses them), RIPMAP levels, an
// offset table the core does not take. A file it opens whose pixels turn
// out damaged fails in read_*() with a one-line reason. declined, if
// given, receives why it was declined.
std::unique_ptr<ImageInput> open_exr_input(const std::string& path, bool unassociated,
                                           std::string* declined = nullptr);

}  // namespace texkit
