// What a batch mode would save: many textures baked in one process, paying
// the start-up (loading OpenImageIO's shared libraries, its plugins, the
// colour config) once, against one mipgen process a texture.
//   texkit_bench_batch OUT_DIR IN...     bakes each IN to OUT_DIR/NAME.tx
// with mipgen's defaults and --wrap periodic, one after the other, as
// `mipgen IN -o OUT_DIR/NAME.tx --wrap periodic` would (the same bytes:
// bench/cluster_scaling.sh checks it), and prints the wall time.
#include "texkit/ops/mipgen.h"
#include "texkit/imaging/wrap.h"

#include <chrono>
#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    using namespace texkit;
    if (argc < 3) {
        std::fprintf(stderr, "usage: texkit_bench_batch OUT_DIR IN...\n");
        return 2;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::string out_dir = argv[1];
    for (int i = 2; i < argc; ++i) {
        MipgenOptions o;
        o.input = argv[i];
        std::string name = o.input.substr(o.input.find_last_of('/') + 1);
        name = name.substr(0, name.find_last_of('.'));
        o.output = out_dir + "/" + name + ".tx";
        o.mip.wrap = parse_wrapmodes("periodic");
        run_mipgen(o, Log("batch", true, false));
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%d textures in %.3f s\n", argc - 2, s);
    return 0;
}
