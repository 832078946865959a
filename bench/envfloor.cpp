// The floor for the environment benchmark: the time any tool must spend to
// decode the input and encode an output of the given size, with no mapping.
// Decodes INPUT to float (as spheremap and exrenvmap do), then writes a W x H
// scanline zip OpenEXR in half of the first W*H texels (repeated), through
// the parallel writer spheremap uses (exrwrite.h: OpenImageIO's header, the
// chunks deflated on every core), in bands of 256 rows.
//   texkit_bench_envfloor INPUT OUTPUT.exr W H
#include "texkit/io/oiioconvert.h"
#include "texkit/core/error.h"
#include "texkit/io/exrwrite.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/timer.h>

#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: texkit_bench_envfloor INPUT OUTPUT.exr W H\n");
        return 2;
    }
    OIIO::Timer timer;
    auto in = OIIO::ImageInput::open(argv[1]);
    if (!in) {
        std::fprintf(stderr, "texkit_bench_envfloor: %s\n", OIIO::geterror().c_str());
        return 1;
    }
    const OIIO::ImageSpec spec = in->spec();
    const int nc = spec.nchannels;
    std::vector<float> src(size_t(spec.width) * spec.height * nc);
    if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, src.data()))
        return 1;
    in.reset();
    const double decode = timer.lap();
    const int w = std::atoi(argv[3]), h = std::atoi(argv[4]);
    std::vector<float> dst(size_t(w) * h * nc);
    for (size_t i = 0; i < dst.size(); ++i)
        dst[i] = src[i % src.size()];
    OIIO::ImageSpec os(w, h, nc, OIIO::TypeDesc::HALF);
    os.attribute("compression", "zip");
    try {
        auto out = texkit::ExrChunkWriter::create(argv[2], argv[2], {texkit::from_oiio(os)}, 0);
        if (!out)
            return 1;
        for (int y0 = 0; y0 < h; y0 += 256)
            out->add_rows(0, 0, y0, std::min(h, y0 + 256), dst.data() + size_t(y0) * w * nc);
        out->finish();
    } catch (const texkit::Error& e) {
        std::fprintf(stderr, "texkit_bench_envfloor: %s\n", e.message().c_str());
        return 1;
    }
    std::printf("decode %.2f s, encode %.2f s\n", decode, timer.lap());
    return 0;
}
