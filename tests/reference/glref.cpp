// The OpenGL side of texrender's reference comparisons (issue 5): renders a
// texrender scene with the fixed-function pipeline of Mesa's llvmpipe,
// through OSMesa, and writes a linear float image.
//   texkit_glref SCENE.json OUTPUT.exr [LATLONG.exr]
// (LATLONG: the lat-long that the scene's cube maps were made from, to fill
// GL's cube faces from; see upload_environment.)
// It shares only the scene reader and the object meshes (texkit/render.h:
// make_mesh, view_matrix, projection_matrix) with texrender; transforms,
// clipping, rasterisation, lighting, level selection, filtering and texture
// environments are OpenGL's. Textures are uploaded level by level from the
// same mipgen files, as linear 8-bit values (GL filters what it is given), so
// both sides filter the same pyramid. Single sample per pixel.
//
// Lights with a shadow map (texrender(5), SHADOW MAPS) are drawn by ARB_shadow
// depth-texture shadow mapping, in passes added together:
//   pass 0        ambient and the lights without shadow maps;
//   pass per map  that light alone (no ambient), GL_MODULATE'd by its
//                 shadow texture: GL_LINEAR depth compare (GL_LEQUAL) is
//                 2x2 percentage-closer filtering; GL_ONE + GL_ONE blending
//                 and GL_EQUAL depth onto pass 0.
// The 8-bit framebuffer clamps the sum: clamp(ambient + unshadowed lights +
// visibility x shadowed light), as texrender's lit colour (each light's part
// is clamped per vertex by GL, so a scene keeps each below 1).
// The shadow map file itself is the texture: its eye-space depths (plus the
// light's constant shadow_bias) become the window depths (z/w + 1)/2 of the
// file's own projection (worldtocamera^-1 worldtoscreen), and each vertex
// gets (s, t, r, q) from worldtoscreen, r being the window depth of its eye
// depth less the slope-scaled part of the bias (texrender(5)). texrender
// evaluates shadowed lights at every pixel; GL lights vertices, so in a scene
// with shadow maps every triangle is cut into triangles of at most
// kFineEdge pixels on screen (the unshadowed lights, in pass 0, are then lit
// at those vertices too: keep them constant over a face, or leave them out).
// Outside a map texrender lights; GL clamps to the map's edge texels: keep
// receivers inside the maps (a spot's cone inside its map).
#include "plain_environment.h"

#include "texkit/imaging/color.h"
#include "texkit/env/envinput.h"
#include "texkit/env/envsample.h"
#include "texkit/core/error.h"
#include "texkit/io/imageio.h"
#include "texkit/render/render.h"
#include "texkit/scene/scene.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

using namespace texkit;

namespace {

void load_matrix(const Imath::M44d& m) {
    GLdouble a[16];
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            a[c * 4 + r] = m[r][c];  // column-major
    glLoadMatrixd(a);
}

GLint gl_wrap(Wrap w) {
    switch (w) {
    case Wrap::Periodic: return GL_REPEAT;
    case Wrap::Mirror: return GL_MIRRORED_REPEAT;
    case Wrap::Black: return GL_CLAMP_TO_BORDER;
    default: return GL_CLAMP_TO_EDGE;
    }
}

// TEXKIT_GLREF_ANISO=N: anisotropic filtering of at most N
// (GL_EXT_texture_filter_anisotropic) for the bound 2D texture, for
// bench/filtering_study.sh; unset: none, as OpenGL's default. Exits 3 when
// the driver does not expose the extension.
void set_anisotropy() {
    const char* n = std::getenv("TEXKIT_GLREF_ANISO");
    if (!n || !*n)
        return;
    const char* ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    if (!ext || !std::strstr(ext, "GL_EXT_texture_filter_anisotropic")) {
        std::fprintf(stderr, "texkit_glref: this OpenGL has no GL_EXT_texture_filter_anisotropic\n");
        std::exit(3);
    }
    constexpr GLenum kMaxAnisotropy = 0x84FE;  // GL_TEXTURE_MAX_ANISOTROPY_EXT
    glTexParameterf(GL_TEXTURE_2D, kMaxAnisotropy, GLfloat(std::atof(n)));
}

GLuint upload_texture(const std::string& path, const ColorConfig& config) {
    ReadOptions ro;
    const Pyramid levels = read_pyramid(path, config, ro);
    WrapModes wrap{Wrap::Periodic, Wrap::Periodic};
    try {
        wrap = parse_wrapmodes(read_spec(path).get_string_attribute("wrapmodes", "periodic"));
    } catch (const std::exception&) {
    }
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    for (size_t k = 0; k < levels.size(); ++k) {
        const Image& l = levels[k];
        std::vector<unsigned char> rgba(size_t(l.width) * l.height * 4);
        for (int y = 0; y < l.height; ++y)
            for (int x = 0; x < l.width; ++x) {
                // GL's t = 0 is the first row: our bottom row (t up).
                const float* p = l.at(x, l.height - 1 - y);
                unsigned char* q = &rgba[(size_t(y) * l.width + x) * 4];
                for (int c = 0; c < 4; ++c) {
                    float v = l.nchannels >= 3 ? (c < 3 ? p[c] : (l.nchannels == 4 ? p[3] : 1.0f))
                                               : (c < 3 ? p[0] : (l.nchannels == 2 ? p[1] : 1.0f));
                    if (c < 3 && l.nchannels % 2 == 0) {
                        const float a = l.nchannels == 4 ? p[3] : p[1];
                        v = a > 0 ? v / a : 0;  // GL wants unassociated colour
                    }
                    q[c] = (unsigned char)std::lround(std::clamp(v, 0.0f, 1.0f) * 255);
                }
            }
        glTexImage2D(GL_TEXTURE_2D, GLint(k), GL_RGBA8, l.width, l.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     rgba.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(levels.size() - 1));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                    levels.size() > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    set_anisotropy();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(wrap.s));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(wrap.t));
    const GLfloat border[4] = {0, 0, 0, 0};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    return id;
}

// The direction of texel (i, j) of GL's cube face f (n x n texels, j along
// t): the OpenGL specification's cube-map face table (2.1, table 3.21) read
// backwards. A face's major axis picks it, and
//   +X: sc = -rz, tc = -ry     -X: sc = +rz, tc = -ry
//   +Y: sc = +rx, tc = +rz     -Y: sc = +rx, tc = -rz
//   +Z: sc = +rx, tc = -ry     -Z: sc = -rx, tc = -ry
// with s = (sc/|ma| + 1)/2 and t = (tc/|ma| + 1)/2.
Imath::V3f gl_face_direction(int f, int i, int j, int n) {
    const float sc = 2 * (float(i) + 0.5f) / float(n) - 1, tc = 2 * (float(j) + 0.5f) / float(n) - 1;
    const Imath::V3f dirs[6] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc},
                                {sc, -1, -tc}, {sc, -tc, 1}, {-sc, -tc, -1}};
    return dirs[f];
}

// An environment for GL: a sphere map as a 2D texture with box levels (for
// GL_SPHERE_MAP), or GL's six cube faces for GL_REFLECTION_MAP, filled from
// a lat-long or cube map by PlainEnvironment (plain_environment.h).
// latlong, when not empty, is the lat-long that the scene's cube map was made
// from: the faces are filled from it, so that the comparison also checks the
// conversion.
GLuint upload_environment(const std::string& path, const std::string& latlong, const ColorConfig& config,
                          bool& sphere) {
    ReadOptions ro;
    EnvironmentInput in = read_environment(path, "", false, config, ro);
    Image rgb = texkit_ref::rgb_of(in.image);
    GLuint id = 0;
    glGenTextures(1, &id);
    auto bytes = [](const Image& l, bool flip) {
        std::vector<unsigned char> b(size_t(l.width) * l.height * 3);
        for (int y = 0; y < l.height; ++y)
            for (int x = 0; x < l.width; ++x)
                for (int c = 0; c < 3; ++c)
                    b[(size_t(y) * l.width + x) * 3 + size_t(c)] = (unsigned char)std::lround(
                        std::clamp(l.at(x, flip ? l.height - 1 - y : y)[c], 0.0f, 1.0f) * 255);
        return b;
    };
    sphere = in.layout == EnvLayout::Sphere;
    if (sphere) {
        glBindTexture(GL_TEXTURE_2D, id);
        MipOptions mo;
        mo.filter = FilterKind::Box;
        const Pyramid levels = build_pyramid(rgb, mo);
        for (size_t k = 0; k < levels.size(); ++k) {
            const auto b = bytes(levels[k], true);
            glTexImage2D(GL_TEXTURE_2D, GLint(k), GL_RGB8, levels[k].width, levels[k].height, 0, GL_RGB,
                         GL_UNSIGNED_BYTE, b.data());
        }
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(levels.size() - 1));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        return id;
    }
    const int n = in.layout == EnvLayout::Cube ? in.image.width : in.image.height / 2;
    if (!latlong.empty()) {
        in = read_environment(latlong, "latlong", false, config, ro);
        rgb = texkit_ref::rgb_of(in.image);
    }
    const texkit_ref::PlainEnvironment env(rgb, in.layout);
    glBindTexture(GL_TEXTURE_CUBE_MAP, id);
    for (int f = 0; f < 6; ++f) {
        Image face(n, n, 3);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                env.lookup(gl_face_direction(f, i, j, n), face.at(i, j));  // row j is GL's t
        const auto b = bytes(face, false);
        glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGB8, n, n, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, b.data());
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return id;
}

void set_color4(GLenum pname, const Imath::V3f& c, float scale = 1) {
    const GLfloat v[4] = {c.x * scale, c.y * scale, c.z * scale, 1};
    glMaterialfv(GL_FRONT_AND_BACK, pname, v);
}

using Imath::M44d;
using Imath::V3d;
using Imath::V4d;

V4d times(const V4d& p, const M44d& m) {  // row vector p * m
    V4d r(0, 0, 0, 0);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            r[j] += p[i] * m[i][j];
    return r;
}

// A light's shadow map as a GL_DEPTH_COMPONENT texture with ARB_shadow's
// comparison, and what a vertex needs to look it up.
struct GlShadow {
    GLuint id = 0;
    int width = 0, height = 0;
    M44d to_camera, to_screen, from_screen;  // row vectors (p * M), as stored
    M44d camera_to_screen;                   // to_camera^-1 to_screen: the projection

    // The window depth (z/w + 1) / 2 of the point at eye depth d on the
    // light's axis (the map's projection makes z/w a function of depth
    // alone: linear for an orthographic map, a + b/d for a perspective one).
    double window_depth(double d) const {
        if (!std::isfinite(d))
            return d > 0 ? 1 : 0;
        const V4d s = times(V4d(0, 0, -d, 1), camera_to_screen);
        if (!(s[3] > 0))
            return 0;  // at or behind a perspective light's eye: nearer than anything
        return (s[2] / s[3] + 1) / 2;
    }

    // (s, t, r, q) of world point p, with unit world normal n and unit
    // direction l toward the light: s/q, t/q the map's texture coordinates
    // (the bias matrix on worldtoscreen: x and y from -1..1 to 0..1), r/q
    // the window depth of p's eye depth less texrender's slope-scaled bias,
    // 1.5 map texels on p (a texel over in screen x, unprojected) times
    // tan theta, at most 10.
    V4d coord(const V3d& p, const V3d& n, const V3d& l) const {
        const V4d ph(p.x, p.y, p.z, 1);
        const V4d sp = times(ph, to_screen), cp = times(ph, to_camera);
        if (!(sp[3] > 0))
            return V4d(0.5, 0.5, 0, 1);  // behind the light: lit (texrender's too)
        const double x = sp[0] / sp[3], y = sp[1] / sp[3];
        const double d = -cp[2] / cp[3];
        const double ndl = n.dot(l);
        const double tan_theta = ndl > 0 ? std::sqrt(std::max(0.0, 1 - ndl * ndl)) / ndl : 10;
        const V4d wq = times(V4d((x + 2.0 / width) * sp[3], y * sp[3], sp[2], sp[3]), from_screen);
        const double texel = (V3d(wq[0], wq[1], wq[2]) / wq[3] - p).length();
        const double slope = 1.5 * texel * std::min(tan_theta, 10.0);
        return V4d((sp[0] + sp[3]) / 2, (sp[1] + sp[3]) / 2, window_depth(d - slope) * sp[3], sp[3]);
    }
};

M44d matrix_attribute(const texkit::ImageSpec& spec, const char* name, const std::string& path) {
    const texkit::ParamValue* a = spec.find_attribute(name, texkit::TypeMatrix44);
    if (!a)
        throw Error(path, std::string("has no ") + name + " matrix: not a shadow map");
    const float* m = static_cast<const float*>(a->data());
    M44d r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            r[i][j] = m[i * 4 + j];
    return r;
}

// The shadow map file of a light as a depth texture: texel (i, j) holds the
// window depth of its stored eye depth plus the light's shadow_bias
// (texrender's test d <= stored + bias is r <= D for the increasing window
// depth; the slope-scaled part of the bias is the receiver's, in r). Rows
// bottom first (GL's t up); background (infinite depth) is 1, the far plane.
GlShadow upload_shadow(const std::string& path, double bias, const ColorConfig& config) {
    ReadOptions ro;
    ro.data = true;
    ro.allow_nonfinite = true;  // +Inf: no surface seen there
    const Image depth = read_image(path, config, ro);
    const texkit::ImageSpec spec = read_spec(path);
    GlShadow s;
    s.width = depth.width;
    s.height = depth.height;
    s.to_camera = matrix_attribute(spec, "worldtocamera", path);
    s.to_screen = matrix_attribute(spec, "worldtoscreen", path);
    s.from_screen = s.to_screen.inverse();
    s.camera_to_screen = s.to_camera.inverse() * s.to_screen;
    const M44d& q = s.camera_to_screen;
    const double scale = std::abs(q[2][2]) + std::abs(q[3][2]) + std::abs(q[2][3]) + std::abs(q[3][3]);
    for (const double v : {q[0][2], q[1][2], q[0][3], q[1][3]})
        if (std::abs(v) > 1e-5 * scale)
            throw Error(path, "worldtoscreen's depth depends on more than the eye depth (an oblique projection)");
    std::vector<float> win(depth.npixels());
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x)
            win[size_t(y) * size_t(depth.width) + size_t(x)] =
                float(std::clamp(s.window_depth(double(depth.at(x, depth.height - 1 - y)[0]) + bias), 0.0, 1.0));
    glGenTextures(1, &s.id);
    glBindTexture(GL_TEXTURE_2D, s.id);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, depth.width, depth.height, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                 win.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    return s;
}

// The longest edge, in pixels, of the triangles of a scene with shadow maps.
constexpr double kFineEdge = 4;

// The mesh with each triangle cut into n x n, n the same for the whole mesh
// (so that shared edges are cut at the same points: no T-junctions, no
// cracks) and up to 128, so that no edge is longer than kFineEdge pixels on
// screen (to_clip: object -> clip, column vectors). Positions, normals and
// texture coordinates are interpolated linearly in object space (what
// texrender's perspective-correct interpolation of the whole triangle
// gives); flat shading gets the face normal (texrender's) at every point.
Mesh fine_mesh(const Mesh& m, const M44d& to_clip, int w, int h, bool flat) {
    int n = 1;
    for (size_t k = 0; k + 2 < m.tri.size() && n < 128; k += 3) {
        V3d win[3];
        for (int i = 0; i < 3; ++i) {
            const V3d& p = m.p[size_t(m.tri[k + size_t(i)])];
            const V4d ph(p.x, p.y, p.z, 1);
            V4d c(0, 0, 0, 0);
            for (int r = 0; r < 4; ++r)
                for (int j = 0; j < 4; ++j)
                    c[r] += to_clip[r][j] * ph[j];
            if (!(c[3] > 1e-9)) {
                n = 128;  // (at or behind the eye)
                break;
            }
            win[i] = V3d((c[0] / c[3] + 1) / 2 * w, (c[1] / c[3] + 1) / 2 * h, 0);
        }
        if (n < 128)
            for (int i = 0; i < 3; ++i)
                n = std::max(n, std::min(128, int(std::ceil((win[i] - win[(i + 1) % 3]).length() / kFineEdge))));
    }
    Mesh f;
    for (size_t k = 0; k + 2 < m.tri.size(); k += 3) {
        const size_t ia = size_t(m.tri[k]), ib = size_t(m.tri[k + 1]), ic = size_t(m.tri[k + 2]);
        const V3d P[3] = {m.p[ia], m.p[ib], m.p[ic]};
        V3d N[3] = {m.n[ia], m.n[ib], m.n[ic]};
        if (flat) {
            V3d fn = (P[1] - P[0]).cross(P[2] - P[0]);
            if (fn.dot(N[0] + N[1] + N[2]) < 0)
                fn = -fn;  // as texrender: follow the normals
            N[0] = N[1] = N[2] = fn;
        }
        const V3d T[3] = {m.stq[ia], m.stq[ib], m.stq[ic]};
        const int base = int(f.p.size());
        auto index = [&](int i, int j) { return base + j * (n + 1) - j * (j - 1) / 2 + i; };  // i + j <= n
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i + j <= n; ++i) {
                // (Weights of whole numbers: an edge's points have the same bits in both its triangles.)
                const double a = double(n - i - j) / n, b = double(i) / n, c = double(j) / n;
                f.p.push_back(P[0] * a + P[1] * b + P[2] * c);
                f.n.push_back(N[0] * a + N[1] * b + N[2] * c);
                f.stq.push_back(T[0] * a + T[1] * b + T[2] * c);
            }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i + j < n; ++i) {
                f.tri.insert(f.tri.end(), {index(i, j), index(i + 1, j), index(i, j + 1)});
                if (i + j + 1 < n)
                    f.tri.insert(f.tri.end(), {index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
            }
    }
    return f;
}

// Draws a mesh; with a shadow map, each vertex also gets that light's
// shadow texture coordinates on texture unit 1.
void draw_mesh(const Mesh& mesh, const SceneObject& o, const GlShadow* shadow, const SceneLight* light) {
    const M44d& M = o.transform;  // row vectors
    const M44d N = M.inverse().transposed();
    glBegin(GL_TRIANGLES);
    for (int idx : mesh.tri) {
        const auto& n = mesh.n[size_t(idx)];
        const auto& t = mesh.stq[size_t(idx)];
        const auto& p = mesh.p[size_t(idx)];
        glNormal3d(n.x, n.y, n.z);
        glTexCoord4d(t.x * o.repeat.x, t.y * o.repeat.y, 0, t.z);
        if (shadow) {
            V3d wp, wn;
            M.multVecMatrix(p, wp);
            N.multDirMatrix(n, wn);
            wn = wn.length() > 0 ? wn.normalized() : wn;
            const V3d l = light->kind == SceneLight::Kind::Directional ? -light->direction.normalized()
                                                                        : (light->position - wp).normalized();
            const V4d c = shadow->coord(wp, wn, l);
            glMultiTexCoord4d(GL_TEXTURE1, c[0], c[1], c[2], c[3]);
        }
        glVertex3d(p.x, p.y, p.z);
    }
    glEnd();
}

// The GL state of one object: its transform, material, texture and
// environment.
void object_state(const SceneObject& o, bool lit, const Imath::M44d& view, std::map<std::string, GLuint>& textures,
                  const ColorConfig& config, const std::string& latlong) {
    const SceneMaterial& m = o.material;
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();  // (a cube map's rotation is the object's own)
    glMatrixMode(GL_MODELVIEW);
    load_matrix(view * o.transform.transposed());
    if (lit) {
        glEnable(GL_LIGHTING);
        set_color4(GL_AMBIENT, m.diffuse);
        set_color4(GL_DIFFUSE, m.diffuse);
        set_color4(GL_SPECULAR, m.specular);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, GLfloat(std::min(128.0, m.shininess)));
    } else {
        glDisable(GL_LIGHTING);
        glColor3f(m.diffuse.x, m.diffuse.y, m.diffuse.z);  // unlit: ambient-free colour
    }
    glShadeModel(m.shading == Shading::Flat ? GL_FLAT : GL_SMOOTH);
    if (!m.texture.empty()) {
        if (!textures.count(m.texture))
            textures[m.texture] = upload_texture(m.texture, config);
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, textures[m.texture]);
        const GLint mode = m.mode == TextureMode::Modulate ? GL_MODULATE
                           : m.mode == TextureMode::Decal  ? GL_DECAL
                           : m.mode == TextureMode::Blend  ? GL_BLEND
                                                           : GL_REPLACE;
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
        const GLfloat cc[4] = {m.blend_color.x, m.blend_color.y, m.blend_color.z, 1};
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, cc);
    } else {
        glDisable(GL_TEXTURE_2D);
    }
    glDisable(GL_TEXTURE_CUBE_MAP);
    for (GLenum g : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R})
        glDisable(g);
    if (!m.environment.empty()) {
        // A mirror (reflectivity 1 only: the comparisons use no mix).
        bool sphere = false;
        const GLuint id = upload_environment(m.environment, latlong, config, sphere);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        if (sphere) {
            glEnable(GL_TEXTURE_2D);
            glBindTexture(GL_TEXTURE_2D, id);
            glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
            glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
            glEnable(GL_TEXTURE_GEN_S);
            glEnable(GL_TEXTURE_GEN_T);
        } else {
            glDisable(GL_TEXTURE_2D);
            glEnable(GL_TEXTURE_CUBE_MAP);
            glBindTexture(GL_TEXTURE_CUBE_MAP, id);
            for (GLenum c : {GL_S, GL_T, GL_R})
                glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
            for (GLenum g : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R})
                glEnable(g);
            // Eye-space reflections to world space: the view's rotation, inverted.
            Imath::M44d r = view;
            r[0][3] = r[1][3] = r[2][3] = 0;
            glMatrixMode(GL_TEXTURE);
            load_matrix(r.transposed());
            glMatrixMode(GL_MODELVIEW);
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 && argc != 4) {
        std::fprintf(stderr, "usage: texkit_glref SCENE.json OUTPUT.exr [LATLONG.exr]\n");
        return 2;
    }
    const std::string latlong = argc == 4 ? argv[3] : "";
    try {
        const Scene sc = load_scene(argv[1]);
        const int w = sc.image.width, h = sc.image.height;
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
        std::vector<unsigned char> fb(size_t(w) * h * 4);
        if (!ctx || !OSMesaMakeCurrent(ctx, fb.data(), GL_UNSIGNED_BYTE, w, h)) {
            std::fprintf(stderr, "texkit_glref: cannot make an OSMesa context\n");
            return 1;
        }
        ColorConfig config;
        glViewport(0, 0, w, h);
        glClearColor(sc.image.background.x, sc.image.background.y, sc.image.background.z, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_NORMALIZE);  // texgen uses the eye normal as given
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glDepthFunc(GL_LESS);
        glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
        glMatrixMode(GL_PROJECTION);
        load_matrix(projection_matrix(sc.camera, double(w) / h));
        glMatrixMode(GL_MODELVIEW);
        const Imath::M44d view = view_matrix(sc.camera);
        // Lights, in world space: positions are given under the view matrix.
        load_matrix(view);
        const GLfloat amb[4] = {sc.ambient.x, sc.ambient.y, sc.ambient.z, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
        const bool lit = !sc.lights.empty();
        // Shadow maps, one texture per file and bias; their lights are
        // left out of pass 0.
        std::map<std::pair<std::string, double>, GlShadow> maps;
        std::vector<const GlShadow*> shadow_of(sc.lights.size(), nullptr);
        for (size_t i = 0; i < sc.lights.size() && i < 8; ++i) {
            const SceneLight& l = sc.lights[i];
            const GLenum L = GLenum(GL_LIGHT0 + i);
            GLfloat pos[4];
            if (l.kind == SceneLight::Kind::Directional) {
                const Imath::V3d d = -l.direction.normalized();
                pos[0] = GLfloat(d.x), pos[1] = GLfloat(d.y), pos[2] = GLfloat(d.z), pos[3] = 0;
            } else {
                pos[0] = GLfloat(l.position.x), pos[1] = GLfloat(l.position.y), pos[2] = GLfloat(l.position.z), pos[3] = 1;
            }
            glLightfv(L, GL_POSITION, pos);
            const GLfloat col[4] = {GLfloat(l.color.x * l.intensity), GLfloat(l.color.y * l.intensity),
                                    GLfloat(l.color.z * l.intensity), 1};
            const GLfloat black[4] = {0, 0, 0, 1};
            glLightfv(L, GL_DIFFUSE, col);
            glLightfv(L, GL_SPECULAR, col);
            glLightfv(L, GL_AMBIENT, black);
            if (l.kind == SceneLight::Kind::Spot) {
                const GLfloat dir[3] = {GLfloat(l.direction.x), GLfloat(l.direction.y), GLfloat(l.direction.z)};
                glLightfv(L, GL_SPOT_DIRECTION, dir);
                glLightf(L, GL_SPOT_CUTOFF, GLfloat(l.cone));
                glLightf(L, GL_SPOT_EXPONENT, GLfloat(std::min(128.0, l.falloff)));
            }
            if (l.shadow.empty()) {
                glEnable(L);
                continue;
            }
            const auto key = std::make_pair(l.shadow, l.shadow_bias);
            if (!maps.count(key))
                maps[key] = upload_shadow(l.shadow, l.shadow_bias, config);
            shadow_of[i] = &maps[key];
        }
        const bool any_shadow = !maps.empty();
        const Imath::M44d proj = projection_matrix(sc.camera, double(w) / h);
        std::vector<Mesh> meshes;
        for (const SceneObject& o : sc.objects) {
            Mesh m = make_mesh(o);
            if (any_shadow)
                m = fine_mesh(m, proj * view * o.transform.transposed(), w, h, o.material.shading == Shading::Flat);
            meshes.push_back(std::move(m));
        }
        std::map<std::string, GLuint> textures;
        // Pass 0: ambient and the unshadowed lights.
        for (size_t k = 0; k < sc.objects.size(); ++k) {
            object_state(sc.objects[k], lit, view, textures, config, latlong);
            draw_mesh(meshes[k], sc.objects[k], nullptr, nullptr);
        }
        // A pass per shadowed light, added onto the same surfaces.
        if (any_shadow) {
            glDepthFunc(GL_EQUAL);
            glDepthMask(GL_FALSE);
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE);
            const GLfloat none[4] = {0, 0, 0, 1};
            glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
        }
        for (size_t i = 0; i < shadow_of.size(); ++i) {
            if (!shadow_of[i])
                continue;
            for (size_t j = 0; j < sc.lights.size() && j < 8; ++j)
                j == i ? glEnable(GLenum(GL_LIGHT0 + j)) : glDisable(GLenum(GL_LIGHT0 + j));
            glActiveTexture(GL_TEXTURE1);
            glEnable(GL_TEXTURE_2D);
            glBindTexture(GL_TEXTURE_2D, shadow_of[i]->id);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
            glActiveTexture(GL_TEXTURE0);
            for (size_t k = 0; k < sc.objects.size(); ++k) {
                const SceneMaterial& m = sc.objects[k].material;
                // A mirror or a replaced texture shows no lighting.
                if (!m.environment.empty() || (!m.texture.empty() && m.mode == TextureMode::Replace))
                    continue;
                if (!m.texture.empty() && m.mode != TextureMode::Modulate)
                    throw Error(sc.path, "objects[" + std::to_string(k) +
                                             "]: glref adds shadowed lights only to modulate textures");
                object_state(sc.objects[k], lit, view, textures, config, latlong);
                draw_mesh(meshes[k], sc.objects[k], shadow_of[i], &sc.lights[i]);
            }
            glActiveTexture(GL_TEXTURE1);
            glDisable(GL_TEXTURE_2D);
            glActiveTexture(GL_TEXTURE0);
        }
        glFinish();
        // Window rows are bottom-up; the image is top-down.
        OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
        std::vector<float> img(size_t(w) * h * 3);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c)
                    img[(size_t(y) * w + x) * 3 + size_t(c)] = fb[(size_t(h - 1 - y) * w + x) * 4 + size_t(c)] / 255.0f;
        auto out = OIIO::ImageOutput::create(argv[2]);
        if (!out || !out->open(argv[2], spec) || !out->write_image(OIIO::TypeDesc::FLOAT, img.data()) || !out->close()) {
            std::fprintf(stderr, "texkit_glref: cannot write %s\n", argv[2]);
            return 1;
        }
        OSMesaDestroyContext(ctx);
    } catch (const Error& e) {
        std::fprintf(stderr, "texkit_glref: %s\n", e.message().c_str());
        return 1;
    }
    return 0;
}
