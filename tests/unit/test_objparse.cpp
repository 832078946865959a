// texkit's parallel OBJ parser (objparse.h) against the reference reader
// (tinyobjloader through ObjLineCheck): the same meshes to the bit, the same
// refusals with the same messages, wherever the chunks end.
#include "helpers.h"

#include "texkit/core/error.h"
#include "texkit/scene/obj.h"
#include "texkit/scene/objparse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

using namespace texkit;

namespace {

void write(const std::string& path, const std::string& text) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

// The options of a parallel read in chunks of `chunk` bytes, or of the reference reader.
ObjOptions parallel(int64_t chunk, int threads = 2) {
    ObjOptions o;
    o.chunk_bytes = chunk;
    o.threads = threads;
    return o;
}

ObjOptions reference() {
    ObjOptions o;
    o.reference = true;
    return o;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Every object the same to the bit (NaN included), the same warnings and MTL files.
void expect_same_mesh(const ObjMesh& a, const ObjMesh& b) {
    EXPECT_EQ(a.warnings, b.warnings);
    EXPECT_EQ(a.mtl_files, b.mtl_files);
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (size_t k = 0; k < a.objects.size(); ++k) {
        const SceneObject &x = a.objects[k], &y = b.objects[k];
        EXPECT_TRUE(same_bytes(x.positions, y.positions)) << "object " << k;
        EXPECT_TRUE(same_bytes(x.stq, y.stq)) << "object " << k;
        EXPECT_TRUE(same_bytes(x.normals, y.normals)) << "object " << k;
        EXPECT_TRUE(same_bytes(x.colors, y.colors)) << "object " << k;
        EXPECT_EQ(x.material.diffuse, y.material.diffuse) << "object " << k;
        EXPECT_EQ(x.material.texture, y.material.texture) << "object " << k;
        EXPECT_EQ(x.material.json_path, y.material.json_path) << "object " << k;
    }
}

std::string error_of(const std::string& path, const ObjOptions& opts) {
    try {
        read_obj(path, SceneObject(), opts);
    } catch (const Error& e) {
        return e.message();
    }
    return "";
}

// A grid of n x n quads: positions, texture coordinates and normals, with
// faces as quads, triangles split from them, negative indices and two
// materials, in every number form a writer uses.
std::string generated_obj(int n) {
    std::string t = "# generated\nmtllib two.mtl\no grid\n";
    char buf[256];
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double x = i * 0.37 - 2.1, y = std::sin(i * 0.3) * std::cos(j * 0.2), z = j * -0.41;
            const char* form = (i + j) % 3 == 0 ? "v %.9g %.6f %.3e\n" : (i + j) % 3 == 1 ? "v %f %.17g %g\n"
                                                                                          : "v  %.4f\t%.8f %.12f \n";
            std::snprintf(buf, sizeof buf, form, x, y, z);
            t += buf;
            std::snprintf(buf, sizeof buf, "vt %.7f %.5f\nvn %.6f %.6f 1\n", i / double(n), j / double(n), y * 0.1,
                          -y * 0.2);
            t += buf;
        }
    const int m = (n + 1) * (n + 1) + 1;
    for (int j = 0; j < n; ++j) {
        t += j % 7 == 3 ? "usemtl red\n" : j % 7 == 5 ? "usemtl blue\ng part\n" : "";
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 1, d = c + 1;
            if ((i + j) % 4 == 0)
                std::snprintf(buf, sizeof buf, "f %d/%d/%d %d/%d/%d %d/%d/%d %d/%d/%d\n", a, a, a, b, b, b, d, d, d, c,
                              c, c);
            else if ((i + j) % 4 == 1)
                std::snprintf(buf, sizeof buf, "f %d//%d %d//%d %d//%d\nf %d %d %d\n", a, a, b, b, d, d, a, d, c);
            else if ((i + j) % 4 == 2)
                std::snprintf(buf, sizeof buf, "f %d/%d %d/%d %d/%d\nf\t%d/%d/%d %d/%d/%d %d/%d/%d \n", a, a, b, b, d,
                              d, a, a, a, d, d, d, c, c, c);
            else  // (negative: back from the last of the (n + 1)^2)
                std::snprintf(buf, sizeof buf, "s 1\nf %d/%d/%d %d//%d %d\nf %d %d %d\n", a - m, a - m, a - m, b - m,
                              b - m, d - m, a, d, c);
            t += buf;
        }
    }
    return t;
}

}  // namespace

TEST(ObjParse, ReadsWhatTinyobjloaderReadsToTheBit) {
    const std::string d = texkit_test::scratch("obj_parse_same") + "/";
    write(d + "two.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
    write(d + "grid.obj", generated_obj(240));  // 115k triangles, 7 MB: chunks of 4 MiB, 64 KiB and 4099 bytes
    const ObjMesh want = read_obj(d + "grid.obj", SceneObject(), reference());
    ASSERT_EQ(want.objects.size(), 3u);
    for (int64_t chunk : {int64_t(4) << 20, int64_t(65536), int64_t(4099)}) {
        for (int threads : {1, 2}) {
            const ObjMesh got = read_obj(d + "grid.obj", SceneObject(), parallel(chunk, threads));
            EXPECT_EQ(got.reference_read, "") << chunk;
            expect_same_mesh(got, want);
        }
    }
}

// assimp's space_in_material_name.obj: a material's name is the rest of
// the newmtl and usemtl lines (tinyobjloader's own usemtl keeps only the
// first word, and found no such material), in both readers.
TEST(ObjParse, MaterialNamesMayHoldSpaces) {
    const std::string d = texkit_test::scratch("obj_parse_material_spaces") + "/";
    write(d + "m.mtl", "newmtl Hard\nKd 1 0 0\nnewmtl Hard Shiny Plastic White \nKd 0 0 1\n");
    write(d + "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                       "usemtl Hard Shiny Plastic White\t\r\nf 1 2 3\nf 1 2\nusemtl Hard\nf 1 3 4\n"
                       "usemtl   Hard Shiny Plastic White\nf 1 2 4\n");
    for (const ObjOptions& o : {reference(), parallel(4099), parallel(7, 1)}) {
        const ObjMesh m = read_obj(d + "m.obj", SceneObject(), o);
        ASSERT_EQ(m.objects.size(), 2u) << o.reference;
        EXPECT_EQ(m.objects[0].material.diffuse, Imath::V3f(0, 0, 1)) << o.reference;
        EXPECT_EQ(m.objects[0].positions.size(), 6u) << o.reference;  // two triangles
        EXPECT_EQ(m.objects[1].material.diffuse, Imath::V3f(1, 0, 0)) << o.reference;
        for (const std::string& w : m.warnings)
            EXPECT_EQ(w.find("in no MTL"), std::string::npos) << w;
    }
}

// A byte-order mark: UTF-8's is no part of line 1 (Notepad writes it);
// UTF-16 is refused with how to convert it (assimp's box_UTF16BE.obj).
TEST(ObjParse, ByteOrderMarks) {
    const std::string d = texkit_test::scratch("obj_parse_bom") + "/";
    write(d + "utf8.obj", "\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
    for (const ObjOptions& o : {reference(), parallel(4099), parallel(2, 1)}) {
        const ObjMesh m = read_obj(d + "utf8.obj", SceneObject(), o);
        ASSERT_EQ(m.objects.size(), 1u) << o.reference;
        EXPECT_EQ(m.objects[0].positions.size(), 3u) << o.reference;
    }
    write(d + "utf16.obj", std::string("\xFE\xFF\0v\0 \0" "0\0\n", 10));
    for (const ObjOptions& o : {reference(), parallel(4099)})
        EXPECT_EQ(error_of(d + "utf16.obj", o),
                  d + "utf16.obj: is UTF-16 text (it begins with a byte-order mark), and an OBJ is read as UTF-8: "
                      "convert it first (iconv -f UTF-16 -t UTF-8 IN.obj > OUT.obj)");
}

TEST(ObjParse, ReadsNumbersAsTinyobjloaderDoes) {
    // Its digit-by-digit reading, not the nearest float: long mantissas,
    // exponents, leading and trailing points, signs, junk after a number,
    // words that are no number (0), colours of three numbers or none.
    const std::string d = texkit_test::scratch("obj_parse_numbers") + "/";
    const char* words[] = {"0.1",   "0.30000000000000004", "123456789012345678901234567890", "-.5",  "+.25",
                           "5.",    "-0",                  "1e5",   "1.5E-3", "2.5e+2",  "-7.e1",  ".",      "-.",
                           "1.5x",  "3x4",                 "0e400", "9.999999999999999e-39", "1e-38", "0.000001",
                           "3.14159265358979323846264338327950288", "1e", "1e+", "x", "+-5", "--1", "0x1p3",
                           "16777217", "0.1000000000000000055511151231257827", "1234.5678e-2", "7e0", "7e-0",
                           "7.6678e+08", "3.2591705e+07", "8.941022e+07"};
    const size_t n = sizeof words / sizeof words[0];
    std::string t;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; j += 7)
            t += std::string("v ") + words[i] + " " + words[j] + " " + words[(i + j) % n] + "\nvt " + words[j] + " " +
                 words[i] + "\n";
    t += "v 1 2 3 0.5 0.25 1\nv 1 2 3 0.5 x 1\n";
    for (size_t k = 1; k + 2 <= n * ((n + 6) / 7); k += 3)
        t += "f " + std::to_string(k) + "/" + std::to_string(k) + " " + std::to_string(k + 1) + "/" +
             std::to_string(k + 1) + " " + std::to_string(k + 2) + "/" + std::to_string(k + 2) + "\n";
    write(d + "n.obj", t);
    const ObjMesh got = read_obj(d + "n.obj", SceneObject(), parallel(512));
    EXPECT_EQ(got.reference_read, "");
    expect_same_mesh(got, read_obj(d + "n.obj", SceneObject(), reference()));
    // Where the nearest float is the other neighbour: tinyobjloader's.
    write(d + "e.obj", "v 3.2591705e+07 7.6678e+08 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
    const ObjMesh e = read_obj(d + "e.obj", SceneObject(), parallel(9));
    EXPECT_EQ(e.objects[0].positions[0], Imath::V3d(32591706, 766779968, 0));  // (std::from_chars: 32591704, 766780032)
    // Colours on every vertex: kept, the same.
    write(d + "c.obj", "v 0 0 0 1 0.5e0 .25\nv 1 0 0 0 1 0\nv 1 1 0 0 0 1\nf 1 2 3\n");
    const ObjMesh c = read_obj(d + "c.obj", SceneObject(), parallel(9));
    EXPECT_EQ(c.objects[0].colors[0], Imath::V3f(1, 0.5f, 0.25f));
    expect_same_mesh(c, read_obj(d + "c.obj", SceneObject(), reference()));
}

TEST(ObjParse, KnownAnswers) {
    const std::string d = texkit_test::scratch("obj_parse_known") + "/";
    // A quad split along its shorter diagonal; negative indices; a normal of
    // the file's and the face's own.
    write(d + "q.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nvt 0.5 0.25\nvn 0 0 2\nf 1/1 2/1 3/1 4/1\n"
                       "f -4//-1 -3//1 -1\n");
    const ObjMesh m = read_obj(d + "q.obj", SceneObject(), parallel(5));
    EXPECT_EQ(m.reference_read, "");
    ASSERT_EQ(m.objects.size(), 1u);
    const SceneObject& o = m.objects[0];
    const std::vector<Imath::V3d> p = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0},
                                       {0, 0, 0}, {2, 0, 0}, {0, 1, 0}};
    EXPECT_EQ(o.positions, p);  // (0,1,3), (1,2,3): the diagonals are equal, the second is taken
    EXPECT_EQ(o.stq[0], Imath::V3d(0.5, 0.25, 1));
    EXPECT_EQ(o.stq[6], Imath::V3d(0, 0, 1));  // no vt: (0, 0, 1)
    EXPECT_EQ(o.normals[6], Imath::V3d(0, 0, 2));  // the file's, as written
    EXPECT_EQ(o.normals[8], Imath::V3d(0, 0, 1));  // the face's
    // A pentagon (ear clipping), materials by usemtl before and after the
    // mtllib line, l and p lines counted.
    write(d + "m.mtl", "newmtl red\nKd 1 0 0\n");
    write(d + "p.obj", "v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.5 0\nv -0.5 1 0\nusemtl red\nf 1 2 3\n"
                       "mtllib m.mtl\nf 1 2 3 4 5\nusemtl red\nf 3 4 5\nl 1 2\np 1\np 2\n");
    const ObjMesh pm = read_obj(d + "p.obj", SceneObject(), parallel(11));
    EXPECT_EQ(pm.reference_read, "");
    ASSERT_EQ(pm.objects.size(), 2u);
    EXPECT_EQ(pm.objects[0].positions.size(), 3u * 4);  // before the MTL was read: the default
    EXPECT_EQ(pm.objects[1].positions.size(), 3u);
    EXPECT_EQ(pm.objects[1].material.diffuse, Imath::V3f(1, 0, 0));
    ASSERT_EQ(pm.warnings.size(), 1u);
    EXPECT_EQ(pm.warnings[0], d + "p.obj: 1 line element (l) and 2 point elements (p) skipped: texrender draws "
                                  "faces only");
    expect_same_mesh(pm, read_obj(d + "p.obj", SceneObject(), reference()));
}

TEST(ObjParse, LineEndsAcrossChunks) {
    const std::string d = texkit_test::scratch("obj_parse_ends") + "/";
    write(d + "m.mtl", "newmtl red\nKd 1 0 0\n");
    const std::string t = "mtllib m.mtl\n\n  \nv 0 0 0\nv 1 0 0\nv 1 1 0\n# c\nusemtl red\nf 1 2 3\nl 1 2\nf 3 2 1";
    for (const char* end : {"\n", "\r", "\r\n", "\n\r"}) {
        std::string out;
        for (char c : t)
            out += c == '\n' ? std::string(end) : std::string(1, c);
        write(d + "e.obj", out);
        const ObjMesh want = read_obj(d + "e.obj", SceneObject(), reference());
        for (int64_t chunk = 1; chunk < 40; ++chunk) {
            const ObjMesh got = read_obj(d + "e.obj", SceneObject(), parallel(chunk));
            EXPECT_EQ(got.reference_read, "") << chunk;
            expect_same_mesh(got, want);
        }
    }
}

TEST(ObjParse, RefusesWhatTheReferenceRefusesWherevertheChunksEnd) {
    const std::string d = texkit_test::scratch("obj_parse_refuse") + "/";
    const std::string v = "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\n";
    const std::string o = d + "r.obj: ";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {v + "f 1 2 0\n", "line 6: a vertex index of 0 (OBJ counts from 1)"},
        {v + "f 1 2 4\n", "line 6: the vertex index 4 refers to nothing: the file defines 3"},
        {v + "f 1/2 2/1 3/1\n", "line 6: the texture coordinate index 2 refers to nothing: the file defines 1"},
        {v + "f -4 1 2\n", "line 6: the vertex index -4 refers back before the first (3 defined so far)"},
        {"f -1 -1 -1\n" + v, "line 1: the vertex index -1 refers back before the first (0 defined so far)"},
        {v + "f 1 2 99999999999999999999\n", "line 6: the vertex index 99999999999999999999 is out of range (over 64 "
                                             "bits)"},
        {v + "f 1 2 4294967297\n", "line 6: the vertex index 4294967297 is out of range (3 defined so far)"},
        {v + "f 1 2 x\n", "line 6: 'x' is not a vertex index"},
        {"v 0 nan 0\n" + v, "line 1: a vertex with 'nan', not a finite number"},
        {v + "f 1 2 3\nvw 0 -1 0.5\n", "is not a readable OBJ: line 7: an 'v' element with an index of 0 (OBJ counts "
                                       "from 1)"},
        {v + "f 1/1/ 2/1/ 3/1/\n", "is not a readable OBJ: line 6: an 'f' element with an index of 0 (OBJ counts from 1)"},
        {v + "f 1 2 3\nl 1 0\n", "is not a readable OBJ: line 7: an 'l' element with an index of 0 (OBJ counts from 1)"},
        {v + "f 1 2 3\np x\n", "is not a readable OBJ: line 7: an 'p' element with an index of 0 (OBJ counts from 1)"},
        {v + "v\nf 1 2 4\n", "a face names vertex 4 of the 3 vertices that could be read (a v, vt or vn line that is not "
                             "three, two or three numbers?)"},
        {v + std::string("f 1 2 3\0\n", 9), "line 6: holds a NUL byte (is it an OBJ file?)"},
        {"v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", ""}};
    for (const auto& c : cases) {
        write(d + "r.obj", c.first);
        const std::string want = c.second.empty() ? "" : o + c.second;
        EXPECT_EQ(error_of(d + "r.obj", reference()), want);
        for (int64_t chunk = 1; chunk <= int64_t(c.first.size()) + 1; ++chunk)
            EXPECT_EQ(error_of(d + "r.obj", parallel(chunk)), want) << "chunk " << chunk << ": " << c.first;
    }
    // A line over the limit, and a face over it.
    write(d + "r.obj", v + "f 1 2 3 " + std::string(200, ' ') + "\n");
    ObjOptions lim = parallel(64);
    lim.limits.max_line_bytes = 100;
    EXPECT_EQ(error_of(d + "r.obj", lim), o + "line 6: is longer than the limit of 0 MiB a line (raise it with "
                                              "--limit line-mib=N)");
    write(d + "r.obj", v + "f 1 2 3 1 2\n");
    lim = parallel(7);
    lim.limits.max_face_vertices = 4;
    EXPECT_EQ(error_of(d + "r.obj", lim), o + "line 6: a face of 5 vertices, over the limit of 4 (raise it with "
                                              "--limit face-vertices=N)");
}

TEST(ObjParse, ForgivesWhatExportersWriteAsTheReferenceDoesWherevertheChunksEnd) {
    // A zero normal used by some corners, faces of fewer than 3 corners, a
    // face that goes round its 4 corners 234 times (936 corners), a repeated
    // corner, a face of no area, a triangle naming a vertex twice, a vt and
    // a vn that are not finite, faces with and without vt, unused vertices:
    // read, with one warning a kind, by both readers alike.
    const std::string d = texkit_test::scratch("obj_parse_forgive") + "/";
    std::string t = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\nv 2 0 0\nvt 0 0\nvt 1 0\nvt 1 1\n"
                    "vn 0 0 1\nvn 0 0 0\nvn 0 0.0 -0\n";                        // lines 1-12
    t += "f 1/1/1 2/2/2 3/3/1\n";                                                // 13: a zero normal
    t += "f 1 2\nf\n";                                                            // 14, 15: short
    t += "f 1//3 3//1 4//1\n";                                                   // 16: no vt
    t += "f";                                                                      // 17: round and round
    for (int k = 0; k < 234; ++k)
        t += " 1 2 3 4";
    t += "\nf 1 2 2 3 4\n";                                                       // 18: a repeated corner
    t += "f 1 2 6\n";                                                              // 19: no area
    t += "f 3/1 3/2 4/3\n";                                                        // 20: a vertex twice
    t += "vt nan 1e400\nvn 0 -1e999 1\nf 1/4/4 2/4/4 3/4/4\n";                      // 21-23: not finite
    write(d + "f.obj", t);
    const std::string f = d + "f.obj: ";
    SceneObject textured;  // (a texture: faces without vt are worth a word)
    textured.material.texture = d + "tex.tx";
    const ObjMesh want = read_obj(d + "f.obj", textured, reference());
    const std::vector<std::string> warnings = {
        f + "2 faces of fewer than 3 corners, the first at line 14: left out",
        f + "2 zero normals (vn 0 0 0), the first at line 11: the corners that use them take their face's normal",
        f + "line 22: a normal that is not finite: the corners that use it take their face's normal",
        f + "line 21: a texture coordinate that is not finite: the corners that use it take (0, 0)",
        f + "4 textured faces without texture coordinates (vt) among faces with them, the first at line 16: their "
            "corners take (0, 0)",
        f + "2 faces that repeat their corners, the first at line 17: drawn without the repeats"};
    EXPECT_EQ(want.warnings, warnings);
    ASSERT_EQ(want.objects.size(), 1u);
    const SceneObject& o = want.objects[0];
    // 1 + 1 + 2 (the quad, once) + 2 (the quad, without the repeat) + 1 (no
    // area, as written: it draws nothing); line 20 none; + 1 (line 23).
    ASSERT_EQ(o.positions.size(), 3u * 8);
    EXPECT_EQ(o.normals[21], Imath::V3d(0, 0, 1));  // (the face's)
    EXPECT_EQ(o.stq[21], Imath::V3d(0, 0, 1));      // (0, 0)
    EXPECT_EQ(o.normals[0], Imath::V3d(0, 0, 1));
    EXPECT_EQ(o.normals[1], Imath::V3d(0, 0, 1));  // the zero normal: the face's
    EXPECT_EQ(o.normals[3], Imath::V3d(0, 0, 1));  // (vn 3, 0 0.0 -0: zero too)
    for (int64_t chunk : {int64_t(1), int64_t(7), int64_t(64), int64_t(1000), int64_t(1) << 20}) {
        const ObjMesh got = read_obj(d + "f.obj", textured, parallel(chunk));
        EXPECT_EQ(got.reference_read, "") << chunk;
        expect_same_mesh(got, want);
    }
    // Line ends of other systems count as the reference counts them.
    std::string cr;
    for (char c : t)
        cr += c == '\n' ? std::string("\r\n") : std::string(1, c);
    write(d + "f.obj", cr);
    const ObjOptions p = parallel(13);
    EXPECT_EQ(read_obj(d + "f.obj", textured, p).warnings, warnings);
    // Untextured, faces without vt are as good as any: nothing said.
    EXPECT_EQ(read_obj(d + "f.obj", SceneObject(), p).warnings.size(), 5u);
}

namespace {

// A small OBJ of random lines: keys with words that are numbers, indices
// or neither, blanks and line ends of every kind.
std::string random_obj(std::mt19937& rng) {
    static const char* const any[] = {
        "v", "vt", "f", "l", "vw", "usemtl", "usemtlred", "mtllib", "g", "#", "1", "3", "-1", "+1", "0", "-0", "4",
        "1/1", "1//1", "1/1/1", "-1/-1/-1", "1/", "/1", "1/1/", "1/1/1/1", "+-1", "1x", "x", "-.5", ".", "1e5",
        "1e400", "0e400", "nan", "-inf", "1e-400", "0.0", "99999999999", "4294967297", "99999999999999999999", "red",
        "m.mtl", "\t", "  ", "\r", "1e99999", "1e2147483648", "255", "5.", "\v"};
    static const char* const keys[] = {"v", "vt", "vn", "f", "f", "f", "l", "p", "usemtl", "mtllib", "s", "vw", "#"};
    static const char* const numbers[] = {"1", "-1", "0.5", "-.5", "1e5", "2.5E-2", "3.2591705e+07", "0", "x", "255", "."};
    static const char* const indices[] = {"1", "2", "3", "-1", "-2", "1/1", "2//1", "3/1/1", "-1/-1/-1", "+2"};
    std::string t = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\n";
    for (int l = int(rng() % 12); l >= 0; --l) {
        std::string line = rng() % 8 == 0 ? any[rng() % std::size(any)] : keys[rng() % std::size(keys)];
        const bool faces = line == "f" || line == "l" || line == "p";
        for (int w = int(rng() % 6); w > 0; --w)
            line += std::string(rng() % 5 == 0 ? "\t" : " ") +
                    (rng() % 4 == 0 ? any[rng() % std::size(any)]
                     : faces        ? indices[rng() % std::size(indices)]
                                    : numbers[rng() % std::size(numbers)]);
        t += line + (rng() % 10 == 0 ? " " : "") + (rng() % 6 == 0 ? "\r\n" : rng() % 8 == 0 ? "\r" : "\n");
    }
    return t + (rng() % 3 == 0 ? "f 1 2 3" : "");
}

}  // namespace

TEST(ObjParse, RandomLinesAreReadOrRefusedAsTheReferenceDoes) {
    const std::string d = texkit_test::scratch("obj_parse_random") + "/";
    write(d + "m.mtl", "newmtl red\nKd 1 0 0\n");
    std::mt19937 rng(20);
    int parsed = 0;
    for (int k = 0; k < 2000; ++k) {
        const std::string text = random_obj(rng);
        write(d + "r.obj", text);
        ObjMesh want, got;
        std::string want_error, got_error;
        try {
            want = read_obj(d + "r.obj", SceneObject(), reference());
        } catch (const Error& e) {
            want_error = e.message();
        }
        try {
            got = read_obj(d + "r.obj", SceneObject(), parallel(int64_t(1 + rng() % 40), k % 8 == 0 ? 2 : 1));
        } catch (const Error& e) {
            got_error = e.message();
        }
        ASSERT_EQ(got_error, want_error) << text;
        if (want_error.empty())
            expect_same_mesh(got, want);
        parsed += want_error.empty() && got.reference_read.empty();
    }
    EXPECT_GT(parsed, 100);  // (the rest: refused, or left to the reference reader)
}
