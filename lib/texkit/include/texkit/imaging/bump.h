// Blinn's bump mapping (chapter 12.1.3), as data a renderer can use.
//
// A height field b(s, t) displaces a surface point along its normal,
//     P_n = P + b N / |N|,
// and Blinn (1978) showed that the normal of the displaced surface is, to
// first order,
//     N_n = N + (b_s (N x r_v) - b_t (N x r_u)) / |N|,      N = r_u x r_v,
// with b_s, b_t the partial derivatives of b and r_u, r_v those of the
// surface r(u, v). (The chapter prints the two cross products the other way
// round, b_s (N x r_u) - b_t (N x r_v); on the texture plane that turns a
// slope in s into a tilt in t. tests/unit/test_bump.cpp works exercise 12.3
// both ways and shows which one is the surface's true normal.)
//
// Derivatives are taken in texture space, s to the right and t UP
// (texspace.h), per unit of s and t: a ramp that rises by 1 across the image
// has b_s = 1 at any resolution (away from clamped or mirrored edges, where
// the central difference is one-sided). --scale multiplies the height first.
//
//   kernel   b_s at texel i (texel spacing ds = 1/W)    notes
//   forward  (b[i+1] - b[i]) / ds                       the chapter's Obs. 12.1;
//                                                       centred half a texel right
//   central  (b[i+1] - b[i-1]) / (2 ds)                 the default: centred, exact
//                                                       for quadratics, no blur
//   sobel    central, smoothed [1 2 1]/4 across         resists noise
//   scharr   central, smoothed [3 10 3]/16 across       rotation-invariant-er
//
// On the texture plane r(s, t) = (s, t, 0) the perturbed normal is
// (-b_s, -b_t, 1), normalised: the tangent-space normal of a normal map,
// stored RGB = N/2 + 1/2 with +Y up (OpenGL), or green flipped (DirectX).
#pragma once

#include "texkit/core/image.h"
#include "texkit/core/rows.h"
#include "texkit/core/words.h"
#include "texkit/imaging/wrap.h"

#include <Imath/ImathVec.h>

namespace texkit {

enum class DerivKernel { Forward, Central, Sobel, Scharr };
inline constexpr Word<DerivKernel> kKernelWords[] = {{DerivKernel::Forward, "forward"},
                                                     {DerivKernel::Central, "central"},
                                                     {DerivKernel::Sobel, "sobel"},
                                                     {DerivKernel::Scharr, "scharr"}};
constexpr DerivKernel kDefaultKernel = DerivKernel::Central;

struct SlopeOptions {
    DerivKernel kernel = kDefaultKernel;
    WrapModes wrap{Wrap::Clamp, Wrap::Clamp};  // black is treated as clamp
    float scale = 1.0f;   // height units -> texture units
    bool invert = false;  // b -> -b
    int threads = 0;
};

// b_s and b_t of a one-channel height field, per unit of s and t (t up), as a
// two-channel image ("dhds", "dhdt") of the same size. Deterministic.
Image height_derivatives(const Image& height, const SlopeOptions& opts);

// Tangent-space normals (-b_s, -b_t, 1)/|.| encoded N/2 + 1/2, three
// channels; directx flips green.
Image normals_from_derivatives(const Image& derivs, bool directx = false);
// The same from the heights in one parallel pass, without the derivative
// image: normals_from_derivatives(height_derivatives(height, opts)), bit
// for bit.
Image normals_from_height(const Image& height, const SlopeOptions& opts, bool directx = false);

// maketx --bumpslopes' six channels: b0_h, b1_dhds, b2_dhdt, b3_dhds2,
// b4_dhdt2, b5_dh2dsdt, where b3..b5 are the products of first derivatives
// (b_s^2, b_t^2, b_s b_t): moments that filter linearly into MIP levels.
// Unlike maketx's default (texel units, t down), the derivatives are per
// texture unit with t up, as everywhere in texkit. height is scaled/inverted
// as opts says.
Image bump_slopes(const Image& height, const Image& derivs, const SlopeOptions& opts);

// Rows made from a height field's derivatives when asked for (rows.h): a
// writer, or a pyramid's first level, reads them band by band, and the
// image they make never exists whole. Keeps a reference to height.
class HeightRows : public RowSource {
public:
    int width() const override { return height_.width; }
    int height() const override { return height_.height; }
    int nchannels() const override { return int(names_.size()); }
    int alpha_channel() const override { return -1; }
    const std::vector<std::string>& channelnames() const override { return names_; }

protected:
    HeightRows(const Image& height, const SlopeOptions& opts, std::vector<std::string> names);
    const Image& height_;
    SlopeOptions opts_;
    std::vector<std::string> names_;
    std::vector<int> left_, right_;  // each column's neighbours through the wrap
};

// The normals of normals_from_height(), row by row.
class NormalRows final : public HeightRows {
public:
    NormalRows(const Image& height, const SlopeOptions& opts, bool directx);
    const float* row(int y, std::vector<float>& scratch) const override;

private:
    bool directx_;
};

// The six channels of bump_slopes(), row by row.
class SlopeRows final : public HeightRows {
public:
    SlopeRows(const Image& height, const SlopeOptions& opts);
    const float* row(int y, std::vector<float>& scratch) const override;
};

// Blinn's perturbed normal (not normalised) and displaced point.
Imath::V3d blinn_normal(const Imath::V3d& r_u, const Imath::V3d& r_v, double b_s, double b_t);
Imath::V3d displaced_point(const Imath::V3d& p, const Imath::V3d& n, double b);

// The tangent frame of a triangle with texture coordinates: T along +s, B
// along +t, N the face normal (Lengyel's construction), T and B not
// orthonormalised. Throws Error for degenerate texture coordinates.
struct TangentFrame {
    Imath::V3d tangent, bitangent, normal;
};
TangentFrame tangent_frame(const Imath::V3d& p0, const Imath::V3d& p1, const Imath::V3d& p2,
                           const Imath::V2d& st0, const Imath::V2d& st1, const Imath::V2d& st2);

// A tangent-space normal n = (x, y, z) to the surface frame: x T + y B + z N
// (T, B, N normalised first).
Imath::V3d tangent_to_surface(const TangentFrame& f, const Imath::V3d& n);

}  // namespace texkit
