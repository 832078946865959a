// A scene's objects (scene.h): their shapes, transforms and materials, and
// an "obj" object as the Triangles objects of its OBJ file (obj.h).
#include "scene_json.h"

#include "texkit/io/udim.h"

#include "texkit/env/envmap.h"  // is_face_pattern, cube_face_files
#include "texkit/sys/files.h"
#include "texkit/scene/obj.h"

#include <algorithm>

namespace texkit::scene_detail {

namespace {

const std::pair<TextureMode, const char*> kModes[] = {{TextureMode::Modulate, "modulate"},
                                                       {TextureMode::Decal, "decal"},
                                                       {TextureMode::Replace, "replace"},
                                                       {TextureMode::Blend, "blend"}};
const std::pair<Shading, const char*> kShadings[] = {
    {Shading::Flat, "flat"}, {Shading::Gouraud, "gouraud"}, {Shading::Phong, "phong"}};
const std::pair<SceneObject::Kind, const char*> kObjects[] = {{SceneObject::Kind::Plane, "plane"},
                                                               {SceneObject::Kind::Cube, "cube"},
                                                               {SceneObject::Kind::Sphere, "sphere"},
                                                               {SceneObject::Kind::Triangles, "triangles"},
                                                               {SceneObject::Kind::Obj, "obj"}};

// A material's file named by key: relative to the scene file's folder, and
// (require_assets) every file it stands for there: six cube faces of an
// environment's % pattern, the tiles of a texture's UDIM set.
std::string material_asset(Node& n, const std::string& key, const std::string& dir, bool require_assets) {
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
    if (key != "environment" && key != "irradiance" && is_udim_pattern(path)) {
        if (!require_assets)
            return path;
        std::vector<UdimTile> tiles;
        try {
            tiles = find_udim_tiles(path);  // a UDIM set: every tile there is
        } catch (const Error& e) {
            n.fail(e.message(), key);  // (it names the pattern)
        }
        for (const UdimTile& t : tiles)
            if (!named_file_problem(t.path).empty())
                n.fail(named_file_problem(t.path) + " (a tile of '" + path + "')", key);
        return path;
    }
    if (require_assets && !named_file_problem(path).empty())
        n.fail(named_file_problem(path), key);
    return path;
}

SceneMaterial read_material(Node n, const std::string& dir, const std::vector<SceneLight>& lights,
                            bool require_assets) {
    SceneMaterial m;
    m.diffuse = n.color("diffuse", m.diffuse);
    m.specular = n.color("specular", m.specular);
    m.shininess = n.number("shininess", m.shininess, 0, 1e4);
    m.alpha_test = n.number("alpha_test", m.alpha_test, 0, 1);
    if (n.has("sampling"))
        m.sampling = n.word("sampling", SampleMode::Trilinear, kSampleModeWords);
    auto asset = [&](const std::string& key) { return material_asset(n, key, dir, require_assets); };
    m.texture = asset("texture");
    if (!m.texture.empty())
        m.texture_path = n.path("texture");
    m.environment = asset("environment");
    m.physical = n.has("roughness") || n.has("specular_color") || n.has("irradiance");
    if (m.physical && n.has("reflectivity"))
        n.fail("composites a mirror by weight; with roughness, specular_color or irradiance the split sum "
               "weighs the reflection (F0 A + B): drop reflectivity",
               "reflectivity");
    m.reflectivity = n.number("reflectivity", m.environment.empty() ? 0.0 : 1.0, 0, 1);
    m.roughness = n.number("roughness", m.roughness, 0, 1);
    m.specular_color = n.color("specular_color", m.specular_color);
    m.irradiance = asset("irradiance");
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

}  // namespace

void read_objects(Node& n, const std::string& dir, const std::string& file, const SceneReadOptions& opts,
                  Scene& sc) {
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
}

}  // namespace texkit::scene_detail
