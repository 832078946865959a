// What real exporters write, read as a viewer reads it (obj.h, issue 21):
// the faces as triangles without the corners that repeat, and one warning a kind
// of what was forgiven, with its count and its first line.
#include "texkit/scene/objdata.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string_view>

namespace texkit {

namespace {

bool blank(char c) { return c == ' ' || c == '\t'; }

// Whether line [p, q) is element `what`: a vn line (its key and a blank, as
// tinyobjloader takes it), an f line of 3 corners or more, or one of fewer.
bool is_element(std::string_view line, ObjElement what) {
    size_t i = 0;
    while (i < line.size() && blank(line[i]))
        ++i;
    const bool vertex = what == ObjElement::Normal || what == ObjElement::Texcoord;
    const std::string_view key = what == ObjElement::Normal ? "vn" : what == ObjElement::Texcoord ? "vt" : "f";
    if (line.compare(i, key.size(), key) != 0)
        return false;
    i += key.size();
    if (vertex)
        return i < line.size() && blank(line[i]);
    if (i < line.size() && !blank(line[i]))
        return false;
    int words = 0;
    for (; i < line.size() && words < 3; ++words) {
        while (i < line.size() && blank(line[i]))
            ++i;
        if (i == line.size())
            break;
        while (i < line.size() && !blank(line[i]))
            ++i;
    }
    return (words >= 3) == (what == ObjElement::Face);
}

}  // namespace

uint64_t obj_line_of(const std::string& path, ObjElement what, uint64_t k) {
    std::ifstream in(path, std::ios::binary);
    std::string segment;  // up to a '\n'; '\r' ends a line too ("\r\n" one end)
    uint64_t line = 0, seen = 0;
    auto is_k = [&](std::string_view l) { return is_element(l, what) && seen++ == k; };
    while (std::getline(in, segment)) {
        for (size_t from = 0;;) {
            const size_t cr = segment.find('\r', from);
            ++line;
            if (is_k(std::string_view(segment).substr(from, cr == std::string::npos ? std::string::npos : cr - from)))
                return line;
            if (cr == std::string::npos || cr + 1 == segment.size())
                break;  // (the segment's end, or "\r\n": one line end)
            from = cr + 1;
        }
    }
    return 0;
}

std::string obj_counted(const std::string& path, uint64_t n, uint64_t first_line, const std::string& one,
                        const std::string& many, const std::string& then_one, const std::string& then_many) {
    const std::string at = first_line ? std::to_string(first_line) : std::string("?");
    if (n == 1)
        return path + ": line " + at + ": " + one + ": " + then_one;
    return path + ": " + std::to_string(n) + " " + many + ", the first at line " + at + ": " + then_many;
}

namespace {

using V3f = Imath::V3f;

V3f position(const ObjGeometry& g, const ObjCorner& c) {
    const size_t i = 3 * size_t(c.v);
    return V3f(g.vertices[i], g.vertices[i + 1], g.vertices[i + 2]);
}

// Whether a triangle names one vertex twice (it has no area).
bool repeats(const ObjCorner* c) { return c[0].v == c[1].v || c[1].v == c[2].v || c[0].v == c[2].v; }

// A quad split along its shorter diagonal, as tinyobjloader splits it.
std::array<std::array<uint32_t, 3>, 2> split_quad(const ObjGeometry& g, const ObjCorner* q) {
    if ((position(g, q[2]) - position(g, q[0])).length2() < (position(g, q[3]) - position(g, q[1])).length2())
        return {{{0, 1, 2}, {0, 2, 3}}};
    return {{{0, 1, 3}, {1, 2, 3}}};
}

// A face's corners without those that repeat a vertex: one that names the
// vertex of the corner before (the last against the first too; no word is
// said of those), and, of a ring that goes round its corners more than
// once, the rounds after the first. False where a repeat went on to change
// what is drawn: more than one round, or fewer than 3 corners left.
bool face_ring(const ObjCorner* c, uint32_t n, std::vector<ObjCorner>& ring) {
    ring.clear();
    for (uint32_t k = 0; k < n; ++k)
        if (ring.empty() || c[k].v != ring.back().v)
            ring.push_back(c[k]);
    while (ring.size() > 1 && ring.back().v == ring.front().v)
        ring.pop_back();
    const size_t m = ring.size();
    for (size_t p = 1; p <= m / 2; ++p) {
        if (m % p)
            continue;
        size_t i = p;
        while (i < m && ring[i].v == ring[i - p].v)
            ++i;
        if (i == m) {
            ring.resize(p);
            return false;
        }
    }
    return m >= 3;
}

// The first (least) of the faces counted, and how many.
struct Count {
    uint64_t n = 0, first = std::numeric_limits<uint64_t>::max();
    void add(uint64_t at) {
        ++n;
        first = std::min(first, at);
    }
};

// A file of triangles: its arrays as they are, or without those that name
// a vertex twice.
ObjTriangles all_triangles(ObjData& d, int threads, Count& degenerate) {
    const ObjGeometry& g = d.geo;
    const size_t n = g.face_sizes.size(), block = 65536, blocks = (n + block - 1) / block;
    std::vector<Count> counts(blocks);
    obj_tasks(int64_t(blocks), threads, [&](int64_t b) {
        for (size_t f = size_t(b) * block; f < std::min(n, size_t(b + 1) * block); ++f)
            if (repeats(&g.corners[3 * f]))
                counts[size_t(b)].add(f);
    });
    for (const Count& c : counts)
        if (c.n) {
            degenerate.n += c.n;
            degenerate.first = std::min(degenerate.first, c.first);
        }
    ObjTriangles t;
    if (!degenerate.n) {
        t.corners = std::move(d.geo.corners);
        t.material = std::move(d.face_material);
        return t;
    }
    t.corners.reserve(3 * (n - degenerate.n));
    t.material.reserve(n - degenerate.n);
    for (size_t f = 0; f < n; ++f)
        if (!repeats(&g.corners[3 * f])) {
            t.corners.insert(t.corners.end(), g.corners.begin() + std::ptrdiff_t(3 * f),
                             g.corners.begin() + std::ptrdiff_t(3 * f + 3));
            t.material.push_back(d.face_material[f]);
        }
    return t;
}

// Every face as triangles: quads as tinyobjloader splits them, larger
// polygons by triangulate_polygon; the corners that repeat a vertex left
// out (counted by face where that changed what is drawn).
ObjTriangles polygons(const ObjData& d, Count& degenerate) {
    const ObjGeometry& g = d.geo;
    ObjTriangles t;
    t.corners.reserve(g.corners.size());
    std::vector<ObjCorner> ring;
    std::vector<Imath::V3d> points;
    size_t first = 0;  // the face's first corner
    for (size_t f = 0; f < g.face_sizes.size(); first += g.face_sizes[f], ++f) {
        if (!face_ring(&g.corners[first], g.face_sizes[f], ring))
            degenerate.add(f);
        auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
            for (uint32_t k : {a, b, c})
                t.corners.push_back(ring[k]);
            t.material.push_back(d.face_material[f]);
        };
        if (ring.size() == 3) {
            emit(0, 1, 2);
        } else if (ring.size() == 4) {
            for (const auto& tri : split_quad(g, ring.data()))
                emit(tri[0], tri[1], tri[2]);
        } else if (ring.size() > 4) {
            points.resize(ring.size());
            for (size_t k = 0; k < ring.size(); ++k)
                points[k] = Imath::V3d(position(g, ring[k]));
            for (const auto& tri : triangulate_polygon(points))
                emit(tri[0], tri[1], tri[2]);
        }
    }
    return t;
}

// The textured faces (textured[m + 1] for material m, [0] for the default)
// some of whose corners have no vt, in a file whose other faces have them.
Count faces_without_vt(const ObjData& d, const std::vector<char>& textured) {
    const ObjGeometry& g = d.geo;
    Count without;
    if (g.texcoords.empty())
        return without;
    bool any_with = false;
    size_t first = 0;
    for (size_t f = 0; f < g.face_sizes.size(); first += g.face_sizes[f], ++f) {
        const auto b = g.corners.begin() + std::ptrdiff_t(first), e = b + g.face_sizes[f];
        if (std::none_of(b, e, [](const ObjCorner& c) { return c.vt < 0; })) {
            any_with = true;
            continue;
        }
        const size_t m = size_t(d.face_material[f] + 1);
        if (textured[m < textured.size() ? m : 0])
            without.add(f);
    }
    return any_with ? without : Count();
}

}  // namespace

ObjTriangles obj_triangles(const std::string& path, ObjData& d, const std::vector<char>& textured, int threads,
                           std::vector<std::string>& warnings) {
    const ObjGeometry& g = d.geo;
    Count zero_normals, infinite_normals, infinite_texcoords;
    const auto& n = g.normals;
    for (size_t k = 0; 3 * k < n.size(); ++k)
        if (n[3 * k] == 0 && n[3 * k + 1] == 0 && n[3 * k + 2] == 0)
            zero_normals.add(k);
        else if (!std::isfinite(n[3 * k]) || !std::isfinite(n[3 * k + 1]) || !std::isfinite(n[3 * k + 2]))
            infinite_normals.add(k);
    for (size_t k = 0; 2 * k < g.texcoords.size(); ++k)
        if (!std::isfinite(g.texcoords[2 * k]) || !std::isfinite(g.texcoords[2 * k + 1]))
            infinite_texcoords.add(k);
    const Count no_vt = faces_without_vt(d, textured);
    // (the notes of the faces before they are made into triangles)
    if (g.short_faces)
        warnings.push_back(obj_counted(path, g.short_faces, obj_line_of(path, ObjElement::ShortFace, 0),
                                       "a face of fewer than 3 corners", "faces of fewer than 3 corners",
                                       "left out", "left out"));
    if (zero_normals.n)
        warnings.push_back(obj_counted(path, zero_normals.n, obj_line_of(path, ObjElement::Normal, zero_normals.first),
                                       "a zero normal (vn 0 0 0)", "zero normals (vn 0 0 0)",
                                       "the corners that use it take their face's normal",
                                       "the corners that use them take their face's normal"));
    if (infinite_normals.n)
        warnings.push_back(obj_counted(path, infinite_normals.n,
                                       obj_line_of(path, ObjElement::Normal, infinite_normals.first),
                                       "a normal that is not finite", "normals that are not finite",
                                       "the corners that use it take their face's normal",
                                       "the corners that use them take their face's normal"));
    if (infinite_texcoords.n)
        warnings.push_back(obj_counted(path, infinite_texcoords.n,
                                       obj_line_of(path, ObjElement::Texcoord, infinite_texcoords.first),
                                       "a texture coordinate that is not finite",
                                       "texture coordinates that are not finite", "the corners that use it take (0, 0)",
                                       "the corners that use them take (0, 0)"));
    if (no_vt.n)
        warnings.push_back(obj_counted(path, no_vt.n, obj_line_of(path, ObjElement::Face, no_vt.first),
                                       "a textured face without texture coordinates (vt) among faces with them",
                                       "textured faces without texture coordinates (vt) among faces with them",
                                       "its corners take (0, 0)", "their corners take (0, 0)"));
    Count degenerate;
    const bool triangles =
        std::all_of(g.face_sizes.begin(), g.face_sizes.end(), [](uint32_t n) { return n == 3; });
    ObjTriangles t = triangles ? all_triangles(d, threads, degenerate) : polygons(d, degenerate);
    if (degenerate.n)
        warnings.push_back(obj_counted(path, degenerate.n, obj_line_of(path, ObjElement::Face, degenerate.first),
                                       "a face that repeats its corners", "faces that repeat their corners",
                                       "drawn without the repeats", "drawn without the repeats"));
    return t;
}

}  // namespace texkit
