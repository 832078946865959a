#include "texkit/core/suggest.h"

#include <algorithm>
#include <cctype>

namespace texkit {

namespace {

std::string lower(std::string s) {
    for (char& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// Optimal string alignment distance (Levenshtein plus transpositions of two
// neighbours: "sRBG" is one step from "sRGB").
size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
    for (size_t i = 0; i <= a.size(); ++i)
        d[i][0] = i;
    for (size_t j = 0; j <= b.size(); ++j)
        d[0][j] = j;
    for (size_t i = 1; i <= a.size(); ++i)
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

std::string strip_dashes(const std::string& s) {
    const size_t n = s.find_first_not_of('-');
    return n == std::string::npos ? std::string() : s.substr(n);
}

}  // namespace

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates,
                         const std::string& quote) {
    const std::string w = lower(strip_dashes(word));
    if (w.empty())
        return "";
    // A near word: at most one edit in three letters (at least one, at most three).
    const size_t limit = std::clamp<size_t>(w.size() / 3, 1, 3);
    std::vector<std::string> best, prefixed;
    size_t best_d = limit + 1;
    for (const auto& c : candidates) {
        const std::string lc = lower(strip_dashes(c));
        if (lc.empty() || c == word)
            continue;
        // A word begun ("--norm"), or a word and more ("cubemap" for "cube").
        if ((w.size() >= 2 && lc.compare(0, w.size(), w) == 0) ||
            (lc.size() >= 3 && w.compare(0, lc.size(), lc) == 0))
            prefixed.push_back(c);
        const size_t d = edit_distance(w, lc);
        if (d < best_d)
            best = {c}, best_d = d;
        else if (d == best_d && d <= limit && std::find(best.begin(), best.end(), c) == best.end())
            best.push_back(c);
    }
    if (best.empty() && prefixed.size() == 1)
        best = prefixed;
    if (best.empty() || best.size() > 2)
        return "";
    std::string s = " (did you mean " + quote + best[0] + quote;
    if (best.size() == 2)
        s += " or " + quote + best[1] + quote;
    return s + "?)";
}

}  // namespace texkit
