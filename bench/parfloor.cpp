// The floor for mipgen's benchmark after issue 10: the parallel codec alone.
// Decodes INPUT in its own pixel type (OpenImageIO, one libpng stream), then
// writes a tiled zip TIFF of it plus every ROUND_DOWN level made by plain
// decimation (every other texel) through texkit's TiledTiffWriter (tiles
// deflated in parallel by libdeflate), with no filtering, no colour work and
// no overlap of the two.
//   texkit_bench_parfloor INPUT OUTPUT.tx
#include "texkit/error.h"
#include "texkit/tiffwrite.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/timer.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

int main(int argc, char** argv) try {
    if (argc != 3) {
        std::fprintf(stderr, "usage: texkit_bench_parfloor INPUT OUTPUT.tx\n");
        return 2;
    }
    OIIO::Timer timer;
    auto in = OIIO::ImageInput::open(argv[1]);
    if (!in) {
        std::fprintf(stderr, "texkit_bench_parfloor: %s\n", OIIO::geterror().c_str());
        return 1;
    }
    const OIIO::ImageSpec spec = in->spec();
    const OIIO::TypeDesc type = spec.format;
    const size_t px = type.size() * size_t(spec.nchannels);
    std::vector<unsigned char> level(size_t(spec.width) * spec.height * px);
    for (int y = 0; y < spec.height; y += 256)
        if (!in->read_scanlines(0, 0, y, std::min(spec.height, y + 256), 0, 0, spec.nchannels,
                                type, level.data() + size_t(y) * spec.width * px))
            return 1;
    in.reset();
    const double decode = timer.lap();
    texkit::TiledTiffWriter out(argv[2], argv[2], 0);
    int w = spec.width, h = spec.height;
    for (;;) {
        OIIO::ImageSpec os(w, h, spec.nchannels, type);
        os.tile_width = os.tile_height = 64;
        os.attribute("compression", "zip");
        os.attribute("textureformat", "Plain Texture");
        out.begin_level(os);
        for (int y = 0; y < h; y += 256)
            out.write_band(y, std::min(h, y + 256), level.data() + size_t(y) * w * px);
        out.end_level();
        if (w == 1 && h == 1)
            break;
        const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
        std::vector<unsigned char> next(size_t(nw) * nh * px);
        for (int y = 0; y < nh; ++y)
            for (int x = 0; x < nw; ++x)
                std::memcpy(&next[(size_t(y) * nw + x) * px],
                            &level[(size_t(std::min(2 * y, h - 1)) * w + std::min(2 * x, w - 1)) * px], px);
        level.swap(next);
        w = nw;
        h = nh;
    }
    out.close();
    std::printf("decode %.2f s, encode %.2f s\n", decode, timer.lap());
    return 0;
} catch (const texkit::Error& e) {
    std::fprintf(stderr, "texkit_bench_parfloor: %s\n", e.message().c_str());
    return 1;
}
