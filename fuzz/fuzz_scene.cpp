// libFuzzer target: texrender's scene parser (scene.h's parse_scene) on any
// bytes, as the text of a scene file in an otherwise empty folder that holds
// one small OBJ (mesh.obj), so that "obj" objects reach the OBJ reader too.
#include "fuzz_common.h"

#include "texkit/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace texkit_fuzz;
    static const std::string scene = [] {
        write_scratch("mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n");
        return scratch_dir() + "/scene.json";
    }();
    texkit::SceneReadOptions opts;
    opts.require_assets = false;  // textures need not exist: the parse goes on past them
    const std::string text(reinterpret_cast<const char*>(data), size);
    refused_cleanly_or_ran([&] { texkit::parse_scene(text, scene, opts); });
    return 0;
}
