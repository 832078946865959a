// OBJ meshes (obj.h): the file read by texkit's parallel parser (objparse.h)
// or by the reference reader (objtiny.cpp), then made into triangles, one
// object a material, on the tool's threads.
#include "texkit/scene/obj.h"

#include "texkit/core/error.h"
#include "texkit/sys/files.h"
#include "texkit/scene/objdata.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <utility>

namespace texkit {

namespace fs = std::filesystem;

std::string obj_as_written(const std::string& name, const std::string& dir) {
    return !name.empty() && name[0] == '/' ? name : dir + name;
}

bool obj_where_it_says(const std::string& found, const std::string& name, const std::string& dir) {
    std::string slashed = name;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    return found == obj_as_written(name, dir) || found == obj_as_written(slashed, dir);
}

namespace {

bool regular_file(const std::string& path) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

bool same_ignoring_case(const std::string& a, const std::string& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

// The entry of folder dir ("" or ending in '/') named name, ignoring case.
std::string entry_ignoring_case(const std::string& dir, const std::string& name) {
    std::error_code ec;
    for (fs::directory_iterator it(dir.empty() ? "." : dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string entry = it->path().filename().string();
        if (same_ignoring_case(entry, name))
            return dir + entry;
    }
    return "";
}

// rel ('/'-separated) under dir, each part matched exactly or else ignoring
// case; "" unless that is a regular file.
std::string path_ignoring_case(const std::string& dir, const std::string& rel) {
    std::string at = dir;
    size_t i = 0;
    while (i < rel.size()) {
        size_t j = rel.find('/', i);
        j = j == std::string::npos ? rel.size() : j;
        const std::string part = rel.substr(i, j - i);
        i = j + 1;
        if (part.empty() || part == ".")
            continue;
        std::error_code ec;
        std::string next = at + part;
        if (!fs::exists(next, ec) && (part == ".." || (next = entry_ignoring_case(at, part)).empty()))
            return "";
        at = next + (j < rel.size() ? "/" : "");
    }
    return regular_file(at) ? at : "";
}

}  // namespace

std::string find_file(const std::string& written, const std::string& dir) {
    std::string name = written;
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
        name = name.substr(1, name.size() - 2);
    if (name.empty())
        return "";
    if (regular_file(obj_as_written(name, dir)))
        return obj_as_written(name, dir);
    // Another system's path: its trailing parts next to dir, longest first
    // (for C:\Users\bob\tex\wood.png: Users/bob/tex/wood.png, ..., tex/wood.png,
    // wood.png), each exactly and then ignoring case.
    std::string slashed = name;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    for (size_t from = 0; from < slashed.size();) {
        const std::string rel = slashed.substr(from);
        if (rel[0] != '/') {
            if (regular_file(dir + rel))
                return dir + rel;
            const std::string found = path_ignoring_case(dir, rel);
            if (!found.empty())
                return found;
        }
        const size_t slash = slashed.find('/', from);
        from = slash == std::string::npos ? slashed.size() : slash + 1;
    }
    return "";
}


namespace {

// "a, b and 3 more" (at most three named), each item quoted or as it is.
std::string listed(const std::vector<std::string>& items, bool quote = true) {
    std::string s;
    const std::string q = quote ? "'" : "";
    for (size_t i = 0; i < items.size() && i < 3; ++i)
        s += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + q + items[i] + q;
    if (items.size() > 3)
        s += " and " + std::to_string(items.size() - 3) + " more";
    return s;
}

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

// The maps of one MTL that were found elsewhere than it says, or nowhere.
struct MapNotes {
    std::string mtl;
    std::vector<std::string> moved, missing;  // "KEY 'name' of material 'm'" (moved: "'file' for ...")
};

// Whether a key of the scene's "maps" names the map written name: the name
// as written, or its base name (after the last '/' or '\\'), ignoring case.
bool names_map(const std::string& key, const std::string& name) {
    const size_t slash = name.find_last_of("/\\");
    return same_ignoring_case(key, name) ||
           (slash != std::string::npos && same_ignoring_case(key, name.substr(slash + 1)));
}

// A map as the MTL names it: the scene's "maps" file for it, or else the
// file find_file finds next to the MTL, with a note when it is not where
// the MTL says or nowhere ("": left out). The one lookup of every render,
// AOV and bake.
std::string find_map(const std::string& name, const char* key, const ObjMaterial& m, MapNotes& notes,
                     const ObjOptions& opts) {
    if (name.empty())
        return "";
    for (const auto& [from, to] : opts.maps)
        if (names_map(from, name))
            return to;
    const std::string dir = folder_prefix(notes.mtl);
    const std::string found = find_file(name, dir);
    const std::string what = std::string(key) + " '" + name + "' of material '" + m.name + "'";
    if (found.empty()) {
        notes.missing.push_back(what);
    } else if (!obj_where_it_says(found, name, dir)) {
        notes.moved.push_back("'" + found + "' for " + what);
    }
    return found;
}

// The keys of the scene's "maps" that name no map of the MTL materials
// read: one warning line (a typo, or a map the MTL does not name).
void report_unused_maps(const std::string& path, const ObjData& d, const ObjOptions& opts,
                        std::vector<std::string>& out) {
    std::vector<std::string> unused;
    for (const auto& entry : opts.maps) {
        const bool used = std::any_of(d.materials.begin(), d.materials.end(), [&](const ObjMaterial& m) {
            for (const std::string* n : {&m.diffuse_map, &m.normal_map, &m.bump_map})
                if (!n->empty() && names_map(entry.first, *n))
                    return true;
            return false;
        });
        if (!used)
            unused.push_back(entry.first);
    }
    if (!unused.empty())
        out.push_back(path + ": maps " + listed(unused) + " of the scene name no map of its MTL materials" +
                      (opts.keep_material ? " (the scene gives the material: no MTL is read)" : ""));
}

// An MTL material as texrender's: Kd, Ks (none under illum 0 and 1), Ns,
// map_Kd modulated (by Kd, or by 1 where Kd is black), norm or else
// map_Bump/bump as the normal map, with -bm as its scale.
SceneMaterial scene_material(const ObjMaterial& m, MapNotes& notes, const std::string& json_path,
                             const ObjOptions& opts) {
    SceneMaterial sm;
    sm.diffuse = {float(m.diffuse[0]), float(m.diffuse[1]), float(m.diffuse[2])};
    if (m.illum != 0 && m.illum != 1)
        sm.specular = {float(m.specular[0]), float(m.specular[1]), float(m.specular[2])};
    sm.shininess = std::clamp(double(m.shininess), 0.0, 1e4);
    sm.texture = find_map(m.diffuse_map, "map_Kd", m, notes, opts);
    sm.mode = TextureMode::Modulate;
    if (!m.diffuse_map.empty() && sm.diffuse == Imath::V3f(0, 0, 0))  // (Maya's way: the map is the colour)
        sm.diffuse = sm.texture.empty() ? SceneMaterial().diffuse : Imath::V3f(1, 1, 1);
    sm.normal_map = find_map(m.normal_map, "norm", m, notes, opts);
    sm.bump_scale = m.normal_bump_scale;
    if (sm.normal_map.empty()) {
        sm.normal_map = find_map(m.bump_map, "map_Bump", m, notes, opts);
        sm.bump_scale = m.bump_bump_scale;
    }
    sm.bump_scale = std::clamp(sm.bump_scale, -1e6, 1e6);
    sm.json_path = json_path + " (material '" + m.name + "')";
    return sm;
}

// One line for an MTL's maps found elsewhere, and one for those found nowhere.
void report_maps(const MapNotes& n, std::vector<std::string>& out) {
    if (n.moved.size() == 1)
        out.push_back(n.mtl + ": a map is not where it says; using " + n.moved[0]);
    else if (!n.moved.empty())
        out.push_back(n.mtl + ": " + std::to_string(n.moved.size()) + " maps are not where it says; using " +
                      listed(n.moved, false));
    if (n.missing.size() == 1)
        out.push_back(n.mtl + ": " + n.missing[0] + " not found: rendered without it");
    else if (!n.missing.empty())
        out.push_back(n.mtl + ": " + std::to_string(n.missing.size()) + " maps not found (" +
                      listed(n.missing, false) + "): rendered without them");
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
