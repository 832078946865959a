// What a render reads (render.h): the scene without what it leaves out.
#include "texkit/render/render.h"

#include "texkit/env/envmap.h"  // files_of_name
#include "texkit/core/error.h"
#include "texkit/sys/files.h"

#include <algorithm>

namespace texkit {

namespace {

// Leaves out the assets that aov does not look at.
void drop_unread_assets(Scene& sc, Aov aov) {
    if (aov == Aov::Beauty)
        return;
    const bool geometry_only = aov != Aov::MipLevel;  // depth, normal, uv
    for (SceneObject& o : sc.objects) {
        SceneMaterial& m = o.material;
        if (geometry_only && m.alpha_test < 0)  // (an alpha test cuts the geometry by the texture)
            m.texture.clear();
        m.normal_map.clear();
        m.bump_slopes.clear();
        m.environment.clear();
        m.irradiance.clear();
        m.shadow_texture.clear();
    }
    for (SceneLight& l : sc.lights)
        l.shadow.clear();
    if (geometry_only)
        sc.mtl_files.clear();  // materials shade; they do not move a triangle
}

// The files a file name stands for (six for a cube's % pattern).
std::vector<std::string> files_of(const std::string& name) {
    if (name.empty())
        return {};
    return files_of_name(name);
}

// Every file the scene's assets name must exist: the first that does not
// is an Error naming the JSON path that names it.
void require_assets(const Scene& sc) {
    auto require = [&](const std::string& name, const std::string& json_path) {
        for (const std::string& f : files_of(name)) {
            const std::string problem = named_file_problem(f);
            if (!problem.empty())
                throw Error(sc.path, json_path + ": " + problem + (f == name ? "" : " (a face of '" + name + "')"));
        }
    };
    for (size_t i = 0; i < sc.lights.size(); ++i)
        require(sc.lights[i].shadow, "lights[" + std::to_string(i) + "].shadow");
    for (const SceneObject& o : sc.objects) {
        const SceneMaterial& m = o.material;
        const std::string at = m.json_path.empty() ? std::string("material") : m.json_path;
        require(m.texture, at + ".texture");
        require(m.normal_map, at + ".normal_map");
        require(m.bump_slopes, at + ".bump_slopes");
        require(m.environment, at + ".environment");
        require(m.irradiance, at + ".irradiance");
        require(m.shadow_texture, at + ".shadow_texture");
    }
}

}  // namespace

Scene scene_for_render(Scene sc, Aov aov, const std::vector<std::string>& exclude) {
    // Every name first, against the whole scene (its suggestions), then
    // every object of the names (an OBJ becomes one a material).
    for (const std::string& name : exclude)
        if (std::none_of(sc.objects.begin(), sc.objects.end(), [&](const SceneObject& o) { return o.name == name; }))
            throw UsageError("--exclude", no_object_named(sc, name));
    sc.objects.erase(std::remove_if(sc.objects.begin(), sc.objects.end(),
                                    [&](const SceneObject& o) {
                                        return std::find(exclude.begin(), exclude.end(), o.name) != exclude.end();
                                    }),
                     sc.objects.end());
    drop_unread_assets(sc, aov);
    return sc;
}

Scene load_scene_for_render(const std::string& path, Aov aov, const std::vector<std::string>& exclude,
                            SceneReadOptions opts) {
    opts.require_assets = aov == Aov::Beauty && exclude.empty();
    if (opts.require_assets)
        return load_scene(path, opts);  // reads everything: load_scene's own checks
    Scene sc = scene_for_render(load_scene(path, opts), aov, exclude);
    require_assets(sc);
    return sc;
}

}  // namespace texkit
