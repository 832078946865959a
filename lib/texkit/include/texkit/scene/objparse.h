// texkit's own OBJ parser (issue 20): the file's line ranges read and parsed
// on the tool's threads, into what tinyobjloader reads of the same file.
//
// It reads the files that tinyobjloader and ObjLineCheck (obj.h) read
// without a word: every line ObjLineCheck passes and tinyobjloader reads
// the same way. Numbers are tinyobjloader's (its digit-by-digit reading,
// step for step, so the same float, not the nearest one), ObjLineCheck's
// test of them is its own (std::from_chars: finite positions); face
// indices are read with std::from_chars and held to ObjLineCheck's rules
// (at most max_face_vertices corners, fewer than 3 counted and left out, no 0, negative ones not before the
// first element, positive ones not past the file's last). A file it cannot
// vouch for (a refusal, a line the two readers would read apart, such as
// "f 1/2/", "vw", a "v" of no numbers, an exponent over 9999) is left to
// the reference reader (objtiny.cpp: tinyobjloader through ObjLineCheck),
// which refuses or reads it as before, with the same one-line messages.
//
// The file is cut into chunks of chunk_bytes; a chunk holds the lines that
// start in it, and is parsed with nothing of the chunks before it: a
// negative index is resolved, and checked, once the counts before its chunk
// are known. The result does not depend on the chunk size or the threads.
#pragma once

#include "texkit/core/limits.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace texkit {

// A corner of a face: indices from 0 into ObjGeometry's arrays, -1 for none
// (tinyobjloader's index_t).
struct ObjCorner {
    int32_t v = -1, vt = -1, vn = -1;
};

// An mtllib line (its names as written, without the blanks around them) or
// a usemtl line (its first word), after faces_before faces of the file.
struct ObjMaterialLine {
    bool library = false;
    std::string name;
    uint64_t faces_before = 0;
};

// An OBJ's geometry as tinyobjloader reads it.
struct ObjGeometry {
    std::vector<float> vertices, texcoords, normals;  // 3, 2 and 3 values an element
    std::vector<float> colors;                        // 3 a vertex if every v line has them, else none
    std::vector<ObjCorner> corners;                   // the faces' corners, in file order
    std::vector<uint32_t> face_sizes;                 // corners a face
    std::vector<ObjMaterialLine> material_lines;      // in file order
    uint64_t polylines = 0, points = 0;               // l and p lines
    uint64_t short_faces = 0;                         // f lines of fewer than 3 corners (left out)
};

struct ObjParseOptions {
    Limits limits;                          // max_face_vertices, max_line_bytes
    int threads = 0;                        // 0: every core
    int64_t chunk_bytes = int64_t(4) << 20; // the file's share of one task
    // Bytes read so far; called from the tasks, one call at a time.
    std::function<void(uint64_t)> on_read;
};

// Reads the OBJ at path (a regular file) into out. "" when it did;
// otherwise why the reference reader must read it ("a 'vw' line", ...), out
// then unspecified.
std::string parse_obj_lines(const std::string& path, const ObjParseOptions& opts, ObjGeometry& out);

// --- The parts of the parser (objparse.cpp, objchunks.cpp) ------------------

// What one chunk's lines hold, parsed without the chunks before it.
struct ObjChunk {
    ObjGeometry geo;
    bool all_colors = true;  // every v line had r g b (geo.colors then holds them)
    // The corners (3 * corner + kind) of negative indices: resolved against
    // this chunk's own counts, to be moved by the counts before it.
    std::vector<uint64_t> relative;
    int64_t count[3] = {0, 0, 0};            // v, vt and vn lines
    int64_t max_index[3] = {0, 0, 0};        // the largest positive index of each (from 1)
    int64_t min_relative[3] = {0, 0, 0};     // the least resolved negative one (< 0: before the chunk)
    const char* unsure = nullptr;            // why the reference reader must read the file
};

// Parses the lines of [p, q) (whole lines, no line ends) into chunk.
void parse_obj_range(const char* p, const char* q, const Limits& limits, ObjChunk& chunk);

// task(i) for i in [0, n): on the threads, or on the calling thread alone
// when there is one task or one thread (a small file wakes no pool).
void obj_tasks(int64_t n, int threads, const std::function<void(int64_t)>& task);

// tinyobjloader's reading of a number, [s, e) one word: false where it
// takes the default instead; unsure where this copy might read otherwise
// (an exponent over 9999).
bool tinyobj_number(const char* s, const char* e, double& value, bool& unsure);

}  // namespace texkit
