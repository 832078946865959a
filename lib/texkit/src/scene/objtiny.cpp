// The reference OBJ reader: tinyobjloader through ObjLineCheck, one thread,
// as texkit read every OBJ before issue 20. texkit's parallel parser
// (objparse.h) leaves it the files it cannot vouch for, and the tests hold
// the parser to it. MTL files are always read here, by tinyobjloader.
#include "texkit/scene/objdata.h"

#include "texkit/core/error.h"
#include "texkit/sys/files.h"

#include <tiny_obj_loader.h>

#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <streambuf>

namespace texkit {

namespace {

// The OBJ as tinyobjloader reads it, a chunk at a time. It counts the bytes
// (for progress) and notes what tinyobjloader does not say or says
// otherwise: the mtllib and usemtl lines as written (it would split a
// library's name at its spaces and drop its backslashes, and keep a
// material's first word), and how many l and p lines there are.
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
    // The mtllib and usemtl lines, in file order, each with the faces
    // before it: tinyobjloader's own usemtl takes only a name's first
    // word, so the materials are the parallel parser's (read_obj_materials).
    std::vector<ObjMaterialLine> material_lines;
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
            if (read_ == 0 && n >= 3 && std::memcmp(raw_.data(), "\xEF\xBB\xBF", 3) == 0)
                raw_.erase(raw_.begin(), raw_.begin() + 3);  // UTF-8's byte-order mark (as the parallel parser)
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
            look_at(p, q);
            const char* r = q;
            while (r < end && line_end(*r))
                ++r;
            count_line_ends(q, r);
            p = r;
        }
        out_.assign(begin, end);
    }

    // Notes what line [p, q) says.
    void look_at(const char* p, const char* q) {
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
            material_lines.push_back({true, rest(6), check_.faces()});
        } else if (q - p >= 6 && std::equal(p, p + 6, "usemtl")) {
            material_lines.push_back({false, rest(6), check_.faces()});
        } else if (keyword("l", 1)) {
            ++polylines;
        } else if (keyword("p", 1)) {
            ++points;
        }
    }

    std::FILE* in_;
    ObjLineCheck check_;
    uint64_t max_line_;
    std::vector<char> raw_, out_;
    bool eof_ = false, failed_ = false, after_cr_ = false;
    uint64_t read_ = 0, line_ = 0;  // bytes read; lines passed on
    std::string problem_;
};

// The material libraries an OBJ names ("mtllib #K", K the index of a line's
// names as written in mtllibs): found as find_file finds them next to the
// OBJ (the names of a line taken as one name, else one by one), each read
// once.
class MtlReader : public tinyobj::MaterialReader {
public:
    MtlReader(const std::vector<std::string>& mtllibs, std::string dir, bool skip)
        : mtllibs_(mtllibs), dir_(std::move(dir)), skip_(skip) {}

    std::vector<std::string> read;                            // the files read
    std::vector<std::pair<std::string, std::string>> failed;  // a name as written, and why
    std::vector<std::pair<std::string, std::string>> moved;   // a name as written, and the file used
    std::vector<std::string> material_file;                   // the MTL of each material

    bool operator()(const std::string& id, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* map, std::string*, std::string*) override {
        const size_t k =
            id.size() > 1 && id[0] == '#' ? std::strtoul(id.c_str() + 1, nullptr, 10) : mtllibs_.size();
        if (skip_ || k >= mtllibs_.size() || mtllibs_[k].empty())
            return false;
        const std::string& names = mtllibs_[k];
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
        if (!obj_where_it_says(file, name, dir_))
            moved.emplace_back(name, file);
        std::string warnings, errors;  // (tinyobjloader's: nothing the user needs)
        tinyobj::LoadMtl(map, materials, &in, &warnings, &errors);
        material_file.resize(materials->size(), file);
        read.push_back(file);
        return true;
    }

    const std::vector<std::string>& mtllibs_;
    std::string dir_;
    bool skip_;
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

// tinyobjloader's materials as texkit's, each with the MTL it came from.
std::vector<ObjMaterial> materials_of(const std::vector<tinyobj::material_t>& ms,
                                      const std::vector<std::string>& files) {
    std::vector<ObjMaterial> out;
    for (size_t k = 0; k < ms.size(); ++k) {
        const tinyobj::material_t& m = ms[k];
        ObjMaterial o;
        o.name = m.name;
        o.file = k < files.size() ? files[k] : "";
        std::copy(m.diffuse, m.diffuse + 3, o.diffuse);
        std::copy(m.specular, m.specular + 3, o.specular);
        o.shininess = m.shininess;
        o.illum = m.illum;
        o.diffuse_map = m.diffuse_texname;
        o.normal_map = m.normal_texname;
        o.bump_map = m.bump_texname;
        o.normal_bump_scale = m.normal_texopt.bump_multiplier;
        o.bump_bump_scale = m.bump_texopt.bump_multiplier;
        out.push_back(std::move(o));
    }
    return out;
}

void take_mtl(MtlReader& mtl, const std::vector<tinyobj::material_t>& materials, ObjData& d) {
    d.materials = materials_of(materials, mtl.material_file);
    d.mtl_read = std::move(mtl.read);
    d.mtl_failed = std::move(mtl.failed);
    d.mtl_moved = std::move(mtl.moved);
}

// tinyobjloader's shapes as one ObjGeometry: every index (checked against
// the arrays), then the faces in order, each with its count (those of 256
// corners or more from ObjLineCheck: tinyobjloader counts them in a byte)
// and material, and only the corners they use. The counts must be the
// indices read: a face line tinyobjloader reads otherwise than the line
// check would shift them (found by fuzzing).
void flatten(const std::string& path, tinyobj::attrib_t& a, const std::vector<tinyobj::shape_t>& shapes,
             const std::vector<std::pair<uint64_t, uint32_t>>& big_faces, ObjData& d) {
    ObjGeometry& g = d.geo;
    g.vertices.swap(a.vertices);
    g.texcoords.swap(a.texcoords);
    g.normals.swap(a.normals);
    g.colors.swap(a.colors);
    for (const auto& shape : shapes)
        for (const tinyobj::index_t& i : shape.mesh.indices)
            g.corners.push_back({i.vertex_index, i.texcoord_index, i.normal_index});
    check_indices_read(path, g);
    size_t base = 0, kept = 0, big = 0;
    uint64_t face = 0;
    for (const auto& shape : shapes) {
        const tinyobj::mesh_t& m = shape.mesh;
        size_t first = 0;  // the face's first index in the shape
        for (size_t f = 0; f < m.num_face_vertices.size(); ++f, ++face) {
            uint32_t n = m.num_face_vertices[f];
            if (big < big_faces.size() && big_faces[big].first == face)
                n = big_faces[big++].second;
            if (n < 3 || first + n > m.indices.size())
                throw Error(path, "a face of " + std::to_string(n) + " corners where " +
                                      std::to_string(m.indices.size() - std::min(first, m.indices.size())) +
                                      " indices are left: the file's faces cannot be read consistently");
            if (kept != base + first)
                std::copy_n(g.corners.begin() + std::ptrdiff_t(base + first), n, g.corners.begin() + std::ptrdiff_t(kept));
            kept += n;
            first += n;
            g.face_sizes.push_back(n);
        }
        base += m.indices.size();
    }
    g.corners.resize(kept);
}

}  // namespace

ObjData read_obj_reference(const std::string& path, const ObjOptions& opts) {
    check_regular_file(path);
    ObjStream stream(path, opts.limits);
    if (!stream.is_open())
        throw Error(path, "cannot be opened");
    std::error_code ec;
    const uint64_t size = std::filesystem::file_size(path, ec);
    Steps steps(opts.progress, "reading " + path + " (MiB)", ec ? 1 : size, uint64_t(1) << 20);
    stream.on_read = [&](uint64_t n) { steps(n); };
    std::istream in(&stream);
    std::string warnings, errors;  // (tinyobjloader's, for nobody's eyes)
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    // (No material reader: the materials are read_obj_materials', below.)
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &errors, &in, nullptr, false, false);
    if (stream.failed())
        throw Error(path, "could not be read (an I/O error)");
    if (!stream.problem().empty())
        throw Error(path, stream.problem());
    if (!ok)
        throw Error(path, parse_error(errors));
    ObjData d;
    d.geo.polylines = stream.polylines;
    d.geo.points = stream.points;
    d.geo.short_faces = stream.checks().short_faces();
    flatten(path, attrib, shapes, stream.checks().big_faces(), d);
    d.geo.material_lines = std::move(stream.material_lines);
    read_obj_materials(path, opts.keep_material, d);
    return d;
}

void read_obj_materials(const std::string& path, bool keep_material, ObjData& d) {
    std::vector<std::string> libraries;
    for (const ObjMaterialLine& l : d.geo.material_lines)
        if (l.library)
            libraries.push_back(l.name);
    MtlReader mtl(libraries, folder_prefix(path), keep_material);
    std::vector<tinyobj::material_t> materials;
    std::map<std::string, int> map;
    d.face_material.assign(d.geo.face_sizes.size(), -1);
    size_t k = 0;
    int current = -1;  // (tinyobjloader's: the last usemtl's, when it named a material read by then)
    uint64_t from = 0;
    for (const ObjMaterialLine& l : d.geo.material_lines) {
        if (l.library) {
            std::string warnings, errors;
            mtl("#" + std::to_string(k++), &materials, &map, &warnings, &errors);
            continue;
        }
        d.materials_used.insert(l.name);
        std::fill(d.face_material.begin() + std::ptrdiff_t(from), d.face_material.begin() + std::ptrdiff_t(l.faces_before),
                  current);
        from = l.faces_before;
        const auto it = map.find(l.name);
        current = it == map.end() ? -1 : it->second;
    }
    std::fill(d.face_material.begin() + std::ptrdiff_t(from), d.face_material.end(), current);
    take_mtl(mtl, materials, d);
    d.mtllib_lines = libraries.size();
}

}  // namespace texkit
