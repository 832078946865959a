// The OpenGL side of texrender's reference comparisons (issue 5): renders a
// texrender scene with the fixed-function pipeline of Mesa's llvmpipe,
// through OSMesa, and writes a linear float image.
//   texkit_glref SCENE.json OUTPUT.exr
// It shares only the scene reader and the object meshes (texkit/render.h:
// make_mesh, view_matrix, projection_matrix) with texrender; transforms,
// clipping, rasterisation, lighting, level selection, filtering and texture
// environments are OpenGL's. Textures are uploaded level by level from the
// same mipgen files, as linear 8-bit values (GL filters what it is given), so
// both sides filter the same pyramid. Single sample per pixel.
#include "texkit/color.h"
#include "texkit/envinput.h"
#include "texkit/envsample.h"
#include "texkit/error.h"
#include "texkit/imageio.h"
#include "texkit/render.h"
#include "texkit/scene.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <map>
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
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(wrap.s));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(wrap.t));
    const GLfloat border[4] = {0, 0, 0, 0};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    return id;
}

// An environment for GL: a sphere map as a 2D texture with box levels (for
// GL_SPHERE_MAP), or a cube or lat-long map resampled onto GL's six cube
// faces (GL's face orientations, spec table 3.21) for GL_REFLECTION_MAP.
GLuint upload_environment(const std::string& path, const ColorConfig& config, bool& sphere) {
    ReadOptions ro;
    EnvironmentInput in = read_environment(path, "", false, config, ro);
    Image rgb(in.image.width, in.image.height, 3);
    for (size_t i = 0; i < rgb.npixels(); ++i)
        for (size_t k = 0; k < 3; ++k)
            rgb.pixels[3 * i + k] = in.image.pixels[size_t(in.image.nchannels) * i + (in.image.nchannels >= 3 ? k : 0)];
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
    const EnvironmentMap env(rgb, in.layout);
    const int n = in.layout == EnvLayout::Cube ? in.image.width : in.image.height / 2;
    glBindTexture(GL_TEXTURE_CUBE_MAP, id);
    for (int f = 0; f < 6; ++f) {
        Image face(n, n, 3);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const double sc = 2 * (i + 0.5) / n - 1, tc = 2 * (j + 0.5) / n - 1;
                const Imath::V3d dirs[6] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc},
                                            {sc, -1, -tc}, {sc, -tc, 1}, {-sc, -tc, -1}};
                env.lookup(dirs[f], 1e-6, face.at(i, j));  // row j is GL's t
            }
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

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: texkit_glref SCENE.json OUTPUT.exr\n");
        return 2;
    }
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
        for (size_t i = 0; i < sc.lights.size() && i < 8; ++i) {
            const SceneLight& l = sc.lights[i];
            const GLenum L = GLenum(GL_LIGHT0 + i);
            glEnable(L);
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
        }
        std::map<std::string, GLuint> textures;
        for (const SceneObject& o : sc.objects) {
            const SceneMaterial& m = o.material;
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
                const GLuint id = upload_environment(m.environment, config, sphere);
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
            const Mesh mesh = make_mesh(o);
            glBegin(GL_TRIANGLES);
            for (int idx : mesh.tri) {
                const auto& n = mesh.n[size_t(idx)];
                const auto& t = mesh.stq[size_t(idx)];
                const auto& p = mesh.p[size_t(idx)];
                glNormal3d(n.x, n.y, n.z);
                glTexCoord4d(t.x * o.repeat.x, t.y * o.repeat.y, 0, t.z);
                glVertex3d(p.x, p.y, p.z);
            }
            glEnd();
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
