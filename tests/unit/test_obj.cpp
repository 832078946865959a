#include "helpers.h"

#include "texkit/core/error.h"
#include "texkit/scene/obj.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace texkit;

namespace {

void write(const std::string& path, const std::string& text) {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

// A quad of two triangles, the given lines before its faces.
std::string quad(const std::string& before_faces) {
    return "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n" + before_faces +
           "f 1/1 2/2 3/3 4/4\n";
}

std::string error_of(const std::string& path) {
    try {
        read_obj(path, SceneObject());
    } catch (const Error& e) {
        return e.message();
    }
    return "";
}

}  // namespace

TEST(Obj, FindsFilesAsOtherSystemsNameThem) {
    const std::string d = texkit_test::scratch("obj_find") + "/";
    write(d + "wood.png", "x");
    write(d + "Maps/Bricks Old.PNG", "x");
    write(d + "textures/rock.jpg", "x");
    EXPECT_EQ(find_file("wood.png", d), d + "wood.png");
    EXPECT_EQ(find_file(d + "wood.png", "elsewhere/"), d + "wood.png");  // absolute, as written
    EXPECT_EQ(find_file(".\\wood.png", d), d + "./wood.png");
    EXPECT_EQ(find_file("\"wood.png\"", d), d + "wood.png");
    EXPECT_EQ(find_file("WOOD.png", d), d + "wood.png");
    EXPECT_EQ(find_file("maps\\bricks old.png", d), d + "Maps/Bricks Old.PNG");
    EXPECT_EQ(find_file("C:\\Users\\bob\\tex\\wood.png", d), d + "wood.png");
    EXPECT_EQ(find_file("/home/bob/assets/textures/Rock.jpg", d), d + "textures/rock.jpg");
    EXPECT_EQ(find_file("D:\\scans\\maps\\Bricks Old.png", d), d + "Maps/Bricks Old.PNG");
    EXPECT_EQ(find_file("nosuch.png", d), "");
    EXPECT_EQ(find_file("Maps", d), "");  // a folder is no file
    EXPECT_EQ(find_file("", d), "");
}

TEST(Obj, MapsMtlKeysOntoTexrendersMaterial) {
    const std::string d = texkit_test::scratch("obj_keys") + "/";
    for (const char* f : {"kd.png", "n.png", "b.png", "ks.png", "alpha.png"})
        write(d + f, "x");
    write(d + "m.mtl", "newmtl shiny\nKa 0.1 0.1 0.1\nKd 0.2 0.3 0.4\nKs 0.5 0.6 0.7\nNs 90\nd 0.5\nTr 0.5\n"
                       "illum 2\nmap_Kd kd.png\nmap_Ks ks.png\nmap_d alpha.png\nmap_Bump -bm 0.5 b.png\n"
                       "newmtl matte\nKd 1 0 0\nKs 1 1 1\nillum 1\nbump b.png\nnorm -bm 2 n.png\n"
                       "newmtl maya\nKd 0 0 0\nmap_Kd kd.png\n");
    write(d + "m.obj", "mtllib m.mtl\n" + quad("usemtl shiny\n") + "usemtl matte\nf 1/1 2/2 3/3\nusemtl maya\nf 1/1 3/3 4/4\n");
    SceneObject base;
    base.obj_json_path = "objects[0].file";
    const ObjMesh m = read_obj(d + "m.obj", base);
    EXPECT_TRUE(m.warnings.empty()) << m.warnings[0];  // Ka, d, Tr, map_Ks, map_d: silently ignored
    ASSERT_EQ(m.objects.size(), 3u);
    const SceneMaterial& shiny = m.objects[0].material;
    EXPECT_EQ(shiny.diffuse, Imath::V3f(0.2f, 0.3f, 0.4f));
    EXPECT_EQ(shiny.specular, Imath::V3f(0.5f, 0.6f, 0.7f));
    EXPECT_DOUBLE_EQ(shiny.shininess, 90);
    EXPECT_EQ(shiny.texture, d + "kd.png");
    EXPECT_EQ(shiny.mode, TextureMode::Modulate);
    EXPECT_EQ(shiny.normal_map, d + "b.png");
    EXPECT_DOUBLE_EQ(shiny.bump_scale, 0.5);
    EXPECT_EQ(shiny.json_path, "objects[0].file (material 'shiny')");
    const SceneMaterial& matte = m.objects[1].material;
    EXPECT_EQ(matte.specular, Imath::V3f(0, 0, 0));  // illum 1: no highlight
    EXPECT_EQ(matte.normal_map, d + "n.png");        // norm wins over bump
    EXPECT_DOUBLE_EQ(matte.bump_scale, 2);
    EXPECT_EQ(m.objects[2].material.diffuse, Imath::V3f(1, 1, 1));  // Kd 0 beside a map: the map's colour
    EXPECT_EQ(m.objects[0].positions.size(), 6u);
    EXPECT_EQ(m.objects[0].kind, SceneObject::Kind::Triangles);
    EXPECT_EQ(m.mtl_files, std::vector<std::string>{d + "m.mtl"});
}

TEST(Obj, ForgivesMissingLibrariesMaterialsAndMaps) {
    const std::string d = texkit_test::scratch("obj_forgive") + "/";
    write(d + "nolib.obj", "mtllib gone.mtl\n" + quad("usemtl red\n"));
    SceneObject base;
    base.material.diffuse = {0.1f, 0.2f, 0.3f};
    ObjMesh m = read_obj(d + "nolib.obj", base);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0], d + "nolib.obj: material library 'gone.mtl' not found: faces of its materials have "
                                 "the default material");
    ASSERT_EQ(m.objects.size(), 1u);
    EXPECT_EQ(m.objects[0].material.diffuse, base.material.diffuse);
    EXPECT_TRUE(m.mtl_files.empty());  // (not a dependency)

    write(d + "lib.mtl", "newmtl red\nKd 1 0 0\nmap_Kd tex\\gone.png\n");
    write(d + "unknown.obj", "mtllib lib.mtl\n" + quad("usemtl Steel\n") + "usemtl Chrome\nf 1 2 3\n");
    m = read_obj(d + "unknown.obj", base);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0], d + "unknown.obj: materials 'Chrome' and 'Steel' are in no MTL it names: those faces "
                                 "have the default material");
    ASSERT_EQ(m.objects.size(), 1u);  // (both default)

    write(d + "nomap.obj", "mtllib lib.mtl\n" + quad("usemtl red\n"));
    m = read_obj(d + "nomap.obj", base);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0],
              d + "lib.mtl: map_Kd 'tex\\gone.png' of material 'red' not found: rendered without it");
    EXPECT_EQ(m.objects[0].material.texture, "");
    EXPECT_EQ(m.objects[0].material.diffuse, Imath::V3f(1, 0, 0));

    // The scene's own material: no MTL is read, nothing is said.
    ObjOptions keep;
    keep.keep_material = true;
    m = read_obj(d + "nolib.obj", base, keep);
    EXPECT_TRUE(m.warnings.empty());
    EXPECT_EQ(m.objects[0].material.diffuse, base.material.diffuse);
}

TEST(Obj, MapsAreFoundOneWayAndTheScenesMapsReplaceThem) {
    // A Windows exporter's names (".\\", backslashes) are where they say:
    // found, without a word. The scene's "maps" put baked files in their
    // place, by the name as written or its base name, ignoring case.
    const std::string d = texkit_test::scratch("obj_maps") + "/";
    write(d + "models/SpiderTex.jpg", "x");
    write(d + "models/tex/Bump.png", "x");
    write(d + "baked/spider.tx", "x");
    write(d + "models/s.mtl", "newmtl skin\nKd 1 1 1\nmap_Kd .\\SpiderTex.jpg\nmap_Bump tex\\Bump.png\n");
    write(d + "models/s.obj", "mtllib s.mtl\n" + quad("usemtl skin\n"));
    ObjMesh m = read_obj(d + "models/s.obj", SceneObject());
    EXPECT_TRUE(m.warnings.empty()) << m.warnings[0];
    EXPECT_EQ(m.objects[0].material.texture, d + "models/./SpiderTex.jpg");
    EXPECT_EQ(m.objects[0].material.normal_map, d + "models/tex/Bump.png");
    ObjOptions opts;
    opts.maps = {{"spidertex.JPG", d + "baked/spider.tx"}, {"nosuch.png", d + "baked/spider.tx"}};
    m = read_obj(d + "models/s.obj", SceneObject(), opts);
    EXPECT_EQ(m.objects[0].material.texture, d + "baked/spider.tx");
    EXPECT_EQ(m.objects[0].material.normal_map, d + "models/tex/Bump.png");
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0], d + "models/s.obj: maps 'nosuch.png' of the scene name no map of its MTL materials");
    opts.maps = {{".\\SpiderTex.jpg", d + "baked/spider.tx"}};  // (as written)
    EXPECT_EQ(read_obj(d + "models/s.obj", SceneObject(), opts).objects[0].material.texture, d + "baked/spider.tx");
}

TEST(Obj, ReadsLibraryNamesAsWritten) {
    const std::string d = texkit_test::scratch("obj_mtllib") + "/";
    write(d + "my model.mtl", "newmtl a\nKd 1 0 0\n");
    write(d + "two.mtl", "newmtl b\nKd 0 1 0\n");
    write(d + "Mats/Windows.MTL", "newmtl c\nKd 0 0 1\n");
    write(d + "spaces.obj", "mtllib my model.mtl\n" + quad("usemtl a\n"));
    ObjMesh m = read_obj(d + "spaces.obj", SceneObject());
    EXPECT_TRUE(m.warnings.empty());
    EXPECT_EQ(m.objects[0].material.diffuse, Imath::V3f(1, 0, 0));
    // Several libraries on one line (all read), a Windows path in another case.
    write(d + "several.obj", "mtllib my\\ model.mtl two.mtl\nmtllib .\\mats\\windows.mtl\n" +
                                 quad("usemtl b\n") + "usemtl c\nf 1 2 3\n");
    m = read_obj(d + "several.obj", SceneObject());
    ASSERT_EQ(m.objects.size(), 2u);
    EXPECT_EQ(m.objects[0].material.diffuse, Imath::V3f(0, 1, 0));
    EXPECT_EQ(m.objects[1].material.diffuse, Imath::V3f(0, 0, 1));
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0], d + "several.obj: material library '.\\mats\\windows.mtl' is not where it says; using '" +
                                 d + "Mats/Windows.MTL'");
    EXPECT_EQ(m.mtl_files.size(), 3u);
    write(d + "missing.obj", "mtllib two.mtl gone.mtl\n" + quad("usemtl b\n"));
    m = read_obj(d + "missing.obj", SceneObject());
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0], d + "missing.obj: material library 'gone.mtl' not found: faces of its materials have "
                                 "the default material");
    EXPECT_EQ(m.objects[0].material.diffuse, Imath::V3f(0, 1, 0));
}

TEST(Obj, ReadsLinesThatCrossChunksAndOldLineEnds) {
    const std::string d = texkit_test::scratch("obj_chunks") + "/";
    write(d + "m.mtl", "newmtl red\nKd 1 0 0\n");
    // The mtllib line starts 3 bytes before the stream's 1 MiB chunk ends.
    const size_t chunk = size_t(1) << 20;
    std::string text = "#" + std::string(chunk - 5, 'x') + "\n";
    text += "mtllib m.mtl\n" + quad("usemtl red\n");
    write(d + "big.obj", text);
    ObjMesh m = read_obj(d + "big.obj", SceneObject());
    EXPECT_TRUE(m.warnings.empty());
    EXPECT_EQ(m.objects[0].material.diffuse, Imath::V3f(1, 0, 0));
    // Classic Mac OS line ends (CR only) and DOS ones.
    for (const char* end : {"\r", "\r\n"}) {
        std::string t = "mtllib m.mtl\n" + quad("usemtl red\nl 1 2\n");
        std::string out;
        for (char c : t)
            out += c == '\n' ? std::string(end) : std::string(1, c);
        write(d + "cr.obj", out);
        m = read_obj(d + "cr.obj", SceneObject());
        EXPECT_EQ(m.objects[0].material.diffuse, Imath::V3f(1, 0, 0));
        ASSERT_EQ(m.warnings.size(), 1u);
        EXPECT_NE(m.warnings[0].find("1 line element (l) skipped"), std::string::npos) << m.warnings[0];
    }
}

TEST(Obj, VertexColoursAreTheDefaultMaterialsDiffuse) {
    const std::string d = texkit_test::scratch("obj_colours") + "/";
    write(d + "m.mtl", "newmtl blue\nKd 0 0 1\n");
    write(d + "c.obj", "mtllib m.mtl\nv 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0 0 0 1\nv 0 1 0 1 1 1\n"
                       "f 1 2 3\nusemtl blue\nf 1 3 4\n");
    ObjMesh m = read_obj(d + "c.obj", SceneObject());
    ASSERT_EQ(m.objects.size(), 2u);
    const std::vector<Imath::V3f> want = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    EXPECT_EQ(m.objects[0].colors, want);
    EXPECT_TRUE(m.objects[1].colors.empty());  // the material says otherwise
    // 0-255 values are scaled, with a warning; some vertices without: none.
    write(d + "bytes.obj", "v 0 0 0 255 0 51\nv 1 0 0 255 0 51\nv 1 1 0 255 0 51\nf 1 2 3\n");
    m = read_obj(d + "bytes.obj", SceneObject());
    EXPECT_EQ(m.objects[0].colors[0], Imath::V3f(1, 0, 0.2f));
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0], d + "bytes.obj: vertex colours above 1 read as 0-255");
    write(d + "some.obj", "v 0 0 0 1 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
    EXPECT_TRUE(read_obj(d + "some.obj", SceneObject()).objects[0].colors.empty());
    // The scene's material: its diffuse colour wins; without one, the
    // vertex colours are every face's.
    ObjOptions keep;
    keep.keep_material = true;
    m = read_obj(d + "c.obj", SceneObject(), keep);
    ASSERT_EQ(m.objects.size(), 1u);
    EXPECT_EQ(m.objects[0].colors.size(), 6u);
    keep.keep_diffuse = true;
    EXPECT_TRUE(read_obj(d + "c.obj", SceneObject(), keep).objects[0].colors.empty());
}

TEST(Obj, RefusesWhatIsBroken) {
    const std::string d = texkit_test::scratch("obj_broken") + "/";
    write(d + "wire.obj", "v 0 0 0\nv 1 0 0\nl 1 2\np 1\n");
    EXPECT_EQ(error_of(d + "wire.obj"),
              d + "wire.obj: holds no triangles (only lines and points, which texrender does not draw)");
    write(d + "empty.obj", "# nothing\n");
    EXPECT_EQ(error_of(d + "empty.obj"), d + "empty.obj: holds no triangles");
    write(d + "zero.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 0 1 2\n");
    EXPECT_EQ(error_of(d + "zero.obj"),
              d + "zero.obj: line 4: a vertex index of 0 (OBJ counts from 1)");
    write(d + "far.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\no thing\nf 1 2 9\n");
    EXPECT_EQ(error_of(d + "far.obj"), d + "far.obj: line 5: the vertex index 9 refers to nothing: the file defines 3");
    EXPECT_EQ(error_of(d + "nosuch.obj"), d + "nosuch.obj: cannot open: No such file or directory");
    EXPECT_EQ(error_of(d), d + ": is a folder, not a file");
}

namespace {

// Twice the area of the triangles, and whether each is wound like the polygon.
double split_area(const std::vector<Imath::V3d>& p, const std::vector<std::array<uint32_t, 3>>& tris,
                  bool& all_ccw) {
    double sum = 0;
    all_ccw = true;
    for (const auto& t : tris) {
        const double a = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).z;
        all_ccw = all_ccw && a > 0;
        sum += a;
    }
    return sum;
}

}  // namespace

TEST(Obj, SplitsConvexPolygonsInLinearTime) {
    const uint32_t n = 100000;
    std::vector<Imath::V3d> ring;
    for (uint32_t k = 0; k < n; ++k)
        ring.emplace_back(std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n), 0);
    const auto t0 = std::chrono::steady_clock::now();
    const auto tris = triangulate_polygon(ring);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(tris.size(), n - 2);
    bool ccw = false;
    // The polygon's area: n/2 sin(2 pi/n), twice that from the cross products.
    EXPECT_NEAR(split_area(ring, tris, ccw), n * std::sin(2 * M_PI / n), 1e-6);
    EXPECT_TRUE(ccw);
    EXPECT_LT(seconds, 1.0) << "tinyobjloader's ear clipping took 20 s for this face";
}

TEST(Obj, SplitsConcavePolygonsInsideThemselves) {
    // An L of six corners and a comb of 40, clockwise in the file: every
    // triangle inside (wound as the polygon), the areas summing to its own.
    std::vector<Imath::V3d> ell = {{0, 0, 0}, {0, 2, 0}, {1, 2, 0}, {1, 1, 0}, {2, 1, 0}, {2, 0, 0}};
    bool ccw = false;
    auto tris = triangulate_polygon(ell);
    ASSERT_EQ(tris.size(), 4u);
    EXPECT_DOUBLE_EQ(split_area(ell, tris, ccw), -6.0);  // clockwise: twice -3
    // A comb, counter-clockwise: a spine along y = -1 .. 0, ten teeth up to y = 3.
    std::vector<Imath::V3d> comb = {{0, -1, 0}, {20, -1, 0}};
    for (int k = 9; k >= 0; --k) {
        comb.emplace_back(2 * k + 2, 3, 0);
        comb.emplace_back(2 * k + 1, 3, 0);
        comb.emplace_back(2 * k + 1, 0, 0);
        comb.emplace_back(2 * k, 0, 0);
    }
    tris = triangulate_polygon(comb);
    ASSERT_EQ(tris.size(), comb.size() - 2);
    double shoelace = 0;
    for (size_t k = 0; k < comb.size(); ++k) {
        const auto& a = comb[k];
        const auto& b = comb[(k + 1) % comb.size()];
        shoelace += a.x * b.y - a.y * b.x;
    }
    bool all_same = false;
    const double area = split_area(comb, tris, all_same);
    EXPECT_NEAR(area, shoelace, 1e-9);
    for (const auto& t : tris) {  // none wound against the polygon (none outside it)
        const double a = (comb[t[1]] - comb[t[0]]).cross(comb[t[2]] - comb[t[0]]).z;
        EXPECT_GT(a * shoelace, 0) << t[0] << " " << t[1] << " " << t[2];
    }
}

TEST(Obj, FacesOverTheLimitAreRefusedUnlessRaised) {
    // The default (65536) takes any face a real file holds; under a lower
    // limit one over it is refused, with how to raise it.
    const std::string d = texkit_test::scratch("obj_big_face") + "/";
    std::string text;
    const int n = 300;  // over the byte tinyobjloader counts corners in
    for (int k = 0; k < n; ++k)
        text += "v " + std::to_string(std::cos(2 * M_PI * k / n)) + " " + std::to_string(std::sin(2 * M_PI * k / n)) +
                " 0\n";
    text += "f";
    for (int k = 1; k <= n; ++k)
        text += " " + std::to_string(k);
    write(d + "big.obj", text + "\n");
    const ObjMesh mesh = read_obj(d + "big.obj", SceneObject());
    ASSERT_EQ(mesh.objects.size(), 1u);
    EXPECT_EQ(mesh.objects[0].positions.size(), size_t(3 * (n - 2)));
    EXPECT_TRUE(mesh.warnings.empty());
    ObjOptions opts;
    opts.limits.max_face_vertices = 256;
    try {
        read_obj(d + "big.obj", SceneObject(), opts);
        ADD_FAILURE() << "not refused";
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), d + "big.obj: line " + std::to_string(n + 1) +
                                   ": a face of 300 vertices, over the limit of 256 (raise it with --limit "
                                   "face-vertices=N)");
    }
}

TEST(Obj, LinesAreChecked) {
    Limits lim;
    ObjLineCheck c(lim);
    auto check = [&](const std::string& line) { return c.check(line.data(), line.data() + line.size(), 7); };
    EXPECT_EQ(check("v 1 2 3"), "");
    EXPECT_EQ(check("v 1 -inf 3"), "line 7: a vertex with '-inf', not a finite number");
    EXPECT_EQ(check("vn 0 0 0"), "");  // (read: its corners take the face's normal)
    EXPECT_EQ(check("f 1 1"), "");     // (counted: left out)
    EXPECT_EQ(c.short_faces(), 1u);
    EXPECT_EQ(check("f 1 1 -1"), "");
    // (two vertex lines so far: the refused one counts)
    EXPECT_EQ(check("f 1 1 -2"), "");
    EXPECT_EQ(check("f 1 1 -3"), "line 7: the vertex index -3 refers back before the first (2 defined so far)");
    EXPECT_EQ(check("f 1 1 4294967297"), "line 7: the vertex index 4294967297 is out of range (2 defined so far)");
    EXPECT_EQ(check("f 1/x 1 1"), "line 7: 'x' is not a texture coordinate index");
    EXPECT_EQ(check(std::string("f 1 1\0 1", 9)), "line 7: holds a NUL byte (is it an OBJ file?)");
    EXPECT_EQ(c.at_end(), "");
    EXPECT_EQ(check("f 1 2 3"), "");
    EXPECT_EQ(c.at_end(), "line 7: the vertex index 3 refers to nothing: the file defines 2");
}
