// The files a scene reads (scene.h), for depfiles: all of them, or those of
// its geometry.
#include "texkit/scene/scene.h"

#include "texkit/env/envmap.h"  // is_face_pattern, cube_face_files

#include <algorithm>

namespace texkit {

std::vector<std::string> scene_files(const Scene& scene) {
    std::vector<std::string> files = {scene.path};
    auto add = [&](const std::string& f) {
        if (!f.empty() && std::find(files.begin(), files.end(), f) == files.end())
            files.push_back(f);
    };
    for (const SceneObject& o : scene.objects) {
        add(o.obj_file);
        // (A UDIM set's name stands for every tile of it.)
        for (const std::string* name : {&o.material.texture, &o.material.normal_map, &o.material.bump_slopes,
                                        &o.material.shadow_texture, &o.material.irradiance})
            if (!name->empty())
                for (const auto& f : files_of_name(*name))
                    add(f);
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

std::vector<std::string> scene_geometry_files(const Scene& scene) {
    std::vector<std::string> files = {scene.path};
    for (const SceneObject& o : scene.objects)
        if (!o.obj_file.empty() && std::find(files.begin(), files.end(), o.obj_file) == files.end())
            files.push_back(o.obj_file);
    return files;
}

}  // namespace texkit
