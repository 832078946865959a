// libFuzzer target: a bake round trip on tiny images. The bytes are decoded
// and baked by run_mipgen (mipgen.h) into a tiled TIFF or OpenEXR in the
// scratch folder on one thread, then again on two: the two files must hold
// the same bytes (DESIGN.md: whatever --threads is). Then texkit must read
// its own asset back, with the levels and the size mipgen reported.
#include "fuzz_common.h"

#include "texkit/io/imageio.h"
#include "texkit/ops/mipgen.h"
#include "texkit/sys/pipes.h"

#include <fstream>
#include <iterator>

namespace {

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The options the bytes choose: the output's format and data or colour, by
// the last byte's low bits, so that a mutation there reaches both writers.
texkit::MipgenOptions bake_options(const std::string& input, uint8_t choice) {
    texkit::MipgenOptions o;
    o.input = input;
    o.output = texkit_fuzz::scratch_dir() + ((choice & 2) ? "/out.exr" : "/out.tx");
    o.data = choice & 4;
    o.common.quiet = true;
    o.common.limits.max_side = 64;
    o.common.limits.max_bytes = int64_t(1) << 20;
    return o;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace texkit_fuzz;
    const std::string ext = texkit::format_by_magic(data, size);
    if (ext.empty())
        return 0;  // mipgen would read it as the image target does; bake only what decodes
    const std::string input = write_scratch("source." + ext, data, size);
    texkit::MipgenOptions o = bake_options(input, size ? data[size - 1] : 0);
    const texkit::Log log("mipgen", true, false);
    texkit::MipgenResult one;
    o.common.threads = 1;
    if (!refused_cleanly_or_ran([&] { one = texkit::run_mipgen(o, log); }))
        return 0;
    const std::string first = file_bytes(o.output);
    o.common.threads = 2;
    texkit::MipgenResult two;
    if (!refused_cleanly_or_ran([&] { two = texkit::run_mipgen(o, log); }))
        finding("the bake succeeded on one thread and failed on two");
    if (file_bytes(o.output) != first)
        finding("the bake's bytes differ between --threads 1 and 2");
    if (one.nlevels != two.nlevels || one.width != two.width || one.height != two.height)
        finding("the bake's result differs between --threads 1 and 2");
    const texkit::ColorConfig config("", false);
    texkit::ReadOptions ro;
    ro.data = o.data;
    texkit::Pyramid back;
    if (!refused_cleanly_or_ran([&] { back = texkit::read_pyramid(o.output, config, ro); }))
        finding("texkit cannot read back the asset it baked");
    if (int(back.size()) != one.nlevels || back.empty() || back[0].width != one.width ||
        back[0].height != one.height)
        finding("the asset read back has other levels or another size than mipgen reported");
    return 0;
}
