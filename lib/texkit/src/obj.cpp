#include "texkit/obj.h"

#include "texkit/error.h"
#include "texkit/files.h"
#include "texkit/progress.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <streambuf>

namespace texkit {

namespace {

namespace fs = std::filesystem;

std::string folder_of(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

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

// name as written: absolute, or relative to dir.
std::string as_written(const std::string& name, const std::string& dir) {
    return !name.empty() && name[0] == '/' ? name : dir + name;
}

}  // namespace

std::string find_file(const std::string& written, const std::string& dir) {
    std::string name = written;
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
        name = name.substr(1, name.size() - 2);
    if (name.empty())
        return "";
    if (regular_file(as_written(name, dir)))
        return as_written(name, dir);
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

// The OBJ as tinyobjloader reads it, a chunk at a time. It counts the bytes
// (for progress), notes what tinyobjloader does not say (the names usemtl
// lines give, how many l and p lines there are), and hands each mtllib line
// on as "mtllib #K", K the index of its names as written in mtllibs:
// tinyobjloader would split a name at its spaces and drop its backslashes.
class ObjStream : public std::streambuf {
public:
    ObjStream(const std::string& path, const Limits& limits)
        : in_(std::fopen(path.c_str(), "rb")), check_(limits), max_line_(uint64_t(limits.max_line_bytes)) {}
    ~ObjStream() override {
        if (in_)
            std::fclose(in_);
    }
    ObjStream(const ObjStream&) = delete;
    ObjStream& operator=(const ObjStream&) = delete;
    bool is_open() const { return in_ != nullptr; }
    bool failed() const { return failed_; }  // a read error
    // The first problem ObjLineCheck found ("line N: what"), or "".
    const std::string& problem() const { return problem_; }
    const ObjLineCheck& checks() const { return check_; }

    std::function<void(uint64_t)> on_read;  // bytes read so far
    std::vector<std::string> mtllibs;       // each mtllib line's names, as written
    std::set<std::string> materials_used;   // usemtl names, as tinyobjloader takes them
    uint64_t polylines = 0, points = 0;     // l and p lines

protected:
    int_type underflow() override {
        while (gptr() == egptr()) {
            if (!problem_.empty() || (eof_ && raw_.empty()))
                return traits_type::eof();
            refill();
        }
        return traits_type::to_int_type(*gptr());
    }

private:
    static constexpr size_t kChunk = size_t(1) << 20;
    static bool line_end(char c) { return c == '\n' || c == '\r'; }

    // Reads a chunk after the partial line kept from the last one, and
    // passes on its complete lines (all of it at the end of the file). A
    // line longer than the limit stops the stream with its problem.
    void refill() {
        if (!eof_) {
            const size_t kept = raw_.size();
            raw_.resize(kept + kChunk);
            const size_t n = std::fread(raw_.data() + kept, 1, kChunk, in_);
            raw_.resize(kept + n);
            if (n < kChunk) {
                eof_ = true;
                failed_ = std::ferror(in_) != 0;
            }
            read_ += n;
            if (on_read)
                on_read(read_);
        }
        size_t end = raw_.size();
        if (!eof_) {
            while (end > 0 && !line_end(raw_[end - 1]))
                --end;
            if (end == 0) {
                if (raw_.size() > max_line_)
                    stop(check_.check(raw_.data(), raw_.data() + raw_.size(), line_ + 1));
                return;  // (read on: the line goes on)
            }
        }
        pass_on(raw_.data(), raw_.data() + end);
        if (problem_.empty())
            raw_.erase(raw_.begin(), raw_.begin() + std::ptrdiff_t(end));
        if (eof_ && problem_.empty() && raw_.empty())
            stop(check_.at_end());
        setg(out_.data(), out_.data(), out_.data() + (problem_.empty() ? out_.size() : 0));
    }

    void stop(const std::string& problem) {
        if (problem.empty())
            return;
        problem_ = problem;
        raw_.clear();
        eof_ = true;
    }

    // The line ends of [p, q): "\n", "\r\n" and a lone "\r" each end a line.
    void count_line_ends(const char* p, const char* q) {
        for (; p < q; ++p) {
            if (*p == '\n' && !after_cr_)
                ++line_;
            else if (*p == '\r')
                ++line_;
            after_cr_ = *p == '\r';
        }
    }

    void pass_on(const char* begin, const char* end) {
        out_.clear();
        const char* copied = begin;
        for (const char* p = begin; p < end;) {
            const char* q = p;
            while (q < end && !line_end(*q))
                ++q;
            if (q > p)
                after_cr_ = false;
            if (q > p) {
                const std::string problem = check_.check(p, q, line_ + 1);
                if (!problem.empty())
                    return stop(problem);
            }
            if (look_at(p, q)) {  // an mtllib line: "mtllib #K"
                out_.insert(out_.end(), copied, p);
                const std::string line = "mtllib #" + std::to_string(mtllibs.size() - 1);
                out_.insert(out_.end(), line.begin(), line.end());
                copied = q;
            }
            const char* r = q;
            while (r < end && line_end(*r))
                ++r;
            count_line_ends(q, r);
            p = r;
        }
        out_.insert(out_.end(), copied, end);
    }

    // Notes what line [p, q) says; true for an mtllib line (its names kept).
    bool look_at(const char* p, const char* q) {
        while (p < q && (*p == ' ' || *p == '\t'))
            ++p;
        auto keyword = [&](const char* k, size_t n) {
            return size_t(q - p) > n && std::equal(k, k + n, p) && (p[n] == ' ' || p[n] == '\t');
        };
        auto rest = [&](size_t n) {
            const char* b = p + n;
            while (b < q && (*b == ' ' || *b == '\t'))
                ++b;
            const char* e = q;
            while (e > b && (e[-1] == ' ' || e[-1] == '\t'))
                --e;
            return std::string(b, e);
        };
        if (keyword("mtllib", 6)) {
            mtllibs.push_back(rest(6));
            return true;
        }
        if (q - p >= 6 && std::equal(p, p + 6, "usemtl")) {  // (tinyobjloader takes the first word)
            const std::string name = rest(6);
            materials_used.insert(name.substr(0, name.find_first_of(" \t")));
        } else if (keyword("l", 1)) {
            ++polylines;
        } else if (keyword("p", 1)) {
            ++points;
        }
        return false;
    }

    std::FILE* in_;
    ObjLineCheck check_;
    uint64_t max_line_;
    std::vector<char> raw_, out_;
    bool eof_ = false, failed_ = false, after_cr_ = false;
    uint64_t read_ = 0, line_ = 0;  // bytes read; lines passed on
    std::string problem_;
};

// The material libraries an OBJ names (ObjStream's "mtllib #K"): found as
// find_file finds them next to the OBJ (the names of a line taken as one
// name, else one by one), each read once.
class MtlReader : public tinyobj::MaterialReader {
public:
    MtlReader(const ObjStream& stream, std::string dir, bool skip)
        : stream_(stream), dir_(std::move(dir)), skip_(skip) {}

    std::vector<std::string> read;                            // the files read
    std::vector<std::pair<std::string, std::string>> failed;  // a name as written, and why
    std::vector<std::pair<std::string, std::string>> moved;   // a name as written, and the file used
    std::vector<std::string> material_file;                   // the MTL of each material

    bool operator()(const std::string& id, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* map, std::string*, std::string*) override {
        const size_t k = id.size() > 1 && id[0] == '#' ? std::strtoul(id.c_str() + 1, nullptr, 10)
                                                       : stream_.mtllibs.size();
        if (skip_ || k >= stream_.mtllibs.size() || stream_.mtllibs[k].empty())
            return false;
        const std::string& names = stream_.mtllibs[k];
        const std::string whole = find_file(names, dir_);
        if (!whole.empty())
            return load(names, whole, materials, map);
        bool any = false;
        for (const std::string& name : split(names)) {
            const std::string found = find_file(name, dir_);
            if (found.empty())
                failed.emplace_back(name, "not found");
            else
                any = load(name, found, materials, map) || any;
        }
        return any;
    }

private:
    // The names of an mtllib line: separated by spaces, "\ " a space of a name.
    static std::vector<std::string> split(const std::string& names) {
        std::vector<std::string> out(1);
        for (size_t i = 0; i < names.size(); ++i) {
            const char c = names[i];
            if (c == '\\' && i + 1 < names.size() && names[i + 1] == ' ') {
                out.back() += ' ';
                ++i;
            } else if (c == ' ' || c == '\t') {
                if (!out.back().empty())
                    out.emplace_back();
            } else {
                out.back() += c;
            }
        }
        if (out.back().empty())
            out.pop_back();
        return out;
    }

    bool load(const std::string& name, const std::string& file, std::vector<tinyobj::material_t>* materials,
              std::map<std::string, int>* map) {
        if (std::find(read.begin(), read.end(), file) != read.end())
            return true;
        std::ifstream in(file, std::ios::binary);
        if (!in) {
            failed.emplace_back(name, "cannot be read");
            return false;
        }
        if (file != as_written(name, dir_))
            moved.emplace_back(name, file);
        std::string warnings, errors;  // (tinyobjloader's: nothing the user needs)
        tinyobj::LoadMtl(map, materials, &in, &warnings, &errors);
        material_file.resize(materials->size(), file);
        read.push_back(file);
        return true;
    }

    const ObjStream& stream_;
    std::string dir_;
    bool skip_;
};

// What tinyobjloader and the stream read of one OBJ.
struct ObjData {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::vector<std::string> material_file;  // the MTL of each material
    std::vector<std::string> mtl_read;
    std::vector<std::pair<std::string, std::string>> mtl_failed, mtl_moved;
    size_t mtllib_lines = 0;
    std::set<std::string> materials_used;
    uint64_t polylines = 0, points = 0;
    std::vector<std::pair<uint64_t, uint32_t>> big_faces;  // ObjLineCheck::big_faces
};

// Progress in steps: a report when the hundredth changes (a terminal) or
// the tenth (a log).
class Steps {
public:
    Steps(Progress* p, std::string what, uint64_t total, uint64_t unit = 1)
        : p_(p && p->enabled() ? p : nullptr), what_(std::move(what)), total_(std::max<uint64_t>(total, 1)),
          unit_(unit), per_(Progress::stderr_is_terminal() ? 100 : 10) {}
    void operator()(uint64_t done) {
        const int step = int(std::min<uint64_t>(done, total_) * per_ / total_);
        if (p_ && step != shown_) {
            shown_ = step;
            p_->update(what_, int((std::min(done, total_) + unit_ - 1) / unit_), int((total_ + unit_ - 1) / unit_));
        }
    }

private:
    Progress* p_;
    std::string what_;
    uint64_t total_, unit_;
    int per_, shown_ = -1;
};

// tinyobjloader's error for a broken file ("Failed parse `f' line(e.g. zero
// value for face index. line 7.)") in our words.
std::string parse_error(const std::string& err) {
    const size_t tick = err.find('`'), at = err.rfind("line ");
    if (tick == std::string::npos || tick + 1 >= err.size() || at == std::string::npos)
        return "is not a readable OBJ";
    const std::string line = err.substr(at + 5, err.find_first_not_of("0123456789", at + 5) - at - 5);
    return "is not a readable OBJ: line " + line + ": an '" + err.substr(tick + 1, 1) +
           "' element with an index of 0 (OBJ counts from 1)";
}

// Every index of every face inside the arrays tinyobjloader filled. The line
// check (objcheck.cpp) holds them to the file's own counts of v, vt and vn
// lines; where tinyobjloader reads a line otherwise (fuzzing found one), an
// index past its arrays is refused here rather than read.
void check_indices_read(const std::string& path, const ObjData& d) {
    const auto nv = d.attrib.vertices.size() / 3, nt = d.attrib.texcoords.size() / 2,
               nn = d.attrib.normals.size() / 3;
    for (const auto& shape : d.shapes)
        for (const tinyobj::index_t& i : shape.mesh.indices)
            if (i.vertex_index < 0 || size_t(i.vertex_index) >= nv || (i.texcoord_index >= 0 && size_t(i.texcoord_index) >= nt) ||
                (i.normal_index >= 0 && size_t(i.normal_index) >= nn))
                throw Error(path, "a face names vertex " + std::to_string(i.vertex_index + 1) + " of the " +
                                      std::to_string(nv) + " vertices that could be read (a v, vt or vn line "
                                      "that is not three, two or three numbers?)");
}

// The parse: tinyobjloader through ObjStream and MtlReader (triangulated;
// vertex colours only where every vertex has them).
ObjData parse_obj(const std::string& path, const ObjOptions& opts) {
    check_regular_file(path);
    ObjStream stream(path, opts.limits);
    if (!stream.is_open())
        throw Error(path, "cannot be opened");
    std::error_code ec;
    const uint64_t size = fs::file_size(path, ec);
    Steps steps(opts.progress, "reading " + path + " (MiB)", ec ? 1 : size, uint64_t(1) << 20);
    stream.on_read = [&](uint64_t n) { steps(n); };
    MtlReader mtl(stream, folder_of(path), opts.keep_material);
    std::istream in(&stream);
    std::string warnings, errors;  // (tinyobjloader's, for nobody's eyes)
    ObjData d;
    const bool ok = tinyobj::LoadObj(&d.attrib, &d.shapes, &d.materials, &warnings, &errors, &in, &mtl, false, false);
    if (stream.failed())
        throw Error(path, "could not be read (an I/O error)");
    if (!stream.problem().empty())
        throw Error(path, stream.problem());
    if (!ok)
        throw Error(path, parse_error(errors));
    d.material_file = std::move(mtl.material_file);
    d.mtl_read = std::move(mtl.read);
    d.mtl_failed = std::move(mtl.failed);
    d.mtl_moved = std::move(mtl.moved);
    d.mtllib_lines = stream.mtllibs.size();
    d.materials_used = std::move(stream.materials_used);
    d.polylines = stream.polylines;
    d.points = stream.points;
    d.big_faces = stream.checks().big_faces();
    check_indices_read(path, d);
    return d;
}

// A quad split along its shorter diagonal, as tinyobjloader splits it.
std::array<std::array<uint32_t, 3>, 2> split_quad(const tinyobj::attrib_t& a, const tinyobj::index_t* q) {
    auto at = [&](int k) {
        const size_t i = 3 * size_t(q[k].vertex_index);
        return Imath::V3f(a.vertices[i], a.vertices[i + 1], a.vertices[i + 2]);
    };
    if ((at(2) - at(0)).length2() < (at(3) - at(1)).length2())
        return {{{0, 1, 2}, {0, 2, 3}}};
    return {{{0, 1, 3}, {1, 2, 3}}};
}

// Every face as triangles: quads as tinyobjloader splits them, larger
// polygons by triangulate_polygon (linear for convex ones; tinyobjloader's
// ear clipping is quadratic: 20 s for a face of 100,000 corners).
void triangulate(const std::string& path, ObjData& d) {
    uint64_t face = 0;
    size_t big = 0;
    for (auto& shape : d.shapes) {
        tinyobj::mesh_t& m = shape.mesh;
        tinyobj::mesh_t t;
        t.indices.reserve(m.indices.size());
        size_t first = 0;
        for (size_t f = 0; f < m.num_face_vertices.size(); ++f, ++face) {
            uint32_t n = m.num_face_vertices[f];
            if (big < d.big_faces.size() && d.big_faces[big].first == face)
                n = d.big_faces[big++].second;
            // The corners counted per face must be the indices read (a face
            // line tinyobjloader reads otherwise than texkit's line check
            // would shift them: found by fuzzing, never read past the end).
            if (n < 3 || first + n > m.indices.size())
                throw Error(path, "a face of " + std::to_string(n) + " corners where " +
                                      std::to_string(m.indices.size() - std::min(first, m.indices.size())) +
                                      " indices are left: the file's faces cannot be read consistently");
            const int mid = f < m.material_ids.size() ? m.material_ids[f] : -1;
            auto emit = [&](const std::array<uint32_t, 3>& tri) {
                for (uint32_t k : tri)
                    t.indices.push_back(m.indices[first + k]);
                t.num_face_vertices.push_back(3);
                t.material_ids.push_back(mid);
            };
            if (n == 3) {
                emit({0, 1, 2});
            } else if (n == 4) {
                for (const auto& tri : split_quad(d.attrib, &m.indices[first]))
                    emit(tri);
            } else {
                std::vector<Imath::V3d> points(n);
                for (uint32_t k = 0; k < n; ++k) {
                    const size_t i = 3 * size_t(m.indices[first + k].vertex_index);
                    points[k] = Imath::V3d(d.attrib.vertices[i], d.attrib.vertices[i + 1], d.attrib.vertices[i + 2]);
                }
                for (const auto& tri : triangulate_polygon(points))
                    emit(tri);
            }
            first += n;
        }
        m.indices.swap(t.indices);
        m.num_face_vertices.swap(t.num_face_vertices);
        m.material_ids.swap(t.material_ids);
    }
}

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
                                              [&](const tinyobj::material_t& m) { return m.name == name; }))
                unknown.push_back(name);
        if (!unknown.empty())
            out.push_back(path + ": material" + (unknown.size() == 1 ? " " : "s ") + listed(unknown) +
                          (unknown.size() == 1 ? " is" : " are") +
                          (d.mtllib_lines ? " in no MTL it names" : " used, but it names no MTL (mtllib)") +
                          ": those faces have the default material");
    }
    if (d.polylines || d.points)
        out.push_back(path + ": " +
                      (d.polylines ? std::to_string(d.polylines) + " line element" + (d.polylines == 1 ? "" : "s") +
                                         " (l)"
                                   : "") +
                      (d.polylines && d.points ? " and " : "") +
                      (d.points ? std::to_string(d.points) + " point element" + (d.points == 1 ? "" : "s") + " (p)"
                                : "") +
                      " skipped: texrender draws faces only");
}

// The maps of one MTL that were found elsewhere than it says, or nowhere.
struct MapNotes {
    std::string mtl;
    std::vector<std::string> moved, missing;  // "KEY 'name' of material 'm'" (moved: "'file' for ...")
};

// A map as the MTL names it: the file find_file finds next to the MTL,
// with a note when it is not where the MTL says or nowhere ("": left out).
std::string find_map(const std::string& name, const char* key, const tinyobj::material_t& m, MapNotes& notes,
                     bool require_assets) {
    if (name.empty())
        return "";
    const std::string dir = folder_of(notes.mtl);
    if (!require_assets)
        return as_written(name, dir);
    const std::string found = find_file(name, dir);
    const std::string what = std::string(key) + " '" + name + "' of material '" + m.name + "'";
    if (found.empty()) {
        notes.missing.push_back(what);
    } else if (found != as_written(name, dir)) {
        notes.moved.push_back("'" + found + "' for " + what);
    }
    return found;
}

// An MTL material as texrender's: Kd, Ks (none under illum 0 and 1), Ns,
// map_Kd modulated (by Kd, or by 1 where Kd is black), norm or else
// map_Bump/bump as the normal map, with -bm as its scale.
SceneMaterial scene_material(const tinyobj::material_t& m, MapNotes& notes, const std::string& json_path,
                             bool require_assets) {
    SceneMaterial sm;
    sm.diffuse = {float(m.diffuse[0]), float(m.diffuse[1]), float(m.diffuse[2])};
    if (m.illum != 0 && m.illum != 1)
        sm.specular = {float(m.specular[0]), float(m.specular[1]), float(m.specular[2])};
    sm.shininess = std::clamp(double(m.shininess), 0.0, 1e4);
    sm.texture = find_map(m.diffuse_texname, "map_Kd", m, notes, require_assets);
    sm.mode = TextureMode::Modulate;
    if (!m.diffuse_texname.empty() && sm.diffuse == Imath::V3f(0, 0, 0))  // (Maya's way: the map is the colour)
        sm.diffuse = sm.texture.empty() ? SceneMaterial().diffuse : Imath::V3f(1, 1, 1);
    sm.normal_map = find_map(m.normal_texname, "norm", m, notes, require_assets);
    sm.bump_scale = m.normal_texopt.bump_multiplier;
    if (sm.normal_map.empty()) {
        sm.normal_map = find_map(m.bump_texname, "map_Bump", m, notes, require_assets);
        sm.bump_scale = m.bump_texopt.bump_multiplier;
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

// The faces' groups: one object per material the faces use (the default,
// -1, for faces without one, and for all when the scene gave the
// material), in the order of first use, with their triangle counts.
struct Groups {
    size_t materials = 0;  // how many the MTLs define
    bool keep_material = false;
    std::vector<int> material;
    std::vector<size_t> triangles;
    std::map<int, size_t> index;
    // The material of face f of a mesh, -1 for the default.
    int material_of(const tinyobj::mesh_t& mesh, size_t f) const {
        const int mid = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
        return keep_material || mid < 0 || size_t(mid) >= materials ? -1 : mid;
    }
};

Groups group_faces(const ObjData& d, bool keep_material) {
    Groups g;
    g.materials = d.materials.size();
    g.keep_material = keep_material;
    for (const auto& shape : d.shapes) {
        const auto& mesh = shape.mesh;
        for (size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
            if (mesh.num_face_vertices[f] != 3)
                continue;
            const int mid = g.material_of(mesh, f);
            const auto it = g.index.emplace(mid, g.material.size()).first;
            if (it->second == g.material.size()) {
                g.material.push_back(mid);
                g.triangles.push_back(0);
            }
            ++g.triangles[it->second];
        }
    }
    return g;
}

// The objects of the groups, each a copy of base with its material (an
// MTL's, mapped; the default keeps base's), storage reserved.
std::vector<SceneObject> make_objects(const ObjData& d, const Groups& g, const SceneObject& base, bool colours,
                                      const ObjOptions& opts, std::vector<std::string>& warnings) {
    std::vector<MapNotes> notes;
    std::vector<SceneObject> objects;
    for (size_t k = 0; k < g.material.size(); ++k) {
        SceneObject o = base;
        o.kind = SceneObject::Kind::Triangles;
        const int mid = g.material[k];
        if (mid >= 0) {
            const std::string mtl = size_t(mid) < d.material_file.size() ? d.material_file[size_t(mid)] : "";
            auto n = std::find_if(notes.begin(), notes.end(), [&](const MapNotes& x) { return x.mtl == mtl; });
            if (n == notes.end())
                n = notes.insert(notes.end(), MapNotes{mtl, {}, {}});
            o.material = scene_material(d.materials[size_t(mid)], *n, base.obj_json_path, opts.require_assets);
        }
        const size_t corners = 3 * g.triangles[k];
        o.positions.reserve(corners);
        o.stq.reserve(corners);
        o.normals.reserve(corners);
        if (colours && mid < 0)
            o.colors.reserve(corners);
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
bool read_corner(const tinyobj::attrib_t& a, const tinyobj::index_t& idx, CornerData& c) {
    const size_t pi = size_t(idx.vertex_index);
    if (idx.vertex_index < 0 || 3 * pi + 2 >= a.vertices.size() ||
        (idx.texcoord_index >= 0 && 2 * size_t(idx.texcoord_index) + 1 >= a.texcoords.size()) ||
        (idx.normal_index >= 0 && 3 * size_t(idx.normal_index) + 2 >= a.normals.size()))
        return false;
    c.p = Imath::V3d(a.vertices[3 * pi], a.vertices[3 * pi + 1], a.vertices[3 * pi + 2]);
    if (idx.texcoord_index >= 0) {
        const size_t ti = size_t(idx.texcoord_index);
        c.stq = Imath::V3d(a.texcoords[2 * ti], a.texcoords[2 * ti + 1], 1.0);
    }
    c.has_normal = idx.normal_index >= 0;
    if (c.has_normal) {
        const size_t ni = size_t(idx.normal_index);
        c.n = Imath::V3d(a.normals[3 * ni], a.normals[3 * ni + 1], a.normals[3 * ni + 2]);
    }
    if (3 * pi + 2 < a.colors.size())
        c.color = Imath::V3f(float(a.colors[3 * pi]), float(a.colors[3 * pi + 1]), float(a.colors[3 * pi + 2]));
    return true;
}

// Every triangle into its group's object; a corner without a normal gets
// the face's.
void fill_triangles(const std::string& path, const ObjData& d, const Groups& g, bool colours,
                    std::vector<SceneObject>& objects, Progress* progress) {
    size_t total = 0, done = 0;
    for (size_t t : g.triangles)
        total += t;
    Steps steps(progress, "making triangles of " + path, total);
    for (const auto& shape : d.shapes) {
        const auto& mesh = shape.mesh;
        size_t first = 0;  // the face's first index
        for (size_t f = 0; f < mesh.num_face_vertices.size(); first += mesh.num_face_vertices[f], ++f) {
            if (mesh.num_face_vertices[f] != 3)
                continue;
            const int mid = g.material_of(mesh, f);
            SceneObject& o = objects[g.index.at(mid)];
            const bool coloured = colours && mid < 0;
            CornerData c[3];
            for (size_t v = 0; v < 3; ++v)
                if (!read_corner(d.attrib, mesh.indices[first + v], c[v]))
                    throw Error(path, "has a face" + (shape.name.empty() ? "" : " (in '" + shape.name + "')") +
                                          " that refers to a vertex, texture coordinate or normal it does not "
                                          "define");
            Imath::V3d fn = (c[1].p - c[0].p).cross(c[2].p - c[0].p);
            fn = fn.length() > 0 ? fn.normalized() : Imath::V3d(0, 0, 1);
            for (const CornerData& k : c) {
                o.positions.push_back(k.p);
                o.stq.push_back(k.stq);
                o.normals.push_back(k.has_normal ? k.n : fn);
                if (coloured)
                    o.colors.push_back(k.color);
            }
            if (++done % 65536 == 0)
                steps(done);
        }
    }
    steps(total);
}

// Vertex colours, where every vertex has them: 0-255 values (any above 1)
// scaled to 0-1, with a warning. False when there are none.
bool prepare_colours(const std::string& path, ObjData& d, std::vector<std::string>& warnings) {
    auto& c = d.attrib.colors;
    if (c.empty() || c.size() != d.attrib.vertices.size())
        return false;
    if (*std::max_element(c.begin(), c.end()) > 1) {
        for (auto& v : c)
            v /= 255;
        warnings.push_back(path + ": vertex colours above 1 read as 0-255");
    }
    return true;
}

}  // namespace

ObjMesh read_obj(const std::string& path, const SceneObject& base, const ObjOptions& opts) {
    ObjData d = parse_obj(path, opts);
    triangulate(path, d);
    ObjMesh mesh;
    const Groups g = group_faces(d, opts.keep_material);
    if (g.material.empty())
        throw Error(path, "holds no triangles" + std::string(d.polylines || d.points
                                                                 ? " (only lines and points, which texrender "
                                                                   "does not draw)"
                                                                 : ""));
    report_obj(path, d, opts.keep_material, mesh.warnings);
    const bool colours = !opts.keep_diffuse && g.index.count(-1) && prepare_colours(path, d, mesh.warnings);
    mesh.objects = make_objects(d, g, base, colours, opts, mesh.warnings);
    fill_triangles(path, d, g, colours, mesh.objects, opts.progress);
    mesh.mtl_files = d.mtl_read;
    return mesh;
}

}  // namespace texkit
