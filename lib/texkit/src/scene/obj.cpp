// OBJ meshes (obj.h): the file read by texkit's parallel parser (objparse.h)
// or by the reference reader (objtiny.cpp), then made into triangles, one
// object a material (objmaterials.cpp), on the tool's threads.
#include "texkit/scene/obj.h"

#include "obj_detail.h"

#include "texkit/core/error.h"
#include "texkit/sys/files.h"
#include "texkit/scene/objdata.h"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <utility>

namespace texkit {

namespace fs = std::filesystem;

namespace {

using obj_detail::listed;
using obj_detail::MapNotes;
using obj_detail::report_maps;
using obj_detail::report_unused_maps;
using obj_detail::scene_material;

// One line each for the libraries that could not be read, the materials no
// library defines, and the l and p lines skipped.
void report_obj(const std::string& path, const ObjData& d, bool keep_material, std::vector<std::string>& out) {
    if (!keep_material && !d.mtl_failed.empty()) {
        std::vector<std::string> names;
        for (const auto& f : d.mtl_failed)
            names.push_back(f.first);
        const bool one = names.size() == 1;
        out.push_back(path + ": material librar" + (one ? "y " : "ies ") + listed(names) + " " +
                      (one ? d.mtl_failed[0].second : "not found or unreadable") +
                      ": faces of its materials have the default material");
    }
    if (!keep_material && !d.mtl_moved.empty()) {
        std::vector<std::string> names;
        for (const auto& f : d.mtl_moved)
            names.push_back(f.first);
        out.push_back(path + ": material librar" + (names.size() == 1 ? "y " : "ies ") + listed(names) +
                      (names.size() == 1 ? " is" : " are") + " not where it says; using '" + d.mtl_moved[0].second +
                      "'" + (names.size() == 1 ? "" : " and others of their names"));
    }
    if (!keep_material && d.mtl_failed.empty()) {
        std::vector<std::string> unknown;
        for (const std::string& name : d.materials_used)
            if (!name.empty() && std::none_of(d.materials.begin(), d.materials.end(),
                                              [&](const ObjMaterial& m) { return m.name == name; }))
                unknown.push_back(name);
        if (!unknown.empty())
            out.push_back(path + ": material" + (unknown.size() == 1 ? " " : "s ") + listed(unknown) +
                          (unknown.size() == 1 ? " is" : " are") +
                          (d.mtllib_lines ? " in no MTL it names" : " used, but it names no MTL (mtllib)") +
                          ": those faces have the default material");
    }
    const uint64_t lines = d.geo.polylines, points = d.geo.points;
    if (lines || points)
        out.push_back(path + ": " +
                      (lines ? std::to_string(lines) + " line element" + (lines == 1 ? "" : "s") + " (l)" : "") +
                      (lines && points ? " and " : "") +
                      (points ? std::to_string(points) + " point element" + (points == 1 ? "" : "s") + " (p)" : "") +
                      " skipped: texrender draws faces only");
}

// The triangles' groups: one object per material they use (the default,
// -1, for those without one, and for all when the scene gave the
// material), in the order of first use, with their triangle counts.
struct Groups {
    std::vector<int> material;
    std::vector<size_t> triangles;
    std::map<int, size_t> index;
    std::vector<uint32_t> of;  // each triangle's group
};

Groups group_triangles(const ObjTriangles& t, size_t materials, bool keep_material) {
    Groups g;
    g.of.resize(t.material.size());
    int last = INT_MIN;  // the material of the triangle before, and its group
    size_t group = 0;
    for (size_t i = 0; i < t.material.size(); ++i) {
        const int m = t.material[i];
        const int mid = keep_material || m < 0 || size_t(m) >= materials ? -1 : m;
        if (mid != last) {
            const auto it = g.index.emplace(mid, g.material.size()).first;
            if (it->second == g.material.size()) {
                g.material.push_back(mid);
                g.triangles.push_back(0);
            }
            last = mid;
            group = it->second;
        }
        g.of[i] = uint32_t(group);
        ++g.triangles[group];
    }
    return g;
}

// The objects of the groups, each a copy of base with its material (an
// MTL's, mapped; the default keeps base's).
std::vector<SceneObject> make_objects(const ObjData& d, const Groups& g, const SceneObject& base,
                                      const ObjOptions& opts, std::vector<std::string>& warnings) {
    std::vector<MapNotes> notes;
    std::vector<SceneObject> objects;
    for (size_t k = 0; k < g.material.size(); ++k) {
        SceneObject o = base;
        o.kind = SceneObject::Kind::Triangles;
        const int mid = g.material[k];
        if (mid >= 0) {
            const std::string& mtl = d.materials[size_t(mid)].file;
            auto n = std::find_if(notes.begin(), notes.end(), [&](const MapNotes& x) { return x.mtl == mtl; });
            if (n == notes.end())
                n = notes.insert(notes.end(), MapNotes{mtl, {}, {}});
            o.material = scene_material(d.materials[size_t(mid)], *n, base.obj_json_path, opts);
        }
        objects.push_back(std::move(o));
    }
    for (const MapNotes& n : notes)
        report_maps(n, warnings);
    return objects;
}

// One corner of a face: its position, texture coordinates, normal and
// colour (false: an index refers to nothing the file defines). The one
// place the file's indices are read.
struct CornerData {
    Imath::V3d p, stq{0, 0, 1}, n;
    Imath::V3f color{1, 1, 1};
    bool has_normal = false;
};
bool read_corner(const ObjGeometry& a, const ObjCorner& idx, CornerData& c) {
    const size_t pi = size_t(idx.v);
    if (idx.v < 0 || 3 * pi + 2 >= a.vertices.size() || (idx.vt >= 0 && 2 * size_t(idx.vt) + 1 >= a.texcoords.size()) ||
        (idx.vn >= 0 && 3 * size_t(idx.vn) + 2 >= a.normals.size()))
        return false;
    c.p = Imath::V3d(a.vertices[3 * pi], a.vertices[3 * pi + 1], a.vertices[3 * pi + 2]);
    if (idx.vt >= 0) {
        const size_t ti = size_t(idx.vt);
        c.stq = Imath::V3d(a.texcoords[2 * ti], a.texcoords[2 * ti + 1], 1.0);
    }
    c.has_normal = idx.vn >= 0;
    if (c.has_normal) {
        const size_t ni = size_t(idx.vn);
        c.n = Imath::V3d(a.normals[3 * ni], a.normals[3 * ni + 1], a.normals[3 * ni + 2]);
    }
    if (3 * pi + 2 < a.colors.size())
        c.color = Imath::V3f(float(a.colors[3 * pi]), float(a.colors[3 * pi + 1]), float(a.colors[3 * pi + 2]));
    return true;
}

// Triangle i into its object at triangle slot `at`; a corner without a
// normal, or with a zero or non-finite one, gets the face's; one of
// non-finite texture coordinates (0, 0).
void put_triangle(const std::string& path, const ObjGeometry& a, const ObjTriangles& t, size_t i, bool coloured,
                  SceneObject& o, size_t at) {
    CornerData c[3];
    for (size_t v = 0; v < 3; ++v)
        if (!read_corner(a, t.corners[3 * i + v], c[v]))
            throw Error(path, "has a face that refers to a vertex, texture coordinate or normal it does not define");
    Imath::V3d fn = (c[1].p - c[0].p).cross(c[2].p - c[0].p);
    fn = fn.length() > 0 ? fn.normalized() : Imath::V3d(0, 0, 1);
    for (size_t v = 0; v < 3; ++v) {
        o.positions[3 * at + v] = c[v].p;
        o.stq[3 * at + v] = c[v].stq;
        const Imath::V3d& n = c[v].n;
        const bool direction = n != Imath::V3d(0, 0, 0) && std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z);
        o.normals[3 * at + v] = c[v].has_normal && direction ? n : fn;
        if (!std::isfinite(c[v].stq.x) || !std::isfinite(c[v].stq.y))
            o.stq[3 * at + v] = Imath::V3d(0, 0, 1);
        if (coloured)
            o.colors[3 * at + v] = c[v].color;
    }
}

// Every triangle into its group's object, in blocks on the tool's threads:
// each block's triangles of a group go after those of the blocks before.
void fill_triangles(const std::string& path, const ObjData& d, const ObjTriangles& t, const Groups& g, bool colours,
                    std::vector<SceneObject>& objects, const ObjOptions& opts) {
    const size_t n = t.material.size(), groups = g.material.size(), block = 65536;
    const size_t blocks = (n + block - 1) / block;
    std::vector<size_t> at(blocks * groups, 0);  // then: each block's first slot in each group
    obj_tasks(int64_t(blocks), opts.threads, [&](int64_t b) {
        for (size_t i = size_t(b) * block; i < std::min(n, size_t(b + 1) * block); ++i)
            ++at[size_t(b) * groups + g.of[i]];
    });
    for (size_t k = 0; k < groups; ++k) {
        SceneObject& o = objects[k];
        size_t slot = o.positions.size() / 3;
        for (size_t b = 0; b < blocks; ++b)
            slot += std::exchange(at[b * groups + k], slot);
        o.positions.resize(3 * slot);
        o.stq.resize(3 * slot);
        o.normals.resize(3 * slot);
        if (colours && g.material[k] < 0)
            o.colors.resize(3 * slot);
    }
    Steps steps(opts.progress, "making triangles of " + path, n);
    std::atomic<size_t> done{0};
    std::mutex report;
    size_t reported = 0;
    obj_tasks(int64_t(blocks), opts.threads, [&](int64_t b) {
        size_t* slot = &at[size_t(b) * groups];
        for (size_t i = size_t(b) * block; i < std::min(n, size_t(b + 1) * block); ++i) {
            const uint32_t k = g.of[i];
            put_triangle(path, d.geo, t, i, colours && g.material[k] < 0, objects[k], slot[k]++);
        }
        const size_t now = done.fetch_add(block) + block;
        std::lock_guard<std::mutex> lock(report);
        reported = std::max(reported, now);
        steps(reported);
    });
    steps(n);
}

// Vertex colours, where every vertex has them: 0-255 values (any above 1)
// scaled to 0-1, with a warning. False when there are none.
bool prepare_colours(const std::string& path, ObjData& d, std::vector<std::string>& warnings) {
    auto& c = d.geo.colors;
    if (c.empty() || c.size() != d.geo.vertices.size())
        return false;
    if (*std::max_element(c.begin(), c.end()) > 1) {
        for (auto& v : c)
            v /= 255;
        warnings.push_back(path + ": vertex colours above 1 read as 0-255");
    }
    return true;
}

// The file through the parallel parser, or where it cannot vouch for the
// file (or opts.reference asks), through the reference reader.
ObjData read_data(const std::string& path, const ObjOptions& opts) {
    check_regular_file(path);
    std::string why = "ObjOptions::reference";
    if (!opts.reference) {
        std::error_code ec;
        const uint64_t size = fs::file_size(path, ec);
        Steps steps(opts.progress, "reading " + path + " (MiB)", ec ? 1 : size, uint64_t(1) << 20);
        ObjParseOptions po;
        po.limits = opts.limits;
        po.threads = opts.threads;
        po.chunk_bytes = opts.chunk_bytes;
        po.on_read = [&](uint64_t bytes) { steps(bytes); };
        ObjData d;
        why = parse_obj_lines(path, po, d.geo);
        if (why.empty()) {
            check_indices_read(path, d.geo);
            read_obj_materials(path, opts.keep_material, d);
            return d;
        }
    }
    ObjData d = read_obj_reference(path, opts);
    d.reference_read = why;
    return d;
}

// Whether each material has a map that texture coordinates look up ([0]
// the default, the scene's; [m + 1] the MTL's material m).
std::vector<char> textured_materials(const ObjData& d, const SceneMaterial& base, const ObjOptions& opts) {
    const bool scene = !base.texture.empty() || !base.normal_map.empty() || !base.bump_slopes.empty() ||
                       !base.shadow_texture.empty();
    std::vector<char> textured = {char(scene)};
    for (const ObjMaterial& m : d.materials)
        textured.push_back(opts.keep_material ? scene
                                              : !m.diffuse_map.empty() || !m.normal_map.empty() || !m.bump_map.empty());
    return textured;
}

}  // namespace

void check_indices_read(const std::string& path, const ObjGeometry& g) {
    const auto nv = g.vertices.size() / 3, nt = g.texcoords.size() / 2, nn = g.normals.size() / 3;
    for (const ObjCorner& i : g.corners)
        if (i.v < 0 || size_t(i.v) >= nv || (i.vt >= 0 && size_t(i.vt) >= nt) || (i.vn >= 0 && size_t(i.vn) >= nn))
            throw Error(path, "a face names vertex " + std::to_string(i.v + 1) + " of the " + std::to_string(nv) +
                                  " vertices that could be read (a v, vt or vn line that is not three, two or three "
                                  "numbers?)");
}

ObjMesh read_obj(const std::string& path, const SceneObject& base, const ObjOptions& opts) {
    ObjData d = read_data(path, opts);
    ObjMesh mesh;
    const ObjTriangles t = obj_triangles(path, d, textured_materials(d, base.material, opts), opts.threads, mesh.warnings);
    mesh.reference_read = d.reference_read;
    const Groups g = group_triangles(t, d.materials.size(), opts.keep_material);
    if (g.material.empty())
        throw Error(path, "holds no triangles" + std::string(d.geo.polylines || d.geo.points
                                                                 ? " (only lines and points, which texrender "
                                                                   "does not draw)"
                                                                 : ""));
    report_obj(path, d, opts.keep_material, mesh.warnings);
    const bool colours = !opts.keep_diffuse && g.index.count(-1) && prepare_colours(path, d, mesh.warnings);
    mesh.objects = make_objects(d, g, base, opts, mesh.warnings);
    report_unused_maps(path, d, opts, mesh.warnings);
    fill_triangles(path, d, t, g, colours, mesh.objects, opts);
    mesh.mtl_files = d.mtl_read;
    return mesh;
}

}  // namespace texkit
