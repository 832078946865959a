// What a user of OpenGL writes instead of shadowbake for a directional
// light's depth map, as a whole process with nothing of texkit's in it
// (issue 20's peer): tinyobjloader reads the OBJ (its single-threaded
// LoadObj), the light's orthographic camera is fitted to the mesh's bounding
// box, Mesa's llvmpipe draws the triangles into a depth buffer through
// OSMesa (colour writes off, glDrawElements from float arrays), the depth is
// read back as float, turned into eye depth along the light's axis (infinite
// where nothing was drawn) and written as a one-channel float zip EXR
// through OpenEXR.
//   texkit_bench_plain_gldepth MESH.obj DX DY DZ SIZE OUTPUT.exr
// It prints "plain_gldepth: read R s, draw D s (T triangles), readback B s,
// write W s" on stderr.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <tiny_obj_loader.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace {

struct V3 {
    double x, y, z;
};
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 normalized(V3 a) {
    const double l = std::sqrt(dot(a, a));
    return {a.x / l, a.y / l, a.z / l};
}

double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 7) {
        std::fprintf(stderr, "usage: texkit_bench_plain_gldepth MESH.obj DX DY DZ SIZE OUTPUT.exr\n");
        return 2;
    }
    const V3 dir = normalized({std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4])});
    const int size = std::atoi(argv[5]);
    auto t0 = std::chrono::steady_clock::now();
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, argv[1], nullptr, true)) {
        std::fprintf(stderr, "plain_gldepth: %s: %s\n", argv[1], err.c_str());
        return 1;
    }
    std::vector<GLuint> index;
    for (const auto& s : shapes)
        for (const auto& i : s.mesh.indices)
            index.push_back(GLuint(i.vertex_index));

    // The light's frame: z against the light's direction, its box the mesh's.
    const V3 z = {-dir.x, -dir.y, -dir.z};
    const V3 up = std::abs(z.y) > 0.999 ? V3{0, 0, 1} : V3{0, 1, 0};
    const V3 x = normalized(cross(up, z)), y = cross(z, x);
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    const std::vector<float>& v = attrib.vertices;
    for (size_t i = 0; i + 2 < v.size(); i += 3) {
        const V3 p = {v[i], v[i + 1], v[i + 2]};
        const double c[3] = {dot(p, x), dot(p, y), dot(p, z)};
        for (int k = 0; k < 3; ++k)
            lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
    }
    const double cx = (lo[0] + hi[0]) / 2, cy = (lo[1] + hi[1]) / 2;
    const double half = std::max(hi[0] - lo[0], hi[1] - lo[1]) / 2 * 1.01;
    const double margin = (hi[2] - lo[2]) * 0.01 + 1e-3;
    const double eye_z = hi[2] + margin;  // the eye looks down -z from here
    const double n = margin, f = hi[2] - lo[2] + 2 * margin;
    const double t_read = since(t0);

    t0 = std::chrono::steady_clock::now();
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    std::vector<unsigned char> fb(size_t(size) * size * 4);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb.data(), GL_UNSIGNED_BYTE, size, size)) {
        std::fprintf(stderr, "plain_gldepth: cannot make an OSMesa context\n");
        return 1;
    }
    glViewport(0, 0, size, size);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(cx - half, cx + half, cy - half, cy + half, n, f);
    glMatrixMode(GL_MODELVIEW);
    const GLdouble view[16] = {x.x, y.x, z.x, 0, x.y, y.y, z.y, 0, x.z, y.z, z.z, 0, 0, 0, -eye_z, 1};
    glLoadMatrixd(view);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, v.data());
    glDrawElements(GL_TRIANGLES, GLsizei(index.size()), GL_UNSIGNED_INT, index.data());
    glFinish();
    const double t_draw = since(t0);

    t0 = std::chrono::steady_clock::now();
    std::vector<float> d(size_t(size) * size);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size, size, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
    std::vector<float> depth(d.size());
    for (int r = 0; r < size; ++r)  // rows bottom-up -> top-down
        for (int c = 0; c < size; ++c) {
            const float w = d[size_t(size - 1 - r) * size_t(size) + size_t(c)];
            depth[size_t(r) * size_t(size) + size_t(c)] =
                w < 1 ? float(n + w * (f - n)) : std::numeric_limits<float>::infinity();
        }
    OSMesaDestroyContext(ctx);
    const double t_readback = since(t0);

    t0 = std::chrono::steady_clock::now();
    Imf::Header header(size, size);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    Imf::OutputFile file(argv[6], header);
    Imf::FrameBuffer frame;
    frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(depth.data()), sizeof(float),
                                 sizeof(float) * size_t(size)));
    file.setFrameBuffer(frame);
    file.writePixels(size);
    const double t_write = since(t0);
    std::fprintf(stderr, "plain_gldepth: read %.3f s, draw %.3f s (%zu triangles), readback %.3f s, write %.3f s\n",
                 t_read, t_draw, index.size() / 3, t_readback, t_write);
    return 0;
}
