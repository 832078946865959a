// What texkit checks of an OBJ itself (issue 12): tinyobjloader parses
// indices as wrapping ints and only warns about those out of range, and
// takes "nan" for a number (and splits a polygon in quadratic time:
// objtriangulate.cpp).
#include "texkit/scene/obj.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace texkit {

namespace {

bool blank(char c) { return c == ' ' || c == '\t'; }

// The next word of [p, q) (p moved past it), empty at the end.
std::string_view next_word(const char*& p, const char* q) {
    while (p < q && blank(*p))
        ++p;
    const char* b = p;
    while (p < q && !blank(*p))
        ++p;
    return std::string_view(b, size_t(p - b));
}

const char* const kKinds[3] = {"vertex", "texture coordinate", "normal"};

}  // namespace

ObjLineCheck::ObjLineCheck(const Limits& limits) : limits_(limits) {}

std::string ObjLineCheck::check(const char* p, const char* q, uint64_t line) {
    const std::string at = "line " + std::to_string(line) + ": ";
    if (int64_t(q - p) > limits_.max_line_bytes)
        return at + "is longer than the limit of " + std::to_string(limits_.max_line_bytes >> 20) +
               " MiB a line (raise it with --limit line-mib=N)";
    if (std::memchr(p, 0, size_t(q - p))) {
        const unsigned char* u = reinterpret_cast<const unsigned char*>(p);
        if (line == 1 && q - p >= 2 && ((u[0] == 0xFE && u[1] == 0xFF) || (u[0] == 0xFF && u[1] == 0xFE)))
            return "is UTF-16 text (it begins with a byte-order mark), and an OBJ is read as UTF-8: convert it "
                   "first (iconv -f UTF-16 -t UTF-8 IN.obj > OUT.obj)";
        return at + "holds a NUL byte (is it an OBJ file?)";
    }
    const std::string_view key = next_word(p, q);
    std::string problem;
    if (key == "v" || key == "vn" || key == "vt") {
        const int kind = key == "v" ? 0 : key == "vt" ? 1 : 2;
        ++count_[kind];
        problem = numbers(p, q, kind);
    } else if (key == "f") {
        problem = face(p, q, line);
    }
    return problem.empty() ? problem : at + problem;
}

// The numbers of a v line must be finite (a vt or vn line's need not: their
// corners take (0, 0) or the face's normal, as those of a zero normal do;
// objrepair.cpp).
std::string ObjLineCheck::numbers(const char* p, const char* q, int kind) {
    for (std::string_view w = next_word(p, q); !w.empty(); w = next_word(p, q)) {
        const char* b = w.data() + (w[0] == '+' ? 1 : 0);
        double d = 0;
        const auto r = std::from_chars(b, w.data() + w.size(), d);
        if (r.ec == std::errc::result_out_of_range)
            d = HUGE_VAL;
        else if (r.ec != std::errc())
            continue;  // (tinyobjloader's reading: not a number, 0)
        if (kind == 0 && !std::isfinite(d))
            return std::string("a ") + kKinds[kind] + " with '" + std::string(w) + "', not a finite number";
    }
    return "";
}

// A face: up to max_face_vertices corners, every index a 64-bit number
// that is not 0, negative ones not before the first element defined so
// far; positive ones are checked against the counts at the end. One of
// fewer than 3 corners is counted (tinyobjloader drops it).
std::string ObjLineCheck::face(const char* p, const char* q, uint64_t line) {
    int64_t corners = 0;
    for (std::string_view w = next_word(p, q); !w.empty(); w = next_word(p, q), ++corners) {
        size_t from = 0;
        for (int kind = 0; kind < 3 && from <= w.size(); ++kind) {
            const size_t slash = std::min(w.find('/', from), w.size());
            const std::string_view part = w.substr(from, slash - from);
            from = slash + 1;
            if (part.empty())
                continue;
            const std::string problem = index(part, kind, line);
            if (!problem.empty())
                return problem;
        }
    }
    if (corners < 3) {
        ++short_faces_;
        return "";
    }
    if (corners > limits_.max_face_vertices)
        return "a face of " + std::to_string(corners) + " vertices, over the limit of " +
               std::to_string(limits_.max_face_vertices) + " (raise it with --limit face-vertices=N)";
    if (corners >= 256)
        big_faces_.emplace_back(faces_, uint32_t(corners));
    ++faces_;
    return "";
}

std::string ObjLineCheck::index(std::string_view part, int kind, uint64_t line) {
    int64_t v = 0;
    const char* b = part.data() + (part[0] == '+' ? 1 : 0);
    const auto r = std::from_chars(b, part.data() + part.size(), v);
    const std::string text(part);
    if (r.ec == std::errc::result_out_of_range)
        return "the " + std::string(kKinds[kind]) + " index " + text + " is out of range (over 64 bits)";
    if (r.ec != std::errc() || r.ptr != part.data() + part.size())
        return "'" + text + "' is not a " + kKinds[kind] + " index";
    if (v == 0)
        return "a " + std::string(kKinds[kind]) + " index of 0 (OBJ counts from 1)";
    if (v < 0 && v < -count_[kind])
        return "the " + std::string(kKinds[kind]) + " index " + text + " refers back before the first (" +
               std::to_string(count_[kind]) + " defined so far)";
    if (v > int64_t(INT32_MAX))
        return "the " + std::string(kKinds[kind]) + " index " + text + " is out of range (" +
               std::to_string(count_[kind]) + " defined so far)";
    if (v > max_[kind]) {
        max_[kind] = v;
        max_line_[kind] = line;
    }
    return "";
}

std::string ObjLineCheck::at_end() const {
    for (int kind = 0; kind < 3; ++kind)
        if (max_[kind] > count_[kind])
            return "line " + std::to_string(max_line_[kind]) + ": the " + kKinds[kind] + " index " +
                   std::to_string(max_[kind]) + " refers to nothing: the file defines " +
                   std::to_string(count_[kind]);
    return "";
}

}  // namespace texkit
