#include "texkit/scene/scene.h"

#include "texkit/env/envmap.h"  // files_of_name
#include "texkit/core/error.h"
#include "texkit/sys/files.h"
#include "texkit/scene/obj.h"
#include "texkit/core/suggest.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace texkit {

namespace {

using nlohmann::json;

std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

// One JSON object, read strictly: every key must be asked for; check_done()
// reports the first one that was not (an unknown key, probably a typo).
class Node {
public:
    Node(const json& j, std::string path, const std::string& file) : j_(j), path_(std::move(path)), file_(file) {
        if (!j_.is_object())
            fail("must be an object, not " + std::string(j_.type_name()));
    }
    [[noreturn]] void fail(const std::string& what, const std::string& key = "") const {
        throw Error(file_, (key.empty() ? path_ : join(path_, key)) + ": " + what);
    }
    bool has(const std::string& key) {
        used_.insert(key);
        return j_.contains(key);
    }
    const json& at(const std::string& key) {
        if (!has(key))
            missing(key, "missing (required)");
        return j_.at(key);
    }
    // A key that must be there is not: a key not asked for that is near it
    // is the typo ("shadowlight"), else key is missing.
    [[noreturn]] void missing(const std::string& key, const std::string& what) const {
        for (auto it = j_.begin(); it != j_.end(); ++it)
            if (!used_.count(it.key()))
                if (const std::string hint = did_you_mean(it.key(), {key}); !hint.empty())
                    fail("unknown key" + hint, it.key());
        fail(what, key);
    }
    std::string path(const std::string& key) const { return join(path_, key); }

    double number(const std::string& key, double def, double lo = -HUGE_VAL, double hi = HUGE_VAL) {
        if (!has(key))
            return def;
        const json& v = j_.at(key);
        if (!v.is_number())
            fail("must be a number, not " + std::string(v.type_name()), key);
        const double d = v.get<double>();
        if (!(d >= lo && d <= hi))
            fail("must be between " + num(lo) + " and " + num(hi) + ", not " + num(d), key);
        return d;
    }
    int integer(const std::string& key, int def, int lo, int hi) {
        if (!has(key))
            return def;
        const double d = integral(j_.at(key), key);
        if (d < lo || d > hi)
            fail("must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", not " + shortest(d),
                 key);
        return int(d);
    }
    // JSON has one number type: 800 and 800.0 are the same integer, 800.5
    // is none. (As a double: exact for every integer a scene can use.)
    double integral(const json& v, const std::string& key) const {
        if (!v.is_number())
            fail("must be an integer, not " + std::string(v.type_name()), key);
        const double d = v.get<double>();
        if (!v.is_number_integer() && d != std::trunc(d))
            fail("must be an integer, not " + shortest(d), key);
        return d;
    }
    bool boolean(const std::string& key, bool def) {
        if (!has(key))
            return def;
        const json& v = j_.at(key);
        if (!v.is_boolean())
            fail("must be true or false, not " + std::string(v.type_name()), key);
        return v.get<bool>();
    }
    std::string string(const std::string& key, const std::string& def) {
        if (!has(key))
            return def;
        const json& v = j_.at(key);
        if (!v.is_string())
            fail("must be a string, not " + std::string(v.type_name()), key);
        return v.get<std::string>();
    }
    template <class E, size_t N>
    E word(const std::string& key, E def, const std::pair<E, const char*> (&words)[N]) {
        if (!has(key))
            return def;
        const std::string w = string(key, "");
        std::string list;
        std::vector<std::string> names;
        for (const auto& p : words) {
            if (w == p.second)
                return p.first;
            list += (list.empty() ? "" : ", ") + std::string(p.second);
            names.push_back(p.second);
        }
        fail("'" + w + "' is not one of " + list + did_you_mean(w, names), key);
    }
    std::vector<double> numbers(const json& v, const std::string& key, size_t n) const {
        if (!v.is_array() || v.size() != n)
            fail("must be an array of " + std::to_string(n) + " numbers", key);
        std::vector<double> out;
        for (const auto& e : v) {
            if (!e.is_number())
                fail("must be an array of " + std::to_string(n) + " numbers", key);
            out.push_back(e.get<double>());
        }
        return out;
    }
    Imath::V3d vec3(const std::string& key, const Imath::V3d& def) {
        if (!has(key))
            return def;
        const auto v = numbers(j_.at(key), key, 3);
        return {v[0], v[1], v[2]};
    }
    Imath::V3f color(const std::string& key, const Imath::V3f& def) {
        if (!has(key))
            return def;
        const json& v = j_.at(key);
        if (v.is_number()) {
            const float g = v.get<float>();
            return {g, g, g};
        }
        const auto c = numbers(v, key, 3);
        return {float(c[0]), float(c[1]), float(c[2])};
    }
    // The keys asked for are the keys this object takes: the nearest is
    // suggested, else they are listed.
    void check_done() const {
        const std::vector<std::string> keys(used_.begin(), used_.end());
        for (auto it = j_.begin(); it != j_.end(); ++it)
            if (!used_.count(it.key())) {
                const std::string hint = did_you_mean(it.key(), keys);
                std::string list;
                for (const std::string& k : keys)
                    list += (list.empty() ? "" : ", ") + k;
                fail("unknown key" + (hint.empty() ? " (a typo? the keys here: " + list + ")" : hint), it.key());
            }
    }

private:
    static std::string num(double d) {
        std::ostringstream s;
        s << d;
        return s.str();
    }
    // The shortest text that reads back as d (800.0000001, not 800).
    static std::string shortest(double d) {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, d);
        return std::string(buf, r.ptr);
    }
    const json& j_;
    std::string path_;
    const std::string& file_;
    std::set<std::string> used_;
};

const std::pair<TextureMode, const char*> kModes[] = {{TextureMode::Modulate, "modulate"},
                                                       {TextureMode::Decal, "decal"},
                                                       {TextureMode::Replace, "replace"},
                                                       {TextureMode::Blend, "blend"}};
const std::pair<Shading, const char*> kShadings[] = {
    {Shading::Flat, "flat"}, {Shading::Gouraud, "gouraud"}, {Shading::Phong, "phong"}};
const std::pair<SceneLight::Kind, const char*> kLights[] = {{SceneLight::Kind::Point, "point"},
                                                             {SceneLight::Kind::Directional, "directional"},
                                                             {SceneLight::Kind::Spot, "spot"}};
const std::pair<SceneObject::Kind, const char*> kObjects[] = {{SceneObject::Kind::Plane, "plane"},
                                                               {SceneObject::Kind::Cube, "cube"},
                                                               {SceneObject::Kind::Sphere, "sphere"},
                                                               {SceneObject::Kind::Triangles, "triangles"},
                                                               {SceneObject::Kind::Obj, "obj"}};
const std::pair<bool, const char*> kProjections[] = {{false, "perspective"}, {true, "orthographic"}};


SceneMaterial read_material(Node n, const std::string& dir, const std::vector<SceneLight>& lights,
                            bool require_assets) {
    SceneMaterial m;
    m.diffuse = n.color("diffuse", m.diffuse);
    m.specular = n.color("specular", m.specular);
    m.shininess = n.number("shininess", m.shininess, 0, 1e4);
    // Asset paths are relative to the scene file's folder.
    auto asset = [&](const std::string& key) {
        const std::string name = n.string(key, "");
        if (name.empty())
            return name;
        const std::string path = name[0] == '/' ? name : dir + name;
        if (key == "environment" && is_face_pattern(path)) {
            for (const auto& f : cube_face_files(path))  // six cube faces
                if (require_assets && !named_file_problem(f).empty())
                    n.fail(named_file_problem(f) + " (a face of '" + path + "')", key);
            return path;
        }
        if (require_assets && !named_file_problem(path).empty())
            n.fail(named_file_problem(path), key);
        return path;
    };
    m.texture = asset("texture");
    if (!m.texture.empty())
        m.texture_path = n.path("texture");
    m.environment = asset("environment");
    m.reflectivity = n.number("reflectivity", m.environment.empty() ? 0.0 : 1.0, 0, 1);
    m.normal_map = asset("normal_map");
    m.bump_slopes = asset("bump_slopes");
    if (!m.normal_map.empty() && !m.bump_slopes.empty())
        n.fail("give normal_map or bump_slopes, not both", "bump_slopes");
    m.bump_scale = n.number("bump_scale", m.bump_scale, -1e6, 1e6);
    m.mode = n.word("mode", m.mode, kModes);
    m.blend_color = n.color("blend_color", m.blend_color);
    m.shading = n.word("shading", m.shading, kShadings);
    m.shadow_texture = asset("shadow_texture");
    if (!m.shadow_texture.empty()) {
        m.shadow_texture_path = n.path("shadow_texture");
        if (!n.has("shadow_light"))
            n.missing("shadow_light", "missing: the light (name or index) whose shadow texture this is");
        const json& l = n.at("shadow_light");
        const std::string name = l.is_number() ? std::to_string(static_cast<long long>(
                                                   std::clamp(n.integral(l, "shadow_light"), -1e15, 1e15)))
                                 : l.is_string() ? l.get<std::string>()
                                                 : std::string();
        m.shadow_light = find_light(lights, name);
        if (m.shadow_light < 0)
            n.fail("'" + name + "' is no light of the scene (a light's name or index)" +
                       did_you_mean(name, light_names(lights)),
                   "shadow_light");
    } else if (n.has("shadow_light")) {
        n.fail("goes with shadow_texture", "shadow_light");
    }
    n.check_done();
    return m;
}

Imath::M44d read_transform(Node& n) {
    Imath::M44d m;  // identity
    if (n.has("matrix")) {
        const auto v = n.numbers(n.at("matrix"), "matrix", 16);
        // Row-major as written, column vectors (M p): Imath's transpose.
        Imath::M44d r;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                r[j][i] = v[size_t(i * 4 + j)];
        m = r;
    }
    // scale, then rotate (x, then y, then z, degrees), then translate.
    const Imath::V3d s = n.vec3("scale", {1, 1, 1});
    const Imath::V3d r = n.vec3("rotate", {0, 0, 0});
    const Imath::V3d t = n.vec3("translate", {0, 0, 0});
    Imath::M44d S, R, T;
    S.setScale(s);
    R.setEulerAngles(Imath::V3d(r.x, r.y, r.z) * (M_PI / 180.0));
    T.setTranslation(t);
    // Imath multiplies row vectors (p * M): the first applied comes first.
    return m * S * R * T;
}

// An obj object's "maps": {"name in the MTL": "file from the scene's folder"}.
std::vector<std::pair<std::string, std::string>> read_maps(Node& n, const std::string& dir, bool require_assets) {
    std::vector<std::pair<std::string, std::string>> maps;
    if (!n.has("maps"))
        return maps;
    const json& m = n.at("maps");
    if (!m.is_object())
        n.fail("must be an object of file names: {\"name in the MTL\": \"file\"}", "maps");
    for (auto it = m.begin(); it != m.end(); ++it) {
        const std::string key = "maps." + it.key();
        if (!it.value().is_string() || it.value().get<std::string>().empty())
            n.fail("must be a file name (a string)", key);
        const std::string f = it.value().get<std::string>();
        const std::string path = f[0] == '/' ? f : dir + f;
        if (require_assets && !named_file_problem(path).empty())
            n.fail(named_file_problem(path), key);
        maps.emplace_back(it.key(), path);
    }
    return maps;
}

// An "obj" object as the Triangles objects of its file (obj.h), its
// errors named by the scene and the object's JSON path.
void add_obj(const SceneObject& o, const std::string& file, const SceneReadOptions& opts, Scene& sc) {
    ObjOptions oo;
    oo.maps = o.obj_maps;
    oo.keep_material = o.obj_keep_material;
    oo.keep_diffuse = o.obj_keep_diffuse;
    oo.progress = opts.progress;
    oo.limits = opts.limits;
    oo.threads = opts.threads;
    ObjMesh mesh;
    try {
        mesh = read_obj(o.obj_file, o, oo);
    } catch (const Error& e) {
        throw Error(file, o.obj_json_path + ": '" + o.obj_file + "' " + e.what());
    }
    for (SceneObject& t : mesh.objects)
        sc.objects.push_back(std::move(t));
    auto add = [](std::vector<std::string>& to, const std::string& s) {
        if (std::find(to.begin(), to.end(), s) == to.end())
            to.push_back(s);
    };
    for (const std::string& f : mesh.mtl_files)
        add(sc.mtl_files, f);
    for (const std::string& w : mesh.warnings)
        add(sc.warnings, w);
}

SceneObject read_object(Node n, const std::string& dir, const std::string& file,
                        const std::vector<SceneLight>& lights, bool require_assets) {
    SceneObject o;
    o.kind = n.word("type", o.kind, kObjects);
    if (!n.has("type"))
        n.missing("type", "missing (required): plane, cube, sphere, triangles or obj");
    o.name = n.string("name", "");
    o.transform = read_transform(n);
    for (int i = 0; i < 16; ++i)
        if (!std::isfinite(o.transform[i / 4][i % 4]))
            n.fail("its transform (matrix, scale, rotate, translate) is not finite: its numbers overflow");
    if (n.has("material"))
        o.material = read_material(Node(n.at("material"), n.path("material"), file), dir, lights, require_assets);
    o.casts_shadows = n.boolean("casts_shadows", o.casts_shadows);  // (shadowbake)
    o.material.json_path = n.path("material");
    if (o.kind == SceneObject::Kind::Obj) {
        const std::string f = n.string("file", "");
        if (f.empty())
            n.missing("file", "missing (required): the OBJ file");
        const std::string path = f[0] == '/' ? f : dir + f;
        if (!named_file_problem(path).empty())
            n.fail(named_file_problem(path), "file");
        o.name = o.name.empty() ? f : o.name;
        o.obj_file = path;
        o.obj_json_path = n.path("file");
        o.obj_keep_material = n.has("material");
        o.obj_keep_diffuse = o.obj_keep_material && n.at("material").contains("diffuse");
        o.obj_maps = read_maps(n, dir, require_assets);
    }
    if (n.has("repeat")) {
        const auto v = n.numbers(n.at("repeat"), "repeat", 2);
        o.repeat = {v[0], v[1]};
    }
    o.segments = n.integer("segments", o.segments, 3, 4096);
    if (o.kind == SceneObject::Kind::Triangles) {
        const json& p = n.at("positions");
        if (!p.is_array() || p.empty() || p.size() % 3)
            n.fail("must be an array of 3N points [x, y, z]", "positions");
        for (size_t i = 0; i < p.size(); ++i) {
            const auto v = n.numbers(p[i], "positions[" + std::to_string(i) + "]", 3);
            o.positions.emplace_back(v[0], v[1], v[2]);
        }
        if (n.has("stq")) {
            const json& q = n.at("stq");
            if (!q.is_array() || q.size() != p.size())
                n.fail("must have one [s, t, q] per position", "stq");
            for (size_t i = 0; i < q.size(); ++i) {
                const auto v = n.numbers(q[i], "stq[" + std::to_string(i) + "]", 3);
                o.stq.emplace_back(v[0], v[1], v[2]);
            }
        }
    }
    n.check_done();
    return o;
}

// Rejects duplicate keys while parsing (nlohmann keeps the last silently),
// naming their JSON path.
json parse_strict(const std::string& text, const std::string& file, int64_t max_depth) {
    struct Level {
        bool object;
        std::string key;
        int index = -1;
        std::set<std::string> keys;
    };
    std::vector<Level> stack;
    auto path = [&]() {
        std::string p;
        for (const Level& l : stack) {
            if (l.object && !l.key.empty())
                p = join(p, l.key);
            else if (!l.object && l.index >= 0)
                p += "[" + std::to_string(l.index) + "]";
        }
        return p;
    };
    // Checked as it parses: nlohmann-json has no depth limit of its own,
    // and its copies and dumps recurse.
    auto element = [&]() {
        if (!stack.empty() && !stack.back().object)
            ++stack.back().index;
    };
    auto open = [&](bool object) {
        element();
        if (int64_t(stack.size()) >= max_depth)
            throw Error(file, path().substr(0, 40) + "...: nested more than " + std::to_string(max_depth) +
                                  " levels deep (raise it with --limit json-depth=N)");
        stack.push_back({object, "", -1, {}});
    };
    json::parser_callback_t cb = [&](int, json::parse_event_t ev, json& parsed) {
        switch (ev) {
        case json::parse_event_t::object_start:
            open(true);
            break;
        case json::parse_event_t::array_start:
            open(false);
            break;
        case json::parse_event_t::object_end:
        case json::parse_event_t::array_end:
            stack.pop_back();
            break;
        case json::parse_event_t::key: {
            const std::string k = parsed.get<std::string>();
            Level& l = stack.back();
            l.key = k;
            if (!l.keys.insert(k).second)
                throw Error(file, path() + ": duplicate key");
            break;
        }
        case json::parse_event_t::value:
            element();
            break;
        }
        return true;
    };
    try {
        return json::parse(text, cb);
    } catch (const json::exception& e) {
        // parse errors, and numbers out of range (1e999)
        std::string what = e.what();
        const auto bracket = what.find("] ");
        throw Error(file, "not JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)));
    }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& file, const SceneReadOptions& opts) {
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
        throw Error(file, "starts with a byte-order mark, which JSON (RFC 8259) does not allow: save it as UTF-8 "
                          "without a BOM");
    Scene sc;
    sc.path = file;
    const std::string dir = folder_prefix(file);
    const json root = parse_strict(text, file, opts.limits.max_json_depth);
    if (!root.is_object())
        throw Error(file, "the scene must be a JSON object");
    Node n(root, "", file);
    if (n.has("camera")) {
        Node c(n.at("camera"), "camera", file);
        sc.camera.position = c.vec3("position", sc.camera.position);
        sc.camera.look_at = c.vec3("look_at", sc.camera.look_at);
        sc.camera.up = c.vec3("up", sc.camera.up);
        sc.camera.orthographic = c.word("projection", false, kProjections);
        sc.camera.fov = c.number("fov", sc.camera.fov, 0.01, 179.9);
        sc.camera.height = c.number("height", sc.camera.height, 1e-9, 1e12);
        sc.camera.near = c.number("near", sc.camera.near, 1e-9, 1e12);
        sc.camera.far = c.number("far", sc.camera.far, 1e-9, 1e15);
        if (sc.camera.far <= sc.camera.near)
            c.fail("must be greater than near", "far");
        const Imath::V3d view = sc.camera.look_at - sc.camera.position;
        if (!std::isfinite(view.length()) || !std::isfinite(view.cross(sc.camera.up).length()))
            c.fail("is too far from the camera's position (the view direction overflows)", "look_at");
        if (view.length() == 0)
            c.fail("is the camera's position", "look_at");
        if ((sc.camera.look_at - sc.camera.position).cross(sc.camera.up).length() < 1e-12)
            c.fail("is parallel to the viewing direction", "up");
        c.check_done();
    }
    if (n.has("image")) {
        Node i(n.at("image"), "image", file);
        sc.image.width = i.integer("width", sc.image.width, 1, 65536);
        sc.image.height = i.integer("height", sc.image.height, 1, 65536);
        sc.image.has_background = i.has("background");
        sc.image.background = i.color("background", sc.image.background);
        sc.image.samples = i.integer("samples", sc.image.samples, 1, 16);
        i.check_done();
    }
    sc.ambient = n.color("ambient", sc.ambient);
    if (n.has("lights")) {
        const json& ls = n.at("lights");
        if (!ls.is_array())
            n.fail("must be an array", "lights");
        for (size_t k = 0; k < ls.size(); ++k) {
            Node l(ls[k], "lights[" + std::to_string(k) + "]", file);
            SceneLight L;
            if (!l.has("type"))
                l.missing("type", "missing (required): point, directional or spot");
            L.kind = l.word("type", L.kind, kLights);
            L.position = l.vec3("position", L.position);
            L.direction = l.vec3("direction", L.direction);
            if (L.kind != SceneLight::Kind::Point && L.direction.length() == 0)
                l.fail("must not be zero", "direction");
            L.color = l.color("color", L.color);
            L.intensity = l.number("intensity", L.intensity, 0, 1e12);
            L.cone = l.number("cone", L.cone, 0, 90);
            L.falloff = l.number("falloff", L.falloff, 0, 1e4);
            const std::string sh = l.string("shadow", "");
            if (!sh.empty()) {
                L.shadow = sh[0] == '/' ? sh : dir + sh;
                // A point light's map may be six files named by a %.
                const std::vector<std::string> files =
                    files_of_name(L.shadow);
                for (const std::string& f : files)
                    if (opts.require_assets && !named_file_problem(f).empty())
                        l.fail(named_file_problem(f) + (f == L.shadow ? "" : " (a face of '" + L.shadow + "')"),
                               "shadow");
            }
            L.shadow_bias = l.number("shadow_bias", L.shadow_bias, 0, 1e12);
            L.shadow_softness = l.number("shadow_softness", L.shadow_softness, 0, 64);
            L.name = l.string("name", "");
            for (const SceneLight& other : sc.lights)
                if (!L.name.empty() && other.name == L.name)
                    l.fail("'" + L.name + "' names another light too", "name");
            l.check_done();
            sc.lights.push_back(L);
        }
    }
    const json& os = n.at("objects");
    if (!os.is_array())
        n.fail("must be an array", "objects");
    for (size_t k = 0; k < os.size(); ++k) {
        SceneObject o =
            read_object(Node(os[k], "objects[" + std::to_string(k) + "]", file), dir, file, sc.lights,
                        opts.require_assets);
        if (o.kind == SceneObject::Kind::Obj) {
            add_obj(o, file, opts, sc);
        } else {
            sc.objects.push_back(std::move(o));
        }
    }
    n.check_done();
    return sc;
}

std::vector<std::string> scene_files(const Scene& scene) {
    std::vector<std::string> files = {scene.path};
    auto add = [&](const std::string& f) {
        if (!f.empty() && std::find(files.begin(), files.end(), f) == files.end())
            files.push_back(f);
    };
    for (const SceneObject& o : scene.objects) {
        add(o.obj_file);
        add(o.material.texture);
        add(o.material.normal_map);
        add(o.material.bump_slopes);
        add(o.material.shadow_texture);
        if (is_face_pattern(o.material.environment))
            for (const auto& f : cube_face_files(o.material.environment))
                add(f);
        else
            add(o.material.environment);
    }
    for (const SceneLight& l : scene.lights)
        if (is_face_pattern(l.shadow))
            for (const auto& f : cube_face_files(l.shadow))
                add(f);
        else
            add(l.shadow);
    for (const std::string& f : scene.mtl_files)
        add(f);
    return files;
}

int find_light(const std::vector<SceneLight>& lights, const std::string& name) {
    for (size_t i = 0; i < lights.size(); ++i)
        if (lights[i].name == name)
            return int(i);
    char* end = nullptr;
    const long k = std::strtol(name.c_str(), &end, 10);
    if (!name.empty() && *end == 0 && k >= 0 && size_t(k) < lights.size())
        return int(k);
    return -1;
}

std::vector<std::string> scene_geometry_files(const Scene& scene) {
    std::vector<std::string> files = {scene.path};
    for (const SceneObject& o : scene.objects)
        if (!o.obj_file.empty() && std::find(files.begin(), files.end(), o.obj_file) == files.end())
            files.push_back(o.obj_file);
    return files;
}

Scene load_scene(const std::string& path, const SceneReadOptions& opts) {
    return parse_scene(read_bounded(path, uint64_t(opts.limits.max_scene_bytes), "scene-mib"), path, opts);
}

}  // namespace texkit
