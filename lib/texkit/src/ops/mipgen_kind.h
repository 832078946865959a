// mipgen's knowledge of what its input is (issue 21): a depth shadow map is
// refused with the way to a filterable one; an environment (lat-long, cube,
// sphere map) keeps its layout, its tags and its wraps through the pyramid,
// and a cube's faces are filtered each on its own; a --normal-map that is
// not one is warned about. Private to mipgen.cpp.
#pragma once

#include "texkit/ops/mipgen.h"

#include "texkit/core/spec.h"
#include "texkit/io/inputs.h"

namespace texkit {

// From what INPUT records, settles o.env and, unless --wrap/--swrap/--twrap
// say otherwise, the environment's wraps; throws for a depth shadow map.
void settle_input_kind(MipgenOptions& o, const RunInput& in, const Log& log);

// textureformat, wrapmodes and the environment's own tags, for the texture.
void add_kind_attributes(const MipgenOptions& o, const ImageSpec& in, ParamValueList& attrs);

// One warning when --normal-map is given what does not look like normals.
void check_normal_map(const MipgenOptions& o, const RunInput& in, const Image& level0, const Log& log);

// Level size from src with o's filter and wraps; a cube (W x 6W) face by face.
Image next_level(const RowSource& src, LevelSize size, const MipgenOptions& o);

// Whether the cascade (one stream of rows) can make the levels: not a
// cube's, whose faces are filtered apart.
bool cascade_fits_kind(const MipgenOptions& o);

// Whether levels are clamped (a filter with negative lobes, not a normal
// map); the range of an 8/16-bit source (zero and up); texkit:clamp's words
// for a range ("zero", or "range min=... max=...").
bool clamps(const MipgenOptions& o);
ChannelRange zero_and_up(int nchannels);
std::string clamp_words(const ChannelRange& r);

}  // namespace texkit
