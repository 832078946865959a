// The GL side of shadowbake's benchmark: a light's depth shadow map made as
// a user of OpenGL makes one, on Mesa's llvmpipe through OSMesa.
//   texkit_bench_gldepth SCENE.json LIGHT SIZE OUTPUT.exr [DEPTH_BITS]
// It shares with shadowbake the scene reader (the OBJ parse through
// tinyobjloader), make_mesh and the light's camera (light_cameras fitted to
// caster_bounds, view_matrix, projection_matrix: the same frustum); the rest
// is GL's: a context with a depth buffer (DEPTH_BITS, default 24), colour
// writes off, the casters' triangles drawn from float vertex arrays
// (glDrawElements), the depth buffer read back as float (glReadPixels),
// window depth turned into eye depth along the light's axis (infinite where
// nothing was drawn), and a one-channel float EXR (zip, as shadowbake's)
// written through OpenImageIO with the same worldtocamera and worldtoscreen.
// Spot and directional lights (one view). It prints its phases' times on
// stderr: "gldepth: read R s, arrays A s, draw D s (T triangles, B-bit
// depth), readback B s, write W s": read is load_scene (the OBJ parse) and
// the light's camera, arrays make_mesh and the float positions, draw the GL
// context, the draws and glFinish. Mesa 22.3's OSMesa gives at most 24 bits.
#include "texkit/io/oiioconvert.h"
#include "texkit/core/error.h"
#include "texkit/render/geometry.h"
#include "texkit/scene/scene.h"
#include "texkit/ops/shadowbake.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <OpenImageIO/imageio.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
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

double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5 && argc != 6) {
        std::fprintf(stderr, "usage: texkit_bench_gldepth SCENE.json LIGHT SIZE OUTPUT.exr [DEPTH_BITS]\n");
        return 2;
    }
    const int size = std::atoi(argv[3]);
    const int bits = argc == 6 ? std::atoi(argv[5]) : 24;
    if (size < 2 || (bits != 16 && bits != 24 && bits != 32)) {
        std::fprintf(stderr, "texkit_bench_gldepth: SIZE >= 2, DEPTH_BITS 16, 24 or 32\n");
        return 2;
    }
    try {
        auto t0 = std::chrono::steady_clock::now();
        const Scene sc = load_scene(argv[1]);
        const SceneLight& light = sc.lights[find_scene_light(sc, argv[2])];
        if (light.kind == SceneLight::Kind::Point)
            throw Error(argv[1], "gldepth draws one view: a spot or directional light");
        const SceneCamera cam = light_cameras(light, caster_bounds(sc), size)[0];
        const double t_read = since(t0);

        t0 = std::chrono::steady_clock::now();
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, bits, 0, 0, nullptr);
        std::vector<unsigned char> fb(size_t(size) * size * 4);
        if (!ctx || !OSMesaMakeCurrent(ctx, fb.data(), GL_UNSIGNED_BYTE, size, size)) {
            std::fprintf(stderr, "texkit_bench_gldepth: cannot make an OSMesa context\n");
            return 1;
        }
        GLint depth_bits = 0;
        glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
        glViewport(0, 0, size, size);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDisable(GL_LIGHTING);
        glDisable(GL_CULL_FACE);  // both windings, as shadowbake draws them
        glMatrixMode(GL_PROJECTION);
        load_matrix(projection_matrix(cam, 1.0));
        glMatrixMode(GL_MODELVIEW);
        const Imath::M44d view = view_matrix(cam);
        glEnableClientState(GL_VERTEX_ARRAY);
        long long triangles = 0;
        double t_arrays = 0;
        for (const SceneObject& o : sc.objects) {
            if (!o.casts_shadows)
                continue;
            const auto ta = std::chrono::steady_clock::now();
            const Mesh m = make_mesh(o);
            std::vector<float> p(m.p.size() * 3);
            for (size_t i = 0; i < m.p.size(); ++i)
                for (size_t k = 0; k < 3; ++k)
                    p[3 * i + k] = float(m.p[i][int(k)]);
            t_arrays += since(ta);
            load_matrix(view * o.transform.transposed());  // o.transform is for row vectors
            glVertexPointer(3, GL_FLOAT, 0, p.data());
            glDrawElements(GL_TRIANGLES, GLsizei(m.tri.size()), GL_UNSIGNED_INT, m.tri.data());
            triangles += (long long)(m.tri.size() / 3);
        }
        glFinish();
        const double t_draw = since(t0) - t_arrays;

        t0 = std::chrono::steady_clock::now();
        std::vector<float> d(size_t(size) * size);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, size, size, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
        // Window depth -> eye depth along the axis; rows bottom-up -> top-down.
        const double n = cam.near, f = cam.far;
        std::vector<float> z(d.size());
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const double w = d[size_t(size - 1 - y) * size_t(size) + size_t(x)];
                double e = std::numeric_limits<double>::infinity();
                if (w < 1)
                    e = cam.orthographic ? n + w * (f - n) : 2 * f * n / ((f + n) - (2 * w - 1) * (f - n));
                z[size_t(y) * size_t(size) + size_t(x)] = float(e);
            }
        const double t_readback = since(t0);

        t0 = std::chrono::steady_clock::now();
        OIIO::ImageSpec spec(size, size, 1, OIIO::TypeDesc::FLOAT);
        spec.channelnames = {"Z"};
        spec.attribute("textureformat", "Shadow");
        texkit::ParamValueList attrs;
        add_camera_attributes(cam, size, size, attrs);
        spec.extra_attribs = texkit::to_oiio(attrs);
        auto out = OIIO::ImageOutput::create(argv[4]);
        if (!out || !out->open(argv[4], spec) || !out->write_image(OIIO::TypeDesc::FLOAT, z.data()) ||
            !out->close()) {
            std::fprintf(stderr, "texkit_bench_gldepth: cannot write %s\n", argv[4]);
            return 1;
        }
        const double t_write = since(t0);
        OSMesaDestroyContext(ctx);
        std::fprintf(stderr,
                     "gldepth: read %.3f s, arrays %.3f s, draw %.3f s (%lld triangles, %d-bit depth), readback %.3f s, "
                     "write %.3f s\n",
                     t_read, t_arrays, t_draw, triangles, int(depth_bits), t_readback, t_write);
    } catch (const Error& e) {
        std::fprintf(stderr, "texkit_bench_gldepth: %s\n", e.message().c_str());
        return 1;
    }
    return 0;
}
