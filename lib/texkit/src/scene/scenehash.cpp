#include "texkit/scene/scenehash.h"

#include "texkit/io/provenance.h"

#include <algorithm>
#include <cstdio>

namespace texkit {

namespace {

// A canonical text: "name=value" words, numbers exact (%.17g).
class Canon {
public:
    Canon& num(const char* name, double v) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        return word(name, buf);
    }
    Canon& word(const char* name, const std::string& v) {
        s_ += std::string(name) + "=" + v + " ";
        return *this;
    }
    template <class V>
    Canon& vec(const char* name, const V& v, int n = 3) {
        std::string t;
        for (int i = 0; i < n; ++i) {
            char buf[40];
            std::snprintf(buf, sizeof buf, "%s%.17g", i ? "," : "", double(v[i]));
            t += buf;
        }
        return word(name, t);
    }
    Canon& matrix(const char* name, const Imath::M44d& m) {
        std::string t;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                char buf[40];
                std::snprintf(buf, sizeof buf, "%s%.17g", i + j ? "," : "", m[i][j]);
                t += buf;
            }
        return word(name, t);
    }
    // The bytes of an array of vectors (parsed OBJ data, triangles).
    template <class V>
    Canon& array(const char* name, const std::vector<V>& v) {
        return word(name, v.empty() ? "-" : hash_bytes(v.data(), v.size() * sizeof(V), name));
    }
    Canon& line() {
        s_ += "\n";
        return *this;
    }
    const std::string& text() const { return s_; }

private:
    std::string s_;
};

void add_light(Canon& c, const SceneLight& l, bool shading) {
    c.num("kind", int(l.kind)).vec("position", l.position).vec("direction", l.direction).num("cone", l.cone);
    c.num("shadow_bias", l.shadow_bias);
    if (shading)
        c.vec("color", l.color).num("intensity", l.intensity).num("falloff", l.falloff).word("shadow", l.shadow)
            .num("shadow_softness", l.shadow_softness);
    c.line();
}

// What a depth render draws of an object.
void add_shape(Canon& c, const SceneObject& o) {
    c.num("kind", int(o.kind)).matrix("transform", o.transform).num("segments", o.segments);
    c.array("positions", o.positions);
}

void add_material(Canon& c, const SceneMaterial& m) {
    c.vec("diffuse", m.diffuse).vec("specular", m.specular).num("shininess", m.shininess);
    if (m.alpha_test >= 0)
        c.num("alpha_test", m.alpha_test);  // (said only when set: older renders stay up to date)
    if (m.sampling)
        c.num("sampling", int(*m.sampling));  // (the same)
    c.word("texture", m.texture).num("mode", int(m.mode)).vec("blend", m.blend_color).num("shading", int(m.shading));
    c.word("environment", m.environment).num("reflectivity", m.reflectivity);
    c.word("normal_map", m.normal_map).word("bump_slopes", m.bump_slopes).num("bump_scale", m.bump_scale);
    c.word("shadow_texture", m.shadow_texture).num("shadow_light", m.shadow_light);
    if (m.physical)  // (only then: the hashes of scenes without them stay as they were)
        c.num("roughness", m.roughness).vec("specular_color", m.specular_color).word("irradiance", m.irradiance);
}

// The image files a scene's render reads: scene_files without the scene,
// its OBJ and its MTL files (what was parsed from them is hashed instead).
std::vector<std::string> asset_files(const Scene& scene) {
    std::vector<std::string> parsed = {scene.path};
    for (const SceneObject& o : scene.objects)
        parsed.push_back(o.obj_file);
    parsed.insert(parsed.end(), scene.mtl_files.begin(), scene.mtl_files.end());
    std::vector<std::string> files;
    for (const std::string& f : scene_files(scene))
        if (std::find(parsed.begin(), parsed.end(), f) == parsed.end())
            files.push_back(f);
    return files;
}

void add_camera(Canon& c, const SceneCamera& cam, SceneReads::Camera reads) {
    c.num("near", cam.near).num("far", cam.far);
    if (reads == SceneReads::Camera::DepthRangeAndFrame)
        c.vec("look", cam.look_at - cam.position).vec("up", cam.up);
    if (reads == SceneReads::Camera::Whole)
        c.vec("position", cam.position).vec("look_at", cam.look_at).vec("up", cam.up)
            .num("orthographic", cam.orthographic).num("fov", cam.fov).num("height", cam.height);
    c.line();
}

}  // namespace

std::string shadow_inputs_hash(const Scene& scene, size_t light, const std::vector<size_t>& baked) {
    Canon c;
    c.word("light", scene.lights[light].name);
    add_light(c, scene.lights[light], false);
    for (const SceneObject& o : scene.objects)
        if (o.casts_shadows) {
            c.word("caster", "");
            add_shape(c, o);
            c.line();
        }
    for (size_t i : baked) {
        const SceneObject& o = scene.objects[i];
        c.word("baked", "");
        add_shape(c, o);
        c.array("stq", o.stq).array("normals", o.normals).line();
    }
    return hash_string(c.text());
}

std::string render_inputs_hash(const Scene& scene, const SceneReads& reads) {
    Canon c;
    add_camera(c, scene.camera, reads.camera);
    const SceneImage& im = scene.image;
    if (reads.image_size)
        c.num("width", im.width).num("height", im.height);
    c.vec("background", im.background).num("has_background", im.has_background).num("samples", im.samples).line();
    if (reads.shading) {
        c.vec("ambient", scene.ambient).line();
        for (const SceneLight& l : scene.lights)
            add_light(c, l, true);
    }
    for (const SceneObject& o : scene.objects) {
        add_shape(c, o);
        c.vec("repeat", o.repeat, 2).array("stq", o.stq).array("normals", o.normals);
        if (reads.shading) {
            c.array("colors", o.colors);
            add_material(c, o.material);
        } else {
            c.word("texture", o.material.texture);  // (the level AOV's; scene_for_render drops the others)
        }
        c.line();
    }
    c.word("assets", hash_files(asset_files(scene)));
    return hash_string(c.text());
}

}  // namespace texkit
