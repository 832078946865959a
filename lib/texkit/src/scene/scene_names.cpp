#include "texkit/scene/scene.h"

#include "texkit/core/suggest.h"

#include <algorithm>

namespace texkit {

std::vector<std::string> light_names(const std::vector<SceneLight>& lights) {
    std::vector<std::string> names;
    for (size_t i = 0; i < lights.size(); ++i)
        names.push_back(lights[i].name.empty() ? std::to_string(i) : lights[i].name);
    return names;
}

std::vector<std::string> object_names(const Scene& scene) {
    std::vector<std::string> names;
    for (const SceneObject& o : scene.objects)
        if (!o.name.empty() && std::find(names.begin(), names.end(), o.name) == names.end())
            names.push_back(o.name);
    return names;
}

std::string no_object_named(const Scene& scene, const std::string& name) {
    const std::vector<std::string> names = object_names(scene);
    std::string msg = "no object is named '" + name + "' in " + scene.path;
    const std::string hint = did_you_mean(name, names);
    if (!hint.empty())
        return msg + hint;
    if (names.empty())
        return msg + " (it names none: give an object a \"name\")";
    std::string list;
    for (const std::string& n : names)
        list += (list.empty() ? "" : ", ") + n;
    return msg + " (its objects: " + list + ")";
}

}  // namespace texkit
