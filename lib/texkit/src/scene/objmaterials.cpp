// An OBJ's MTL materials as the scene's (obj_detail.h): their colours, and
// their maps, found where the scene's "maps" or find_file say, with one
// warning line for those found elsewhere or nowhere.
#include "obj_detail.h"

#include "texkit/sys/files.h"

#include <algorithm>

namespace texkit::obj_detail {

namespace {

// Whether a key of the scene's "maps" names the map written name: the name
// as written, or its base name (after the last '/' or '\\'), ignoring case.
bool names_map(const std::string& key, const std::string& name) {
    const size_t slash = name.find_last_of("/\\");
    return same_ignoring_case(key, name) ||
           (slash != std::string::npos && same_ignoring_case(key, name.substr(slash + 1)));
}

// A map as the MTL names it: the scene's "maps" file for it, or else the
// file find_file finds next to the MTL, with a note when it is not where
// the MTL says or nowhere ("": left out). The one lookup of every render,
// AOV and bake.
std::string find_map(const std::string& name, const char* key, const ObjMaterial& m, MapNotes& notes,
                     const ObjOptions& opts) {
    if (name.empty())
        return "";
    for (const auto& [from, to] : opts.maps)
        if (names_map(from, name))
            return to;
    const std::string dir = folder_prefix(notes.mtl);
    const std::string found = find_file(name, dir);
    const std::string what = std::string(key) + " '" + name + "' of material '" + m.name + "'";
    if (found.empty()) {
        notes.missing.push_back(what);
    } else if (!obj_where_it_says(found, name, dir)) {
        notes.moved.push_back("'" + found + "' for " + what);
    }
    return found;
}

}  // namespace

// The keys of the scene's "maps" that name no map of the MTL materials
// read: one warning line (a typo, or a map the MTL does not name).
void report_unused_maps(const std::string& path, const ObjData& d, const ObjOptions& opts,
                        std::vector<std::string>& out) {
    std::vector<std::string> unused;
    for (const auto& entry : opts.maps) {
        const bool used = std::any_of(d.materials.begin(), d.materials.end(), [&](const ObjMaterial& m) {
            for (const std::string* n : {&m.diffuse_map, &m.normal_map, &m.bump_map})
                if (!n->empty() && names_map(entry.first, *n))
                    return true;
            return false;
        });
        if (!used)
            unused.push_back(entry.first);
    }
    if (!unused.empty())
        out.push_back(path + ": maps " + listed(unused) + " of the scene name no map of its MTL materials" +
                      (opts.keep_material ? " (the scene gives the material: no MTL is read)" : ""));
}

// An MTL material as texrender's: Kd, Ks (none under illum 0 and 1), Ns,
// map_Kd modulated (by Kd, or by 1 where Kd is black), norm or else
// map_Bump/bump as the normal map, with -bm as its scale.
SceneMaterial scene_material(const ObjMaterial& m, MapNotes& notes, const std::string& json_path,
                             const ObjOptions& opts) {
    SceneMaterial sm;
    sm.diffuse = {float(m.diffuse[0]), float(m.diffuse[1]), float(m.diffuse[2])};
    if (m.illum != 0 && m.illum != 1)
        sm.specular = {float(m.specular[0]), float(m.specular[1]), float(m.specular[2])};
    sm.shininess = std::clamp(double(m.shininess), 0.0, 1e4);
    sm.texture = find_map(m.diffuse_map, "map_Kd", m, notes, opts);
    sm.mode = TextureMode::Modulate;
    if (!m.diffuse_map.empty() && sm.diffuse == Imath::V3f(0, 0, 0))  // (Maya's way: the map is the colour)
        sm.diffuse = sm.texture.empty() ? SceneMaterial().diffuse : Imath::V3f(1, 1, 1);
    sm.normal_map = find_map(m.normal_map, "norm", m, notes, opts);
    sm.bump_scale = m.normal_bump_scale;
    if (sm.normal_map.empty()) {
        sm.normal_map = find_map(m.bump_map, "map_Bump", m, notes, opts);
        sm.bump_scale = m.bump_bump_scale;
    }
    sm.bump_scale = std::clamp(sm.bump_scale, -1e6, 1e6);
    sm.json_path = json_path + " (material '" + m.name + "')";
    return sm;
}

// One line for an MTL's maps found elsewhere, and one for those found nowhere.
void report_maps(const MapNotes& n, std::vector<std::string>& out) {
    if (n.moved.size() == 1)
        out.push_back(n.mtl + ": a map is not where it says; using " + n.moved[0]);
    else if (!n.moved.empty())
        out.push_back(n.mtl + ": " + std::to_string(n.moved.size()) + " maps are not where it says; using " +
                      listed(n.moved, false));
    if (n.missing.size() == 1)
        out.push_back(n.mtl + ": " + n.missing[0] + " not found: rendered without it");
    else if (!n.missing.empty())
        out.push_back(n.mtl + ": " + std::to_string(n.missing.size()) + " maps not found (" +
                      listed(n.missing, false) + "): rendered without them");
}

}  // namespace texkit::obj_detail
