// libFuzzer target: the OBJ reader with texkit's own checks (obj.h's
// read_obj): the bytes are an OBJ file in the scratch folder, its MTL files
// (if it names any) are looked for beside it and found missing.
#include "fuzz_common.h"

#include "texkit/scene/obj.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace texkit_fuzz;
    const std::string path = write_scratch("mesh.obj", data, size);
    texkit::SceneObject base;
    base.name = "fuzz";
    base.kind = texkit::SceneObject::Kind::Obj;
    base.obj_file = path;
    base.obj_json_path = "objects[0]";
    texkit::ObjOptions opts;
    refused_cleanly_or_ran([&] { texkit::read_obj(path, base, opts); });
    return 0;
}
