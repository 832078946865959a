// The geometry stage of the rendering pipeline (chapter 12.2): objects to
// world, then clip space, clipped and set up for the rasteriser.
//
//   SceneObject --make_mesh--> object space (Mesh)
//     --M, M^-T--> world positions and normals (Vertex::world, normal)
//     --View--> eye space (looking down -z) --projection--> clip space
//     --clip_polygon: near and far, and a guard band of 64 viewports--> pieces
//     --viewport, 1/w--> ScreenVertex --setup_triangle (raster.h)--> TriangleSetup
//
// Matrices are for column vectors (m[row][col]), as OpenGL's; the files'
// worldtocamera and worldtoscreen are their transposes (row vectors, p * M),
// as OpenImageIO's renderers record them.
//
// texrender, --cubemap-at, spheremap --scene and shadowbake's depth pass all
// go through build_geometry; what they keep of each triangle is theirs.
#pragma once

#include "texkit/render/raster.h"
#include "texkit/scene/scene.h"

#include "texkit/core/spec.h"

#include <Imath/ImathBox.h>
#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>

#include <array>
#include <functional>
#include <vector>

namespace texkit {

// An object's triangles in object space, as the renderer draws them (also
// what the OpenGL reference program in tests/reference draws).
struct Mesh {
    std::vector<Imath::V3d> p, n, stq;  // positions, normals, (s, t, q)
    std::vector<int> tri;               // three indices a triangle
    void quad(const Imath::V3d& a, const Imath::V3d& b, const Imath::V3d& c, const Imath::V3d& d,
              const Imath::V3d& normal);
};
Mesh make_mesh(const SceneObject& object);
// The world bounds of make_mesh's positions under the object's transform
// (without copying a triangle object's positions).
Imath::Box3d world_bounds(const SceneObject& object);

// The camera's world -> eye matrix (eye looks down -z, +y up) and its
// OpenGL-style eye -> clip projection, both for column vectors (m[row][col]).
Imath::M44d view_matrix(const SceneCamera& camera);
Imath::M44d projection_matrix(const SceneCamera& camera, double aspect);

// The camera as OpenImageIO's renderers record it: worldtocamera and
// worldtoscreen, row vectors (p * M), for an image of w x h. A depth render
// from a light with these is the shadow map shadowmap.h reads.
void add_camera_attributes(const SceneCamera& camera, int w, int h, ParamValueList& attrs);

// The camera of one render: its eye frame in world space and projection.
struct Camera {
    Imath::V3d pos, x, y, z;  // eye frame in world space (looking down -z)
    Imath::M44d proj;         // eye -> clip, column vectors
    bool ortho = false;
    Camera(const SceneCamera& camera, int width, int height);
    // Clip-space position of a world point, and its depth along the view axis.
    Imath::V4d to_clip(const Imath::V3d& world, double* eye_depth) const;
    // A world direction in eye coordinates.
    Imath::V3d to_eye(const Imath::V3d& d) const { return {d.dot(x), d.dot(y), d.dot(z)}; }
};

// A vertex on its way through the pipeline.
struct Vertex {
    Imath::V4d clip{0, 0, 0, 1};  // clip-space position
    Imath::V3d world{0, 0, 0};    // world position
    Imath::V3d normal{0, 0, 1};   // world normal (unit, or zero)
    Imath::V3d stq{0, 0, 1};      // texture coordinates, times the object's repeat
    Imath::V3d color{0, 0, 0};    // what the vertex shader gave (Gouraud's lit colour);
                                  // before it, the object's vertex colour (SceneObject::colors)
    double eye_depth = 0;         // distance along the view axis
};

// The guard band: triangles are clipped to |x|, |y| <= kGuardBand w in clip
// space, so that the rasteriser's snapped coordinates stay small and a far
// vertex is cut, not moved.
inline constexpr double kGuardBand = 64;

// Clips a polygon (in clip space) against z >= -w, z <= w and the guard
// band. The same edge clipped in two triangles gives the same bits,
// whichever way round they walk it: no cracks.
std::vector<Vertex> clip_polygon(std::vector<Vertex> poly);

// One set-up piece of a clipped triangle: its corners and its edges.
struct TrianglePiece {
    std::array<const Vertex*, 3> v{};
    TriangleSetup setup;
};

// What build_geometry hands on per scene triangle: the object (an index into
// scene.objects), its three vertices (world, clip), and the pieces that are
// left after clipping and that cover a pixel (none: culled). The vertices
// and pieces live until the call returns.
struct GeometryTriangle {
    size_t object = 0;
    std::array<const Vertex*, 3> v{};
    const std::vector<TrianglePiece>* pieces = nullptr;
};

struct GeometryOptions {
    // Which objects to draw (null: all of them).
    std::function<bool(const SceneObject&)> include;
    // The vertex shader: Vertex::color from the world position and normal
    // (null: black). Gouraud shading lights vertices here.
    std::function<Imath::V3d(const SceneObject&, const Vertex&)> shade_vertex;
    // Make only the vertices' positions (world, clip, eye depth), leaving
    // normals, texture coordinates and colours at their defaults: what a
    // depth-only pass needs.
    bool positions_only = false;
};

// Objects to world to clip space, clipped, projected to a width x height
// viewport and set up, in scene order; emit is called once per triangle.
void build_geometry(const Scene& scene, const Camera& camera, int width, int height,
                    const GeometryOptions& opts, const std::function<void(const GeometryTriangle&)>& emit);

// How many triangles the scene's objects make (to reserve storage).
size_t count_triangles(const Scene& scene);

}  // namespace texkit
