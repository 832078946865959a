// Environment mappings: directions <-> texture positions, for the sphere map
// (chapter 12.1.4 and 12.2.2), the lat-long map and the cube map. Every tool
// uses these functions and no environment math of its own.
//
// SPHERE MAP (GL_SPHERE_MAP), in eye space, the viewer looking down -z:
//
//          t
//        1 +----___----+        the unit disc holds the mirror ball seen
//          |  /     \  |        from +z: its centre (s,t) = (1/2,1/2) shows
//          | |   +z  | |        +z (the direction back toward the viewer),
//          | |  (R)  | |        its rim shows -z (straight behind the ball,
//          |  \_____/  |        where the map is singular). s = 1/(2 sqrt2)
//        0 +-----------+-> s    + 1/2, t = 1/2 shows +x.
//          0           1
//   V = (0,0,-1), N = (x, y, sqrt(1 - x^2 - y^2)), R = V - 2 N (N.V),
//   m = 2 sqrt(Rx^2 + Ry^2 + (Rz + 1)^2), s = Rx/m + 1/2, t = Ry/m + 1/2.
//   Texels outside the disc are undefined (black, alpha 0).
//
// LAT-LONG MAP (OpenEXR's ImfEnvmap.h, envmap attribute "latlong"): pixel
// x from 0 to W-1 runs longitude +pi .. -pi, y from 0 (top) to H-1 runs
// latitude +pi/2 .. -pi/2, longitude = atan2(x, z) and latitude = asin(y):
// +z is the centre column, +y the top row. (Pixel centres at the ends, as
// OpenEXR has it: the first and last columns are the same meridian.)
//
// CUBE MAP (OpenEXR, envmap "cube"): one image W x 6W, faces stacked
// top to bottom +X, -X, +Y, -Y, +Z, -Z, each face oriented as ImfEnvmap.h
// draws them; six files are named by a pattern with % replaced by
// +X, -X, +Y, -Y, +Z, -Z, as exrenvmap does.
//
// CROSSES (texkit's, for photographs and other tools' cube maps): the six
// faces of OpenEXR's cube, unfolded around -Z, the default view. OpenEXR's
// faces are each the view from inside the cube, so with -Z in the middle
// no face turns; in the vertical cross +Z, below -Y, is upside down.
//
//   horizontal (4N x 3N)          vertical (3N x 4N)
//        +----+                        +----+
//        | +Y |                        | +Y |
//   +----+----+----+----+         +----+----+----+
//   | -X | -Z | +X | +Z |         | -X | -Z | +X |
//   +----+----+----+----+         +----+----+----+
//        | -Y |                        | -Y |
//        +----+                        +----+
//                                      | +Z | (turned 180 degrees)
//                                      +----+
// The faces keep OpenEXR's pixel positions (centres on the face edges), so
// a cross and a W x 6W cube hold the same texels, moved.
//
// Pixel positions here are continuous, in memory order (y down), with pixel
// centres on integers, as OpenEXR's functions use them.
#pragma once

#include "texkit/core/words.h"

#include <Imath/ImathVec.h>

#include <string>
#include <vector>

namespace texkit {

enum class EnvLayout { Sphere, LatLong, Cube };
inline constexpr Word<EnvLayout> kEnvLayoutWords[] = {
    {EnvLayout::Sphere, "sphere"}, {EnvLayout::LatLong, "latlong"}, {EnvLayout::Cube, "cube"}};

enum class CubeFace { PosX = 0, NegX, PosY, NegY, PosZ, NegZ };
inline constexpr Word<CubeFace> kCubeFaceWords[] = {
    {CubeFace::PosX, "+X"}, {CubeFace::NegX, "-X"}, {CubeFace::PosY, "+Y"},
    {CubeFace::NegY, "-Y"}, {CubeFace::PosZ, "+Z"}, {CubeFace::NegZ, "-Z"}};

// Cube maps as files: a name with '%' is a pattern of six face files, '%'
// replaced by each face's word, in OpenEXR's face order (as exrenvmap names
// them). files_of_name is the files any name stands for: the six faces of a
// pattern, the tiles of a UDIM set (io/udim.h), else the one file.
std::vector<std::string> cube_face_files(const std::string& pattern);
inline bool is_face_pattern(const std::string& name) {
    return name.find('%') != std::string::npos;
}
std::vector<std::string> files_of_name(const std::string& name);

// Sphere map: texture coordinates (s, t) of direction r (any length > 0).
Imath::V2d sphere_st(const Imath::V3d& r);
// The reflected direction a sphere-map texel (s, t) shows; returns false
// (and the direction straight behind, -z) outside the unit disc.
bool sphere_direction(double s, double t, Imath::V3d& dir);

// atan2(y, x) to within 2e-8 radians (a polynomial, several times faster
// than the C library's; the environment lookups' hot path).
double fast_atan2(double y, double x);

// Lat-long map of w x h pixels. latlong_pixel is exact to 2e-8 radians
// (fast_atan2): 1e-5 of a texel on a 4096-wide map.
Imath::V2d latlong_pixel(const Imath::V3d& dir, int w, int h);
Imath::V3d latlong_direction(const Imath::V2d& pixel, int w, int h);

// Cube map with faces of size x size pixels: the face a direction hits and
// its position inside the face (0 .. size-1), and the reverse.
void cube_face_position(const Imath::V3d& dir, int size, CubeFace& face, Imath::V2d& pos);
Imath::V3d cube_direction(CubeFace face, const Imath::V2d& pos, int size);
// Position inside a face -> pixel of the W x 6W image, and the reverse.
Imath::V2d cube_pixel(CubeFace face, const Imath::V2d& pos, int size);
void cube_face_of_pixel(const Imath::V2d& pixel, int size, CubeFace& face, Imath::V2d& pos);

// cube_direction(cube_face_of_pixel(.)) is affine in the pixel: the
// (unnormalised) direction of memory pixel (mx, my) of face f's own image
// (my from 0 at the face's top row) is origin + mx du + my dv.
void cube_face_affine(CubeFace face, int size, Imath::V3d& origin, Imath::V3d& du, Imath::V3d& dv);

enum class CrossLayout { Horizontal, Vertical };
// Where a face sits in a cross: its cell (column, row, in faces) and
// whether it is turned 180 degrees.
struct CrossCell {
    int column = 0, row = 0;
    bool turned = false;
};
CrossCell cross_cell(CrossLayout layout, CubeFace face);
// A cross's size in faces: 4 x 3 (horizontal) or 3 x 4 (vertical).
int cross_columns(CrossLayout layout);
int cross_rows(CrossLayout layout);

}  // namespace texkit
