// Texture sampling from a MIP pyramid (chapter 12.3), as texrender uses it.
//
// Level selection is Williams' formula. For a pixel whose pre-image has the
// texture-space derivatives (ds/du, dt/du) and (ds/dv, dt/dv), measured in
// texels of level 0,
//     rho = 2^(i-1) = max( sqrt((ds/du)^2 + (dt/du)^2),
//                          sqrt((ds/dv)^2 + (dt/dv)^2) )
// and the chapter's level i = 1 + log2(rho); our level index counts from 0,
// so lod = log2(rho) (clamped to [0, nlevels-1]). A 512x512 image seen with a
// pre-image of 4x4 texels uses level 2 (128x128, the chapter's i = 3).
//
//   nearest      nearest texel of level 0, no filtering
//   bilinear     bilinear on level 0 (magnification filter)
//   trilinear    bilinear on the two levels around lod, blended
//   anisotropic  several trilinear probes along the major axis of the
//                footprint, at the lod of the minor axis (at most max_aniso)
//   ewa          an elliptical weighted average (Heckbert) of the texels of
//                the level the minor axis selects, weighted by the pixel's
//                own footprint (src/imaging/ewa.h); eccentricity clamped to
//                max_aniso
#pragma once

#include "texkit/imaging/mipmap.h"
#include "texkit/imaging/wrap.h"

#include <string_view>

namespace texkit {

enum class SampleMode { Nearest, Bilinear, Trilinear, Anisotropic, Ewa };
inline constexpr Word<SampleMode> kSampleModeWords[] = {
    {SampleMode::Nearest, "nearest"}, {SampleMode::Bilinear, "bilinear"},
    {SampleMode::Trilinear, "trilinear"}, {SampleMode::Anisotropic, "anisotropic"},
    {SampleMode::Ewa, "ewa"}};
SampleMode parse_samplemode(std::string_view word);
const char* to_string(SampleMode m);

struct SampleOptions {
    SampleMode mode = SampleMode::Trilinear;
    WrapModes wrap;
    int max_aniso = 16;
    float lod_bias = 0.0f;
};

// Texture-space derivatives of one pixel's pre-image (units: s and t).
struct Footprint {
    float dsdx = 0, dtdx = 0, dsdy = 0, dtdy = 0;
};

// Williams' rho in level-0 texels, and lod = log2(rho) (unclamped, may be < 0).
float williams_rho(const Footprint& fp, int width, int height);
float williams_lod(const Footprint& fp, int width, int height);

// Bilinear blend of four texels (a b on a row, c d on the next), nc
// channels: the inner loop of every bilinear lookup.
inline void blend_corners(const float* a, const float* b, const float* c, const float* d, float ax,
                          float ay, int nc, float* out) {
    for (int k = 0; k < nc; ++k) {
        const float top = a[k] + ax * (b[k] - a[k]);
        const float bottom = c[k] + ax * (d[k] - c[k]);
        out[k] = top + ay * (bottom - top);
    }
}

// Bilinear lookup of one level at (s, t); writes nchannels floats to out.
void sample_bilinear(const Image& level, float s, float t, WrapModes wrap,
                     float* out);
void sample_nearest(const Image& level, float s, float t, WrapModes wrap,
                    float* out);

// Filtered lookup; writes pyramid[0].nchannels floats to out. Returns the lod
// that was used (for texrender's miplevel view).
float sample(const Pyramid& pyramid, float s, float t, const Footprint& fp,
             const SampleOptions& opts, float* out);

// A UDIM set's pyramids (io/udim.h), every tile of one size, channel count
// and number of levels: tile (u, v) covers s in [u, u + 1), t in [v, v + 1).
class UdimPyramids {
public:
    void add(int u, int v, Pyramid levels);  // throws Error on a tile unlike the first
    const Pyramid* at(int u, int v) const;   // null: no such tile
    bool empty() const { return tiles_.empty(); }
    const Pyramid& first() const { return tiles_.front(); }
    int nchannels() const { return tiles_.front()[0].nchannels; }

private:
    std::vector<Pyramid> tiles_;
    std::vector<std::pair<int, int>> where_;
    std::vector<int> grid_;  // rows_ x cols_ indices into tiles_, -1 for none
    int cols_ = 0, rows_ = 0;
};

// The lookup of sample() on a UDIM set: the tile under (s, t) (black where
// there is none), and each bilinear tap from the tile it falls in, at the
// same level, so that a footprint across a tile edge reads the neighbour
// as one big texture would; a tap in a missing tile follows the wrap.
float sample(const UdimPyramids& set, float s, float t, const Footprint& fp, const SampleOptions& opts,
             float* out);

}  // namespace texkit
