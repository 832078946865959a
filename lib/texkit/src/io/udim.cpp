#include "texkit/io/udim.h"

#include "texkit/core/error.h"

#include <algorithm>
#include <filesystem>
#include <regex>

namespace texkit {

namespace {

enum class Token { Udim, UvTile, UpperU, UpperV, LowerU, LowerV };

struct TokenWord {
    Token token;
    std::string_view word;
};
constexpr TokenWord kTokens[] = {{Token::Udim, "<UDIM>"},   {Token::Udim, "%(UDIM)d"},
                                 {Token::UvTile, "<UVTILE>"}, {Token::UpperU, "<U>"},
                                 {Token::UpperV, "<V>"},     {Token::LowerU, "<u>"},
                                 {Token::LowerV, "<v>"}};

// The pattern as literal text and tokens, in order.
struct Part {
    bool token = false;
    Token kind = Token::Udim;
    std::string text;
};

std::vector<Part> split(std::string_view s) {
    std::vector<Part> parts;
    std::string lit;
    for (size_t i = 0; i < s.size();) {
        const TokenWord* hit = nullptr;
        for (const TokenWord& t : kTokens)
            if (s.substr(i, t.word.size()) == t.word)
                hit = &t;
        if (!hit) {
            lit += s[i++];
            continue;
        }
        if (!lit.empty())
            parts.push_back({false, Token::Udim, lit}), lit.clear();
        parts.push_back({true, hit->token, ""});
        i += hit->word.size();
    }
    if (!lit.empty())
        parts.push_back({false, Token::Udim, lit});
    return parts;
}

bool names_udim(std::string_view pattern) {
    for (const Part& p : split(pattern))
        if (p.token && p.kind == Token::Udim)
            return true;
    return false;
}

std::string regex_escape(const std::string& s) {
    static const std::string special = R"(\^$.|?*+()[]{})";
    std::string out;
    for (char c : s) {
        if (special.find(c) != std::string::npos)
            out += '\\';
        out += c;
    }
    return out;
}

}  // namespace

bool is_udim_pattern(std::string_view name) {
    for (const Part& p : split(name))
        if (p.token)
            return true;
    return false;
}

void check_udim_pattern(const std::string& pattern, const std::string& subject) {
    namespace fs = std::filesystem;
    if (is_udim_pattern(fs::path(pattern).parent_path().string()))
        throw UsageError(subject, pattern + ": the tile token belongs in the file name, not in a folder");
    bool u = false, v = false;
    for (const Part& p : split(pattern)) {
        if (!p.token)
            continue;
        u = u || p.kind == Token::Udim || p.kind == Token::UvTile || p.kind == Token::UpperU || p.kind == Token::LowerU;
        v = v || p.kind == Token::Udim || p.kind == Token::UvTile || p.kind == Token::UpperV || p.kind == Token::LowerV;
    }
    if (!u || !v)
        throw UsageError(subject, pattern + ": names the tiles' " + (u ? "u" : "v") + " but not their " +
                                      (u ? "v" : "u") + ": add " + (u ? "<V>" : "<U>") + ", or use <UDIM> or <UVTILE>");
}

std::string udim_tile_path(std::string_view pattern, int u, int v) {
    std::string out;
    for (const Part& p : split(pattern)) {
        if (!p.token) {
            out += p.text;
            continue;
        }
        switch (p.kind) {
        case Token::Udim:
            if (u < 0 || u > 9 || v < 0)
                throw UsageError(std::string(pattern), "tile u" + std::to_string(u + 1) + "_v" +
                                 std::to_string(v + 1) +
                                 " has no UDIM number (a UDIM row holds ten tiles, u 0 to 9); "
                                 "name the set with <UVTILE> instead");
            out += std::to_string(1001 + u + 10 * v);
            break;
        case Token::UvTile: out += "u" + std::to_string(u + 1) + "_v" + std::to_string(v + 1); break;
        case Token::UpperU: out += std::to_string(u + 1); break;
        case Token::UpperV: out += std::to_string(v + 1); break;
        case Token::LowerU: out += std::to_string(u); break;
        case Token::LowerV: out += std::to_string(v); break;
        }
    }
    return out;
}

std::string udim_tile_name(std::string_view pattern, int u, int v) {
    if (names_udim(pattern))
        return std::to_string(1001 + u + 10 * v);
    return "u" + std::to_string(u + 1) + "_v" + std::to_string(v + 1);
}

std::vector<UdimTile> find_udim_tiles(const std::string& pattern) {
    namespace fs = std::filesystem;
    const fs::path p(pattern);
    const std::string dir = p.parent_path().string(), name = p.filename().string();
    check_udim_pattern(pattern, "");  // (its message names the pattern, as the others here)
    // The file name as a regular expression: a group of digits a token.
    std::string re;
    std::vector<Token> groups;
    for (const Part& part : split(name)) {
        if (!part.token) {
            re += regex_escape(part.text);
            continue;
        }
        if (part.kind == Token::UvTile) {
            re += "u([0-9]+)_v([0-9]+)";
            groups.push_back(Token::UpperU), groups.push_back(Token::UpperV);
        } else {
            re += part.kind == Token::Udim ? "([0-9]{4,5})" : "([0-9]+)";
            groups.push_back(part.kind);
        }
    }
    const std::regex matcher(re);
    std::vector<UdimTile> tiles;
    std::error_code ec;
    const fs::path folder = dir.empty() ? fs::path(".") : fs::path(dir);
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
        const std::string file = e.path().filename().string();
        std::smatch m;
        if (!std::regex_match(file, m, matcher))
            continue;
        int u = -1, v = -1;
        bool ok = true;
        for (size_t g = 0; g < groups.size(); ++g) {
            const int n = std::stoi(m[g + 1].str());
            int tu = -1, tv = -1;
            switch (groups[g]) {
            case Token::Udim:
                if (n < 1001)
                    ok = false;
                tu = (n - 1001) % 10, tv = (n - 1001) / 10;
                break;
            case Token::UpperU: tu = n - 1; break;
            case Token::UpperV: tv = n - 1; break;
            case Token::LowerU: tu = n; break;
            case Token::LowerV: tv = n; break;
            case Token::UvTile: break;
            }
            // Every token names the same tile (a pattern may hold two).
            if (tu >= 0)
                ok = ok && (u < 0 || u == tu), u = tu;
            if (tv >= 0)
                ok = ok && (v < 0 || v == tv), v = tv;
        }
        if (!ok || u < 0 || v < 0)
            continue;
        // The name the pattern gives the tile: 1012, not 01012.
        const std::string path = udim_tile_path(pattern, u, v);
        if (fs::path(path).filename() != file)
            continue;
        tiles.push_back({u, v, path});
    }
    if (ec)
        throw Error(pattern, "cannot list the folder " + folder.string() + ": " + ec.message());
    if (tiles.empty())
        throw Error(pattern, "no tile of this UDIM set exists (looked in " + folder.string() +
                                 " for files named like " + udim_tile_path(pattern, 0, 0) + ")");
    std::sort(tiles.begin(), tiles.end(),
              [](const UdimTile& a, const UdimTile& b) { return a.v != b.v ? a.v < b.v : a.u < b.u; });
    return tiles;
}

}  // namespace texkit
