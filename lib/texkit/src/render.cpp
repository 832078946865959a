#include "texkit/render.h"

#include "texkit/bump.h"
#include "texkit/envinput.h"
#include "texkit/envmap.h"
#include "texkit/envsample.h"
#include "texkit/error.h"
#include "texkit/imageio.h"
#include "texkit/raster.h"

#include <OpenImageIO/parallel.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>

namespace texkit {

namespace {

using Imath::V3d;
using Imath::V4d;

// A vertex on its way through the pipeline.
struct Vertex {
    V4d clip{0, 0, 0, 1};  // clip-space position
    V3d world{0, 0, 0};    // world position (Phong)
    V3d normal{0, 0, 1};   // world normal
    V3d stq{0, 0, 1};
    V3d color{0, 0, 0};  // Gouraud: lit colour (before texturing)
    double eye_depth = 0;
};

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

struct Texture {
    Pyramid levels;
    WrapModes wrap;
};

struct Camera {
    V3d pos, x, y, z;  // eye frame in world space (looking down -z)
    Imath::M44d proj;  // eye -> clip, column vectors
    bool ortho = false;
    V4d to_clip(const V3d& w, double* eye_depth) const {
        const V3d d = w - pos;
        const V4d e(d.dot(x), d.dot(y), d.dot(z), 1.0);
        *eye_depth = -e.z;
        V4d c;
        for (int i = 0; i < 4; ++i)
            c[i] = proj[i][0] * e.x + proj[i][1] * e.y + proj[i][2] * e.z + proj[i][3] * e.w;
        return c;
    }
};

Camera make_camera(const SceneCamera& sc, int w, int h) {
    Camera c;
    c.pos = sc.position;
    c.z = (sc.position - sc.look_at).normalized();
    c.x = sc.up.cross(c.z).normalized();
    c.y = c.z.cross(c.x);
    c.ortho = sc.orthographic;
    c.proj = projection_matrix(sc, double(w) / h);
    return c;
}

}  // namespace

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
    case SceneObject::Kind::Triangles:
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
    return m;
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

void add_camera_attributes(const SceneCamera& camera, int w, int h, OIIO::ParamValueList& attrs) {
    const Imath::M44d v = view_matrix(camera);
    const Imath::M44d s = projection_matrix(camera, double(w) / h) * v;
    float wc[16], ws[16];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            wc[i * 4 + j] = float(v[j][i]);  // column vectors -> row vectors
            ws[i * 4 + j] = float(s[j][i]);
        }
    attrs.attribute("worldtocamera", OIIO::TypeMatrix44, wc);
    attrs.attribute("worldtoscreen", OIIO::TypeMatrix44, ws);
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

namespace {

V3d to_v3d(const Imath::V3f& c) { return {c.x, c.y, c.z}; }

// Blinn-Phong at a point (world space).
V3d clamp01(const V3d& c) {
    return {std::clamp(c.x, 0.0, 1.0), std::clamp(c.y, 0.0, 1.0), std::clamp(c.z, 0.0, 1.0)};
}

// A light's shadow map (DESIGN.md: depth along the light's view axis, with
// worldtocamera and worldtoscreen), read once.
struct ShadowMap {
    Image depth;
    Imath::M44d to_camera, to_screen;  // row vectors, as stored (p * M)
    Imath::M44d from_screen;           // to_screen's inverse
    // The fraction of p that the light sees: 2x2 percentage-closer
    // filtering of depth(p) <= stored + bias; 1 outside the map. The bias
    // grows with the slope (tan_theta: the receiver's angle to the light)
    // times the size of a map texel on the receiver, since the four texels
    // compared lie up to 1.5 texels from p.
    double visibility(const V3d& p, double bias, double tan_theta) const {
        const V4d ph(p.x, p.y, p.z, 1);
        V4d sp(0, 0, 0, 0), cp(0, 0, 0, 0);
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                sp[j] += ph[i] * to_screen[i][j];
                cp[j] += ph[i] * to_camera[i][j];
            }
        if (!(sp.w > 0))
            return 1;
        const double x = sp.x / sp.w, y = sp.y / sp.w;
        if (x < -1 || x > 1 || y < -1 || y > 1)
            return 1;
        const double d = -cp.z / cp.w;  // depth in front of the light
        {
            // One texel's width on the receiver: unproject a texel over.
            const V4d q((x + 2.0 / depth.width) * sp.w, y * sp.w, sp.z, sp.w);
            V4d w(0, 0, 0, 0);
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 4; ++i)
                    w[j] += q[i] * from_screen[i][j];
            const V3d pq(w.x / w.w, w.y / w.w, w.z / w.w);
            bias += 1.5 * (pq - p).length() * std::min(tan_theta, 10.0);
        }
        // Memory coordinates: screen y up is row 0 at the top.
        const double fx = (x + 1) / 2 * depth.width - 0.5, fy = (1 - y) / 2 * depth.height - 0.5;
        const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
        const double ax = fx - x0, ay = fy - y0;
        double lit = 0;
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
                const int xx = std::clamp(x0 + i, 0, depth.width - 1), yy = std::clamp(y0 + j, 0, depth.height - 1);
                const double w = (i ? ax : 1 - ax) * (j ? ay : 1 - ay);
                if (d <= depth.at(xx, yy)[0] + bias)
                    lit += w;
            }
        return lit;
    }
};

// Which lights shade() sums: all of them (with ambient), those without a
// shadow map (with ambient: the part Gouraud and flat shading evaluate per
// vertex or face), or those with one (per pixel, without ambient).
enum class LightSet { All, Unshadowed, Shadowed };

// Blinn-Phong at a point (world space), not clamped; shadows from
// shadows[i] (null for a light without a map).
V3d shade_sum(const Scene& sc, const SceneMaterial& m, const V3d& p, V3d n, const V3d& eye, LightSet set,
              const std::vector<const ShadowMap*>& shadows) {
    n = n.length() > 0 ? n.normalized() : n;
    const V3d kd = to_v3d(m.diffuse), ks = to_v3d(m.specular);
    if (sc.lights.empty())
        return set == LightSet::Shadowed ? V3d(0, 0, 0) : kd;  // no lights: unlit, as OpenGL with lighting off
    V3d c(0, 0, 0);
    if (set != LightSet::Shadowed)
        c = V3d(sc.ambient.x * kd.x, sc.ambient.y * kd.y, sc.ambient.z * kd.z);
    const V3d v = (eye - p).normalized();
    for (size_t li = 0; li < sc.lights.size(); ++li) {
        const SceneLight& l = sc.lights[li];
        const ShadowMap* sm = li < shadows.size() ? shadows[li] : nullptr;
        if ((set == LightSet::Unshadowed && sm) || (set == LightSet::Shadowed && !sm))
            continue;
        V3d L(0, 0, 0);
        double atten = l.intensity;
        if (l.kind == SceneLight::Kind::Directional) {
            L = -l.direction.normalized();
        } else {
            L = (l.position - p);
            const double d = L.length();
            if (d == 0)
                continue;
            L /= d;
            if (l.kind == SceneLight::Kind::Spot) {
                const double cosang = (-L).dot(l.direction.normalized());
                if (cosang < std::cos(l.cone * M_PI / 180.0))
                    continue;
                atten *= std::pow(std::max(0.0, cosang), l.falloff);
            }
        }
        const double ndl = n.dot(L);
        if (ndl <= 0)
            continue;
        if (sm) {
            const double tan_theta = std::sqrt(std::max(0.0, 1 - ndl * ndl)) / ndl;
            atten *= sm->visibility(p, l.shadow_bias, tan_theta);
            if (atten == 0)
                continue;
        }
        const V3d hv = (L + v).normalized();
        const double spec = std::pow(std::max(0.0, n.dot(hv)), m.shininess);
        const V3d lc = to_v3d(l.color) * atten;
        c += V3d(lc.x * (kd.x * ndl + ks.x * spec), lc.y * (kd.y * ndl + ks.y * spec),
                 lc.z * (kd.z * ndl + ks.z * spec));
    }
    return c;
}

// Lit colours are clamped to [0, 1], as OpenGL's fixed function clamps
// them (the texture environments are defined on such colours); HDR comes
// from textures and environment maps.
V3d shade(const Scene& sc, const SceneMaterial& m, const V3d& p, const V3d& n, const V3d& eye, LightSet set,
          const std::vector<const ShadowMap*>& shadows) {
    return clamp01(shade_sum(sc, m, p, n, eye, set, shadows));
}

struct Environment {
    std::unique_ptr<EnvironmentMap> map;
    bool eye_space = false;  // a sphere map: looked up with eye-space directions
};

// What shading needs of a vertex once the triangle is set up: a third of a
// Vertex's size (a million-triangle mesh keeps them all).
struct Corner {
    Imath::V3f world{0, 0, 0}, normal{0, 0, 1}, color{0, 0, 0};
    V3d stq{0, 0, 1};
    float eye_depth = 0;
};

Corner corner_of(const Vertex& v) {
    Corner c;
    c.world = Imath::V3f(float(v.world.x), float(v.world.y), float(v.world.z));
    c.normal = Imath::V3f(float(v.normal.x), float(v.normal.y), float(v.normal.z));
    c.color = Imath::V3f(float(v.color.x), float(v.color.y), float(v.color.z));
    c.stq = v.stq;
    c.eye_depth = float(v.eye_depth);
    return c;
}

V3d to_d(const Imath::V3f& v) { return {v.x, v.y, v.z}; }

struct DrawTriangle {
    TriangleSetup setup;
    std::array<Corner, 3> v;
    const SceneObject* object = nullptr;
    const Texture* texture = nullptr;
    const Texture* bump = nullptr;  // normal map or slopes
    const Environment* env = nullptr;
    bool has_frame = false;
    TangentFrame frame{V3d(1, 0, 0), V3d(0, 1, 0), V3d(0, 0, 1)};  // world: T along +s, B along +t
    V3d face_color{0, 0, 0};  // flat shading
    V3d face_normal{0, 0, 1};
};

// Clips a polygon (in clip space) against z >= -w and z <= w.
// The guard band: x and y within kGuard times the viewport (in clip space,
// |x|, |y| <= kGuard w), so that the rasteriser's snapped coordinates stay
// small and a far vertex is cut, not moved.
constexpr double kGuard = 64;

std::vector<Vertex> clip_polygon(std::vector<Vertex> poly) {
    for (int plane = 0; plane < 6; ++plane) {
        auto dist = [&](const Vertex& v) {
            switch (plane) {
            case 0: return v.clip.z + v.clip.w;  // near
            case 1: return v.clip.w - v.clip.z;  // far
            case 2: return kGuard * v.clip.w + v.clip.x;
            case 3: return kGuard * v.clip.w - v.clip.x;
            case 4: return kGuard * v.clip.w + v.clip.y;
            default: return kGuard * v.clip.w - v.clip.y;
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

}  // namespace

Image render_scene(const Scene& sc, const ColorConfig& config, const RenderOptions& opts,
                   std::vector<std::string>* warnings) {
    const int ns = sc.image.samples;
    const int W = sc.image.width * ns, H = sc.image.height * ns;
    {
        // The image against the limits, before any work: samples, depth and
        // the colour (the largest AOV) in memory.
        const int64_t bytes = int64_t(W) * H * int64_t(4 + 3 * 4);
        if (sc.image.width > opts.limits.max_side || sc.image.height > opts.limits.max_side)
            throw UsageError(sc.path, "image: " + std::to_string(sc.image.width) + "x" +
                                          std::to_string(sc.image.height) + " is wider or taller than --max-side");
        if (bytes > opts.limits.max_bytes)
            throw UsageError(sc.path, "image: " + std::to_string(sc.image.width) + "x" +
                                          std::to_string(sc.image.height) + " at " + std::to_string(ns) + "x" +
                                          std::to_string(ns) + " samples needs " +
                                          std::to_string(bytes >> 20) + " MiB, over --max-gib");
    }
    const Camera cam = make_camera(sc.camera, W, H);

    // Where the scene names an asset (for messages): the JSON path.
    auto asset_path = [&](const std::string& file) {
        for (const SceneObject& o : sc.objects) {
            const SceneMaterial& m = o.material;
            for (const std::string* f : {&m.texture, &m.normal_map, &m.bump_slopes, &m.environment})
                if (*f == file)
                    return m.json_path.empty() ? file : m.json_path;
        }
        return file;
    };
    // Textures, each read once; normal maps and slopes as data.
    std::map<std::string, std::unique_ptr<Texture>> textures;
    auto texture = [&](const std::string& path, bool data) -> const Texture* {
        if (path.empty())
            return nullptr;
        const std::string key = (data ? "data:" : "colour:") + path;
        auto it = textures.find(key);
        if (it != textures.end())
            return it->second.get();
        auto t = std::make_unique<Texture>();
        ReadOptions ro;
        ro.threads = opts.threads;
        ro.data = data;
        ro.limits = opts.limits;
        try {
            t->levels = read_pyramid(path, config, ro);
        } catch (const Error& e) {
            throw Error(sc.path, asset_path(path) + ": " + e.message());
        }
        const std::string wm = read_spec(path).get_string_attribute("wrapmodes", "periodic,periodic");
        try {
            t->wrap = parse_wrapmodes(wm);
        } catch (const std::exception&) {
            t->wrap = {Wrap::Periodic, Wrap::Periodic};
        }
        const std::string warning = path + ": has no MIP levels, used at level 0 (make them with mipgen)";
        if (t->levels.size() == 1 && warnings && t->levels[0].width * t->levels[0].height > 1 &&
            std::find(warnings->begin(), warnings->end(), warning) == warnings->end())
            warnings->push_back(warning);
        return (textures[key] = std::move(t)).get();
    };
    std::map<std::string, std::unique_ptr<Environment>> environments;
    auto environment = [&](const std::string& path) -> const Environment* {
        if (path.empty())
            return nullptr;
        auto it = environments.find(path);
        if (it != environments.end())
            return it->second.get();
        ReadOptions ro;
        ro.threads = opts.threads;
        ro.limits = opts.limits;
        EnvironmentInput in;
        try {
            in = read_environment(path, "", false, config, ro);
        } catch (const Error& e) {
            throw Error(sc.path, asset_path(path) + ": " + e.message());
        }
        auto e = std::make_unique<Environment>();
        MipOptions mo;
        mo.filter = FilterKind::Box;
        mo.threads = opts.threads;
        e->map = std::make_unique<EnvironmentMap>(in.image, in.layout, mo);  // alpha dropped
        e->eye_space = in.layout == EnvLayout::Sphere;
        return (environments[path] = std::move(e)).get();
    };

    // Shadow maps, one a light that names one.
    std::vector<std::unique_ptr<ShadowMap>> shadow_maps;
    std::vector<const ShadowMap*> shadows(sc.lights.size(), nullptr);
    for (size_t li = 0; li < sc.lights.size(); ++li) {
        const std::string& path = sc.lights[li].shadow;
        if (path.empty())
            continue;
        auto m = std::make_unique<ShadowMap>();
        ReadOptions ro;
        ro.data = true;
        ro.threads = opts.threads;
        ro.limits = opts.limits;
        try {
            m->depth = read_image(path, config, ro);
        } catch (const Error& e) {
            throw Error(sc.path, "lights[" + std::to_string(li) + "].shadow: " + e.message());
        }
        const OIIO::ImageSpec spec = read_spec(path);
        const OIIO::ParamValue* c = spec.find_attribute("worldtocamera", OIIO::TypeMatrix44);
        const OIIO::ParamValue* s = spec.find_attribute("worldtoscreen", OIIO::TypeMatrix44);
        if (!c || !s)
            throw Error(sc.path, "lights[" + std::to_string(li) + "].shadow: '" + path +
                                     "' has no worldtocamera and worldtoscreen matrices: not a shadow map "
                                     "(render one with texrender --aov depth to .exr from the light)");
        const float* cm = static_cast<const float*>(c->data());
        const float* smx = static_cast<const float*>(s->data());
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                m->to_camera[i][j] = cm[i * 4 + j];
                m->to_screen[i][j] = smx[i * 4 + j];
            }
        m->from_screen = m->to_screen.inverse();
        shadows[li] = m.get();
        shadow_maps.push_back(std::move(m));
    }
    const bool any_shadow = !shadow_maps.empty();

    // Geometry: transform, light (Gouraud), clip, project, set up.
    std::vector<DrawTriangle> tris;
    {
        size_t n = 0;
        for (const SceneObject& o : sc.objects)
            n += o.kind == SceneObject::Kind::Triangles ? o.positions.size() / 3
                 : o.kind == SceneObject::Kind::Sphere  ? size_t(o.segments) * size_t(o.segments)
                                                        : 12;
        tris.reserve(n + n / 8);  // clipping may split a few
    }
    for (const SceneObject& o : sc.objects) {
        const Mesh m = make_mesh(o);
        const Imath::M44d& M = o.transform;
        const Imath::M44d N = M.inverse().transposed();
        // Vertices are made as triangles need them (a mesh of separate
        // triangles, an OBJ's, shares none, and a million of them would
        // otherwise sit in memory twice).
        auto make_vertex = [&](size_t i) {
            Vertex v;
            M.multVecMatrix(m.p[i], v.world);
            N.multDirMatrix(m.n[i], v.normal);
            v.normal = v.normal.length() > 0 ? v.normal.normalized() : v.normal;
            v.stq = V3d(m.stq[i].x * o.repeat.x, m.stq[i].y * o.repeat.y, m.stq[i].z);
            v.clip = cam.to_clip(v.world, &v.eye_depth);
            if (o.material.shading == Shading::Gouraud)
                v.color = shade(sc, o.material, v.world, v.normal, cam.pos, LightSet::Unshadowed, shadows);
            return v;
        };
        const Texture* tex = texture(o.material.texture, false);
        const Texture* bump = texture(!o.material.normal_map.empty() ? o.material.normal_map
                                                                      : o.material.bump_slopes,
                                      true);
        const Environment* env = environment(o.material.environment);
        for (size_t k = 0; k + 2 < m.tri.size(); k += 3) {
            const Vertex a = make_vertex(size_t(m.tri[k])), b = make_vertex(size_t(m.tri[k + 1])),
                         c = make_vertex(size_t(m.tri[k + 2]));
            V3d face_color(0, 0, 0), face_normal(0, 0, 1);
            if (o.material.shading == Shading::Flat) {
                V3d fn = (b.world - a.world).cross(c.world - a.world);
                if (fn.dot(a.normal + b.normal + c.normal) < 0)
                    fn = -fn;  // a mirroring transform turns the winding: follow the normals
                face_color = shade(sc, o.material, (a.world + b.world + c.world) / 3.0, fn, cam.pos,
                                   LightSet::Unshadowed, shadows);
                face_normal = fn;
            }
            TangentFrame frame{V3d(1, 0, 0), V3d(0, 1, 0), V3d(0, 0, 1)};
            bool has_frame = false;
            if (bump && a.stq.z > 0 && b.stq.z > 0 && c.stq.z > 0) {  // (q <= 0: no frame)
                auto st = [](const Vertex& v) { return Imath::V2d(v.stq.x / v.stq.z, v.stq.y / v.stq.z); };
                try {
                    frame = tangent_frame(a.world, b.world, c.world, st(a), st(b), st(c));
                    has_frame = std::isfinite(frame.tangent.length()) && std::isfinite(frame.bitangent.length());
                } catch (const Error&) {
                    // degenerate texture coordinates: no bump on this triangle
                }
            }
            auto inside = [](const Vertex& v) {
                const V4d& c = v.clip;
                return c.z >= -c.w && c.z <= c.w && std::abs(c.x) <= kGuard * c.w && std::abs(c.y) <= kGuard * c.w;
            };
            std::vector<Vertex> clipped;
            const bool whole = inside(a) && inside(b) && inside(c);  // the common case: no copies
            if (!whole)
                clipped = clip_polygon({a, b, c});
            const size_t count = whole ? 3 : clipped.size();
            auto corner = [&](size_t i) -> const Vertex& { return whole ? (i == 0 ? a : i == 1 ? b : c) : clipped[i]; };
            for (size_t i = 1; i + 1 < count; ++i) {
                DrawTriangle d;
                const Vertex* pv[3] = {&corner(0), &corner(i), &corner(i + 1)};
                d.v = {corner_of(*pv[0]), corner_of(*pv[1]), corner_of(*pv[2])};
                d.object = &o;
                d.texture = tex;
                d.bump = bump;
                d.env = env;
                d.frame = frame;
                d.has_frame = has_frame;
                d.face_color = face_color;
                d.face_normal = face_normal;
                ScreenVertex sv[3];
                for (size_t j = 0; j < 3; ++j) {
                    const V4d& cp = pv[j]->clip;
                    const double iw = 1.0 / cp.w;
                    sv[j] = {(cp.x * iw + 1) * 0.5 * W, (1 - cp.y * iw) * 0.5 * H, (cp.z * iw + 1) * 0.5, iw};
                }
                d.setup = setup_triangle(sv[0], sv[1], sv[2], W, H);
                if (!d.setup.empty)
                    tris.push_back(d);
            }
        }
    }

    // Shading, in bands of rows.
    const int nc = opts.aov == Aov::Depth || opts.aov == Aov::MipLevel ? 1
                   : opts.aov == Aov::Uv                             ? 2
                                                                     : 3;
    // Uninitialised: each band clears its own rows, in parallel, before it
    // draws (one pass over the memory, not three).
    Image fine = Image::uninitialized(W, H, nc);
    if (nc == 3)
        fine.channelnames = {"R", "G", "B"};
    if (opts.aov == Aov::Depth)
        fine.channelnames = {"Z"};
    else if (opts.aov == Aov::Uv)
        fine.channelnames = {"s", "t"};
    else if (opts.aov == Aov::MipLevel)
        fine.channelnames = {"Y"};
    fine.alpha_channel = -1;
    std::unique_ptr<float[]> zbuf(new float[size_t(W) * H]);
    const V3d bg = to_v3d(sc.image.background);
    float clear[3] = {0, 0, 0};
    if (opts.aov == Aov::Beauty)
        clear[0] = float(bg.x), clear[1] = float(bg.y), clear[2] = float(bg.z);
    else if (opts.aov == Aov::MipLevel)
        clear[0] = -1;
    else if (opts.aov == Aov::Depth)
        clear[0] = std::numeric_limits<float>::infinity();  // nothing: as far as can be
    constexpr int kBand = 16;
    // Each band's triangles, in scene order (so each band draws the same
    // sequence whatever thread takes it).
    const int nbands = (H + kBand - 1) / kBand;
    std::vector<std::vector<uint32_t>> band_tris(static_cast<size_t>(nbands));
    for (size_t i = 0; i < tris.size(); ++i)
        for (int b = tris[i].setup.y0 / kBand; b <= tris[i].setup.y1 / kBand && b < nbands; ++b)
            band_tris[size_t(b)].push_back(uint32_t(i));
    std::atomic<int> rows_done{0};
    std::atomic<long long> fragments{0}, textured{0};
    std::mutex progress_mutex;
    SampleOptions so;
    so.mode = opts.sampling;
    OIIO::parallel_for_chunked(
        0, nbands, 1,
        [&](int64_t b0, int64_t b1) {
            std::vector<float> texel(16);
            long long nfrag = 0, ntex = 0;
            for (int64_t band = b0; band < b1; ++band) {
                const int ya = int(band) * kBand, yb = std::min(H - 1, ya + kBand - 1);
                std::fill(zbuf.get() + size_t(ya) * W, zbuf.get() + size_t(yb + 1) * W,
                          std::numeric_limits<float>::infinity());
                for (int y = ya; y <= yb; ++y)
                    for (int x = 0; x < W; ++x)
                        std::copy(clear, clear + nc, fine.at(x, y));
                for (const uint32_t ti : band_tris[size_t(band)]) {
                    const DrawTriangle& d = tris[ti];
                    TriangleSetup t = d.setup;
                    t.y0 = std::max(t.y0, ya);
                    t.y1 = std::min(t.y1, yb);
                    const SceneMaterial& mat = d.object->material;
                    rasterize(t, [&](int x, int y, const double* l) {
                        const PerspectiveInterpolator in(t, l);
                        // Window depth is affine in screen space: the
                        // screen barycentrics, not the perspective weights.
                        const double z = l[0] * t.v[0].z + l[1] * t.v[1].z + l[2] * t.v[2].z;
                        float& zb = zbuf[size_t(y) * W + x];
                        if (!(float(z) < zb))
                            return;
                        zb = float(z);
                        ++nfrag;
                        float* px = fine.at(x, y);
                        const auto wv = in.weights();
                        auto attr = [&](auto get) {
                            return get(d.v[0]) * wv[0] + get(d.v[1]) * wv[1] + get(d.v[2]) * wv[2];
                        };
                        if (opts.aov == Aov::Depth) {
                            px[0] = float(attr([](const Corner& v) { return double(v.eye_depth); }));
                            return;
                        }
                        // (The normal only where something uses it.)
                        const bool wants_normal = opts.aov == Aov::Normal || mat.shading == Shading::Phong ||
                                                  d.bump || d.env || any_shadow;
                        V3d normal = wants_normal ? attr([](const Corner& v) { return to_d(v.normal); })
                                                  : V3d(0, 0, 1);
                        if (opts.aov == Aov::Normal) {
                            normal = normal.length() > 0 ? normal.normalized() : normal;
                            px[0] = float(normal.x), px[1] = float(normal.y), px[2] = float(normal.z);
                            return;
                        }
                        // s/q and t/q with exact derivatives (texture space per pixel).
                        double sx, sy, tx, ty, qx, qy;
                        const double s = in.value(d.v[0].stq.x, d.v[1].stq.x, d.v[2].stq.x, &sx, &sy);
                        const double tt = in.value(d.v[0].stq.y, d.v[1].stq.y, d.v[2].stq.y, &tx, &ty);
                        const double q = in.value(d.v[0].stq.z, d.v[1].stq.z, d.v[2].stq.z, &qx, &qy);
                        const double S = s / q, T = tt / q;
                        if (opts.aov == Aov::Uv) {
                            px[0] = float(S), px[1] = float(T);
                            return;
                        }
                        Footprint fp;
                        fp.dsdx = float((sx * q - s * qx) / (q * q));
                        fp.dsdy = float((sy * q - s * qy) / (q * q));
                        fp.dtdx = float((tx * q - tt * qx) / (q * q));
                        fp.dtdy = float((ty * q - tt * qy) / (q * q));
                        if (d.bump && d.has_frame) {
                            // Bump mapping, per pixel (12.1.3).
                            SampleOptions o = so;
                            o.wrap = d.bump->wrap;
                            const int bc = d.bump->levels[0].nchannels;
                            if (size_t(bc) > texel.size())
                                texel.resize(size_t(bc));
                            sample(d.bump->levels, float(S), float(T), fp, o, texel.data());
                            const double k = mat.bump_scale;
                            if (!mat.normal_map.empty() && bc >= 3) {
                                const V3d nt((texel[0] * 2 - 1) * k, (texel[1] * 2 - 1) * k, texel[2] * 2 - 1);
                                TangentFrame f = d.frame;
                                f.normal = normal;
                                normal = tangent_to_surface(f, nt);
                            } else if (bc >= 3) {
                                // Blinn's perturbation (bump.h) of the face's
                                // r_s x r_t, carried onto the smooth normal.
                                const V3d& rs = d.frame.tangent;
                                const V3d& rt = d.frame.bitangent;
                                const V3d nf = rs.cross(rt);
                                V3d D = blinn_normal(rs, rt, texel[1] * k, texel[2] * k) - nf;
                                const V3d nn = normal.length() > 0 ? normal.normalized() : normal;
                                if (nf.dot(nn) < 0)
                                    D = -D;  // mirrored texture coordinates: r_s x r_t points inward
                                normal = nn * nf.length() + D;
                            }
                        }
                        V3d color(0, 0, 0);
                        const V3d P = any_shadow || mat.shading == Shading::Phong
                                          ? attr([](const Corner& v) { return to_d(v.world); })
                                          : V3d(0, 0, 0);
                        if (mat.shading == Shading::Gouraud)
                            color = attr([](const Corner& v) { return to_d(v.color); });
                        else if (mat.shading == Shading::Flat)
                            color = d.face_color;
                        else
                            color = shade(sc, mat, P, normal, cam.pos, LightSet::All, shadows);
                        if (any_shadow && mat.shading != Shading::Phong) {
                            // Lights with shadow maps are evaluated per pixel
                            // (a vertex cannot know where a shadow falls).
                            const V3d n = mat.shading == Shading::Flat ? d.face_normal : normal;
                            color = clamp01(color + shade_sum(sc, mat, P, n, cam.pos, LightSet::Shadowed, shadows));
                        }
                        float lod = -1;
                        if (d.texture) {
                            ++ntex;
                            SampleOptions o = so;
                            o.wrap = d.texture->wrap;
                            const int tc = d.texture->levels[0].nchannels;
                            if (size_t(tc) > texel.size())
                                texel.resize(size_t(tc));
                            lod = sample(d.texture->levels, float(S), float(T), fp, o, texel.data());
                            const V3d cta = tc >= 3 ? V3d(texel[0], texel[1], texel[2]) : V3d(texel[0], texel[0], texel[0]);
                            const double at = tc == 4 ? texel[3] : tc == 2 ? texel[1] : 1.0;
                            // OpenGL's environments take the texture's colour
                            // unassociated (our texels are premultiplied);
                            // decal weighs it by alpha itself.
                            const V3d ct = at > 0 && at < 1 ? cta / at : at > 0 ? cta : V3d(0, 0, 0);
                            const V3d cc = to_v3d(mat.blend_color);
                            switch (mat.mode) {
                            case TextureMode::Replace: color = ct; break;
                            case TextureMode::Modulate:
                                color = V3d(color.x * ct.x, color.y * ct.y, color.z * ct.z);
                                break;
                            case TextureMode::Decal:
                                // C = Cf (1 - At) + Ct At, Ct At being the premultiplied texel.
                                color = color * (1 - at) + cta;
                                break;
                            case TextureMode::Blend:
                                color = V3d(color.x * (1 - ct.x) + cc.x * ct.x, color.y * (1 - ct.y) + cc.y * ct.y,
                                            color.z * (1 - ct.z) + cc.z * ct.z);
                                break;
                            }
                        }
                        if (d.env && mat.reflectivity > 0) {
                            // Environment reflection: R = V - 2 N (N.V), the
                            // environment along R filtered over the angle R
                            // turns from one pixel to the next.
                            auto reflect = [&](const V3d& p, V3d n) {
                                n = n.length() > 0 ? n.normalized() : V3d(0, 0, 1);
                                const V3d v = (p - cam.pos).normalized();
                                return v - n * (2 * n.dot(v));
                            };
                            V3d P, Px, Py;
                            for (int k = 0; k < 3; ++k) {
                                double dx, dy;
                                P[k] = in.value(double(d.v[0].world[k]), double(d.v[1].world[k]),
                                                double(d.v[2].world[k]), &dx, &dy);
                                Px[k] = dx;
                                Py[k] = dy;
                            }
                            V3d Nx, Ny;
                            for (int k = 0; k < 3; ++k) {
                                double dx, dy;
                                in.value(double(d.v[0].normal[k]), double(d.v[1].normal[k]),
                                         double(d.v[2].normal[k]), &dx, &dy);
                                Nx[k] = dx;
                                Ny[k] = dy;
                            }
                            const V3d R = reflect(P, normal);
                            const V3d Rx = reflect(P + Px, normal + Nx), Ry = reflect(P + Py, normal + Ny);
                            auto angle = [](const V3d& u, const V3d& w) {
                                return std::atan2(u.cross(w).length(), u.dot(w));
                            };
                            const double foot = std::max(angle(R, Rx), angle(R, Ry));
                            const V3d dir = d.env->eye_space ? V3d(R.dot(cam.x), R.dot(cam.y), R.dot(cam.z)) : R;
                            float e[16];
                            std::vector<float> eh;
                            float* ev = e;
                            if (d.env->map->nchannels() > 16) {
                                eh.resize(size_t(d.env->map->nchannels()));
                                ev = eh.data();
                            }
                            d.env->map->lookup(dir, foot, ev);
                            const int ec = d.env->map->nchannels();
                            const V3d E = ec >= 3 ? V3d(ev[0], ev[1], ev[2]) : V3d(ev[0], ev[0], ev[0]);
                            color = color * (1 - mat.reflectivity) + E * mat.reflectivity;
                        }
                        if (opts.aov == Aov::MipLevel) {
                            px[0] = lod;
                            return;
                        }
                        px[0] = float(color.x), px[1] = float(color.y), px[2] = float(color.z);
                    });
                }
                fragments += nfrag;
                textured += ntex;
                nfrag = ntex = 0;
                const int done = rows_done += (yb - ya + 1);
                if (opts.progress) {
                    std::lock_guard<std::mutex> lock(progress_mutex);
                    opts.progress(done / ns, H / ns);  // image rows, not sample rows
                }
            }
        },
        OIIO::paropt(opts.threads));

    if (opts.stats) {
        opts.stats->triangles += (long long)tris.size();
        opts.stats->fragments += fragments;
        opts.stats->textured += textured;
    }
    if (ns == 1)
        return fine;
    // Resolve: the mean of each pixel's n x n samples.
    // (Depth takes the nearest sample instead: a mean of depths across an
    // edge is a depth where nothing is, a false shadow in a shadow map.)
    Image out(sc.image.width, sc.image.height, nc);
    out.channelnames = fine.channelnames;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < nc; ++c) {
                double sum = 0;
                float nearest = std::numeric_limits<float>::infinity();
                for (int j = 0; j < ns; ++j)
                    for (int i = 0; i < ns; ++i) {
                        const float v = fine.at(x * ns + i, y * ns + j)[c];
                        sum += v;
                        nearest = std::min(nearest, v);
                    }
                if (opts.aov == Aov::MipLevel) {
                    // The mean of the textured samples only (-1: none).
                    double lsum = 0;
                    int count = 0;
                    for (int j = 0; j < ns; ++j)
                        for (int i = 0; i < ns; ++i) {
                            const float v = fine.at(x * ns + i, y * ns + j)[c];
                            if (v >= 0)
                                lsum += v, ++count;
                        }
                    out.at(x, y)[c] = count ? float(lsum / count) : -1.0f;
                    continue;
                }
                out.at(x, y)[c] = opts.aov == Aov::Depth ? nearest : float(sum / (ns * ns));
            }
    return out;
}

Image render_cube_faces(const Scene& scene, const Imath::V3d& at, int size,
                        const std::vector<std::string>& exclude, const ColorConfig& config,
                        const RenderOptions& opts, std::vector<std::string>* warnings) {
    if (size < 2)
        throw UsageError("--size", "a cube face needs at least 2x2 pixels");
    Scene sc = scene;
    for (const std::string& name : exclude) {
        // Every object of the name (an OBJ becomes one a material).
        const auto before = sc.objects.size();
        sc.objects.erase(std::remove_if(sc.objects.begin(), sc.objects.end(),
                                        [&](const SceneObject& o) { return o.name == name; }),
                         sc.objects.end());
        if (sc.objects.size() == before)
            throw UsageError("--exclude", "no object is named '" + name + "' in " + scene.path);
    }
    const int n = size;
    // The six faces against the limits before any allocation.
    if (int64_t(n) > opts.limits.max_side || int64_t(n) * n * 6 * 16 > opts.limits.max_bytes)
        throw UsageError("--size", std::to_string(n) + "x" + std::to_string(n) +
                                       " faces are over the --max-side or --max-gib limit");
    Image cube(n, 6 * n, opts.aov == Aov::Depth || opts.aov == Aov::MipLevel ? 1
                         : opts.aov == Aov::Uv                             ? 2
                                                                           : 3);
    for (int f = 0; f < 6; ++f) {
        // The face's pixel -> direction map is affine (envmap.h): the
        // centre c, b per row down.
        V3d origin, a, b;
        cube_face_affine(CubeFace(f), n, origin, a, b);
        const V3d c = origin + a * ((n - 1) / 2.0) + b * ((n - 1) / 2.0);
        sc.camera.position = at;
        sc.camera.look_at = at + c;
        sc.camera.up = -b;
        sc.camera.orthographic = false;
        sc.camera.fov = 2 * std::atan(double(n) / (n - 1)) * 180.0 / M_PI;
        sc.image.width = sc.image.height = n;
        const Image face = render_scene(sc, config, opts, f == 0 ? warnings : nullptr);
        std::copy(face.pixels.begin(), face.pixels.end(), cube.row(f * n));
    }
    cube.channelnames = default_channel_names(cube.nchannels);
    return cube;
}

Image miplevel_heatmap(const Image& lod) {
    static const float kColours[8][3] = {{0, 0, 1},   {0, 1, 1},   {0, 1, 0}, {1, 1, 0},
                                         {1, 0.5, 0}, {1, 0, 0},   {1, 0, 1}, {1, 1, 1}};
    Image out(lod.width, lod.height, 3);
    for (size_t i = 0; i < lod.npixels(); ++i) {
        const float l = lod.pixels[i * size_t(lod.nchannels)];
        float* p = &out.pixels[3 * i];
        if (!(l >= 0)) {
            p[0] = p[1] = p[2] = 0;
            continue;
        }
        const float c = std::min(l, 7.0f);
        const int a = int(c), b = std::min(a + 1, 7);
        const float f = c - float(a);
        for (int k = 0; k < 3; ++k)
            p[k] = kColours[a][k] * (1 - f) + kColours[b][k] * f;
    }
    return out;
}

}  // namespace texkit
