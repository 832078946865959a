// Procedural height sources b(s, t) for bump mapping (chapter 12.1.3, Blinn:
// P_n = P + b N/|N|) and Perlin's noise textures (Observacao 12.2).
//
// Everything is evaluated in texture space (texspace.h): s to the right, t UP,
// [0,1]^2 the texture. A height field image stores memory rows top first, so
// row 0 holds t near 1 (texel centres, texel_to_st()).
//
// Noise: Ken Perlin's IMPROVED noise (2002), in 3-D:
//   - the lattice point (i, j, k) gets a pseudo-random gradient, one of the 12
//     directions from the centre of a cube to its edges, (+-1,+-1,0),
//     (+-1,0,+-1), (0,+-1,+-1) (16 table entries: 4 of them appear twice),
//     picked by hashing (i, j, k) through a permutation P of 0..255:
//     h = P[P[P[i & 255] + (j & 255)] + (k & 255)] (P doubled to 512 entries);
//   - the value at (x, y, z) blends the 8 corner terms g . (p - corner) of its
//     cell with the quintic fade f(u) = 6u^5 - 15u^4 + 10u^3 (continuous
//     second derivative, so bump normals show no lattice creases).
//   The value is 0 at every lattice point, its mean is 0, and it lies in about
//   [-1, 1] (the largest |n| in 40 million random samples was 1.004; the tests
//   hold it within 1.1). The permutation is a Fisher-Yates shuffle
//   of 0..255 driven by splitmix64 from a 64-bit seed: the same seed gives the
//   same noise on every platform and standard library.
//
// Periodic noise (as GLSL pnoise): the lattice coordinates i, j are wrapped
// modulo integer periods (px, py) before hashing, so n(x + px, y) = n(x, y)
// = n(x, y + py). Unwrapped noise is the same function with periods 256 (the
// table's own period). A pattern of frequency F (lattice cells across [0,1])
// evaluated with period F tiles the texture exactly.
//
// Fractal sums over octaves i = 0 .. octaves-1, each at frequency lacunarity^i
// and amplitude gain^i (octave i of a periodic sum has period p * lacunarity^i,
// so the lacunarity must be an integer for it to tile):
//   fbm(p)        = sum gain^i  n(lacunarity^i p)     in about +-(sum gain^i)
//   turbulence(p) = sum gain^i |n(lacunarity^i p)|    in [0, sum gain^i)
//
// The patterns (ProceduralKind), with X = freq s, Y = freq t, Z = z (the slice
// of 3-D noise, in base lattice units), and turb/fbm the sums above at (X,Y,Z):
//   perlin      n(X, Y, Z)                                     about [-1, 1]
//   fbm         fbm(X, Y, Z)                                   about +-2 (6 oct.)
//   turbulence  turb(X, Y, Z)                                  [0, about 2)
//   marble      sin(2 pi freq s + strength turb(X, Y, Z))      [-1, 1]
//               Perlin's marble: freq vertical veins across s, bent by turbulence
//   wood        fract(rings d + strength fbm(X, Y, Z))          [0, 1]
//               Perlin's wood: the tree's axis runs along z through the centre
//               (0.5, 0.5); d = sqrt(ds^2 + dt^2) is the distance from it, with
//               ds = s - 0.5 (periodic: ds = fract(s) - 0.5, so every tile has
//               its own rings and the field tiles). rings rings per unit of d.
//   sine        sin(freq s) / freq (freq in radians per texture unit), the
//               height of exercise 12.3, b(s, t) = sin(5 s) / 5, by default;
//               unbounded s allowed (the exercise samples s = 2)
//
// Command-line spec (--procedural), parse_procedural()/to_string() round-trip:
//   KIND[:key=value]...      e.g. perlin:freq=8:seed=3
//                                 fbm:freq=4:octaves=6:lacunarity=2:gain=0.5:seed=1
//                                 marble:freq=4:strength=5:periodic=1
//                                 wood:rings=12   sine
//
//   key         kinds                           default           must be
//   freq        all                             4 (sine: 5)       > 0; integer if periodic
//   octaves     fbm turbulence marble wood      6 (wood: 1)       integer 1..32
//   lacunarity  fbm turbulence marble wood      2                 > 0; integer if periodic
//   gain        fbm turbulence marble wood      0.5               finite
//   strength    marble wood                     5 (wood: 1)       finite
//   rings       wood                            12                finite
//   z           all but sine                    0                 |z| <= 2^24
//   seed        all but sine                    0                 integer 0..2^64-1
//   periodic    all but sine                    0                 0 or 1 ("periodic" = 1)
//
// Numbers are C-locale decimals ("0.5", "2e-1"); the finest octave's frequency
// freq * lacunarity^(octaves-1) must not exceed 2^24. Any other key, a key given
// twice, a kind not in the table or a bad number throws
// UsageError("--procedural", ...) saying what is accepted.
#pragma once

#include "texkit/core/image.h"
#include "texkit/core/words.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace texkit {

// splitmix64 (Steele, Lea, Flood 2014): a fixed 64-bit generator, so seeded
// shuffles are the same everywhere. next() advances and returns one value.
struct SplitMix64 {
    uint64_t state = 0;
    explicit SplitMix64(uint64_t seed) : state(seed) {}
    uint64_t next();
    // Uniform in [0, n) for n >= 1, without modulo bias (rejection).
    uint64_t below(uint64_t n);
};

// Perlin's improved noise with a permutation shuffled from a seed. Immutable
// after construction, so one object serves any number of threads.
class PerlinNoise {
public:
    explicit PerlinNoise(uint64_t seed = 0);

    // n(x, y, z); NaN when a coordinate is not finite.
    double operator()(double x, double y, double z = 0.0) const {
        return periodic(x, y, z, 0, 0);
    }
    // Noise that tiles in x with period px and in y with period py (lattice
    // units); a period <= 0 means the table's own period, 256. z never wraps.
    double periodic(double x, double y, double z, int px, int py) const;

    uint64_t seed() const { return seed_; }
    // The shuffled permutation of 0..255 (entries 256..511 repeat it).
    const std::array<uint8_t, 512>& permutation() const { return perm_; }

private:
    uint64_t seed_;
    std::array<uint8_t, 512> perm_;
};

// Octave parameters of the fractal sums.
struct Fractal {
    int octaves = 6;
    double lacunarity = 2.0;  // frequency ratio between octaves
    double gain = 0.5;        // amplitude ratio between octaves
};

// The fractal sums of the header comment, at (x, y, z) in lattice units of the
// first octave. With px, py > 0 octave i is periodic with period
// round(p * lacunarity^i) (0 when that is not below 2^31: no wrap).
double fbm(const PerlinNoise& noise, double x, double y, double z, const Fractal& f,
           int px = 0, int py = 0);
double turbulence(const PerlinNoise& noise, double x, double y, double z,
                  const Fractal& f, int px = 0, int py = 0);

enum class ProceduralKind { Perlin, Fbm, Turbulence, Marble, Wood, Sine };
inline constexpr Word<ProceduralKind> kProceduralWords[] = {
    {ProceduralKind::Perlin, "perlin"},   {ProceduralKind::Fbm, "fbm"},
    {ProceduralKind::Turbulence, "turbulence"}, {ProceduralKind::Marble, "marble"},
    {ProceduralKind::Wood, "wood"},       {ProceduralKind::Sine, "sine"}};

const char* to_string(ProceduralKind k);
const char* procedural_kind_words();  // "perlin, fbm, turbulence, marble, wood, sine"

// One procedural height source. The member initialisers are perlin's and
// fbm's defaults; procedural_defaults() gives any kind's (the table above).
// Fields a kind does not use are ignored (and not printed).
struct ProceduralSpec {
    ProceduralKind kind = ProceduralKind::Perlin;
    double freq = 4.0;
    int octaves = 6;
    double lacunarity = 2.0;
    double gain = 0.5;
    double strength = 5.0;
    double rings = 12.0;
    double z = 0.0;
    uint64_t seed = 0;
    bool periodic = false;

    // Canonical form: the kind, then every key it uses in the table's order,
    // numbers in their shortest round-trip form, e.g.
    // "fbm:freq=4:octaves=6:lacunarity=2:gain=0.5:z=0:seed=1:periodic=0".
    std::string to_string() const;
    // Same canonical form: the same pattern.
    bool operator==(const ProceduralSpec& o) const { return to_string() == o.to_string(); }
    bool operator!=(const ProceduralSpec& o) const { return !(*this == o); }
};

ProceduralSpec procedural_defaults(ProceduralKind kind);

// Parses "KIND[:key=value]...", starting from procedural_defaults(KIND), and
// validates the result. Throws UsageError("--procedural", ...).
ProceduralSpec parse_procedural(std::string_view spec);

// Throws UsageError("--procedural", ...) naming the key when a value is out of
// range, or freq/lacunarity is not an integer while periodic.
void validate_procedural(const ProceduralSpec& spec);

// Multi-line summary of the kinds, keys and defaults, for --help and the man
// page (made from the same tables as the parser).
std::string procedural_help();

// A validated spec with its permutation built once: the fast way to evaluate
// many samples. Immutable, safe to share between threads.
class ProceduralHeight {
public:
    explicit ProceduralHeight(const ProceduralSpec& spec);  // validates
    // b(s, t) in texture space, computed in double, rounded to float.
    float height(float s, float t) const;
    const ProceduralSpec& spec() const { return spec_; }

private:
    ProceduralSpec spec_;
    PerlinNoise noise_;
};

// b(s, t) for one sample (builds the permutation each call: for a few samples;
// use ProceduralHeight or make_height_field for many).
float procedural_height(const ProceduralSpec& spec, float s, float t);

// A width x height, 1-channel data image, channel "Y" (the name a grey height
// map read from a file gets), holding b at every texel centre: memory texel
// (x, y) is b(texel_to_st(x, y)), row 0 at the top (t near 1). Filled in
// parallel (threads <= 0: all cores); every texel is a pure function of its
// position, so the pixels are identical whatever the thread count. Throws
// UsageError for an invalid spec, Error for a size below 1x1. progress, if
// set, is called (from any thread, one at a time) with the rows done.
Image make_height_field(const ProceduralSpec& spec, int width, int height,
                        int threads = 0, const std::function<void(int, int)>& progress = {});

}  // namespace texkit
