// What obj.cpp (with objmaterials.cpp) and objtiny.cpp hand each other: an
// OBJ as read, by texkit's parallel parser (objparse.h) or by the reference
// reader (tinyobjloader through ObjLineCheck), before it is made into
// triangles. Not for callers of read_obj; tinyobjloader's types stay in
// objtiny.cpp.
#pragma once

#include "texkit/scene/obj.h"
#include "texkit/scene/objparse.h"
#include "texkit/sys/progress.h"

#include <algorithm>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace texkit {

// An MTL material: what texrender takes of tinyobjloader's material_t.
struct ObjMaterial {
    std::string name, file;  // file: the MTL that defines it
    float diffuse[3] = {0, 0, 0}, specular[3] = {0, 0, 0}, shininess = 1;
    int illum = 0;
    std::string diffuse_map, normal_map, bump_map;  // map_Kd, norm, map_Bump or bump, as written
    float normal_bump_scale = 1, bump_bump_scale = 1;  // their -bm
};

struct ObjData {
    ObjGeometry geo;
    std::vector<int> face_material;  // each face's: an index into materials, or -1
    std::vector<ObjMaterial> materials;
    std::vector<std::string> mtl_read;                                // the MTL files read
    std::vector<std::pair<std::string, std::string>> mtl_failed;      // a name as written, and why
    std::vector<std::pair<std::string, std::string>> mtl_moved;       // a name as written, and the file used
    size_t mtllib_lines = 0;
    std::set<std::string> materials_used;  // usemtl names, as tinyobjloader takes them
    std::string reference_read;            // ObjMesh::reference_read
};

// The OBJ through tinyobjloader and ObjLineCheck, one thread (objtiny.cpp),
// with its refusals: the reader of every file before issue 20.
ObjData read_obj_reference(const std::string& path, const ObjOptions& opts);

// The material libraries of the parsed lines, read in file order as
// tinyobjloader reads them (keep_material: none), and each face's material
// from the usemtl line before it.
void read_obj_materials(const std::string& path, bool keep_material, ObjData& d);

// Every index of every face inside the arrays read (the one place the
// reference reader's reading of a line can differ from ObjLineCheck's).
void check_indices_read(const std::string& path, const ObjGeometry& g);

// The faces as triangles, three corners and a material each.
struct ObjTriangles {
    std::vector<ObjCorner> corners;
    std::vector<int> material;
};

// Every face as triangles (objrepair.cpp): quads as tinyobjloader splits
// them, larger polygons by triangulate_polygon (linear for convex ones;
// tinyobjloader's ear clipping is quadratic), without the corners that
// repeat a vertex: one that names the vertex of the corner before, the
// rounds after the first of a ring that goes round more than once, a face
// left with fewer than 3. One warning line a kind (count and first line):
// faces whose repeats change what is drawn, faces of fewer than 3
// corners (left out by the readers), zero or non-finite normals (their
// corners take the face's normal, in obj.cpp), non-finite vt ((0, 0)) and textured faces without vt among faces
// with them (textured[m + 1]: whether material m has a map, [0] the
// default). A file of triangles without degenerate ones gives its arrays
// up. The same triangles whatever threads is (0: every core).
ObjTriangles obj_triangles(const std::string& path, ObjData& d, const std::vector<char>& textured, int threads,
                           std::vector<std::string>& warnings);

// The line (from 1) of element k (from 0) of an OBJ, found by reading it
// again (only for a warning): the k-th vn or vt line, f line of 3 corners
// or more (a face of ObjGeometry), or f line of fewer; 0 if there is none.
enum class ObjElement { Normal, Texcoord, Face, ShortFace };
uint64_t obj_line_of(const std::string& path, ObjElement what, uint64_t k);

// "PATH: line L: ONE: THEN_ONE" for n = 1, else
// "PATH: N MANY, the first at line L: THEN_MANY".
std::string obj_counted(const std::string& path, uint64_t n, uint64_t first_line, const std::string& one,
                        const std::string& many, const std::string& then_one, const std::string& then_many);

// name as written: absolute, or relative to dir.
std::string obj_as_written(const std::string& name, const std::string& dir);
// Whether find_file found name where it says: as written, or with '\' read
// as '/' (a Windows path, ".\tex\a.png", is where it says).
bool obj_where_it_says(const std::string& found, const std::string& name, const std::string& dir);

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

}  // namespace texkit
