// The geometry stage (render/geometry.h): the built-in meshes, the camera's
// matrices, clipping and build_geometry.
#include "texkit/render/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

using namespace texkit;
using Imath::V3d;
using Imath::V4d;

namespace {

V3d times(const Imath::M44d& m, const V3d& p) {  // column vectors
    V4d r;
    for (int i = 0; i < 4; ++i)
        r[i] = m[i][0] * p.x + m[i][1] * p.y + m[i][2] * p.z + m[i][3];
    return {r.x / r.w, r.y / r.w, r.z / r.w};
}

Imath::M44d row_matrix(const ParamValueList& attrs, const char* name) {
    const float* m = static_cast<const float*>(attrs.find(name)->data());
    Imath::M44d r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            r[i][j] = m[i * 4 + j];
    return r;
}

V3d row_times(const V3d& p, const Imath::M44d& m) {  // row vectors, p * M
    double r[4];
    for (int j = 0; j < 4; ++j)
        r[j] = p.x * m[0][j] + p.y * m[1][j] + p.z * m[2][j] + m[3][j];
    return {r[0] / r[3], r[1] / r[3], r[2] / r[3]};
}

Vertex clip_vertex(double x, double y, double z, double w) {
    Vertex v;
    v.clip = V4d(x, y, z, w);
    v.eye_depth = w;
    return v;
}

}  // namespace

// The unit plane (facing +y), the unit cube (counter-clockwise seen from
// outside) and the sphere of radius 0.5: their sizes, normals and counts.
TEST(Geometry, BuiltInMeshes) {
    SceneObject o;
    o.kind = SceneObject::Kind::Plane;
    Mesh m = make_mesh(o);
    EXPECT_EQ(m.tri.size(), 6u);
    for (const V3d& n : m.n)
        EXPECT_EQ(n, V3d(0, 1, 0));
    o.kind = SceneObject::Kind::Cube;
    m = make_mesh(o);
    ASSERT_EQ(m.tri.size(), 36u);
    for (size_t k = 0; k < m.tri.size(); k += 3) {
        const V3d &a = m.p[size_t(m.tri[k])], &b = m.p[size_t(m.tri[k + 1])], &c = m.p[size_t(m.tri[k + 2])];
        const V3d face = (b - a).cross(c - a);
        EXPECT_GT(face.dot(m.n[size_t(m.tri[k])]), 0) << "triangle " << k / 3 << " winds inward";
        for (const V3d* p : {&a, &b, &c})
            EXPECT_EQ(std::max({std::abs(p->x), std::abs(p->y), std::abs(p->z)}), 0.5);
    }
    o.kind = SceneObject::Kind::Sphere;
    o.segments = 16;
    m = make_mesh(o);
    EXPECT_EQ(m.tri.size() / 3, 16u * 16u);
    for (size_t i = 0; i < m.p.size(); ++i) {
        EXPECT_NEAR(m.p[i].length(), 0.5, 1e-12);
        EXPECT_NEAR((m.n[i] - m.p[i] * 2.0).length(), 0, 1e-12);
    }
    Scene s;
    s.objects = {o};
    EXPECT_EQ(count_triangles(s), 16u * 16u);
}

// count_triangles is what make_mesh makes, object by object: 2 for a
// plane, 12 for a cube, 2 nu max(2, nu / 2) for a sphere of nu segments
// (odd or few as well), a third of a triangle object's corners.
TEST(Geometry, CountTrianglesIsWhatMakeMeshMakes) {
    auto made = [](const SceneObject& o) {
        Scene s;
        s.objects = {o};
        return std::make_pair(count_triangles(s), make_mesh(o).tri.size() / 3);
    };
    SceneObject o;
    o.kind = SceneObject::Kind::Plane;
    EXPECT_EQ(made(o), std::make_pair(size_t(2), size_t(2)));
    o.kind = SceneObject::Kind::Cube;
    EXPECT_EQ(made(o), std::make_pair(size_t(12), size_t(12)));
    o.kind = SceneObject::Kind::Sphere;
    for (int segments : {3, 4, 7, 16, 33}) {
        o.segments = segments;
        const auto [counted, meshed] = made(o);
        EXPECT_EQ(counted, meshed) << segments << " segments";
    }
    o.kind = SceneObject::Kind::Triangles;
    o.positions = {V3d(0, 0, 0), V3d(1, 0, 0), V3d(0, 1, 0), V3d(0, 0, 1), V3d(1, 0, 1), V3d(0, 1, 1)};
    EXPECT_EQ(made(o), std::make_pair(size_t(2), size_t(2)));
    Scene s;
    SceneObject plane, cube;
    cube.kind = SceneObject::Kind::Cube;
    s.objects = {plane, cube, plane};
    EXPECT_EQ(count_triangles(s), 16u);
}

// world_bounds: the mesh's positions under the object's transform.
TEST(Geometry, WorldBoundsFollowTheTransform) {
    SceneObject o;
    o.kind = SceneObject::Kind::Cube;
    o.transform.setScale(V3d(4, 1, 2));
    o.transform *= Imath::M44d().setTranslation(V3d(1, 2, 3));
    const Imath::Box3d b = world_bounds(o);
    EXPECT_EQ(b.min, V3d(-1, 1.5, 2));
    EXPECT_EQ(b.max, V3d(3, 2.5, 4));
    SceneObject t;
    t.kind = SceneObject::Kind::Triangles;
    t.positions = {V3d(0, 0, 0), V3d(1, 0, 0), V3d(0, 5, 0), V3d(9, 9, 9)};  // (a fourth point is no triangle)
    const Imath::Box3d tb = world_bounds(t);
    EXPECT_EQ(tb.max, V3d(1, 5, 0));
}

// The view matrix takes the camera to the origin looking down -z; the
// projection takes near to -1 and far to +1 and the field of view's edge
// to y = 1; orthographic, height / 2 to y = 1.
TEST(Geometry, ViewAndProjection) {
    SceneCamera c;
    c.position = {1, 2, 3};
    c.look_at = {1, 2, -7};
    c.fov = 60;
    c.near = 0.5;
    c.far = 50;
    const Imath::M44d v = view_matrix(c);
    EXPECT_NEAR((times(v, c.position) - V3d(0, 0, 0)).length(), 0, 1e-12);
    EXPECT_NEAR((times(v, c.look_at) - V3d(0, 0, -10)).length(), 0, 1e-12);
    const Imath::M44d p = projection_matrix(c, 2.0);
    EXPECT_NEAR(times(p, V3d(0, 0, -0.5)).z, -1, 1e-12);
    EXPECT_NEAR(times(p, V3d(0, 0, -50)).z, 1, 1e-12);
    const double edge = std::tan(30 * M_PI / 180) * 8;
    EXPECT_NEAR(times(p, V3d(0, edge, -8)).y, 1, 1e-12);
    EXPECT_NEAR(times(p, V3d(2 * edge, 0, -8)).x, 1, 1e-12);  // aspect 2
    c.orthographic = true;
    c.height = 3;
    const Imath::M44d o = projection_matrix(c, 1.0);
    EXPECT_NEAR(times(o, V3d(0, 1.5, -20)).y, 1, 1e-12);
    EXPECT_NEAR(times(o, V3d(-1.5, 0, -7)).x, -1, 1e-12);
}

// Camera::to_clip: a point's depth along the view axis, whatever its
// offset across it; clip w is that depth in perspective.
TEST(Geometry, ClipSpaceAndEyeDepth) {
    SceneCamera sc;
    sc.position = {0, 0, 5};
    sc.look_at = {0, 0, 0};
    const Camera cam(sc, 64, 32);
    double depth = 0;
    const V4d c = cam.to_clip(V3d(1.5, -0.75, -2), &depth);
    EXPECT_NEAR(depth, 7, 1e-12);
    EXPECT_NEAR(c.w, 7, 1e-12);
    EXPECT_NEAR((cam.to_eye(V3d(0, 0, -1)) - V3d(0, 0, -1)).length(), 0, 1e-12);
}

// Clipping: a triangle inside is kept as it is; one crossing the near
// plane is cut there (every vertex then has z >= -w); one behind the
// camera is gone; and an edge two triangles share is cut to the same bits
// whichever way round each walks it.
TEST(Geometry, ClipPolygonCutsAtTheNearPlane) {
    const Vertex a = clip_vertex(0, 0, 0.5, 1), b = clip_vertex(0.5, 0, 0.5, 1), c = clip_vertex(0, 0.5, 0.5, 1);
    const std::vector<Vertex> kept = clip_polygon({a, b, c});
    ASSERT_EQ(kept.size(), 3u);
    EXPECT_EQ(kept[1].clip, b.clip);
    const Vertex behind = clip_vertex(0, 0, -3, 1);  // z < -w
    const std::vector<Vertex> cut = clip_polygon({a, b, behind});
    ASSERT_EQ(cut.size(), 4u);
    for (const Vertex& v : cut)
        EXPECT_GE(v.clip.z + v.clip.w, -1e-12);
    EXPECT_TRUE(clip_polygon({behind, clip_vertex(1, 0, -2, 1), clip_vertex(0, 1, -5, 1)}).empty());
    // The shared edge a-behind, walked a -> behind in one and behind -> a in the other.
    const Vertex d = clip_vertex(-0.5, 0, 0.5, 1);
    const std::vector<Vertex> one = clip_polygon({a, behind, b}), two = clip_polygon({behind, a, d});
    auto on_near = [](const std::vector<Vertex>& p) {  // the cut of edge a-behind: x = y = 0, not a
        for (const Vertex& v : p)
            if (v.clip.x == 0 && v.clip.y == 0 && v.clip.z != 0.5)
                return v.clip;
        return V4d(-1, -1, -1, -1);
    };
    const V4d s1 = on_near(one), s2 = on_near(two);
    EXPECT_EQ(std::memcmp(&s1, &s2, sizeof s1), 0) << s1 << " vs " << s2;
    EXPECT_NE(s1, V4d(-1, -1, -1, -1));
}

// build_geometry: every triangle of every object include() takes, in
// scene order, with its object's index; positions only where asked; the
// vertex shader's colour on each vertex.
TEST(Geometry, BuildGeometryInSceneOrder) {
    Scene s;
    s.camera.position = {0, 0, 6};
    SceneObject cube;
    cube.kind = SceneObject::Kind::Cube;
    SceneObject ball;
    ball.kind = SceneObject::Kind::Sphere;
    ball.segments = 8;
    ball.transform.setTranslation(V3d(1.5, 0, 0));
    ball.casts_shadows = false;
    s.objects = {cube, ball};
    const Camera cam(s.camera, 64, 64);
    std::vector<size_t> objects;
    size_t pieces = 0;
    GeometryOptions go;
    go.shade_vertex = [](const SceneObject&, const Vertex& v) { return v.world * 2.0; };
    build_geometry(s, cam, 64, 64, go, [&](const GeometryTriangle& t) {
        objects.push_back(t.object);
        pieces += t.pieces->size();
        for (const TrianglePiece& p : *t.pieces)
            EXPECT_FALSE(p.setup.empty);  // (a piece covers a pixel, else it is culled)
        for (const Vertex* v : t.v) {
            EXPECT_NEAR(v->normal.length(), 1, 1e-12);
            EXPECT_EQ(v->color, v->world * 2.0);
        }
    });
    ASSERT_EQ(objects.size(), 12u + 64u);
    EXPECT_TRUE(std::is_sorted(objects.begin(), objects.end()));
    EXPECT_EQ(objects.front(), 0u);
    EXPECT_EQ(objects.back(), 1u);
    EXPECT_GT(pieces, 30u);
    GeometryOptions only;
    only.include = [](const SceneObject& o) { return !o.casts_shadows; };
    only.positions_only = true;
    size_t n = 0;
    build_geometry(s, cam, 64, 64, only, [&](const GeometryTriangle& t) {
        ++n;
        EXPECT_EQ(t.object, 1u);
        for (const Vertex* v : t.v) {
            EXPECT_EQ(v->normal, V3d(0, 0, 1));  // (left at its default)
            EXPECT_EQ(v->stq, V3d(0, 0, 1));
            double depth = 0;
            cam.to_clip(v->world, &depth);
            EXPECT_EQ(v->eye_depth, depth);
        }
    });
    EXPECT_EQ(n, 64u);
}

// The camera as OpenImageIO's renderers record it: worldtocamera takes the
// camera to the origin, worldtoscreen the point looked at to the screen's
// centre (row vectors).
TEST(Geometry, CameraAttributesAreRowVectorMatrices) {
    SceneCamera c;
    c.position = {3, 1, 2};
    c.look_at = {-1, 0, 0};
    ParamValueList attrs;
    add_camera_attributes(c, 200, 100, attrs);
    const V3d cam = row_times(c.position, row_matrix(attrs, "worldtocamera"));
    EXPECT_NEAR(cam.length(), 0, 1e-5);
    const V3d centre = row_times(c.look_at, row_matrix(attrs, "worldtoscreen"));
    EXPECT_NEAR(centre.x, 0, 1e-5);
    EXPECT_NEAR(centre.y, 0, 1e-5);
    EXPECT_GT(centre.z, -1);
    EXPECT_LT(centre.z, 1);
}
