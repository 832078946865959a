// The procedural height fields of bumpnormal --procedural (noise.h): the
// spec's keys, defaults, printing, parsing and validation, and the fields
// evaluated over texture space.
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
// The spec: keys, defaults, printing, parsing, validation

namespace {

constexpr const char* kSubject = "--procedural";
constexpr double kMaxFrequency = 16777216.0;  // 2^24

enum class Key { Freq, Octaves, Lacunarity, Gain, Strength, Rings, Z, Seed, Periodic };

constexpr unsigned bit(ProceduralKind k) { return 1u << unsigned(k); }
constexpr unsigned kNoiseKinds = bit(ProceduralKind::Perlin) | bit(ProceduralKind::Fbm) |
                                 bit(ProceduralKind::Turbulence) |
                                 bit(ProceduralKind::Marble) | bit(ProceduralKind::Wood);
constexpr unsigned kFractalKinds = kNoiseKinds & ~bit(ProceduralKind::Perlin);
constexpr unsigned kAllKinds = kNoiseKinds | bit(ProceduralKind::Sine);

struct KeyInfo {
    Key key;
    const char* name;
    unsigned kinds;
    const char* meaning;
};

// The order is the canonical order of to_string().
constexpr KeyInfo kKeys[] = {
    {Key::Freq, "freq", kAllKinds,
     "lattice cells across [0,1] (sine: radians per texture unit)"},
    {Key::Octaves, "octaves", kFractalKinds, "number of octaves, 1..32"},
    {Key::Lacunarity, "lacunarity", kFractalKinds, "frequency ratio between octaves"},
    {Key::Gain, "gain", kFractalKinds, "amplitude ratio between octaves"},
    {Key::Strength, "strength", bit(ProceduralKind::Marble) | bit(ProceduralKind::Wood),
     "weight of the noise in the veins or rings"},
    {Key::Rings, "rings", bit(ProceduralKind::Wood), "rings per unit of distance from the axis"},
    {Key::Z, "z", kNoiseKinds, "slice of the 3-D noise, in lattice units"},
    {Key::Seed, "seed", kNoiseKinds, "permutation seed, 0..2^64-1"},
    {Key::Periodic, "periodic", kNoiseKinds,
     "1: tile over [0,1]^2 (integer freq and lacunarity)"},
};

bool uses(ProceduralKind kind, const KeyInfo& k) { return (k.kinds & bit(kind)) != 0; }

std::string number(double v) { return shortest(v); }

std::string value_of(const ProceduralSpec& s, Key k) {
    switch (k) {
    case Key::Freq: return number(s.freq);
    case Key::Octaves: return std::to_string(s.octaves);
    case Key::Lacunarity: return number(s.lacunarity);
    case Key::Gain: return number(s.gain);
    case Key::Strength: return number(s.strength);
    case Key::Rings: return number(s.rings);
    case Key::Z: return number(s.z);
    case Key::Seed: return std::to_string(s.seed);
    case Key::Periodic: return s.periodic ? "1" : "0";
    }
    return "";
}

std::string keys_of(ProceduralKind kind) {
    std::string s;
    for (const auto& k : kKeys)
        if (uses(kind, k))
            s += (s.empty() ? "" : ", ") + std::string(k.name);
    return s;
}

[[noreturn]] void fail(const std::string& what) { throw UsageError(kSubject, what); }

double parse_double(const KeyInfo& k, std::string_view v) {
    double d = 0.0;
    auto r = std::from_chars(v.data(), v.data() + v.size(), d);
    if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size())
        fail(std::string(k.name) + ": '" + std::string(v) + "' is not a number");
    if (!std::isfinite(d))
        fail(std::string(k.name) + ": '" + std::string(v) + "' is not a finite number");
    return d;
}

template <typename Int>
Int parse_integer(const KeyInfo& k, std::string_view v, const char* range) {
    Int n = 0;
    auto r = std::from_chars(v.data(), v.data() + v.size(), n);
    if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size())
        fail(std::string(k.name) + ": '" + std::string(v) + "' is not an integer " + range);
    return n;
}

void set_key(ProceduralSpec& s, const KeyInfo& k, std::string_view v) {
    switch (k.key) {
    case Key::Freq: s.freq = parse_double(k, v); break;
    case Key::Octaves: s.octaves = parse_integer<int>(k, v, "in 1..32"); break;
    case Key::Lacunarity: s.lacunarity = parse_double(k, v); break;
    case Key::Gain: s.gain = parse_double(k, v); break;
    case Key::Strength: s.strength = parse_double(k, v); break;
    case Key::Rings: s.rings = parse_double(k, v); break;
    case Key::Z: s.z = parse_double(k, v); break;
    case Key::Seed: s.seed = parse_integer<uint64_t>(k, v, "in 0..2^64-1"); break;
    case Key::Periodic:
        if (v == "1")
            s.periodic = true;
        else if (v == "0")
            s.periodic = false;
        else
            fail("periodic: '" + std::string(v) + "' is not 0 or 1");
        break;
    }
}

bool is_integer(double v) { return std::floor(v) == v; }

}  // namespace

const char* to_string(ProceduralKind k) { return word_of(kProceduralWords, k); }

const char* procedural_kind_words() {
    static const std::string words = word_list(kProceduralWords);
    return words.c_str();
}

ProceduralSpec procedural_defaults(ProceduralKind kind) {
    ProceduralSpec s;
    s.kind = kind;
    switch (kind) {
    case ProceduralKind::Wood:
        s.octaves = 1;
        s.strength = 1.0;
        break;
    case ProceduralKind::Sine: s.freq = 5.0; break;
    default: break;
    }
    return s;
}

std::string ProceduralSpec::to_string() const {
    std::string s = texkit::to_string(kind);
    for (const auto& k : kKeys)
        if (uses(kind, k))
            s += ":" + std::string(k.name) + "=" + value_of(*this, k.key);
    return s;
}

void validate_procedural(const ProceduralSpec& s) {
    const char* kind = texkit::to_string(s.kind);
    auto positive = [](const char* key, double v) {
        if (!(std::isfinite(v) && v > 0.0))
            fail(std::string(key) + " must be a number > 0 (got " + number(v) + ")");
    };
    auto finite = [](const char* key, double v) {
        if (!std::isfinite(v))
            fail(std::string(key) + " must be a finite number (got " + number(v) + ")");
    };
    const bool fractal = (kFractalKinds & bit(s.kind)) != 0;
    const bool noise = (kNoiseKinds & bit(s.kind)) != 0;
    positive("freq", s.freq);
    double finest = s.freq;
    if (fractal) {
        if (s.octaves < 1 || s.octaves > 32)
            fail("octaves must be in 1..32 (got " + std::to_string(s.octaves) + ")");
        positive("lacunarity", s.lacunarity);
        finite("gain", s.gain);
        for (int i = 1; i < s.octaves && s.lacunarity > 1.0; ++i)
            finest *= s.lacunarity;
    }
    if (s.kind == ProceduralKind::Marble || s.kind == ProceduralKind::Wood)
        finite("strength", s.strength);
    if (s.kind == ProceduralKind::Wood)
        finite("rings", s.rings);
    if (noise) {
        if (!(std::fabs(s.z) <= kMaxFrequency))
            fail("z must be a number in [-2^24, 2^24] (got " + number(s.z) + ")");
        if (finest > kMaxFrequency)
            fail(std::string("the finest octave's frequency ") +
                 (fractal ? "freq*lacunarity^(octaves-1) = " : "freq = ") + number(finest) +
                 " exceeds 2^24");
    }
    if (s.periodic) {
        if (!noise)
            fail(std::string(kind) + " does not tile: periodic is for the noise kinds");
        if (!is_integer(s.freq))
            fail("freq=" + number(s.freq) + ": periodic=1 needs an integer freq");
        if (fractal && !is_integer(s.lacunarity))
            fail("lacunarity=" + number(s.lacunarity) +
                 ": periodic=1 needs an integer lacunarity");
    }
}

ProceduralSpec parse_procedural(std::string_view text) {
    const std::string form = "KIND[:key=value]... with KIND one of " +
                             std::string(procedural_kind_words());
    std::vector<std::string_view> parts;
    for (size_t start = 0;;) {
        size_t colon = text.find(':', start);
        parts.push_back(text.substr(start, colon == std::string_view::npos
                                               ? std::string_view::npos
                                               : colon - start));
        if (colon == std::string_view::npos)
            break;
        start = colon + 1;
    }
    if (parts[0].empty())
        fail("no pattern given (use " + form + ")");

    ProceduralKind kind{};
    bool known = false;
    for (const auto& w : kProceduralWords)
        if (parts[0] == w.word) {
            kind = w.value;
            known = true;
        }
    if (!known)
        fail("unknown pattern '" + std::string(parts[0]) + "' (use " + form + ")");

    ProceduralSpec spec = procedural_defaults(kind);
    unsigned seen = 0;
    for (size_t i = 1; i < parts.size(); ++i) {
        std::string_view item = parts[i];
        size_t eq = item.find('=');
        std::string_view name = item.substr(0, eq);
        const KeyInfo* info = nullptr;
        for (const auto& k : kKeys)
            if (name == k.name && uses(kind, k))
                info = &k;
        if (!info) {
            std::string shown = name.empty() ? "(empty)" : "'" + std::string(name) + "'";
            std::vector<std::string> keys;
            for (const auto& k : kKeys)
                if (uses(kind, k))
                    keys.push_back(k.name);
            fail("unknown key " + shown + " for " + std::string(parts[0]) +
                 did_you_mean(std::string(name), keys) + " (use " + keys_of(kind) + ")");
        }
        const unsigned mask = 1u << unsigned(info->key);
        if (seen & mask)
            fail("key '" + std::string(name) + "' given twice");
        seen |= mask;
        if (eq == std::string_view::npos) {
            if (info->key != Key::Periodic)
                fail("key '" + std::string(name) + "' needs a value (" + std::string(name) +
                     "=" + value_of(spec, info->key) + ")");
            spec.periodic = true;
            continue;
        }
        set_key(spec, *info, item.substr(eq + 1));
    }
    validate_procedural(spec);
    return spec;
}

std::string procedural_help() {
    std::ostringstream h;
    h << "KIND[:key=value]...  KIND: " << procedural_kind_words() << "\n";
    for (const auto& k : kKeys) {
        // The default of the first kind that uses the key, and every
        // kind whose default differs from it.
        std::string def, others;
        for (const auto& w : kProceduralWords) {
            if (!uses(w.value, k))
                continue;
            std::string v = value_of(procedural_defaults(w.value), k.key);
            if (def.empty())
                def = v;
            else if (v != def)
                others += std::string(others.empty() ? "" : ", ") + w.word + ": " + v;
        }
        std::string kinds;
        if (k.kinds == kAllKinds)
            kinds = "all";
        else
            for (const auto& w : kProceduralWords)
                if (uses(w.value, k))
                    kinds += (kinds.empty() ? "" : " ") + std::string(w.word);
        h << "  " << k.name << "=" << def;
        if (!others.empty())
            h << " (" << others << ")";
        h << ": " << k.meaning << " [" << kinds << "]\n";
    }
    return h.str();
}

// ---------------------------------------------------------------------------
// Evaluation

ProceduralHeight::ProceduralHeight(const ProceduralSpec& spec)
    : spec_(spec), noise_(spec.seed) {
    validate_procedural(spec_);
}

float ProceduralHeight::height(float s_in, float t_in) const {
    const ProceduralSpec& p = spec_;
    const double s = s_in, t = t_in;
    if (p.kind == ProceduralKind::Sine)
        return float(std::sin(p.freq * s) / p.freq);

    const double x = p.freq * s, y = p.freq * t, z = p.z;
    const int period = p.periodic ? int(p.freq) : 0;  // validated: integral, <= 2^24
    const Fractal f{p.octaves, p.lacunarity, p.gain};
    constexpr double kTwoPi = 6.283185307179586476925286766559;
    switch (p.kind) {
    case ProceduralKind::Perlin: return float(noise_.periodic(x, y, z, period, period));
    case ProceduralKind::Fbm: return float(fbm(noise_, x, y, z, f, period, period));
    case ProceduralKind::Turbulence:
        return float(turbulence(noise_, x, y, z, f, period, period));
    case ProceduralKind::Marble:
        return float(std::sin(kTwoPi * p.freq * s +
                              p.strength * turbulence(noise_, x, y, z, f, period, period)));
    case ProceduralKind::Wood: {
        const double ds = p.periodic ? s - std::floor(s) - 0.5 : s - 0.5;
        const double dt = p.periodic ? t - std::floor(t) - 0.5 : t - 0.5;
        const double r = p.rings * std::sqrt(ds * ds + dt * dt) +
                         p.strength * fbm(noise_, x, y, z, f, period, period);
        return float(r - std::floor(r));
    }
    case ProceduralKind::Sine: break;  // handled above
    }
    return 0.0f;
}

float procedural_height(const ProceduralSpec& spec, float s, float t) {
    return ProceduralHeight(spec).height(s, t);
}

Image make_height_field(const ProceduralSpec& spec, int width, int height, int threads,
                        const std::function<void(int, int)>& progress) {
    if (width < 1 || height < 1)
        throw Error("", "a height field needs at least 1x1 texels (got " +
                            std::to_string(width) + "x" + std::to_string(height) + ")");
    const ProceduralHeight source(spec);
    Image img = Image::uninitialized(width, height, 1);
    img.channelnames = {"Y"};
    std::mutex mutex;
    int rows = 0;
    texkit::parallel_for(
        int64_t(0), int64_t(height),
        [&](int64_t y) {
            float* row = img.row(int(y));
            for (int x = 0; x < width; ++x) {
                float s, t;
                texel_to_st(x, int(y), width, height, s, t);
                row[x] = source.height(s, t);
            }
            if (progress) {
                std::lock_guard<std::mutex> lock(mutex);
                progress(++rows, height);
            }
        },
        parallel_options(threads));
    return img;
}

}  // namespace texkit
