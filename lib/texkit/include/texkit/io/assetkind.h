// What a file is, as far as its own attributes say, and whether that fits
// the use it is put to (issue 11: files of the wrong kind are not taken
// silently).
//
// texkit's outputs record what they are: bumpnormal's texkit:kind (normal,
// slopes, height), mipgen's texkit:normalmap, spheremap's texkit:envmap,
// shadowbake's shadow maps (textureformat "Shadow") and shadow textures
// (texkit:light), OpenImageIO's "LatLong Environment" and "CubeFace
// Environment". A file that records nothing is taken for what it is used
// as; where the use has a shape to check (a normal map's unit vectors, an
// environment's layout), the readers check it and warn.
#pragma once

#include "texkit/core/image.h"
#include "texkit/core/words.h"

#include "texkit/core/spec.h"

#include <string>

namespace texkit {

enum class AssetKind { Unknown, Colour, NormalMap, BumpSlopes, Height, Environment, ShadowMap, ShadowTexture };

// What spec records itself to be (Unknown: nothing), with the attribute
// that says so, for messages.
struct RecordedKind {
    AssetKind kind = AssetKind::Unknown;
    std::string evidence;  // e.g. "texkit:kind=normal"
};
RecordedKind recorded_kind(const ImageSpec& spec);

// "a normal map", "an environment map", ...
std::string kind_words(AssetKind kind);

// One warning line (without the tool's prefix) when path records a kind
// other than use, else "".
std::string kind_contradiction(const std::string& path, const ImageSpec& spec, AssetKind use);

// The fraction of up to 32 x 32 texels, spread over level, that are
// tangent-space normals: 2c - 1 of unit length (within 0.25) facing out
// (z > 0). Every normal map scores near 1; colour textures seldom do.
double normal_map_score(const Image& level);

}  // namespace texkit
