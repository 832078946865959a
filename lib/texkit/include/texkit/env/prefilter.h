// Environments prefiltered for rough materials (issue 23): the GGX radiance
// of the split sum, Lambert irradiance, spherical harmonics and the DFG
// table. Every function here is deterministic (fixed low-discrepancy
// samples, no seeds) and makes the same values whatever the thread count.
//
// GGX RADIANCE (Karis 2013, "Real Shading in Unreal Engine 4"). With the
// split sum's n = v = r, the value at direction r for perceptual roughness
// rho (alpha = rho^2) is
//     T(r) = Int L(l) D(h) (n.l) dw / Int D(h) (n.l) dw,  over n.l > 0,
// h = normalize(l + r), D the GGX (Trowbridge-Reitz) distribution
//     D(h) = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2).
// The cells are directions on the sphere, not texels of a face, so the
// lobe crosses cube faces, the lat-long seam and the poles as it falls:
// there is no edge fix-up.
//
// LAMBERT IRRADIANCE: E(n) = (1/pi) Int L(l) max(0, n.l) dw (a white
// environment gives 1).
//
// Both are zonal integrals, summed over a pyramid of lat-long cells of the
// environment (SphereCells) by an adaptive quadrature (ZonalFilter): no
// samples, so no noise around a bright sun. Each sum is normalised by the
// same quadrature's integral of the kernel, so a constant environment
// gives that constant.
//
// SPHERICAL HARMONICS (Ramamoorthi and Hanrahan 2001): the 9 real
// coefficients of bands 0-2 of each channel, in the order (l, m) = (0, 0),
// (1, -1), (1, 0), (1, 1), (2, -2), (2, -1), (2, 0), (2, 1), (2, 2), with
//     Y00 = 0.282095, Y1-1 = 0.488603 y, Y10 = 0.488603 z, Y11 = 0.488603 x,
//     Y2-2 = 1.092548 xy, Y2-1 = 1.092548 yz, Y20 = 0.315392 (3z^2 - 1),
//     Y21 = 1.092548 xz, Y22 = 0.546274 (x^2 - y^2)
// in texkit's world axes (+y up). Irradiance from them:
//     E(n) = (1/pi) sum_l A_l sum_m L_lm Y_lm(n),  A_0 = pi, A_1 = 2pi/3, A_2 = pi/4.
//
// DFG TABLE (the split sum's second factor): for n.v and perceptual
// roughness, the scale A and bias B on F0 of GGX with Smith's
// height-correlated visibility and Schlick's Fresnel,
//     Int f(v, l) (n.l) dw = F0 A + B,
//     A = Int (1 - Fc) D Vis (n.l) dw, B = Int Fc D Vis (n.l) dw, Fc = (1 - v.h)^5,
//     Vis = 0.5 / (n.l sqrt((n.v)^2 (1 - a2) + a2) + n.v sqrt((n.l)^2 (1 - a2) + a2)), a2 = alpha^2.
#pragma once

#include "texkit/core/image.h"
#include "texkit/core/words.h"
#include "texkit/env/envsample.h"

#include <Imath/ImathVec.h>

#include <array>
#include <vector>

namespace texkit {

enum class EnvPrefilter { None, Ggx, Lambert };
inline constexpr Word<EnvPrefilter> kEnvPrefilterWords[] = {
    {EnvPrefilter::None, "none"}, {EnvPrefilter::Ggx, "ggx"}, {EnvPrefilter::Lambert, "lambert"}};

// A value of the environment for each direction: what an output texel
// shows, in place of the mirror's footprint lookups (envconvert.h).
class DirectionFilter {
public:
    virtual ~DirectionFilter() = default;
    virtual int nchannels() const = 0;
    // Writes nchannels() floats; dir has any length > 0.
    virtual void value(const Imath::V3d& dir, float* out) const = 0;
    // The same for n neighbouring directions (an output tile: a filter may
    // share its work between them), n x nchannels() floats.
    virtual void values(const Imath::V3d* dirs, int n, float* out) const {
        for (int i = 0; i < n; ++i)
            value(dirs[i], out + size_t(i) * size_t(nchannels()));
    }
};

// GGX's D(h) for cos(theta_h) and alpha = roughness^2.
double ggx_d(double n_dot_h, double alpha);

// The perceptual roughness of each level of a chain of `levels` levels,
// the first `spread` of them from the mirror to 1 (level k at
// k / (spread - 1)) and the rest at 1: a chain's levels below 8 texels a
// side are too coarse for a lobe (a 1 x 1 face is one texel of six), so
// roughness 1 stops at the 8 x 8 level and the smaller ones repeat it.
std::vector<double> ggx_chain_roughness(int levels, int spread);
// The levels of a chain from size down to 1, and how many of them are at
// least 8 texels a side (at least 2).
int ggx_chain_levels(int size);
int ggx_chain_spread(int size);

// The i-th of n points of the Hammersley set in [0, 1)^2: ((i + 1/2) / n,
// the base-2 radical inverse of i). (The DFG table's samples.)
Imath::V2d hammersley(unsigned i, unsigned n);

// The environment as a pyramid of lat-long cells: level 0 has rows x
// 2 rows cells (rows a power of two), each coarser level half of each;
// every cell holds the environment's mean over it, by solid angle, its
// exact solid angle and its radiance's centroid. The quadrature of every
// integral here.
class SphereCells {
public:
    // rows: level 0's, a power of two from 4 to 4096; its cells sample the
    // environment bilinearly at their centres.
    SphereCells(const EnvironmentMap& env, int rows, int threads = 0);
    int nchannels() const { return nchannels_; }
    int levels() const { return int(levels_.size()); }

    struct Level {
        int rows = 0, cols = 0;
        std::vector<float> value;             // rows x cols x nchannels
        std::vector<double> sin_lat, cos_lat;  // of each row's centre
        std::vector<double> sin_lon, cos_lon;  // of each column's centre
        std::vector<double> solid_angle;      // of a cell of each row
        std::vector<double> radius;           // the angle from a cell's centre to its farthest corner
        // Above level 0: each cell's mean direction weighted by its
        // radiance (the mean of its channels), 3 floats a cell, where a
        // summed cell's kernel is taken: a bright point inside a large cell
        // then lands where it is (Barnes and Hut's centre of mass).
        std::vector<float> centroid;
        Imath::V3d direction(int row, int col) const {
            return {sin_lon[size_t(col)] * cos_lat[size_t(row)], sin_lat[size_t(row)],
                    cos_lon[size_t(col)] * cos_lat[size_t(row)]};
        }
        const float* at(int row, int col, int nc) const {
            return &value[(size_t(row) * size_t(cols) + size_t(col)) * size_t(nc)];
        }
    };
    const Level& level(int l) const { return levels_[size_t(l)]; }

private:
    int nchannels_ = 0;
    std::vector<Level> levels_;  // levels_[0] finest; the last has 4 rows
};

// The smallest power of two of rows whose cells are no larger than the
// environment's texels, at most at_most (1024 is enough for the narrowest
// lobe of a chain, whose GGX levels start at 1 / (levels - 1); irradiance
// and harmonics need far fewer).
int sphere_cell_rows(const EnvironmentMap& env, int at_most = 1024);

// A zonal integral of the cells: sum L(l) K(r.l) dw / sum K(r.l) dw, with
// K the GGX lobe of T(r) or Lambert's clamped cosine of E(n). The sum
// adapts its cells to the kernel (an adaptive quadrature, deterministic):
// a cell is summed whole when it is small against its distance from r (its
// radius at most `tolerance` of the angle between them) or against the
// lobe's own width, else split into its four; a cell the horizon n.l = 0
// crosses is split down to a tenth of a radian. values() makes one choice
// of cells for a tile of directions, against the nearest of them (so each
// direction's cells are at least as fine as its own), then sums each
// direction over them: the tiling decides the result, not the threads.
enum class ZonalLobe { Ggx, Lambert };
inline constexpr double kZonalTolerance = 0.15;
class ZonalFilter final : public DirectionFilter {
public:
    // tolerance 0.15 keeps a GGX chain within 1% of the brute-force truth
    // (RMS; 2% at its worst direction) on the samples' sky with its sun
    // (tests/unit/test_prefilter.cpp).
    ZonalFilter(const SphereCells& cells, ZonalLobe lobe, double roughness = 1, double tolerance = kZonalTolerance);
    int nchannels() const override { return cells_.nchannels(); }
    void value(const Imath::V3d& dir, float* out) const override { values(&dir, 1, out); }
    void values(const Imath::V3d* dirs, int n, float* out) const override;

private:
    struct RowLimits {
        double far_cos, far_sin;  // of the nearest angle at which a cell of the row is summed whole
        double far;               // that angle
        double radius, radius_cos, radius_sin;
        bool small;               // small against the lobe: whole wherever it is
        bool horizon;             // large enough to split where the horizon crosses it
    };
    struct Chosen;
    const SphereCells& cells_;
    ZonalLobe lobe_;
    double alpha2_ = 1;
    std::vector<std::vector<RowLimits>> limits_;  // by level and row
    void choose(const Imath::V3d& centre, double spread, Chosen& chosen) const;
};

// The 9 coefficients of each channel, a channel after another:
// coefficients[9 * c + k] for channel c, basis function k (the order above).
struct SphericalHarmonics9 {
    int nchannels = 0;
    std::vector<double> coefficients;
};
std::array<double, 9> sh9_basis(const Imath::V3d& unit_dir);
// Over the cells of the finest level of at most 256 rows.
SphericalHarmonics9 project_sh9(const SphereCells& cells);
// E(n) from the coefficients (nchannels floats).
void sh9_irradiance(const SphericalHarmonics9& sh, const Imath::V3d& n, float* out);
// spheremap --sh's file: the basis described, "channels", and 9 rows of
// "coefficients" (one value a channel); source names the environment. The
// reader throws Error("", what is wrong) for anything else.
std::string sh9_json(const SphericalHarmonics9& sh, const std::string& source);
SphericalHarmonics9 parse_sh9_json(const std::string& text);

// The DFG table, n x n texels of two channels (A, B): column x at
// n.v = (x + 1/2) / n, row y (from the top) at roughness (y + 1/2) / n;
// samples half vectors a texel.
Image dfg_table(int n, int samples, int threads = 0);
// One texel's (A, B), for any n.v in (0, 1] and roughness in [0, 1].
Imath::V2d dfg_value(double n_dot_v, double roughness, int samples);

}  // namespace texkit
