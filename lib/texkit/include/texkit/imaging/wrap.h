// Wrap modes: what lies beyond the edge of a texture.
//
//   black    outside texels are 0 (and contribute 0 with full weight)
//   clamp    the edge texel repeats:        ... a a | a b c d | d d ...
//   periodic the texture tiles:             ... c d | a b c d | a b ...
//   mirror   the texture reflects, edge texel repeated once:
//                                           ... b a | a b c d | d c ...
//
// The words are OpenImageIO's (TextureOpt::parse_wrapmodes) and are written to
// an asset's "wrapmodes" attribute as "S,T", e.g. "periodic,clamp"; one word
// means both axes. parse_*() and to_string() round-trip.
#pragma once

#include "texkit/core/words.h"

#include <string>
#include <string_view>

namespace texkit {

enum class Wrap { Black, Clamp, Periodic, Mirror };
inline constexpr Word<Wrap> kWrapWords[] = {
    {Wrap::Black, "black"}, {Wrap::Clamp, "clamp"}, {Wrap::Periodic, "periodic"},
    {Wrap::Mirror, "mirror"}};

struct WrapModes {
    Wrap s = Wrap::Black;
    Wrap t = Wrap::Black;
    bool operator==(const WrapModes& o) const { return s == o.s && t == o.t; }
};

// Throws UsageError naming the bad word.
Wrap parse_wrap(std::string_view word);
WrapModes parse_wrapmodes(std::string_view words);  // "clamp" or "black,periodic"
const char* to_string(Wrap w);
std::string to_string(const WrapModes& w);  // always "S,T"
// The accepted words, for --help and error messages: "black, clamp, ...".
const char* wrap_words();

// floor(a / b) for b > 0: which period of n = b texels index a falls in.
inline int floor_div(int a, int b) { return a >= 0 ? a / b : -((b - 1 - a) / b); }

// Maps integer texel index i to [0, n), or returns -1 when the texel is black.
inline int wrap_index(Wrap w, int i, int n) {
    if (i >= 0 && i < n)
        return i;
    switch (w) {
    case Wrap::Black: return -1;
    case Wrap::Clamp: return i < 0 ? 0 : n - 1;
    case Wrap::Periodic: {
        if (i >= -n && i < 2 * n)  // (one period out, as filters reach: no division)
            return i < 0 ? i + n : i - n;
        int m = i % n;
        return m < 0 ? m + n : m;
    }
    case Wrap::Mirror: {
        int period = 2 * n;
        int m = i % period;
        if (m < 0)
            m += period;
        return m < n ? m : period - 1 - m;
    }
    }
    return -1;
}

}  // namespace texkit
