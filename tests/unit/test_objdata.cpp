// What obj.cpp and objtiny.cpp hand each other (scene/objdata.h): the
// warnings' words and lines, paths as written, the check of the indices
// read, the materials of the parsed lines and the faces as triangles.
#include "helpers.h"

#include "texkit/core/error.h"
#include "texkit/scene/objdata.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

using namespace texkit;

namespace {

void write(const std::string& path, const std::string& text) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

// The OBJ at path through the parallel parser, then its materials.
ObjData parsed(const std::string& path, bool keep_material = false) {
    ObjData d;
    const std::string why = parse_obj_lines(path, ObjParseOptions(), d.geo);
    EXPECT_EQ(why, "") << path;
    read_obj_materials(path, keep_material, d);
    return d;
}

}  // namespace

TEST(ObjData, CountedWarningsNameTheOneOrTheFirstOfMany) {
    EXPECT_EQ(obj_counted("a.obj", 1, 7, "a zero normal", "zero normals", "it is replaced", "they are replaced"),
              "a.obj: line 7: a zero normal: it is replaced");
    EXPECT_EQ(obj_counted("a.obj", 3, 7, "a zero normal", "zero normals", "it is replaced", "they are replaced"),
              "a.obj: 3 zero normals, the first at line 7: they are replaced");
    // A line that could not be found again is "?".
    EXPECT_EQ(obj_counted("a.obj", 1, 0, "one", "many", "then", "thens"), "a.obj: line ?: one: then");
    EXPECT_EQ(obj_counted("a.obj", 2, 0, "one", "many", "then", "thens"), "a.obj: 2 many, the first at line ?: thens");
}

// "\r\n" is one line end, a lone "\r" one too; a vn or vt line is its key
// and a blank; a face is an f line of 3 corners or more, a short face one
// of fewer.
TEST(ObjData, TheLineOfAnElementCountsEveryLineEnd) {
    const std::string path = texkit_test::scratch("objdata_lines") + "/a.obj";
    write(path, "v 0 0 0\r\nvn 0 0 1\rvn 0 0 0\nvnx 1\nf 1 2\nf 1 2 3\n  vt 0 0\nf 1/1 2/1 3/1 1/1\n");
    EXPECT_EQ(obj_line_of(path, ObjElement::Normal, 0), 2u);
    EXPECT_EQ(obj_line_of(path, ObjElement::Normal, 1), 3u);
    EXPECT_EQ(obj_line_of(path, ObjElement::Normal, 2), 0u);  // "vnx" is no vn line
    EXPECT_EQ(obj_line_of(path, ObjElement::ShortFace, 0), 5u);
    EXPECT_EQ(obj_line_of(path, ObjElement::Face, 0), 6u);
    EXPECT_EQ(obj_line_of(path, ObjElement::Face, 1), 8u);
    EXPECT_EQ(obj_line_of(path, ObjElement::Texcoord, 0), 7u);
    EXPECT_EQ(obj_line_of(path + ".none", ObjElement::Face, 0), 0u);
}

TEST(ObjData, PathsAsWrittenAndWhereTheySay) {
    EXPECT_EQ(obj_as_written("/abs/a.png", "d/"), "/abs/a.png");
    EXPECT_EQ(obj_as_written("a.png", "d/"), "d/a.png");
    EXPECT_EQ(obj_as_written("a.png", ""), "a.png");
    // A Windows path is where it says when '\' read as '/' finds it.
    EXPECT_TRUE(obj_where_it_says("d/tex/a.png", "tex\\a.png", "d/"));
    EXPECT_TRUE(obj_where_it_says("d/a.png", "a.png", "d/"));
    EXPECT_FALSE(obj_where_it_says("d/a.png", "tex\\a.png", "d/"));  // found by its base name
    EXPECT_FALSE(obj_where_it_says("d/tex/A.png", "tex/a.png", "d/"));  // found ignoring case
}

TEST(ObjData, IndicesOutsideTheArraysReadAreRefused) {
    ObjGeometry g;
    g.vertices = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    g.texcoords = {0, 0};
    g.corners = {{0, 0, -1}, {1, -1, -1}, {2, -1, -1}};
    EXPECT_NO_THROW(check_indices_read("a.obj", g));
    g.corners.push_back({3, -1, -1});
    try {
        check_indices_read("a.obj", g);
        ADD_FAILURE() << "vertex 4 of 3 passed";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("a.obj: a face names vertex 4 of the 3 vertices"), std::string::npos)
            << e.message();
    }
    g.corners.back() = {2, 1, -1};  // a vt past the one there is
    EXPECT_THROW(check_indices_read("a.obj", g), Error);
    g.corners.back() = {2, -1, 0};  // a normal where there is none
    EXPECT_THROW(check_indices_read("a.obj", g), Error);
}

// Each face takes the material of the usemtl line before it, from the MTL
// files of the mtllib lines; what cannot be found is noted, not refused.
TEST(ObjData, MaterialsOfTheParsedLines) {
    const std::string d = texkit_test::scratch("objdata_materials") + "/";
    write(d + "sub/a.mtl", "newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 20\nillum 2\nmap_Kd tex\\red.png\n"
                           "newmtl bumpy\nKd 0 0 1\nmap_Bump -bm 0.25 b.png\n");
    write(d + "m.obj", "mtllib SUB\\A.MTL\nmtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                       "f 1 2 3\nusemtl red\nf 1 2 3\nf 1 2 3\nusemtl bumpy\nf 1 2 3\nusemtl nothing\nf 1 2 3\n");
    const ObjData o = parsed(d + "m.obj");
    ASSERT_EQ(o.materials.size(), 2u);
    EXPECT_EQ(o.materials[0].name, "red");
    EXPECT_EQ(o.materials[0].file, d + "sub/a.mtl");
    EXPECT_EQ(o.materials[0].diffuse[0], 1.0f);
    EXPECT_EQ(o.materials[0].diffuse[2], 0.0f);
    EXPECT_EQ(o.materials[0].specular[1], 0.5f);
    EXPECT_EQ(o.materials[0].shininess, 20.0f);
    EXPECT_EQ(o.materials[0].illum, 2);
    EXPECT_EQ(o.materials[0].diffuse_map, "tex\\red.png");  // as written
    EXPECT_EQ(o.materials[1].bump_map, "b.png");
    EXPECT_EQ(o.materials[1].bump_bump_scale, 0.25f);
    EXPECT_EQ(o.face_material, (std::vector<int>{-1, 0, 0, 1, -1}));
    EXPECT_EQ(o.materials_used, (std::set<std::string>{"red", "bumpy", "nothing"}));
    EXPECT_EQ(o.mtllib_lines, 2u);
    EXPECT_EQ(o.mtl_read, (std::vector<std::string>{d + "sub/a.mtl"}));
    ASSERT_EQ(o.mtl_moved.size(), 1u);  // found ignoring case
    EXPECT_EQ(o.mtl_moved[0], std::make_pair(std::string("SUB\\A.MTL"), d + "sub/a.mtl"));
    ASSERT_EQ(o.mtl_failed.size(), 1u);
    EXPECT_EQ(o.mtl_failed[0], std::make_pair(std::string("none.mtl"), std::string("not found")));

    // The scene's material: no MTL is read, every face has the default.
    const ObjData kept = parsed(d + "m.obj", true);
    EXPECT_TRUE(kept.materials.empty());
    EXPECT_TRUE(kept.mtl_read.empty());
    EXPECT_TRUE(kept.mtl_failed.empty());
    EXPECT_EQ(kept.face_material, (std::vector<int>(5, -1)));
}

// The reference reader gives what the parallel parser and the materials
// give, for a file both read.
TEST(ObjData, TheReferenceReaderReadsTheSameData) {
    const std::string d = texkit_test::scratch("objdata_reference") + "/";
    write(d + "a.mtl", "newmtl red\nKd 1 0 0\n");
    write(d + "m.obj", "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
                       "usemtl red\nf 1/1/1 2/1/1 3/1/1 4/1/1\nl 1 2\np 3\nf 1 2\n");
    const ObjData p = parsed(d + "m.obj");
    const ObjData r = read_obj_reference(d + "m.obj", ObjOptions());
    EXPECT_EQ(r.geo.vertices, p.geo.vertices);
    EXPECT_EQ(r.geo.texcoords, p.geo.texcoords);
    EXPECT_EQ(r.geo.normals, p.geo.normals);
    EXPECT_EQ(r.geo.face_sizes, (std::vector<uint32_t>{4}));
    EXPECT_EQ(r.geo.face_sizes, p.geo.face_sizes);
    ASSERT_EQ(r.geo.corners.size(), p.geo.corners.size());
    for (size_t i = 0; i < r.geo.corners.size(); ++i) {
        EXPECT_EQ(r.geo.corners[i].v, p.geo.corners[i].v);
        EXPECT_EQ(r.geo.corners[i].vt, p.geo.corners[i].vt);
        EXPECT_EQ(r.geo.corners[i].vn, p.geo.corners[i].vn);
    }
    EXPECT_EQ(r.geo.polylines, 1u);
    EXPECT_EQ(r.geo.points, 1u);
    EXPECT_EQ(r.geo.short_faces, 1u);
    EXPECT_EQ(p.geo.short_faces, 1u);
    EXPECT_EQ(r.face_material, (std::vector<int>{0}));
    EXPECT_EQ(r.face_material, p.face_material);
    ASSERT_EQ(r.materials.size(), 1u);
    EXPECT_EQ(r.materials[0].name, "red");
}

// A quad is two triangles of its four corners; a corner that repeats the
// one before is left out without a word; a ring that goes round twice, or
// a face left with fewer than 3 corners, is drawn without the repeats,
// with one warning for all such faces that names the first one's line.
TEST(ObjData, FacesAsTrianglesWithoutTheirRepeats) {
    const std::string path = texkit_test::scratch("objdata_triangles") + "/m.obj";
    write(path, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 1 2 2 3\nf 1 2 3 1 2 3\nf 1 1 2\n");
    ObjData d = parsed(path);
    std::vector<std::string> warnings;
    const ObjTriangles t = obj_triangles(path, d, {0}, 1, warnings);
    ASSERT_EQ(t.corners.size(), 12u);
    EXPECT_EQ(t.material, (std::vector<int>{-1, -1, -1, -1}));
    std::set<int32_t> quad;
    for (size_t i = 0; i < 6; ++i)
        quad.insert(t.corners[i].v);
    EXPECT_EQ(quad, (std::set<int32_t>{0, 1, 2, 3}));
    for (size_t k = 0; k < 4; ++k) {  // no triangle repeats a vertex
        const int32_t a = t.corners[3 * k].v, b = t.corners[3 * k + 1].v, c = t.corners[3 * k + 2].v;
        EXPECT_TRUE(a != b && b != c && a != c) << "triangle " << k;
    }
    for (size_t k = 2; k < 4; ++k) {  // "1 2 2 3" and "1 2 3 1 2 3": the triangle 1 2 3
        EXPECT_EQ(t.corners[3 * k].v, 0) << "triangle " << k;
        EXPECT_EQ(t.corners[3 * k + 1].v, 1) << "triangle " << k;
        EXPECT_EQ(t.corners[3 * k + 2].v, 2) << "triangle " << k;
    }
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], path + ": 2 faces that repeat their corners, the first at line 7: drawn without the "
                                  "repeats");
}

// The notes before the faces are made into triangles: a zero normal, a
// textured face without vt among faces with them.
TEST(ObjData, WhatTheTrianglesForgiveIsWarnedAboutOnce) {
    const std::string path = texkit_test::scratch("objdata_notes") + "/m.obj";
    write(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 0\nvn 0 0 0\n"
                "f 1/1/1 2/1/2 3/1/1\nf 1 2 3\nf 1 2 3\n");
    ObjData d = parsed(path);
    std::vector<std::string> warnings;
    obj_triangles(path, d, {1}, 1, warnings);  // the default material is textured
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0], path + ": 2 zero normals (vn 0 0 0), the first at line 5: the corners that use them "
                                  "take their face's normal");
    EXPECT_EQ(warnings[1], path + ": 2 textured faces without texture coordinates (vt) among faces with them, the "
                                  "first at line 8: their corners take (0, 0)");
    // (A file of triangles gives its arrays up: read it again.)
    ObjData again = parsed(path);
    warnings.clear();
    const ObjTriangles t = obj_triangles(path, again, {0}, 1, warnings);  // not textured: vt does not matter
    EXPECT_EQ(warnings.size(), 1u);
    EXPECT_EQ(t.corners.size(), 9u);
}
