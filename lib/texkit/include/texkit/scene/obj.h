// OBJ meshes and their MTL materials (issue 11), read the way a modelling
// tool or viewer reads them: leniently where a reader can make sense of the
// file, with one warning line a problem, and an error only where the file
// is broken. The OBJ is parsed by texkit's parallel parser (objparse.h),
// which reads it as tinyobjloader reads it; the files it cannot vouch for,
// and the MTL files, are read by tinyobjloader itself (objtiny.cpp).
//
//   - A face whose `usemtl` names a material no MTL defines, or whose
//     `mtllib` is missing or unreadable, has the default material (the
//     scene object's).
//   - File names as other systems write them (`mtllib`, `map_Kd`, ...) are
//     looked for next to the OBJ or MTL: as written, then with `\` as `/`,
//     then by their base name, each exactly and then ignoring case (find_file).
//     A map that is nowhere is left out (the material keeps its colours).
//     The scene's "maps" (ObjOptions::maps) put a baked file in a map's place.
//   - `l` and `p` lines are skipped; a file of nothing else holds no
//     triangles, which is an error.
//   - What exporters write that cannot be drawn as it is (issue 21), one
//     warning a kind with its count and first line (objrepair.cpp): a zero
//     or non-finite normal (its corners take the face's normal), a
//     non-finite vt (its corners take (0, 0)), a face of fewer than 3
//     corners (left out), a face that repeats its corners (a ring that goes
//     round more than once, fewer than 3 vertices: drawn without the
//     repeats), textured faces without vt among faces with them ((0, 0)). What cannot be drawn (an
//     index out of range, a position that is not finite) is an error.
//   - Vertex colours (`v x y z r g b`, all vertices or none) are the diffuse
//     colour of faces that have no MTL material, unless the scene's material
//     gives one; 0-255 values are scaled.
//   - MTL keys: Kd, Ks, Ns, map_Kd (modulated), norm, map_Bump and bump
//     (a tangent-space normal map; -bm is its bump_scale), illum 0 and 1 (no
//     highlight). Ka, Ke, d, Tr, map_Ks, map_d, map_Ka, disp, refl and the
//     PBR keys have no counterpart in texrender and are ignored.
//
// tinyobjloader's own warnings and errors never reach the user: what
// matters of them is turned into our messages.
#pragma once

#include "texkit/scene/scene.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace texkit {

class Progress;

// The checks texkit makes of each OBJ line itself, as the file streams by
// (tinyobjloader wraps indices, warns instead of failing, reads "nan"):
// lines of at most Limits::max_line_bytes and without NUL bytes; finite
// numbers in v lines; faces of at most
// Limits::max_face_vertices corners whose indices are 64-bit numbers, not
// 0, negative ones not before the first element. Each problem is "line N:
// what" (with how to raise a limit); "" when there is none. Faces of fewer
// than 3 corners are counted, not refused (read_obj warns).
class ObjLineCheck {
public:
    explicit ObjLineCheck(const Limits& limits);
    // Line number `line` of the file, [p, q) without its line end.
    std::string check(const char* p, const char* q, uint64_t line);
    // Positive indices beyond what the whole file defines (they may refer
    // forward).
    std::string at_end() const;
    // The faces of 256 corners or more (tinyobjloader counts corners in a
    // byte): (the face's number in the file, from 0; its corners).
    const std::vector<std::pair<uint64_t, uint32_t>>& big_faces() const { return big_faces_; }
    // The faces of fewer than 3 corners (which tinyobjloader drops).
    uint64_t short_faces() const { return short_faces_; }
    // The faces of 3 corners or more so far (those tinyobjloader keeps).
    uint64_t faces() const { return faces_; }

private:
    std::string numbers(const char* p, const char* q, int kind);
    std::string face(const char* p, const char* q, uint64_t line);
    std::string index(std::string_view part, int kind, uint64_t line);
    Limits limits_;
    int64_t count_[3] = {0, 0, 0};  // v, vt, vn lines so far
    int64_t max_[3] = {0, 0, 0};    // the largest positive index of each
    uint64_t max_line_[3] = {0, 0, 0};
    uint64_t faces_ = 0, short_faces_ = 0;
    std::vector<std::pair<uint64_t, uint32_t>> big_faces_;
};

// A polygon of n >= 3 corners as n - 2 triangles (indices into points),
// by ear clipping in the plane of its Newell normal, testing each ear
// against the reflex corners near it only (a grid): O(n log n) at most
// for a convex polygon, in rounds around the ring. What a
// self-crossing or degenerate polygon leaves is split as a fan.
std::vector<std::array<uint32_t, 3>> triangulate_polygon(const std::vector<Imath::V3d>& points);

struct ObjOptions {
    // The scene's "maps": a map an MTL names (as written, or by its base
    // name, ignoring case) and the file used for it instead (a baked
    // asset). Every other map is looked for by find_file next to its MTL,
    // whatever the caller (a render of any AOV, a bake): one lookup.
    std::vector<std::pair<std::string, std::string>> maps;
    // The scene gave the object's material: no MTL is read; and one with a
    // diffuse colour: no vertex colour is used.
    bool keep_material = false, keep_diffuse = false;
    // Reports the parse (bytes) and the making of triangles; may be null.
    Progress* progress = nullptr;
    // Faces and lines (max_face_vertices, max_line_bytes).
    Limits limits;
    // The parse's and the triangles' threads (0: every core), and the bytes
    // of the file a task parses; the mesh is the same whatever they are.
    int threads = 0;
    int64_t chunk_bytes = int64_t(4) << 20;
    // Reads the file with the reference reader (tinyobjloader through
    // ObjLineCheck, one thread), as every file was read before issue 20:
    // what the parallel parser is tested against.
    bool reference = false;
};

struct ObjMesh {
    // One Triangles object per material the faces use (faces without one
    // share the default), in the order of first use; each a copy of the base.
    std::vector<SceneObject> objects;
    std::vector<std::string> mtl_files;  // the material libraries read
    std::vector<std::string> warnings;   // one line each, "FILE: what"
    // "" when the parallel parser read the file; otherwise why the
    // reference reader did ("a 'vw' line", ...).
    std::string reference_read;
};

// Reads the OBJ at path. base gives each object its transform, name and the
// default material; base.obj_json_path names where the scene asked for it.
// Throws Error(path, what), what a predicate ("holds no triangles").
ObjMesh read_obj(const std::string& path, const SceneObject& base, const ObjOptions& opts = {});

// Where a file that another system named is, relative to dir (a folder
// ending in '/', or ""): name as written (absolute or relative to dir), then
// with '\' read as '/', then its base name in dir; each exactly, then
// ignoring case. Surrounding double quotes are dropped. "" when none is a
// regular file.
std::string find_file(const std::string& name, const std::string& dir);

}  // namespace texkit
