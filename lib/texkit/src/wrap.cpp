#include "texkit/wrap.h"

#include "texkit/error.h"

namespace texkit {

Wrap parse_wrap(std::string_view word) {
    if (word == "black")
        return Wrap::Black;
    if (word == "clamp")
        return Wrap::Clamp;
    if (word == "periodic")
        return Wrap::Periodic;
    if (word == "mirror")
        return Wrap::Mirror;
    throw UsageError("wrap mode", "unknown word '" + std::string(word) +
                                      "' (use " + wrap_words() + ")");
}

WrapModes parse_wrapmodes(std::string_view words) {
    auto comma = words.find(',');
    if (comma == std::string_view::npos) {
        Wrap w = parse_wrap(words);
        return {w, w};
    }
    return {parse_wrap(words.substr(0, comma)), parse_wrap(words.substr(comma + 1))};
}

const char* to_string(Wrap w) {
    switch (w) {
    case Wrap::Black: return "black";
    case Wrap::Clamp: return "clamp";
    case Wrap::Periodic: return "periodic";
    case Wrap::Mirror: return "mirror";
    }
    return "black";
}

std::string to_string(const WrapModes& w) {
    return std::string(to_string(w.s)) + "," + to_string(w.t);
}

const char* wrap_words() { return "black, clamp, periodic, mirror"; }

}  // namespace texkit
