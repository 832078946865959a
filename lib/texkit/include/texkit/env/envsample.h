// Looking up an environment by direction, filtered over a footprint
// (issue 4, library part). An EnvironmentMap holds a lat-long or cube
// environment as MIP pyramids (the cube as six face pyramids, so that coarse
// levels never mix faces); lookup() picks the level whose texels match the
// footprint's angular size and filters bilinearly between texels and
// linearly between levels. Taps that fall past a cube face's edge are carried
// onto the neighbouring face through their direction, and lat-long taps wrap
// across the seam (longitude) and clamp at the poles, so lookups are seamless.
// Values are not clamped: HDR survives.
//
// A single lookup is one filtered probe; integrating over an output texel's
// footprint is the caller's job: several lookups at stratified directions
// inside the texel, each with the sub-footprint (envconvert.h does).
#pragma once

#include "texkit/env/envmap.h"
#include "texkit/imaging/mipmap.h"

#include <array>

namespace texkit {

class EnvironmentMap {
public:
    // A lat-long image (w x h), a cube image (w x 6w, OpenEXR's face order)
    // or a sphere map (w x w, for the identity view frame), linear; mip says
    // how to build the levels (filter, threads).
    EnvironmentMap(const Image& img, EnvLayout layout, const MipOptions& mip = {});
    // The same, taking img's memory: a lat-long or sphere map's level 0 is
    // img itself, not a copy (spheremap's peak memory).
    EnvironmentMap(Image&& img, EnvLayout layout, const MipOptions& mip = {});

    // Levels given, not built: a prefiltered chain (spheremap --prefilter
    // ggx, prefilter.h), each the ROUND_DOWN half of the one before (a
    // cube's W_k x 6 W_k), linear. Lookups blend the given levels.
    static EnvironmentMap with_levels(std::vector<Image> levels, EnvLayout layout);

    // The same environment from level k down, its levels moved out of this
    // one (which is left empty): level k becomes level 0, and texel_angle()
    // is its own. (spheremap's GGX chain lets the finest levels go once its
    // mirror level is written.)
    EnvironmentMap coarser(int k) &&;

    // A sphere map made for another view (spheremap --view): the world
    // directions of its eye-space axes (default: the identity frame).
    void set_sphere_frame(const Imath::V3d& x, const Imath::V3d& y, const Imath::V3d& z);

    EnvLayout layout() const { return layout_; }
    int nchannels() const { return nchannels_; }
    // The angle one level-0 texel spans, in radians (at the equator, or a
    // face's centre).
    double texel_angle() const { return texel_angle_; }

    // The environment along direction dir (any length > 0), filtered over a
    // cone of the given angular diameter in radians; writes nchannels()
    // floats.
    void lookup(const Imath::V3d& dir, double footprint, float* out) const;

    // The same in two steps, for callers that make many lookups of one
    // footprint: the level (fractional) for a footprint, then a lookup at
    // that level. dir need not be normalised.
    double lod_for(double footprint) const;
    void lookup_lod(const Imath::V3d& dir, double lod, float* out) const;

    // Footprints in the map's own texels, for callers that know how a
    // direction changes across their pixel (texrender's reflections): the
    // change of dir's level-0 position that a change d of dir makes, to
    // first order, in texels along two axes of the map (a sphere map's s
    // and t, a cube face's two axes; a lat-long map counts latitude texels,
    // as lod_for does: the angle over texel_angle(), along two axes
    // across dir). A sphere map's texels span ever larger angles toward its
    // rim (radially 1 / cos(theta/2) times the centre's, theta the angle
    // from +z) and a cube face's ever smaller ones toward its corners, so an
    // angle alone picks the wrong level. Then the level (fractional) for a
    // footprint of that many texels.
    Imath::V2d texel_change(const Imath::V3d& dir, const Imath::V3d& d) const;
    double lod_for_texels(double texels) const;

    // The elliptical lookup (SampleMode::Ewa, sampler.h) along dir of the
    // footprint whose sides are the changes d1 and d2 of dir (a pixel's
    // steps): on a sphere map, or on a cube map's face where the footprint
    // stays inside it. Returns the lod used, or -1 (nothing written) for a
    // lat-long map (its texels are not a plane pyramid's) or a footprint
    // across a cube face's edge.
    double lookup_ewa(const Imath::V3d& dir, const Imath::V3d& d1, const Imath::V3d& d2, float* out) const;

private:
    EnvLayout layout_ = EnvLayout::LatLong;
    int nchannels_ = 0;
    double texel_angle_ = 0;
    Pyramid latlong_;  // also the sphere map's levels
    std::array<Pyramid, 6> faces_;
    std::vector<Imath::V2d> scale_;
    Imath::V3d frame_x_{1, 0, 0}, frame_y_{0, 1, 0}, frame_z_{0, 0, 1};  // level-0 pixel position -> level l's
    EnvironmentMap() = default;
    void build(const Image& img, Image* owned, const MipOptions& mip);
    void set_scales_and_angle();
    // Where a direction falls in the map's level 0, worked out once for the
    // levels that a lookup reads.
    struct Place {
        Imath::V2d pos;                  // sphere: (s, t); lat-long: pixel; cube: face position
        CubeFace face = CubeFace::PosX;  // (a cube map's)
    };
    Place place(const Imath::V3d& dir) const;
    void probe(int lod, const Place& where, float* out) const;
    void bilinear_latlong(int lod, const Imath::V2d& pixel0, float* out) const;
    void bilinear_cube(int lod, CubeFace face, const Imath::V2d& pos0, float* out) const;
    void bilinear_cube_slow(int lod, CubeFace face, const Imath::V2d& p, float* out) const;
};

}  // namespace texkit
