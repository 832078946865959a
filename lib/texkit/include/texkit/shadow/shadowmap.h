// Shadow maps (chapter 12.1.2): the scene imaged from the light, looked up
// from a receiver to tell which fraction of the light reaches it.
//
// The stored depth map is DESIGN.md's, OpenImageIO's, maketx --shadow's and
// RenderMan's zfile convention: one float channel of camera-space depth
// along the light's view axis, with the attributes worldtocamera and
// worldtoscreen (row vectors, p * M) and textureformat "Shadow". A point
// light's map is six such views, one per cube face, each with its own
// matrices: six subimages of one file (as Aqsis's occlusion maps and
// 3Delight's aggregated maps), or six % files.
//
// A moment map (shadowbake --kind moments) stores, instead of the depth,
// the four moments of exponential variance shadow maps (EVSM: Lauritzen,
// Salvi, Fortes), channels neg, neg2, pos, pos2 (OpenEXR's alphabetical
// order, so that the order survives a TIFF pyramid, which names none):
//     x = 2 (d - near) / (far - near) - 1          (depth d in [-1, 1])
//     neg = -exp(-c- x), neg2 = neg^2, pos = exp(c+ x), pos2 = pos^2
// Moments average linearly, so a MIP pyramid of them (mipgen --data) is the
// map filtered over any footprint; the lookup bounds the lit fraction with
// Chebyshev's inequality on both warps, takes the smaller, and reduces light
// bleeding with Lauritzen's linstep: p' = clamp((p - a) / (1 - a), 0, 1).
// texkit:shadow records "evsm near=N far=F cpos=C+ cneg=C- bleed=A".
//
// A lookup returns the fraction of the light that arrives: 1 is fully lit,
// 0 is fully shadowed (RenderMan's shadow() returns the opposite).
#pragma once

#include "texkit/imaging/color.h"
#include "texkit/core/image.h"
#include "texkit/io/imageio.h"
#include "texkit/imaging/mipmap.h"
#include "texkit/imaging/sampler.h"

#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>

#include <string>
#include <vector>

namespace texkit {

// EVSM's parameters. The exponents suit 32-bit floats: exp(40)^2 < FLT_MAX.
struct EvsmParams {
    double near = 0, far = 1;  // the depth range mapped to [-1, 1]
    double cpos = 40, cneg = 5;
    double bleed = 0.25;  // light-bleeding reduction: p below it is shadow
    std::string canonical() const;
    static EvsmParams parse(const std::string& text);  // throws std::invalid_argument
};

// The four moments of one depth (neg, neg2, pos, pos2).
void evsm_moments(double depth, const EvsmParams& p, float out[4]);
// The lit fraction of a receiver at depth from filtered moments m.
double evsm_visibility(const float m[4], double depth, const EvsmParams& p);

// One view of a shadow map: the light's camera, and the depths (or their
// moments, as a pyramid).
struct ShadowView {
    Image depth;                       // one channel, rows top first (depth maps)
    Pyramid moments;                   // four channels (moment maps)
    Imath::M44d to_camera, to_screen;  // row vectors, as stored (p * M)
    Imath::M44d from_screen;           // to_screen's inverse
    // Depth maps, for an area light's lookups (build_min_depths): level l
    // holds the nearest depth of each 2^l x 2^l block; empty until built.
    std::vector<Image> min_depths;
};

// Where a shadow is looked up: the receiver's world point, its screen
// derivatives (zero: a point lookup), the bias and the tangent of the
// receiver's angle to the light, and the filter's radius in map texels.
struct ShadowQuery {
    Imath::V3d p{0, 0, 0}, dpdx{0, 0, 0}, dpdy{0, 0, 0};
    double bias = 0, tan_theta = 0, softness = 0;
};

class ShadowMap {
public:
    std::vector<ShadowView> views;
    bool moments = false;
    EvsmParams evsm;
    SampleMode sampling = SampleMode::Trilinear;  // moment maps

    // The fraction of the light that reaches q.p, from the view that sees
    // it nearest its centre (1 outside every view). Depth maps:
    // percentage-closer filtering of depth(p) <= stored + bias, 2x2 bilinear
    // when softness is 0, else averaged over a square of 2 softness texels;
    // the bias grows with the slope times the size of a map texel on the
    // receiver, since the texels compared lie up to 1.5 texels (plus the
    // softness) from p. Moment maps: the moments filtered over the
    // receiver's footprint (at least 2 softness texels wide), then EVSM.
    double visibility(const ShadowQuery& q) const;
};

// An area light's lookups (shadowbake --light-radius, issue 21 item 6):
// where a receiver point falls in a depth map, what blocks the light
// around it, and percentage-closer filtering on a turned disc of taps.
struct MapPoint {
    const ShadowView* view = nullptr;  // null: in no view
    double x = 0, y = 0;               // memory position, in texels
    double depth = 0;                  // along the light's axis
    double texel = 0;                  // the size of a map texel at the receiver, world units
};
// The view that visibility() would take (the one that sees p nearest its
// centre), and p there. texel is computed only when asked for.
MapPoint locate(const ShadowMap& map, const Imath::V3d& p, bool texel = true);
// Builds the min_depths of each view of a depth map.
void build_min_depths(ShadowMap& map);
// True when no depth stored over the square of radius texels about at is
// nearer than the receiver's plane there (`below` at at, changing by
// gradient per texel in x and y): a bound from min_depths, so false may be
// wrong, true never is.
bool clear_of_blockers(const MapPoint& at, double radius, double below, const Imath::V2d& gradient);
// PCSS's blocker search (Fernando 2005): the mean of the depths below the
// receiver's plane at the texels of a k x k grid spread over the square of
// radius texels about at (the plane: `below` at at, and gradient's change
// in depth per texel in x and y); 0 when none is.
double mean_blocker_depth(const MapPoint& at, double below, const Imath::V2d& gradient, double radius, int k);
// The lit fraction of at: bilinear percentage-closer filtering of
// at.depth <= stored + bias at n taps of a Vogel disc of radius texels
// about at, turned by turn radians (one tap: at itself).
double disc_pcf(const MapPoint& at, double bias, double radius, int n, double turn);

// p * M for a row vector p: how the stored worldtocamera and worldtoscreen
// apply.
Imath::V4d row_times(const Imath::V4d& p, const Imath::M44d& m);

// Reads a shadow map: a depth map, a moment map (or its MIP pyramid), with
// one subimage or six; "%" in path names six files, one a cube face.
// Throws Error(path, ...) for a file that is not one.
ShadowMap read_shadow_map(const std::string& path, const ColorConfig& config, const ReadOptions& ro);

}  // namespace texkit
