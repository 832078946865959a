#include "texkit/core/error.h"
#include "texkit/imaging/noise.h"
#include "texkit/core/texspace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

using namespace texkit;

namespace {

// Fixed, non-dyadic sample coordinates in [0, 1) (not on any lattice).
std::vector<float> sample_coords(int n) {
    std::vector<float> v;
    for (int i = 0; i < n; ++i)
        v.push_back(float(std::fmod((i + 0.37) * 0.6180339887, 1.0)));
    return v;
}

// Difference of two values of a pattern that wraps at 1 (wood's fract).
double circular_diff(double a, double b) {
    double d = std::fabs(a - b);
    return std::min(d, 1.0 - d);
}

// parse_procedural(text) must throw UsageError("--procedural", ...) with a
// message that contains `needle`.
void expect_usage_error(const std::string& text, const std::string& needle) {
    try {
        parse_procedural(text);
        ADD_FAILURE() << "'" << text << "' was accepted";
    } catch (const UsageError& e) {
        EXPECT_EQ(e.subject(), "--procedural") << text;
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
            << "'" << text << "': \"" << e.what() << "\" does not mention '" << needle << "'";
    }
}

ProceduralSpec spec_of(const std::string& text) { return parse_procedural(text); }

}  // namespace

// ---------------------------------------------------------------------------
// The generator and the permutation

TEST(NoiseSplitMix64, PublishedOutputsForSeedZero) {
    // The reference splitmix64 sequence from state 0.
    SplitMix64 r(0);
    EXPECT_EQ(r.next(), 0xE220A8397B1DCDAFull);
    EXPECT_EQ(r.next(), 0x6E789E6AA1B965F4ull);
    EXPECT_EQ(r.next(), 0x06C45D188009454Full);
}

TEST(NoiseSplitMix64, BelowStaysInRangeAndCoversIt) {
    SplitMix64 r(7);
    std::set<uint64_t> seen;
    for (int i = 0; i < 2000; ++i) {
        uint64_t v = r.below(10);
        ASSERT_LT(v, 10u);
        seen.insert(v);
    }
    EXPECT_EQ(seen.size(), 10u);
    EXPECT_EQ(r.below(1), 0u);
}

TEST(NoisePermutation, IsAShuffleOfAllBytesRepeatedOnce) {
    PerlinNoise n(12345);
    const auto& p = n.permutation();
    std::set<int> values(p.begin(), p.begin() + 256);
    EXPECT_EQ(values.size(), 256u);
    for (size_t i = 0; i < 256; ++i)
        EXPECT_EQ(p[i], p[i + 256]) << i;
    int fixed = 0;  // a shuffle, not the identity
    for (size_t i = 0; i < 256; ++i)
        fixed += p[i] == i;
    EXPECT_LT(fixed, 10);
}

TEST(NoisePermutation, SameSeedSameTableDifferentSeedDifferentTable) {
    EXPECT_EQ(PerlinNoise(3).permutation(), PerlinNoise(3).permutation());
    EXPECT_NE(PerlinNoise(3).permutation(), PerlinNoise(4).permutation());
    EXPECT_EQ(PerlinNoise(3).seed(), 3u);
}

// ---------------------------------------------------------------------------
// Improved noise

TEST(NoisePerlin, ZeroAtIntegerLatticePoints) {
    for (uint64_t seed : {0ull, 1ull, 99ull}) {
        PerlinNoise n(seed);
        for (int x = -3; x <= 5; ++x)
            for (int y = -2; y <= 4; ++y)
                for (int z : {-1, 0, 2}) {
                    EXPECT_EQ(n(x, y, z), 0.0) << x << " " << y << " " << z;
                    EXPECT_EQ(n.periodic(x, y, z, 3, 5), 0.0);
                }
    }
}

TEST(NoisePerlin, NotZeroBetweenLatticePoints) {
    PerlinNoise n(1);
    int nonzero = 0;
    for (float s : sample_coords(100))
        nonzero += std::fabs(n(s * 7.0, s * 3.0 + 0.5, 0.25)) > 1e-3;
    EXPECT_GT(nonzero, 80);
}

TEST(NoisePerlin, StaysInItsRange) {
    PerlinNoise n(5);
    double lo = 0.0, hi = 0.0, sum = 0.0;
    const int count = 200000;
    for (int i = 0; i < count; ++i) {
        double x = std::fmod(i * 0.7548776662, 1.0) * 40.0 - 20.0;
        double y = std::fmod(i * 0.5698402910, 1.0) * 40.0 - 20.0;
        double z = std::fmod(i * 0.3141592653, 1.0) * 10.0;
        double v = n(x, y, z);
        ASSERT_GE(v, -1.1) << x << " " << y << " " << z;
        ASSERT_LE(v, 1.1) << x << " " << y << " " << z;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        sum += v;
    }
    EXPECT_LT(lo, -0.6);  // it does use its range
    EXPECT_GT(hi, 0.6);
    EXPECT_NEAR(sum / count, 0.0, 0.02);
}

TEST(NoisePerlin, SameSeedSameValuesDifferentSeedDifferentValues) {
    PerlinNoise a(42), b(42), c(43);
    int differ = 0, n = 0;
    for (float s : sample_coords(200)) {
        double x = s * 9.0, y = s * 5.0 + 0.3, z = 0.5;
        EXPECT_EQ(a(x, y, z), b(x, y, z));
        differ += std::fabs(a(x, y, z) - c(x, y, z)) > 1e-4;
        ++n;
    }
    EXPECT_GT(differ, n * 9 / 10);
}

TEST(NoisePerlin, IsContinuous) {
    PerlinNoise n(2);
    for (float s : sample_coords(50)) {
        double x = s * 13.0 - 4.0, y = s * 3.0;
        EXPECT_NEAR(n(x + 1e-7, y, 0.0), n(x, y, 0.0), 1e-6);
        EXPECT_NEAR(n(x, y + 1e-7, 0.0), n(x, y, 0.0), 1e-6);
    }
}

TEST(NoisePerlin, AxisSlicesFollowTheQuinticFadeAndEdgeGradients) {
    // On the x axis (y = z = 0) only the gradients' x components g0, g1 of the
    // cell's two corners matter: n = (1 - f(u)) g0 u + f(u) g1 (u - 1), with
    // f(u) = 6u^5 - 15u^4 + 10u^3 and g0, g1 in {-1, 0, 1} (edge directions).
    // g0 = n'(0) and g1 = n'(1), read by finite differences. The same holds
    // on the y and z axes.
    auto fade = [](double u) { return u * u * u * (u * (u * 6.0 - 15.0) + 10.0); };
    PerlinNoise n(4);
    int nonzero = 0;
    for (int axis = 0; axis < 3; ++axis) {
        auto along = [&](double a) {
            return n(axis == 0 ? a : 0.0, axis == 1 ? a : 0.0, axis == 2 ? a : 0.0);
        };
        for (int k = -4; k < 12; ++k) {
            const double h = 1e-7;
            const double d0 = (along(k + h) - along(k - h)) / (2 * h);
            const double d1 = (along(k + 1 + h) - along(k + 1 - h)) / (2 * h);
            const double g0 = std::round(d0), g1 = std::round(d1);
            ASSERT_NEAR(d0, g0, 1e-5) << "axis " << axis << " cell " << k;
            ASSERT_LE(std::fabs(g0), 1.0);
            nonzero += g0 != 0.0;
            for (double u : {0.125, 0.25, 0.5, 0.8}) {
                const double f = fade(u);
                EXPECT_NEAR(along(k + u), (1 - f) * g0 * u + f * g1 * (u - 1), 1e-12)
                    << "axis " << axis << " cell " << k << " u " << u;
            }
        }
    }
    EXPECT_GT(nonzero, 10);  // the slices are not all flat
}

TEST(NoisePerlin, SecondDerivativeIsContinuousAcrossCells) {
    // The point of the quintic fade: no creases in bump normals.
    PerlinNoise n(3);
    // (A smoothstep fade, 3u^2 - 2u^3, makes n'' jump by several units.)
    const double h = 1e-4;
    auto d2 = [&](double x, double y) {
        return (n(x + h, y, 0.3) - 2 * n(x, y, 0.3) + n(x - h, y, 0.3)) / (h * h);
    };
    for (int k = 1; k < 9; ++k)
        for (double y : {0.2, 1.7, 3.4})
            EXPECT_NEAR(d2(k - 1.5 * h, y), d2(k + 1.5 * h, y), 0.05) << k << " " << y;
}

TEST(NoisePerlin, UnwrappedNoiseIsPeriodicWith256) {
    PerlinNoise n(8);
    for (float s : sample_coords(20)) {
        double x = s * 11.0 - 3.0, y = s * 2.0, z = 0.75;
        EXPECT_EQ(n(x, y, z), n.periodic(x, y, z, 256, 256));
        EXPECT_EQ(n(x, y, z), n.periodic(x, y, z, 0, -1));
        EXPECT_NEAR(n(x + 256.0, y, z), n(x, y, z), 1e-12);
        EXPECT_NEAR(n(x, y - 256.0, z), n(x, y, z), 1e-12);
    }
}

TEST(NoisePerlin, NonFiniteGivesNaN) {
    PerlinNoise n;
    EXPECT_TRUE(std::isnan(n(std::nan(""), 0.5, 0.0)));
    EXPECT_TRUE(std::isnan(n(0.5, HUGE_VAL, 0.0)));
}

TEST(NoisePeriodic, TilesWithItsIntegerPeriods) {
    PerlinNoise n(11);
    int plain_differs = 0;
    for (float s : sample_coords(100)) {
        double x = s * 5.0, y = (1.0 - s) * 3.0 + 0.1, z = 0.4;
        double v = n.periodic(x, y, z, 5, 3);
        EXPECT_NEAR(n.periodic(x + 5.0, y, z, 5, 3), v, 1e-12);
        EXPECT_NEAR(n.periodic(x - 10.0, y, z, 5, 3), v, 1e-12);
        EXPECT_NEAR(n.periodic(x, y + 3.0, z, 5, 3), v, 1e-12);
        EXPECT_NEAR(n.periodic(x, y - 6.0, z, 5, 3), v, 1e-12);
        // Continuous across the seam of the tile (not just repeating).
        EXPECT_NEAR(n.periodic(5.0 - 1e-9, y, z, 5, 3), n.periodic(1e-9, y, z, 5, 3), 1e-6);
        EXPECT_NEAR(n.periodic(x, 3.0 - 1e-9, z, 5, 3), n.periodic(x, 1e-9, z, 5, 3), 1e-6);
        // Inside the first period the periodic noise is the plain noise's
        // lattice wrapped, so away from the far edge they agree.
        if (x < 4.0 && y < 2.0) {
            EXPECT_EQ(v, n(x, y, z));
        }
        plain_differs += std::fabs(n(x + 5.0, y, z) - n(x, y, z)) > 1e-3;
    }
    EXPECT_GT(plain_differs, 50);  // the plain noise does not tile at 5
}

TEST(NoiseFractal, KnownSumsOfOctaves) {
    PerlinNoise n(6);
    const Fractal one{1, 2.0, 0.5};
    const Fractal two{2, 3.0, 0.25};
    for (float s : sample_coords(30)) {
        double x = s * 6.0, y = s * 2.0 + 0.2, z = 0.3;
        EXPECT_EQ(fbm(n, x, y, z, one), n(x, y, z));
        EXPECT_EQ(turbulence(n, x, y, z, one), std::fabs(n(x, y, z)));
        EXPECT_NEAR(fbm(n, x, y, z, two), n(x, y, z) + 0.25 * n(3 * x, 3 * y, 3 * z), 1e-12);
        EXPECT_NEAR(turbulence(n, x, y, z, two),
                    std::fabs(n(x, y, z)) + 0.25 * std::fabs(n(3 * x, 3 * y, 3 * z)), 1e-12);
        EXPECT_GE(turbulence(n, x, y, z, Fractal{}), 0.0);
    }
}

TEST(NoiseFractal, PeriodicOctavesTile) {
    PerlinNoise n(9);
    const Fractal f{5, 2.0, 0.5};
    for (float s : sample_coords(40)) {
        double x = s * 3.0, y = s * 3.0 + 0.7;
        EXPECT_NEAR(fbm(n, x + 3.0, y, 0.0, f, 3, 3), fbm(n, x, y, 0.0, f, 3, 3), 1e-12);
        EXPECT_NEAR(turbulence(n, x, y + 3.0, 0.0, f, 3, 3),
                    turbulence(n, x, y, 0.0, f, 3, 3), 1e-12);
    }
}

// ---------------------------------------------------------------------------
// Patterns in texture space

TEST(NoisePattern, PeriodicPatternsTileOverTheUnitSquare) {
    const char* specs[] = {
        "perlin:freq=8:seed=3:periodic=1",
        "fbm:freq=4:octaves=6:lacunarity=2:gain=0.5:seed=1:periodic=1",
        "turbulence:freq=3:octaves=4:lacunarity=3:seed=2:periodic=1",
        "marble:freq=4:strength=5:seed=4:periodic=1",
        "wood:rings=12:freq=2:octaves=3:seed=5:periodic=1",
        "perlin:freq=5:z=0.3:periodic=1",
    };
    const auto coords = sample_coords(60);
    for (const char* text : specs) {
        const ProceduralSpec spec = spec_of(text);
        const bool wood = spec.kind == ProceduralKind::Wood;
        const ProceduralHeight h(spec);
        auto diff = [wood](double a, double b) {
            return wood ? circular_diff(a, b) : std::fabs(a - b);
        };
        for (size_t i = 0; i < coords.size(); ++i) {
            const float s = coords[i], t = coords[(i * 7 + 3) % coords.size()];
            const double v = h.height(s, t);
            const double vs = h.height(s + 1.0f, t), vt = h.height(s, t + 1.0f);
            const double vm = h.height(s - 1.0f, t - 1.0f);
            // Across the seams the pattern goes on smoothly: a step of 2^-19
            // changes these patterns by less than 3e-4; a seam jumps by ~0.5.
            const float e = 1.0f / 1048576.0f;
            const double ds = diff(h.height(1.0f - e, t), h.height(e, t));
            const double dt = diff(h.height(s, 1.0f - e), h.height(s, e));
            EXPECT_LT(ds, 0.02) << text << " s seam at t=" << t;
            EXPECT_LT(dt, 0.02) << text << " t seam at s=" << s;
            if (wood) {
                EXPECT_LT(circular_diff(vs, v), 1e-5) << text << " s=" << s << " t=" << t;
                EXPECT_LT(circular_diff(vt, v), 1e-5) << text << " s=" << s << " t=" << t;
                EXPECT_LT(circular_diff(vm, v), 1e-5) << text << " s=" << s << " t=" << t;
            } else {
                EXPECT_NEAR(vs, v, 1e-5) << text << " s=" << s << " t=" << t;
                EXPECT_NEAR(vt, v, 1e-5) << text << " s=" << s << " t=" << t;
                EXPECT_NEAR(vm, v, 1e-5) << text << " s=" << s << " t=" << t;
            }
        }
    }
}

TEST(NoisePattern, NonPeriodicPatternsDoNotTile) {
    // The same specs without periodic=1: the tiling test above would fail.
    const char* specs[] = {"perlin:freq=8:seed=3", "fbm:freq=4:seed=1",
                           "turbulence:freq=3:seed=2", "marble:freq=4:seed=4",
                           "wood:freq=2:octaves=3:seed=5"};
    for (const char* text : specs) {
        const ProceduralHeight h(spec_of(text));
        int differ = 0;
        for (float s : sample_coords(40))
            differ += circular_diff(h.height(s + 1.0f, 0.3f), h.height(s, 0.3f)) > 1e-3;
        EXPECT_GT(differ, 20) << text;
    }
}

TEST(NoisePattern, PeriodicHeightFieldEdgesContinueEachOther) {
    // The texel beyond the right edge (s = 1 + 0.5/W) is the first column,
    // the one beyond the left edge (s = -0.5/W) the last; the same for rows.
    const char* specs[] = {"perlin:freq=4:periodic=1", "fbm:freq=2:octaves=5:periodic=1",
                           "turbulence:freq=4:periodic=1", "marble:freq=2:periodic=1",
                           "wood:freq=2:periodic=1"};
    const int W = 24, H = 20;
    for (const char* text : specs) {
        const ProceduralSpec spec = spec_of(text);
        const bool wood = spec.kind == ProceduralKind::Wood;
        const Image img = make_height_field(spec, W, H, 1);
        auto diff = [wood](double a, double b) {
            return wood ? circular_diff(a, b) : std::fabs(a - b);
        };
        for (int y = 0; y < H; ++y) {
            float s, t;
            texel_to_st(0, y, W, H, s, t);
            EXPECT_LT(diff(procedural_height(spec, 1.0f + 0.5f / W, t), img.at(0, y)[0]), 1e-5)
                << text << " row " << y;
            EXPECT_LT(diff(procedural_height(spec, -0.5f / W, t), img.at(W - 1, y)[0]), 1e-5)
                << text << " row " << y;
        }
        for (int x = 0; x < W; ++x) {
            float s, t;
            texel_to_st(x, 0, W, H, s, t);
            // Row H-1 is the bottom (t = 0.5/H); above the top row it recurs.
            EXPECT_LT(diff(procedural_height(spec, s, 1.0f + 0.5f / H), img.at(x, H - 1)[0]),
                      1e-5)
                << text << " column " << x;
            EXPECT_LT(diff(procedural_height(spec, s, -0.5f / H), img.at(x, 0)[0]), 1e-5)
                << text << " column " << x;
        }
    }
}

TEST(NoisePattern, SineIsExercise12_3) {
    const ProceduralSpec spec = spec_of("sine");
    for (float s : {0.0f, 0.1f, 0.25f, 0.5f, 0.77f, 1.0f, 2.0f, -0.3f})
        for (float t : {0.0f, 0.5f, 1.0f})
            EXPECT_EQ(procedural_height(spec, s, t), float(std::sin(5.0 * double(s)) / 5.0))
                << s << " " << t;
    // The exercise maps r(1,1) to (s, t) = (2, 1): b = sin(10)/5.
    EXPECT_NEAR(procedural_height(spec, 2.0f, 1.0f), -0.10880422217787396, 1e-7);
    EXPECT_EQ(procedural_height(spec, 0.0f, 0.3f), 0.0f);
    // freq generalises it: sin(f s)/f.
    EXPECT_EQ(procedural_height(spec_of("sine:freq=3"), 0.4f, 0.0f),
              float(std::sin(3.0 * double(0.4f)) / 3.0));
}

TEST(NoisePattern, RangesOfThePatterns) {
    const auto coords = sample_coords(300);
    auto range = [&](const char* text, float& lo, float& hi) {
        const ProceduralHeight h(spec_of(text));
        lo = 1e30f;
        hi = -1e30f;
        for (size_t i = 0; i < coords.size(); ++i) {
            float v = h.height(coords[i], coords[(i * 13 + 5) % coords.size()]);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    };
    float lo, hi;
    range("turbulence", lo, hi);
    EXPECT_GE(lo, 0.0f);
    EXPECT_LT(hi, 2.0f);
    range("marble", lo, hi);
    EXPECT_GE(lo, -1.0f);
    EXPECT_LE(hi, 1.0f);
    EXPECT_LT(lo, -0.9f);
    EXPECT_GT(hi, 0.9f);
    range("wood", lo, hi);
    EXPECT_GE(lo, 0.0f);
    EXPECT_LE(hi, 1.0f);
    EXPECT_LT(lo, 0.1f);
    EXPECT_GT(hi, 0.9f);
}

TEST(NoisePattern, WoodRingsCircleTheCentre) {
    // strength=0 leaves the bare rings: fract(rings * distance from (0.5, 0.5)).
    const ProceduralSpec spec = spec_of("wood:rings=10:strength=0");
    EXPECT_NEAR(procedural_height(spec, 0.5f, 0.5f), 0.0f, 1e-6);
    EXPECT_NEAR(procedural_height(spec, 0.5f + 0.025f, 0.5f), 0.25f, 1e-5);
    EXPECT_NEAR(procedural_height(spec, 0.5f, 0.5f - 0.075f), 0.75f, 1e-5);
    EXPECT_NEAR(procedural_height(spec, 0.5f + 0.03f, 0.5f + 0.04f), 0.5f, 1e-5);  // r = 0.05
}

TEST(NoisePattern, MarbleWithoutNoiseIsStripesAcrossS) {
    const ProceduralSpec spec = spec_of("marble:freq=3:strength=0");
    for (float s : {0.05f, 0.3f, 0.61f})
        for (float t : {0.1f, 0.9f})
            EXPECT_NEAR(procedural_height(spec, s, t),
                        std::sin(2.0 * 3.14159265358979323846 * 3.0 * s), 1e-6);
}

TEST(NoisePattern, PerlinPatternIsNoiseAtFreqTimesST) {
    const ProceduralSpec spec = spec_of("perlin:freq=8:seed=3:z=0.5");
    const PerlinNoise n(3);
    for (float s : sample_coords(20))
        EXPECT_EQ(procedural_height(spec, s, 1.0f - s),
                  float(n(8.0 * double(s), 8.0 * double(1.0f - s), 0.5)));
}

// ---------------------------------------------------------------------------
// Height fields

TEST(NoiseHeightField, TexelCentresInMemoryOrder) {
    const ProceduralSpec spec = spec_of("fbm:freq=3:seed=7");
    const int W = 10, H = 7;
    const Image img = make_height_field(spec, W, H, 1);
    ASSERT_EQ(img.width, W);
    ASSERT_EQ(img.height, H);
    ASSERT_EQ(img.nchannels, 1);
    ASSERT_EQ(img.channelnames, std::vector<std::string>{"Y"});
    EXPECT_EQ(img.alpha_channel, -1);
    // Row 0 is the top: t = 1 - 0.5/H (near, not equal: texel_to_st rounds
    // its own way).
    EXPECT_NEAR(img.at(0, 0)[0], procedural_height(spec, 0.5f / W, 1.0f - 0.5f / H), 1e-5);
    EXPECT_NEAR(img.at(W - 1, H - 1)[0], procedural_height(spec, 1.0f - 0.5f / W, 0.5f / H),
                1e-5);
    EXPECT_GT(std::fabs(img.at(0, 0)[0] - img.at(0, H - 1)[0]), 1e-3);  // not symmetric
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            float s, t;
            texel_to_st(x, y, W, H, s, t);
            EXPECT_EQ(img.at(x, y)[0], procedural_height(spec, s, t)) << x << " " << y;
        }
}

TEST(NoiseHeightField, SameWhateverTheThreadCount) {
    for (const char* text : {"fbm:freq=4:octaves=6:seed=1", "wood:periodic=1", "sine"}) {
        const ProceduralSpec spec = spec_of(text);
        const Image a = make_height_field(spec, 67, 45, 1);
        const Image b = make_height_field(spec, 67, 45, 2);
        const Image c = make_height_field(spec, 67, 45, 0);
        ASSERT_EQ(a.pixels.size(), b.pixels.size());
        EXPECT_TRUE(std::equal(a.pixels.begin(), a.pixels.end(), b.pixels.begin())) << text;
        EXPECT_TRUE(std::equal(a.pixels.begin(), a.pixels.end(), c.pixels.begin())) << text;
    }
}

TEST(NoiseHeightField, RejectsBadSpecAndSize) {
    ProceduralSpec spec;
    spec.periodic = true;
    spec.freq = 2.5;
    EXPECT_THROW(make_height_field(spec, 4, 4), UsageError);
    EXPECT_THROW(ProceduralHeight{spec}, UsageError);
    EXPECT_THROW(make_height_field(ProceduralSpec{}, 0, 4), Error);
    EXPECT_THROW(make_height_field(ProceduralSpec{}, 4, -1), Error);
}

// ---------------------------------------------------------------------------
// The spec

TEST(NoiseSpec, DefaultsPerKind) {
    const ProceduralSpec p = spec_of("perlin");
    EXPECT_EQ(p.kind, ProceduralKind::Perlin);
    EXPECT_EQ(p.freq, 4.0);
    EXPECT_EQ(p.seed, 0u);
    EXPECT_EQ(p.z, 0.0);
    EXPECT_FALSE(p.periodic);
    EXPECT_EQ(p, ProceduralSpec{});
    const ProceduralSpec f = spec_of("fbm");
    EXPECT_EQ(f.octaves, 6);
    EXPECT_EQ(f.lacunarity, 2.0);
    EXPECT_EQ(f.gain, 0.5);
    EXPECT_EQ(spec_of("marble").strength, 5.0);
    const ProceduralSpec w = spec_of("wood");
    EXPECT_EQ(w.rings, 12.0);
    EXPECT_EQ(w.octaves, 1);
    EXPECT_EQ(w.strength, 1.0);
    EXPECT_EQ(spec_of("sine").freq, 5.0);
    EXPECT_EQ(spec_of("sine"), procedural_defaults(ProceduralKind::Sine));
}

TEST(NoiseSpec, ParsesKeys) {
    const ProceduralSpec s =
        spec_of("fbm:freq=4:octaves=5:lacunarity=3:gain=0.25:seed=18446744073709551615:z=-1.5");
    EXPECT_EQ(s.kind, ProceduralKind::Fbm);
    EXPECT_EQ(s.octaves, 5);
    EXPECT_EQ(s.lacunarity, 3.0);
    EXPECT_EQ(s.gain, 0.25);
    EXPECT_EQ(s.seed, 18446744073709551615ull);
    EXPECT_EQ(s.z, -1.5);
    EXPECT_TRUE(spec_of("perlin:periodic").periodic);
    EXPECT_TRUE(spec_of("perlin:periodic=1").periodic);
    EXPECT_FALSE(spec_of("perlin:periodic=0").periodic);
    EXPECT_EQ(spec_of("perlin:freq=2e1").freq, 20.0);
}

TEST(NoiseSpec, CanonicalForm) {
    EXPECT_EQ(spec_of("fbm:freq=4:octaves=6:lacunarity=2:gain=0.5:seed=1").to_string(),
              "fbm:freq=4:octaves=6:lacunarity=2:gain=0.5:z=0:seed=1:periodic=0");
    EXPECT_EQ(spec_of("perlin:seed=3:freq=8").to_string(), "perlin:freq=8:z=0:seed=3:periodic=0");
    EXPECT_EQ(spec_of("wood:rings=12").to_string(),
              "wood:freq=4:octaves=1:lacunarity=2:gain=0.5:strength=1:rings=12:z=0:seed=0:"
              "periodic=0");
    EXPECT_EQ(spec_of("sine").to_string(), "sine:freq=5");
    EXPECT_EQ(spec_of("marble:freq=0.1").to_string(),
              "marble:freq=0.1:octaves=6:lacunarity=2:gain=0.5:strength=5:z=0:seed=0:"
              "periodic=0");
}

TEST(NoiseSpec, RoundTrips) {
    for (const char* text :
         {"perlin", "perlin:freq=8:seed=3", "fbm:freq=4:octaves=6:lacunarity=2:gain=0.5:seed=1",
          "turbulence:freq=0.3:octaves=3:gain=0.7:z=0.1", "marble:freq=4:strength=5:periodic=1",
          "wood:rings=12:strength=0.3333333333333333:seed=77", "sine", "sine:freq=2.5",
          "fbm:freq=3:lacunarity=3:periodic"}) {
        const ProceduralSpec a = spec_of(text);
        const ProceduralSpec b = spec_of(a.to_string());
        EXPECT_EQ(a, b) << text;
        EXPECT_EQ(a.to_string(), b.to_string()) << text;
        EXPECT_EQ(a.freq, b.freq) << text;
        EXPECT_EQ(a.strength, b.strength) << text;
    }
    EXPECT_NE(spec_of("perlin:seed=1"), spec_of("perlin:seed=2"));
    EXPECT_NE(spec_of("perlin"), spec_of("fbm"));
}

TEST(NoiseSpec, UnknownKind) {
    expect_usage_error("simplex:freq=2", "unknown pattern 'simplex'");
    expect_usage_error("simplex", "perlin, fbm, turbulence, marble, wood, sine");
    expect_usage_error("", "no pattern");
    expect_usage_error(":freq=2", "no pattern");
    expect_usage_error("Perlin", "unknown pattern");
}

TEST(NoiseSpec, UnknownKey) {
    expect_usage_error("fbm:colour=1", "unknown key 'colour' for fbm");
    expect_usage_error("fbm:colour=1", "freq, octaves, lacunarity, gain, z, seed, periodic");
    expect_usage_error("perlin:octaves=3",
                       "unknown key 'octaves' for perlin (use freq, z, seed, periodic)");
    expect_usage_error("sine:seed=1", "unknown key 'seed' for sine (use freq)");
    expect_usage_error("sine:periodic=1", "unknown key 'periodic'");
    expect_usage_error("perlin::freq=2", "unknown key (empty)");
    expect_usage_error("perlin:", "unknown key (empty)");
    expect_usage_error("perlin:freq=2:freq=3", "'freq' given twice");
    expect_usage_error("perlin:freq", "'freq' needs a value");
}

TEST(NoiseSpec, BadNumbers) {
    expect_usage_error("perlin:freq=abc", "freq: 'abc' is not a number");
    expect_usage_error("perlin:freq=4x", "freq: '4x' is not a number");
    expect_usage_error("perlin:freq=", "freq: '' is not a number");
    expect_usage_error("perlin:freq= 4", "is not a number");
    expect_usage_error("perlin:freq=inf", "not a finite number");
    expect_usage_error("perlin:freq=nan", "not a finite number");
    expect_usage_error("perlin:freq=1e999", "is not a number");
    expect_usage_error("perlin:seed=-1", "seed: '-1' is not an integer");
    expect_usage_error("perlin:seed=1.5", "seed: '1.5' is not an integer");
    expect_usage_error("perlin:seed=18446744073709551616", "is not an integer");
    expect_usage_error("fbm:octaves=2.5", "octaves: '2.5' is not an integer");
    expect_usage_error("perlin:periodic=2", "periodic: '2' is not 0 or 1");
    expect_usage_error("perlin:periodic=yes", "periodic");
}

TEST(NoiseSpec, OutOfRange) {
    expect_usage_error("perlin:freq=0", "freq must be a number > 0");
    expect_usage_error("sine:freq=-5", "freq must be a number > 0");
    expect_usage_error("fbm:octaves=0", "octaves must be in 1..32");
    expect_usage_error("fbm:octaves=33", "octaves must be in 1..32");
    expect_usage_error("fbm:lacunarity=0", "lacunarity must be a number > 0");
    expect_usage_error("perlin:z=1e9", "z must be");
    expect_usage_error("fbm:freq=1024:octaves=32", "exceeds 2^24");
    expect_usage_error("perlin:freq=1e8", "exceeds 2^24");
}

TEST(NoiseSpec, PeriodicNeedsIntegers) {
    expect_usage_error("perlin:freq=2.5:periodic=1", "freq=2.5: periodic=1 needs an integer freq");
    expect_usage_error("marble:freq=4.5:periodic", "needs an integer freq");
    expect_usage_error("fbm:freq=4:lacunarity=2.5:periodic=1",
                       "lacunarity=2.5: periodic=1 needs an integer lacunarity");
    // Without periodic the same values are fine, and integers are fine with it.
    EXPECT_NO_THROW(spec_of("perlin:freq=2.5"));
    EXPECT_NO_THROW(spec_of("fbm:freq=4:lacunarity=2.5"));
    EXPECT_NO_THROW(spec_of("fbm:freq=4:lacunarity=3:periodic=1"));
    // A hand-made periodic sine is refused too.
    ProceduralSpec sine = procedural_defaults(ProceduralKind::Sine);
    sine.periodic = true;
    EXPECT_THROW(validate_procedural(sine), UsageError);
}

TEST(NoiseSpec, HelpComesFromTheTables) {
    const std::string h = procedural_help();
    EXPECT_NE(h.find("perlin, fbm, turbulence, marble, wood, sine"), std::string::npos) << h;
    EXPECT_NE(h.find("freq=4 (sine: 5)"), std::string::npos) << h;
    EXPECT_NE(h.find("octaves=6 (wood: 1)"), std::string::npos) << h;
    EXPECT_NE(h.find("strength=5 (wood: 1)"), std::string::npos) << h;
    EXPECT_NE(h.find("rings=12"), std::string::npos) << h;
    EXPECT_EQ(std::string(procedural_kind_words()), "perlin, fbm, turbulence, marble, wood, sine");
    EXPECT_EQ(std::string(to_string(ProceduralKind::Turbulence)), "turbulence");
}
