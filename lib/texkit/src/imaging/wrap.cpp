#include "texkit/imaging/wrap.h"

#include "texkit/core/error.h"

namespace texkit {

Wrap parse_wrap(std::string_view word) { return parse_word(kWrapWords, word, "wrap mode"); }

WrapModes parse_wrapmodes(std::string_view words) {
    auto comma = words.find(',');
    if (comma == std::string_view::npos) {
        Wrap w = parse_wrap(words);
        return {w, w};
    }
    return {parse_wrap(words.substr(0, comma)), parse_wrap(words.substr(comma + 1))};
}

const char* to_string(Wrap w) { return word_of(kWrapWords, w); }

std::string to_string(const WrapModes& w) {
    return std::string(to_string(w.s)) + "," + to_string(w.t);
}

const char* wrap_words() {
    static const std::string words = word_list(kWrapWords);
    return words.c_str();
}

}  // namespace texkit
