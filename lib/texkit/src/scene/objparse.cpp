// The lines of one chunk of an OBJ (objparse.h): what tinyobjloader reads of
// each, held to what ObjLineCheck checks of it, or why the reference reader
// must read the file.
#include "texkit/scene/objparse.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <string_view>

namespace texkit {

namespace {

bool blank(char c) { return c == ' ' || c == '\t'; }
bool digit(char c) { return static_cast<unsigned>(c - '0') < 10u; }
bool line_end(char c) { return c == '\n' || c == '\r'; }

const char* skip_blanks(const char* p, const char* q) {
    while (p < q && blank(*p))
        ++p;
    return p;
}

const char* word_end(const char* p, const char* q) {
    while (p < q && !blank(*p))
        ++p;
    return p;
}

void unsure(ObjChunk& c, const char* why) {
    if (!c.unsure)
        c.unsure = why;
}

// The digits after a decimal point, as tinyobjloader adds them (read counts
// from 1 at the first digit).
double fraction_digits(const char*& c, const char* e, double mantissa) {
    static const double lut[] = {1.0, 0.1, 0.01, 0.001, 0.0001, 0.00001, 0.000001, 0.0000001};
    for (int read = 1; c != e && digit(*c); ++c, ++read)
        mantissa += static_cast<int>(*c - '0') * (read < 8 ? lut[read] : std::pow(10.0, -read));
    return mantissa;
}

// The exponent after 'e' or 'E' (c just past it); false where tinyobjloader
// fails the number. Over 9999 it is unsure (tinyobjloader's int would go on
// to overflow; no file needs it).
bool exponent_digits(const char*& c, const char* e, int& exponent, bool& unsure_) {
    char sign = '+';
    if (c != e && (*c == '+' || *c == '-'))
        sign = *c++;
    else if (c == e || !digit(*c))
        return false;  // (an empty exponent)
    int read = 0;
    for (; c != e && digit(*c); ++c, ++read) {
        if (exponent > 9999) {
            unsure_ = true;
            return false;
        }
        exponent = exponent * 10 + static_cast<int>(*c - '0');
    }
    exponent *= sign == '+' ? 1 : -1;
    return read > 0;
}

// tinyobjloader 2.0.0rc10's tryParseDouble, step for step: the same
// operations in the same order give the same double, and so the same float
// (std::from_chars would round some numbers to the other neighbour). [s, e)
// is one word; tinyobjloader reads the byte at e (a blank or the line's
// end) where this reads nothing. plain: the whole word was digits, with a
// sign and a point at most (ObjLineCheck's std::from_chars reads it as a
// finite number).
bool tinyobj_read(const char* s, const char* e, double& value, bool& unsure_, bool& plain) {
    plain = false;
    if (s >= e)
        return false;
    const char* c = s;
    char sign = '+';
    bool leading_dot = false;
    if (*c == '+' || *c == '-') {
        sign = *c++;
        leading_dot = c != e && *c == '.';
    } else if (*c == '.') {
        leading_dot = true;
    } else if (!digit(*c)) {
        return false;
    }
    const char* digits = c;
    double mantissa = 0.0;
    if (!leading_dot) {
        for (; c != e && digit(*c); ++c) {
            mantissa *= 10;
            mantissa += static_cast<int>(*c - '0');
        }
        if (c == digits)
            return false;
    }
    int exponent = 0;
    const bool point = c != e && *c == '.';
    if (point)
        mantissa = fraction_digits(++c, e, mantissa);
    plain = c == e && c - digits > (point ? 1 : 0) && e - s <= 40;
    if (c != e && (*c == 'e' || *c == 'E') && !exponent_digits(++c, e, exponent, unsure_))
        return false;
    value = (sign == '+' ? 1 : -1) * (exponent ? std::ldexp(mantissa * std::pow(5.0, exponent), exponent) : mantissa);
    return true;
}

}  // namespace

bool tinyobj_number(const char* s, const char* e, double& value, bool& unsure_) {
    bool plain = false;
    return tinyobj_read(s, e, value, unsure_, plain);
}

namespace {

// A word of digits with at most one '.' and a sign, up to 40 bytes: a
// finite number for std::from_chars (never out of range).
bool plain_number(const char* b, const char* e) {
    if (e - b > 40)
        return false;
    const char* c = b + (b < e && (*b == '+' || *b == '-') ? 1 : 0);
    int digits = 0, dots = 0;
    for (; c < e; ++c) {
        if (digit(*c))
            ++digits;
        else if (*c == '.' && dots == 0)
            ++dots;
        else
            return false;
    }
    return digits > 0;
}

// ObjLineCheck::numbers' reading of one word: false where it refuses it
// (not finite, or out of range; a word that is no number it skips).
bool checked_number(const char* b, const char* e) {
    const char* s = b + (*b == '+' ? 1 : 0);
    double d = 0;
    const auto r = std::from_chars(s, e, d);
    if (r.ec == std::errc::result_out_of_range)
        return false;
    return r.ec != std::errc() || std::isfinite(d);
}

// A v (kind 0), vt (1) or vn (2) line after its key: ObjLineCheck's test of
// every number of a v line, tinyobjloader's values (the first three, two or three
// words; 0 where one is missing or no number) and, for v, its colour (the
// next three, if all three are numbers).
void vertex_line(const char* p, const char* q, int kind, ObjChunk& c) {
    double value[6] = {0, 0, 0, 1, 1, 1};
    bool parsed[6] = {false, false, false, false, false, false};
    const int used = kind == 0 ? 6 : kind == 1 ? 2 : 3;
    int n = 0;
    for (p = skip_blanks(p, q); p < q; p = skip_blanks(p, q), ++n) {
        const char* e = word_end(p, q);
        bool plain = false, unsure_number = false;
        if (n < used) {
            parsed[n] = tinyobj_read(p, e, value[n], unsure_number, plain);
            if (unsure_number)
                return unsure(c, "an exponent over 9999");
        }
        if (kind == 0 && !plain && !plain_number(p, e) && !checked_number(p, e))
            return unsure(c, "a number that is not finite");
        p = e;
    }
    ++c.count[kind];
    std::vector<float>& to = kind == 0 ? c.geo.vertices : kind == 1 ? c.geo.texcoords : c.geo.normals;
    for (int k = 0; k < (kind == 1 ? 2 : 3); ++k)
        to.push_back(static_cast<float>(value[k]));
    if (kind != 0)
        return;
    c.all_colors = c.all_colors && parsed[3] && parsed[4] && parsed[5];
    if (c.all_colors)  // (tinyobjloader keeps them while every vertex has them, and drops them at the end)
        for (int k = 3; k < 6; ++k)
            c.geo.colors.push_back(static_cast<float>(value[k]));
}

// One index of a corner: a sign and 1 to 18 digits, not 0, ending at '/',
// a blank or q. False for anything else (ObjLineCheck and tinyobjloader
// read "+-1", "1x" or "" apart, or refuse them).
bool read_index(const char*& p, const char* q, int64_t& v) {
    bool negative = false;
    if (p < q && (*p == '+' || *p == '-'))
        negative = *p++ == '-';
    const char* d = p;
    int64_t x = 0;
    for (; p < q && digit(*p) && p - d < 18; ++p)
        x = x * 10 + (*p - '0');
    if (p == d || x == 0 || (p < q && *p != '/' && !blank(*p)))
        return false;
    v = negative ? -x : x;
    return true;
}

bool corner_ends(const char* p, const char* q) { return p == q || blank(*p); }

// A corner "v", "v/vt", "v//vn" or "v/vt/vn" into idx (0: none); false for
// any other form (tinyobjloader fails "1/2/" and "1/2/3/4", and reads
// "1/ 2" across the blank).
bool read_corner(const char*& p, const char* q, int64_t idx[3]) {
    idx[0] = idx[1] = idx[2] = 0;
    if (!read_index(p, q, idx[0]))
        return false;
    if (corner_ends(p, q))
        return true;
    ++p;  // the '/'
    if (p < q && *p == '/')
        return read_index(++p, q, idx[2]) && corner_ends(p, q);
    if (!read_index(p, q, idx[1]))
        return false;
    if (corner_ends(p, q))
        return true;
    ++p;
    return read_index(p, q, idx[2]) && corner_ends(p, q);
}

// An index of a face as tinyobjloader resolves it (from 0), held to
// ObjLineCheck's bounds: a positive one up to INT32_MAX (the file's count
// is checked at the end), a negative one against this chunk's count so far
// (noted, to be moved by the counts before the chunk).
bool resolve(int64_t v, int kind, size_t corner, ObjChunk& c, int32_t& out) {
    if (v > 0) {
        if (v > INT32_MAX)
            return false;
        c.max_index[kind] = std::max(c.max_index[kind], v);
        out = int32_t(v - 1);
        return true;
    }
    if (v <= INT32_MIN)
        return false;
    const int64_t r = c.count[kind] + v;
    c.min_relative[kind] = std::min(c.min_relative[kind], r);
    c.relative.push_back(3 * uint64_t(corner) + uint64_t(kind));
    out = int32_t(r);
    return true;
}

// A face line after its key: at most max_face_vertices corners; one of
// fewer than 3 is counted and left out (its indices checked all the same).
void face_line(const char* p, const char* q, const Limits& limits, ObjChunk& c) {
    int64_t corners = 0;
    const size_t first = c.geo.corners.size(), relative = c.relative.size();
    for (p = skip_blanks(p, q); p < q; p = skip_blanks(p, q), ++corners) {
        int64_t idx[3];
        if (!read_corner(p, q, idx))
            return unsure(c, "a face corner of another form than v, v/vt, v//vn or v/vt/vn");
        ObjCorner k;
        int32_t* to[3] = {&k.v, &k.vt, &k.vn};
        for (int kind = 0; kind < 3; ++kind)
            if (idx[kind] != 0 && !resolve(idx[kind], kind, c.geo.corners.size(), c, *to[kind]))
                return unsure(c, "a face index out of range");
        c.geo.corners.push_back(k);
    }
    if (corners > limits.max_face_vertices)
        return unsure(c, "a face over the limit");
    if (corners < 3) {
        c.geo.corners.resize(first);
        c.relative.resize(relative);
        ++c.geo.short_faces;
        return;
    }
    c.geo.face_sizes.push_back(uint32_t(corners));
}

// An l or p line after its key: tinyobjloader reads its corners (and fails
// one that is not a number, or 0); its count is what texkit keeps.
void element_line(const char* p, const char* q, ObjChunk& c, uint64_t& count) {
    const char* first = skip_blanks(p, q);
    if (first == q && q - p > 1)
        return unsure(c, "an l or p line of blanks");  // (tinyobjloader reads a corner at the second)
    for (p = first; p < q; p = skip_blanks(p, q)) {
        int64_t idx[3];
        if (!read_corner(p, q, idx) || std::abs(idx[0]) > INT32_MAX || std::abs(idx[1]) > INT32_MAX ||
            std::abs(idx[2]) > INT32_MAX)
            return unsure(c, "an l or p corner of another form than v, v/vt, v//vn or v/vt/vn");
    }
    ++count;
}

// [p, q) with the blanks around it dropped.
std::string trimmed(const char* p, const char* q) {
    p = skip_blanks(p, q);
    while (q > p && blank(q[-1]))
        --q;
    return std::string(p, q);
}

// One line [p, q), without its line end and not empty (nor NUL bytes).
void parse_line(const char* p, const char* q, const Limits& limits, ObjChunk& c) {
    if (q - p > limits.max_line_bytes)
        return unsure(c, "a line over the limit");
    p = skip_blanks(p, q);
    if (p == q || *p == '#')
        return;
    const char* k = word_end(p, q);
    const std::string_view key(p, size_t(k - p));
    if (key == "v" || key == "vt" || key == "vn") {
        if (k == q)  // (ObjLineCheck counts it, tinyobjloader does not)
            return unsure(c, "a v, vt or vn line of nothing");
        return vertex_line(k, q, key == "v" ? 0 : key == "vt" ? 1 : 2, c);
    }
    if (key == "f")
        return face_line(k, q, limits, c);
    if ((key == "l" || key == "p") && k < q)
        return element_line(k, q, c, key == "l" ? c.geo.polylines : c.geo.points);
    if (key == "vw")
        return unsure(c, "a 'vw' line");
    if (key.substr(0, 6) == "usemtl") {  // (tinyobjloader reads "usemtlNAME" too)
        // The name is the rest of the line, as newmtl's is: assimp's and
        // Blender's reading ("usemtl Hard Shiny Plastic White").
        c.geo.material_lines.push_back({false, trimmed(p + 6, q), c.geo.face_sizes.size()});
    } else if (key == "mtllib" && k < q) {
        c.geo.material_lines.push_back({true, trimmed(k, q), c.geo.face_sizes.size()});
    }
}

// The first c of [p, q), or q.
const char* find(const char* p, const char* q, char c) {
    const void* f = std::memchr(p, c, size_t(q - p));
    return f ? static_cast<const char*>(f) : q;
}

}  // namespace

void parse_obj_range(const char* p, const char* q, const Limits& limits, ObjChunk& chunk) {
    if (std::memchr(p, 0, size_t(q - p)))  // (a NUL byte is always in a line: a refusal)
        return unsure(chunk, "a NUL byte");
    const char* newline = find(p, q, '\n');  // the first at or after p (kept: a file of '\r' ends has none)
    while (p < q && !chunk.unsure) {
        while (p < q && line_end(*p))
            ++p;
        if (newline < p)
            newline = find(p, q, '\n');
        const char* e = find(p, newline, '\r');
        if (e > p)
            parse_line(p, e, limits, chunk);
        p = e;
    }
}

}  // namespace texkit
