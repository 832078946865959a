// What a run reads of a scene, hashed for -u (provenance.h, issue 21 item 5).
//
// A hash of the scene file's bytes remakes an output at every edit, even of
// a key the run never reads: a camera's fov re-baked every shadow. These
// hashes are of a canonical text of the parsed scene, only the parts that
// decide the output, plus the bytes of the image assets it reads; an OBJ
// counts by what was parsed from it (positions, texture coordinates,
// normals, colours; its materials only where the run shades). So the scene
// file's spacing, key order and the keys a run ignores leave the hash as
// it was. The depfile still lists every file read (scene_files): make may
// run the rule, and -u then finds the output up to date.
//
//   shadowbake: the light (kind, position, direction, cone, shadow_bias,
//     name), the casters' geometry (kind, transform, segments, positions),
//     and for --bake-object the baked objects' geometry, texture
//     coordinates and normals. Not the camera, the image, the ambient, the
//     other lights, nor any material (casts_shadows decides the casters).
//   texrender, spheremap --scene (SceneReads): the whole parsed scene but
//     the names of objects and lights, casts_shadows and JSON paths; a
//     cube's views (spheremap, texrender --cubemap-at) read of the camera
//     only near and far (and the frame, for spheremap without --view), and
//     not the image's size; the depth, normal and uv AOVs read no material,
//     light nor ambient.
#pragma once

#include "texkit/scene/scene.h"

#include <string>
#include <vector>

namespace texkit {

// shadowbake's: light is an index of scene.lights, baked the indices of the
// objects of --bake-object (empty for a map).
std::string shadow_inputs_hash(const Scene& scene, size_t light, const std::vector<size_t>& baked);

struct SceneReads {
    // Whole: a view from the camera. DepthRange: six cube views, which take
    // only near and far from it. DepthRangeAndFrame: also its look and up
    // directions (spheremap's view frame without --view).
    enum class Camera { Whole, DepthRange, DepthRangeAndFrame } camera = Camera::Whole;
    bool image_size = true;  // false: the views have a size of their own
    bool shading = true;     // false: no material, light nor ambient is read
};

// texrender's and spheremap --scene's, of the scene as the render sees it
// (scene_for_render: the excluded objects and the unread assets left out).
std::string render_inputs_hash(const Scene& scene, const SceneReads& reads);

}  // namespace texkit
