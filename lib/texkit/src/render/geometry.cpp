#include "texkit/render/geometry.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace texkit {

using Imath::V3d;
using Imath::V4d;

void Mesh::quad(const V3d& a, const V3d& b, const V3d& c, const V3d& d, const V3d& normal) {
    // a b c d counter-clockwise seen from the front; st (0,0) (1,0) (1,1) (0,1).
    const int base = int(p.size());
    for (const V3d& q : {a, b, c, d})
        p.push_back(q), n.push_back(normal);
    stq.insert(stq.end(), {V3d(0, 0, 1), V3d(1, 0, 1), V3d(1, 1, 1), V3d(0, 1, 1)});
    tri.insert(tri.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

Mesh make_mesh(const SceneObject& o) {
    Mesh m;
    switch (o.kind) {
    case SceneObject::Kind::Plane:
        // The unit square in the xz plane, facing +y: s along +x, t along -z.
        m.quad({-0.5, 0, 0.5}, {0.5, 0, 0.5}, {0.5, 0, -0.5}, {-0.5, 0, -0.5}, {0, 1, 0});
        break;
    case SceneObject::Kind::Cube: {
        // The unit cube centred at the origin, each face with st over [0,1]^2.
        const double h = 0.5;
        m.quad({-h, -h, h}, {h, -h, h}, {h, h, h}, {-h, h, h}, {0, 0, 1});       // +z
        m.quad({h, -h, -h}, {-h, -h, -h}, {-h, h, -h}, {h, h, -h}, {0, 0, -1});  // -z
        m.quad({h, -h, h}, {h, -h, -h}, {h, h, -h}, {h, h, h}, {1, 0, 0});       // +x
        m.quad({-h, -h, -h}, {-h, -h, h}, {-h, h, h}, {-h, h, -h}, {-1, 0, 0});  // -x
        m.quad({-h, h, h}, {h, h, h}, {h, h, -h}, {-h, h, -h}, {0, 1, 0});       // +y
        m.quad({-h, -h, -h}, {h, -h, -h}, {h, -h, h}, {-h, -h, h}, {0, -1, 0});  // -y
        break;
    }
    case SceneObject::Kind::Sphere: {
        // Radius 0.5 (it fits the unit cube); s = longitude, t = latitude.
        const int nu = o.segments, nv = std::max(2, o.segments / 2);
        for (int j = 0; j <= nv; ++j)
            for (int i = 0; i <= nu; ++i) {
                const double s = double(i) / nu, t = double(j) / nv;
                const double lon = 2 * M_PI * s, lat = M_PI * (t - 0.5);
                V3d d(std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat));
                // Exactly the same points on the seam and at the poles, so
                // that the triangles meeting there share their edges' bits.
                if (i == nu)
                    d = V3d(0, d.y, std::cos(lat));
                if (j == 0 || j == nv)
                    d = V3d(0, j == 0 ? -1 : 1, 0);
                m.p.push_back(d * 0.5);
                m.n.push_back(d);
                m.stq.emplace_back(s, t, 1);
            }
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i) {
                const int a = j * (nu + 1) + i, b = a + 1, c = a + nu + 1, d = c + 1;
                m.tri.insert(m.tri.end(), {a, b, d, a, d, c});
            }
        break;
    }
    case SceneObject::Kind::Obj:  // read into Triangles by the scene reader
    case SceneObject::Kind::Triangles: {
        const size_t count = o.positions.size() / 3 * 3;
        m.p.reserve(count), m.n.reserve(count), m.stq.reserve(count), m.tri.reserve(count);
        for (size_t k = 0; k + 2 < o.positions.size(); k += 3) {
            const V3d a = o.positions[k], b = o.positions[k + 1], c = o.positions[k + 2];
            V3d nn = (b - a).cross(c - a);
            nn = nn.length() > 0 ? nn.normalized() : V3d(0, 0, 1);
            for (size_t i = 0; i < 3; ++i) {
                m.p.push_back(o.positions[k + i]);
                m.n.push_back(o.normals.empty() ? nn : o.normals[k + i]);
                m.stq.push_back(o.stq.empty() ? V3d(0, 0, 1) : o.stq[k + i]);
                m.tri.push_back(int(k + i));
            }
        }
        break;
    }
    }
    return m;
}

Imath::Box3d world_bounds(const SceneObject& o) {
    Imath::Box3d box;
    auto add = [&](const V3d& p) {
        V3d w;
        o.transform.multVecMatrix(p, w);
        box.extendBy(w);
    };
    if (o.kind == SceneObject::Kind::Triangles || o.kind == SceneObject::Kind::Obj) {
        for (size_t k = 0; k < o.positions.size() / 3 * 3; ++k)  // make_mesh's positions, not copied
            add(o.positions[k]);
    } else {
        for (const V3d& p : make_mesh(o).p)
            add(p);
    }
    return box;
}

Imath::M44d view_matrix(const SceneCamera& sc) {
    const V3d z = (sc.position - sc.look_at).normalized();
    const V3d x = sc.up.cross(z).normalized();
    const V3d y = z.cross(x);
    Imath::M44d m;
    const V3d axes[3] = {x, y, z};
    for (int i = 0; i < 3; ++i) {
        m[i][0] = axes[i].x;
        m[i][1] = axes[i].y;
        m[i][2] = axes[i].z;
        m[i][3] = -axes[i].dot(sc.position);
    }
    m[3][0] = m[3][1] = m[3][2] = 0;
    m[3][3] = 1;
    return m;
}

void add_camera_attributes(const SceneCamera& camera, int w, int h, ParamValueList& attrs) {
    const Imath::M44d v = view_matrix(camera);
    const Imath::M44d s = projection_matrix(camera, double(w) / h) * v;
    float wc[16], ws[16];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            wc[i * 4 + j] = float(v[j][i]);  // column vectors -> row vectors
            ws[i * 4 + j] = float(s[j][i]);
        }
    attrs.attribute("worldtocamera", TypeMatrix44, wc);
    attrs.attribute("worldtoscreen", TypeMatrix44, ws);
}

Imath::M44d projection_matrix(const SceneCamera& sc, double aspect) {
    const double n = sc.near, f = sc.far;
    Imath::M44d p(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
    if (sc.orthographic) {
        const double top = sc.height / 2, right = top * aspect;
        p[0][0] = 1 / right;
        p[1][1] = 1 / top;
        p[2][2] = -2 / (f - n);
        p[2][3] = -(f + n) / (f - n);
        p[3][3] = 1;
    } else {
        const double t = 1.0 / std::tan(sc.fov * M_PI / 360.0);
        p[0][0] = t / aspect;
        p[1][1] = t;
        p[2][2] = (f + n) / (n - f);
        p[2][3] = 2 * f * n / (n - f);
        p[3][2] = -1;
    }
    return p;
}

Camera::Camera(const SceneCamera& sc, int w, int h) {
    pos = sc.position;
    z = (sc.position - sc.look_at).normalized();
    x = sc.up.cross(z).normalized();
    y = z.cross(x);
    ortho = sc.orthographic;
    proj = projection_matrix(sc, double(w) / h);
}

V4d Camera::to_clip(const V3d& w, double* eye_depth) const {
    const V3d d = w - pos;
    const V4d e(d.dot(x), d.dot(y), d.dot(z), 1.0);
    *eye_depth = -e.z;
    V4d c;
    for (int i = 0; i < 4; ++i)
        c[i] = proj[i][0] * e.x + proj[i][1] * e.y + proj[i][2] * e.z + proj[i][3] * e.w;
    return c;
}

namespace {

Vertex lerp(const Vertex& a, const Vertex& b, double f) {
    Vertex v;
    v.clip = a.clip + (b.clip - a.clip) * f;
    v.world = a.world + (b.world - a.world) * f;
    v.normal = a.normal + (b.normal - a.normal) * f;
    v.stq = a.stq + (b.stq - a.stq) * f;
    v.color = a.color + (b.color - a.color) * f;
    v.eye_depth = a.eye_depth + (b.eye_depth - a.eye_depth) * f;
    return v;
}

}  // namespace

std::vector<Vertex> clip_polygon(std::vector<Vertex> poly) {
    for (int plane = 0; plane < 6; ++plane) {
        auto dist = [&](const Vertex& v) {
            switch (plane) {
            case 0: return v.clip.z + v.clip.w;  // near
            case 1: return v.clip.w - v.clip.z;  // far
            case 2: return kGuardBand * v.clip.w + v.clip.x;
            case 3: return kGuardBand * v.clip.w - v.clip.x;
            case 4: return kGuardBand * v.clip.w + v.clip.y;
            default: return kGuardBand * v.clip.w - v.clip.y;
            }
        };
        std::vector<Vertex> out;
        for (size_t i = 0; i < poly.size(); ++i) {
            const Vertex& a = poly[i];
            const Vertex& b = poly[(i + 1) % poly.size()];
            const double da = dist(a), db = dist(b);
            if (da >= 0)
                out.push_back(a);
            if ((da >= 0) != (db >= 0)) {
                // The same edge clipped in two triangles must give the same
                // bits, whichever way round they walk it: no cracks.
                const bool ab = std::make_tuple(a.clip.x, a.clip.y, a.clip.z, a.clip.w) <
                                std::make_tuple(b.clip.x, b.clip.y, b.clip.z, b.clip.w);
                out.push_back(ab ? lerp(a, b, da / (da - db)) : lerp(b, a, db / (db - da)));
            }
        }
        poly.swap(out);
        if (poly.empty())
            break;
    }
    return poly;
}


size_t count_triangles(const Scene& scene) {
    size_t n = 0;
    for (const SceneObject& o : scene.objects)
        switch (o.kind) {
        case SceneObject::Kind::Plane: n += 2; break;
        case SceneObject::Kind::Cube: n += 12; break;
        case SceneObject::Kind::Sphere:  // make_mesh's nu x nv quads
            n += 2 * size_t(o.segments) * size_t(std::max(2, o.segments / 2));
            break;
        case SceneObject::Kind::Obj:
        case SceneObject::Kind::Triangles: n += o.positions.size() / 3; break;
        }
    return n;
}

namespace {

bool inside_clip_volume(const Vertex& v) {
    const V4d& c = v.clip;
    return c.z >= -c.w && c.z <= c.w && std::abs(c.x) <= kGuardBand * c.w && std::abs(c.y) <= kGuardBand * c.w;
}

// Viewport: clip space -> pixels (y down), window depth 0 near .. 1 far.
ScreenVertex to_screen(const Vertex& v, int width, int height) {
    const V4d& cp = v.clip;
    const double iw = 1.0 / cp.w;
    return {(cp.x * iw + 1) * 0.5 * width, (1 - cp.y * iw) * 0.5 * height, (cp.z * iw + 1) * 0.5, iw};
}

// An object's triangles as make_mesh gives them, without copying a
// triangle object's arrays (an OBJ's million triangles would otherwise sit
// in memory twice): corner k of the object is vertex index(k).
class MeshView {
public:
    explicit MeshView(const SceneObject& o)
        : o_(o), direct_(o.kind == SceneObject::Kind::Triangles || o.kind == SceneObject::Kind::Obj) {
        if (!direct_)
            m_ = make_mesh(o);
    }
    size_t corners() const { return direct_ ? o_.positions.size() / 3 * 3 : m_.tri.size() / 3 * 3; }
    size_t index(size_t k) const { return direct_ ? k : size_t(m_.tri[k]); }
    const V3d& p(size_t i) const { return direct_ ? o_.positions[i] : m_.p[i]; }
    V3d n(size_t i) const {
        if (!direct_)
            return m_.n[i];
        if (!o_.normals.empty())
            return o_.normals[i];
        // make_mesh's face normal.
        const size_t k = i - i % 3;
        const V3d &a = o_.positions[k], &b = o_.positions[k + 1], &c = o_.positions[k + 2];
        const V3d nn = (b - a).cross(c - a);
        return nn.length() > 0 ? nn.normalized() : V3d(0, 0, 1);
    }
    V3d stq(size_t i) const { return direct_ ? (o_.stq.empty() ? V3d(0, 0, 1) : o_.stq[i]) : m_.stq[i]; }
    // The corner's own diffuse colour (an OBJ's vertex colours), where it has one.
    bool has_colors() const { return direct_ && !o_.colors.empty(); }
    V3d color(size_t i) const { return {o_.colors[i].x, o_.colors[i].y, o_.colors[i].z}; }

private:
    const SceneObject& o_;
    bool direct_;
    Mesh m_;
};

// One object's triangles through the stage.
void object_geometry(const SceneObject& o, size_t index, const Camera& cam, int width, int height,
                     const GeometryOptions& opts, const std::function<void(const GeometryTriangle&)>& emit) {
    const MeshView m(o);
    const Imath::M44d& M = o.transform;
    const Imath::M44d N = M.inverse().transposed();
    // Vertices are made as triangles need them (a mesh of separate
    // triangles, an OBJ's, shares none, and a million of them would
    // otherwise sit in memory twice).
    auto make_vertex = [&](size_t i) {
        Vertex v;
        M.multVecMatrix(m.p(i), v.world);
        v.clip = cam.to_clip(v.world, &v.eye_depth);
        if (opts.positions_only)
            return v;
        N.multDirMatrix(m.n(i), v.normal);
        v.normal = v.normal.length() > 0 ? v.normal.normalized() : v.normal;
        const V3d stq = m.stq(i);
        v.stq = V3d(stq.x * o.repeat.x, stq.y * o.repeat.y, stq.z);
        if (m.has_colors())
            v.color = m.color(i);  // (the vertex shader's diffuse colour)
        if (opts.shade_vertex)
            v.color = opts.shade_vertex(o, v);
        return v;
    };
    std::vector<TrianglePiece> pieces;
    std::vector<Vertex> clipped;
    const size_t corners = m.corners();
    for (size_t k = 0; k < corners; k += 3) {
        const Vertex a = make_vertex(m.index(k)), b = make_vertex(m.index(k + 1)), c = make_vertex(m.index(k + 2));
        const bool whole = inside_clip_volume(a) && inside_clip_volume(b) && inside_clip_volume(c);
        if (!whole)  // (the common case, whole, makes no copies)
            clipped = clip_polygon({a, b, c});
        const size_t count = whole ? 3 : clipped.size();
        auto corner = [&](size_t i) -> const Vertex* {
            return whole ? (i == 0 ? &a : i == 1 ? &b : &c) : &clipped[i];
        };
        pieces.clear();
        for (size_t i = 1; i + 1 < count; ++i) {
            TrianglePiece& p = pieces.emplace_back();  // (set up in place: no copy)
            p.v = {corner(0), corner(i), corner(i + 1)};
            p.setup = setup_triangle(to_screen(*p.v[0], width, height), to_screen(*p.v[1], width, height),
                                     to_screen(*p.v[2], width, height), width, height);
            if (p.setup.empty)
                pieces.pop_back();
        }
        GeometryTriangle t;
        t.object = index;
        t.v = {&a, &b, &c};
        t.pieces = &pieces;
        emit(t);
    }
}

}  // namespace

void build_geometry(const Scene& scene, const Camera& camera, int width, int height,
                    const GeometryOptions& opts, const std::function<void(const GeometryTriangle&)>& emit) {
    for (size_t i = 0; i < scene.objects.size(); ++i)
        if (!opts.include || opts.include(scene.objects[i]))
            object_geometry(scene.objects[i], i, camera, width, height, opts, emit);
}

}  // namespace texkit
