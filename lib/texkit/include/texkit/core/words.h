// Enums that parse from and print to words, through one table each: the
// command line, metadata and messages all use the same words (pbrt's
// ParseWrapMode/ToString, OpenImageIO's parse_wrapmodes).
#pragma once

#include "texkit/core/error.h"

#include <string>
#include <string_view>
#include <vector>

namespace texkit {

template <typename E>
struct Word {
    E value;
    const char* word;
};

// The table's words, e.g. for CLI::IsMember.
template <typename E, size_t N>
std::vector<std::string> words_of(const Word<E> (&table)[N]) {
    std::vector<std::string> w;
    for (const auto& t : table)
        w.push_back(t.word);
    return w;
}

// "a, b, c" for messages and --help.
template <typename E, size_t N>
std::string word_list(const Word<E> (&table)[N]) {
    std::string s;
    for (const auto& t : table)
        s += (s.empty() ? "" : ", ") + std::string(t.word);
    return s;
}

// Throws UsageError(subject, ...) listing the accepted words.
template <typename E, size_t N>
E parse_word(const Word<E> (&table)[N], std::string_view word, const char* subject) {
    for (const auto& t : table)
        if (word == t.word)
            return t.value;
    throw UsageError(subject, "unknown value '" + std::string(word) + "' (use " +
                                  word_list(table) + ")");
}

template <typename E, size_t N>
const char* word_of(const Word<E> (&table)[N], E value) {
    for (const auto& t : table)
        if (t.value == value)
            return t.word;
    return table[0].word;
}

}  // namespace texkit
