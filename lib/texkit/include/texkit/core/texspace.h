// Texture space, as every texkit tool and asset uses it.
//
//        t
//      1 +-----------+ (1,1)          s runs to the right, t runs UP;
//        | row 0     |                (0,0) is the bottom-left corner of the
//        |   ...     |                picture. Texel (i, j), with j counted
//        | row H-1   |                from the BOTTOM row, is centred at
//      0 +-----------+--> s              ((i + 0.5) / W, (j + 0.5) / H).
//     (0,0)         1                 This is OBJ's vt and OpenGL's convention.
//
// Memory rows (image.h) are stored top first, so texel row j is memory row
// H - 1 - j. Homogeneous texture coordinates are (s, t, p, q); a lookup divides
// by q (project()).
#pragma once

namespace texkit {

// Continuous texel coordinates of (s, t) in a W x H image, in MEMORY order:
// x = s*W - 0.5 (x = 0 at the centre of the leftmost column) and
// y = (1 - t)*H - 0.5 (y = 0 at the centre of the top row).
inline void st_to_texel(float s, float t, int w, int h, float& x, float& y) {
    x = s * float(w) - 0.5f;
    y = (1.0f - t) * float(h) - 0.5f;
}

// Texture coordinates of the centre of memory texel (x, y).
inline void texel_to_st(int x, int y, int w, int h, float& s, float& t) {
    s = (float(x) + 0.5f) / float(w);
    t = 1.0f - (float(y) + 0.5f) / float(h);
}

struct TexCoord4 {
    float s = 0, t = 0, p = 0, q = 1;
};

// (s/q, t/q): the point a homogeneous texture coordinate names.
inline void project(const TexCoord4& c, float& s, float& t) {
    s = c.s / c.q;
    t = c.t / c.q;
}

}  // namespace texkit
