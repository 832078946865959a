#include "texkit/imaging/noise.h"
#include "texkit/core/strutil.h"
#include "texkit/core/parallel.h"

#include "texkit/core/error.h"
#include "texkit/core/suggest.h"
#include "texkit/core/texspace.h"


#include <charconv>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

namespace texkit {

// ---------------------------------------------------------------------------
// splitmix64

uint64_t SplitMix64::next() {
    state += 0x9E3779B97F4A7C15ull;
    uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

uint64_t SplitMix64::below(uint64_t n) {
    // Values below 2^64 mod n would make the low residues more likely.
    const uint64_t reject_below = (0 - n) % n;
    for (;;) {
        uint64_t r = next();
        if (r >= reject_below)
            return r % n;
    }
}

// ---------------------------------------------------------------------------
// Improved noise

namespace {

// The 12 cube-edge directions, padded to 16 so that a 4-bit hash picks one
// (the padding repeats 4 of them, as Perlin's 2002 table does).
constexpr signed char kGradients[16][3] = {
    {1, 1, 0},  {-1, 1, 0},  {1, -1, 0}, {-1, -1, 0},  // z = 0 edges
    {1, 0, 1},  {-1, 0, 1},  {1, 0, -1}, {-1, 0, -1},  // y = 0 edges
    {0, 1, 1},  {0, -1, 1},  {0, 1, -1}, {0, -1, -1},  // x = 0 edges
    {1, 1, 0},  {-1, 1, 0},  {0, -1, 1}, {0, -1, -1}}; // padding

inline double fade(double u) { return u * u * u * (u * (u * 6.0 - 15.0) + 10.0); }

inline double lerp(double a, double b, double w) { return a + w * (b - a); }

inline double corner(int hash, double x, double y, double z) {
    const signed char* g = kGradients[hash & 15];
    return double(g[0]) * x + double(g[1]) * y + double(g[2]) * z;
}

// floor(v) modulo period, in [0, period). fmod of an integral double is
// exact, and nothing here is converted to an integer before it is small.
inline int wrap_cell(double cell, int period) {
    double m = std::fmod(cell, double(period));
    if (m < 0.0)
        m += double(period);
    return int(m);
}

}  // namespace

PerlinNoise::PerlinNoise(uint64_t seed) : seed_(seed) {
    std::array<uint8_t, 256> p;
    for (int i = 0; i < 256; ++i)
        p[size_t(i)] = uint8_t(i);
    SplitMix64 rng(seed);
    for (int i = 255; i > 0; --i)  // Fisher-Yates
        std::swap(p[size_t(i)], p[size_t(rng.below(uint64_t(i) + 1))]);
    for (size_t i = 0; i < 512; ++i)
        perm_[i] = p[i & 255];
}

double PerlinNoise::periodic(double x, double y, double z, int px, int py) const {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        return std::numeric_limits<double>::quiet_NaN();
    if (px <= 0)
        px = 256;
    if (py <= 0)
        py = 256;
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    const double u = x - fx, v = y - fy, w = z - fz;  // exact, in [0, 1)
    const int x0 = wrap_cell(fx, px), y0 = wrap_cell(fy, py), z0 = wrap_cell(fz, 256);
    const int x1 = x0 + 1 == px ? 0 : x0 + 1;
    const int y1 = y0 + 1 == py ? 0 : y0 + 1;
    const int z1 = z0 + 1 == 256 ? 0 : z0 + 1;

    const auto& P = perm_;
    auto hash = [&P](int i, int j, int k) {
        return int(P[size_t(P[size_t(P[size_t(i & 255)] + (j & 255))] + (k & 255))]);
    };
    const double c000 = corner(hash(x0, y0, z0), u, v, w);
    const double c100 = corner(hash(x1, y0, z0), u - 1.0, v, w);
    const double c010 = corner(hash(x0, y1, z0), u, v - 1.0, w);
    const double c110 = corner(hash(x1, y1, z0), u - 1.0, v - 1.0, w);
    const double c001 = corner(hash(x0, y0, z1), u, v, w - 1.0);
    const double c101 = corner(hash(x1, y0, z1), u - 1.0, v, w - 1.0);
    const double c011 = corner(hash(x0, y1, z1), u, v - 1.0, w - 1.0);
    const double c111 = corner(hash(x1, y1, z1), u - 1.0, v - 1.0, w - 1.0);

    const double a = fade(u), b = fade(v), c = fade(w);
    return lerp(lerp(lerp(c000, c100, a), lerp(c010, c110, a), b),
                lerp(lerp(c001, c101, a), lerp(c011, c111, a), b), c);
}

// ---------------------------------------------------------------------------
// Fractal sums

namespace {

// round(p * scale) when it is a usable period, else 0 (no wrap).
inline int octave_period(int p, double scale) {
    if (p <= 0)
        return 0;
    const double q = double(p) * scale;
    if (!(q >= 1.0 && q < 2147483648.0))
        return 0;
    return int(std::lround(q));
}

template <typename Shape>
double fractal_sum(const PerlinNoise& noise, double x, double y, double z, const Fractal& f,
                   int px, int py, Shape shape) {
    double sum = 0.0, scale = 1.0, amp = 1.0;
    for (int i = 0; i < f.octaves; ++i) {
        sum += amp * shape(noise.periodic(x * scale, y * scale, z * scale,
                                          octave_period(px, scale), octave_period(py, scale)));
        scale *= f.lacunarity;
        amp *= f.gain;
    }
    return sum;
}

}  // namespace

double fbm(const PerlinNoise& noise, double x, double y, double z, const Fractal& f, int px,
           int py) {
    return fractal_sum(noise, x, y, z, f, px, py, [](double n) { return n; });
}

double turbulence(const PerlinNoise& noise, double x, double y, double z, const Fractal& f,
                  int px, int py) {
    return fractal_sum(noise, x, y, z, f, px, py, [](double n) { return std::fabs(n); });
}


}  // namespace texkit
