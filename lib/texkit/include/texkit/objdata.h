// What obj.cpp and objtiny.cpp hand each other: an OBJ as read, by texkit's
// parallel parser (objparse.h) or by the reference reader (tinyobjloader
// through ObjLineCheck), before it is made into triangles. Not for callers
// of read_obj; tinyobjloader's types stay in objtiny.cpp.
#pragma once

#include "texkit/obj.h"
#include "texkit/objparse.h"
#include "texkit/progress.h"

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

std::string obj_folder_of(const std::string& path);
// name as written: absolute, or relative to dir.
std::string obj_as_written(const std::string& name, const std::string& dir);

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
