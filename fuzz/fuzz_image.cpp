// libFuzzer target: the image-reading path (imageio.h) with the limits
// lowered, so that the fuzzer spends its time on parsing, not on pixels:
// read_image() (8/16-bit scanline files through SourceCodes::read, the
// others through OpenImageIO), then read_pyramid() of what it accepted.
// The file is named by its magic bytes as texkit names a piped input
// (pipes.h). Bytes of no known format are skipped: OpenImageIO would try
// every reader it has on them (0.2 s a run), none of them texkit's code.
#include "fuzz_common.h"

#include "texkit/io/imageio.h"
#include "texkit/sys/pipes.h"

namespace {

texkit::ReadOptions lowered_limits(bool data) {
    texkit::ReadOptions opts;
    opts.limits.max_side = 512;
    opts.limits.max_bytes = int64_t(256) << 10;  // 128x128 RGBA floats: no big buffers to clear
    opts.data = data;
    opts.threads = 1;
    return opts;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace texkit_fuzz;
    static const texkit::ColorConfig config("", false);
    const std::string ext = texkit::format_by_magic(data, size);
    if (ext.empty())
        return 0;
    const std::string path = write_scratch("input." + ext, data, size);
    // The last byte picks data or colour, so both paths are reached.
    const texkit::ReadOptions opts = lowered_limits(size > 0 && (data[size - 1] & 1));
    texkit::SourceInfo info;
    texkit::Image img;
    if (!refused_cleanly_or_ran([&] { img = texkit::read_image(path, config, opts, &info); }))
        return 0;
    if (img.width != info.width || img.height != info.height || img.nchannels != info.nchannels ||
        img.pixels.size() != size_t(img.width) * img.height * img.nchannels)
        finding("read_image's image and SourceInfo disagree");
    if (img.width > opts.limits.max_side || img.height > opts.limits.max_side)
        finding("read_image accepted an image over the limits");
    refused_cleanly_or_ran([&] { texkit::read_pyramid(path, config, opts); });
    return 0;
}
