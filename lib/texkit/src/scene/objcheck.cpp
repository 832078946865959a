// What texkit checks of an OBJ itself (issue 12): tinyobjloader parses
// indices as wrapping ints and only warns about those out of range, takes
// "nan" for a number, and splits a polygon in quadratic time.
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

// --- Polygons into triangles -------------------------------------------------------

namespace {

// The polygon in the plane of its Newell normal's largest axis.
std::vector<std::pair<double, double>> project(const std::vector<Imath::V3d>& p) {
    Imath::V3d n(0, 0, 0);
    for (size_t i = 0; i < p.size(); ++i) {
        const Imath::V3d& a = p[i];
        const Imath::V3d& b = p[(i + 1) % p.size()];
        n += Imath::V3d((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const int axis = std::abs(n.x) >= std::abs(n.y) && std::abs(n.x) >= std::abs(n.z) ? 0
                     : std::abs(n.y) >= std::abs(n.z)                                 ? 1
                                                                                      : 2;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double flip = n[axis] < 0 ? -1 : 1;  // counter-clockwise in (u, v)
    std::vector<std::pair<double, double>> out;
    out.reserve(p.size());
    for (const Imath::V3d& x : p)
        out.emplace_back(x[u], flip * x[v]);
    return out;
}

double cross(const std::pair<double, double>& a, const std::pair<double, double>& b,
             const std::pair<double, double>& c) {
    return (b.first - a.first) * (c.second - a.second) - (b.second - a.second) * (c.first - a.first);
}

bool inside(const std::pair<double, double>& a, const std::pair<double, double>& b,
            const std::pair<double, double>& c, const std::pair<double, double>& x) {
    return cross(a, b, x) >= 0 && cross(b, c, x) >= 0 && cross(c, a, x) >= 0;
}

// The reflex corners of a polygon in a grid of about one cell per corner,
// so that an ear is tested only against those near it.
class ReflexGrid {
public:
    using Point = std::pair<double, double>;
    ReflexGrid(const std::vector<Point>& pt, const std::vector<uint32_t>& reflexes) {
        x0_ = y0_ = HUGE_VAL;
        double x1 = -HUGE_VAL, y1 = -HUGE_VAL;
        for (const Point& p : pt) {
            x0_ = std::min(x0_, p.first), y0_ = std::min(y0_, p.second);
            x1 = std::max(x1, p.first), y1 = std::max(y1, p.second);
        }
        side_ = std::max<int>(1, int(std::sqrt(double(reflexes.size()))));
        sx_ = x1 > x0_ ? side_ / (x1 - x0_) : 0;
        sy_ = y1 > y0_ ? side_ / (y1 - y0_) : 0;
        cells_.resize(size_t(side_) * size_t(side_));
        for (uint32_t r : reflexes)
            cells_[size_t(cy(pt[r].second)) * size_t(side_) + size_t(cx(pt[r].first))].push_back(r);
    }
    // Calls f(r) for the reflex corners in the box of a, b, c (and near it);
    // stops when f returns false.
    template <class F>
    bool each_near(const Point& a, const Point& b, const Point& c, F&& f) const {
        const int i0 = cx(std::min({a.first, b.first, c.first})), i1 = cx(std::max({a.first, b.first, c.first}));
        const int j0 = cy(std::min({a.second, b.second, c.second})), j1 = cy(std::max({a.second, b.second, c.second}));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                for (uint32_t r : cells_[size_t(j) * size_t(side_) + size_t(i)])
                    if (!f(r))
                        return false;
        return true;
    }

private:
    // The cell of coordinate v; NaN (a projection that overflowed: 1e308 and
    // -1e308 on one face) and values past the grid go to its edge cells,
    // before any conversion to int (which would be undefined).
    int cell(double v, double v0, double s) const {
        const double c = (v - v0) * s;
        if (!(c > 0))
            return 0;
        return c < double(side_ - 1) ? int(c) : side_ - 1;
    }
    int cx(double x) const { return cell(x, x0_, sx_); }
    int cy(double y) const { return cell(y, y0_, sy_); }
    double x0_, y0_, sx_, sy_;
    int side_;
    std::vector<std::vector<uint32_t>> cells_;
};

}  // namespace

// Ear clipping on a ring: only reflex corners can lie inside an ear, so an
// ear is tested against them alone, and only those of the grid cells under
// it; a convex polygon costs O(n log n) at most. When no ear is left (a self-crossing or
// degenerate polygon) the rest is a fan.
std::vector<std::array<uint32_t, 3>> triangulate_polygon(const std::vector<Imath::V3d>& points) {
    const uint32_t n = uint32_t(points.size());
    std::vector<std::array<uint32_t, 3>> out;
    if (n < 3)
        return out;
    out.reserve(n - 2);
    const auto pt = project(points);
    std::vector<uint32_t> prev(n), next(n);
    for (uint32_t i = 0; i < n; ++i) {
        prev[i] = (i + n - 1) % n;
        next[i] = (i + 1) % n;
    }
    std::vector<char> reflex(n), removed(n, 0);
    std::vector<uint32_t> reflexes;
    auto classify = [&](uint32_t i) { reflex[i] = cross(pt[prev[i]], pt[i], pt[next[i]]) <= 0; };
    for (uint32_t i = 0; i < n; ++i) {
        classify(i);
        if (reflex[i])
            reflexes.push_back(i);
    }
    const ReflexGrid grid(pt, reflexes);
    auto is_ear = [&](uint32_t i) {
        if (reflex[i])
            return false;
        const uint32_t a = prev[i], c = next[i];
        return grid.each_near(pt[a], pt[i], pt[c], [&](uint32_t r) {
            return removed[r] || !reflex[r] || r == a || r == c || !inside(pt[a], pt[i], pt[c], pt[r]);
        });
    };
    uint32_t left = n, i = 0, misses = 0;
    while (left > 3 && misses < left) {
        if (!is_ear(i)) {
            i = next[i];
            ++misses;
            continue;
        }
        const uint32_t a = prev[i], c = next[i];
        out.push_back({a, i, c});
        removed[i] = 1;
        next[a] = c;
        prev[c] = a;
        --left;
        classify(a);
        classify(c);
        // On past the next corner: ears around the ring in rounds, each
        // round halving it, stay as local (and their grid boxes small) as
        // the polygon allows; going back to a would make a fan of c, whose
        // triangles grow to the whole polygon.
        i = next[c];
        misses = 0;
    }
    for (uint32_t k = next[i]; left >= 3 && next[k] != i; k = next[k], --left)
        out.push_back({i, k, next[k]});
    return out;
}

}  // namespace texkit
