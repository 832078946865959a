// Private to exrread.cpp: an OpenEXR part's header, as OpenEXR's C core
// parsed it, described as OpenImageIO 2.4's OpenEXR reader describes it
// (exrread.h says what that means).
#pragma once

#include "texkit/core/spec.h"

#include <OpenEXR/openexr.h>

#include <string>
#include <vector>

namespace texkit {

struct ExrPart {
    ImageSpec spec;                      // level 0's
    exr_storage_t storage = EXR_STORAGE_SCANLINE;
    exr_compression_t compression = EXR_COMPRESSION_NONE;
    bool mipmapped = false;              // MIPMAP_LEVELS
    bool round_up = false;               // their sizes rounded up
    bool cubeface = false;               // envmap: a cube's faces, stacked
    int nlevels = 1;
    exr_attr_box2i_t data_window{};
    exr_attr_box2i_t display_window{};
    int chunk_rows = 1;                  // scanlines per chunk, or the tile height
    std::vector<int> core_channel;       // spec channel -> the core's channel index
};

// Describes part `part` of the nparts of c. False, with the reason in
// why, when texkit's reader declines it (exrread.h).
bool describe_exr_part(exr_const_context_t c, int part, int nparts, ExrPart& out, std::string& why);

// Whether the parts agree on what OpenEXR's C++ library requires them to
// share (display window, pixel aspect ratio, chromaticities, time code):
// it refuses a file whose parts do not. False, with why, if they do not.
bool exr_parts_agree(exr_const_context_t c, int nparts, std::string& why);

// The spec of MIP level `level` of a part: OpenImageIO's sizes (each
// level half the one before, at least 1) and display window.
ImageSpec exr_level_spec(const ExrPart& part, int level);

}  // namespace texkit
