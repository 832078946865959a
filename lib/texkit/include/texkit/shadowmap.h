// Shadow maps (chapter 12.1.2): the scene imaged from the light, looked up
// from a receiver to tell which fraction of the light reaches it.
//
// The stored map is DESIGN.md's, OpenImageIO's, maketx --shadow's and
// RenderMan's zfile convention: one float channel of camera-space depth
// along the light's view axis, with the attributes worldtocamera and
// worldtoscreen (row vectors, p * M) and textureformat "Shadow". A point
// light's map is six such views, one per cube face, each with its own
// matrices (six subimages of one file, or six % files).
//
// A lookup returns the fraction of the light that arrives: 1 is fully lit,
// 0 is fully shadowed (RenderMan's shadow() returns the opposite).
#pragma once

#include "texkit/color.h"
#include "texkit/image.h"
#include "texkit/imageio.h"

#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>

#include <string>
#include <vector>

namespace texkit {

// One view of a shadow map: the depths and the light's camera.
struct ShadowView {
    Image depth;                       // one channel, rows top first
    Imath::M44d to_camera, to_screen;  // row vectors, as stored (p * M)
    Imath::M44d from_screen;           // to_screen's inverse
};

class ShadowMap {
public:
    std::vector<ShadowView> views;

    // The fraction of the light that reaches world point p: 2x2
    // percentage-closer filtering of depth(p) <= stored + bias; 1 outside
    // every view. The bias grows with the slope (tan_theta: the tangent of
    // the receiver's angle to the light) times the size of a map texel on
    // the receiver, since the four texels compared lie up to 1.5 texels
    // from p.
    double visibility(const Imath::V3d& p, double bias, double tan_theta) const;
};

// Reads a shadow map; throws Error(path, ...) for a file that is not one.
ShadowMap read_shadow_map(const std::string& path, const ColorConfig& config, const ReadOptions& ro);

}  // namespace texkit
