// What the files that make an OBJ's objects share (obj.cpp, objfiles.cpp,
// objmaterials.cpp): words for the warnings, names compared ignoring case,
// and an MTL material as the scene's. Private to them.
#pragma once

#include "texkit/scene/objdata.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace texkit::obj_detail {

inline bool same_ignoring_case(const std::string& a, const std::string& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

// "a, b and 3 more" (at most three named), each item quoted or as it is.
inline std::string listed(const std::vector<std::string>& items, bool quote = true) {
    std::string s;
    const std::string q = quote ? "'" : "";
    for (size_t i = 0; i < items.size() && i < 3; ++i)
        s += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + q + items[i] + q;
    if (items.size() > 3)
        s += " and " + std::to_string(items.size() - 3) + " more";
    return s;
}

// --- An MTL's materials as the scene's (objmaterials.cpp) ---

// The maps of one MTL that were found elsewhere than it says, or nowhere.
struct MapNotes {
    std::string mtl;
    std::vector<std::string> moved, missing;  // "KEY 'name' of material 'm'" (moved: "'file' for ...")
};

// The keys of the scene's "maps" that name no map of the MTL materials
// read: one warning line (a typo, or a map the MTL does not name).
void report_unused_maps(const std::string& path, const ObjData& d, const ObjOptions& opts,
                        std::vector<std::string>& out);

// An MTL material as texrender's: Kd, Ks (none under illum 0 and 1), Ns,
// map_Kd modulated (by Kd, or by 1 where Kd is black), norm or else
// map_Bump/bump as the normal map, with -bm as its scale.
SceneMaterial scene_material(const ObjMaterial& m, MapNotes& notes, const std::string& json_path,
                             const ObjOptions& opts);

// One line for an MTL's maps found elsewhere, and one for those found nowhere.
void report_maps(const MapNotes& n, std::vector<std::string>& out);

}  // namespace texkit::obj_detail
