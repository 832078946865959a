// Makes a big RGBA 8-bit PNG for the memory benchmark, a row at a time (so
// a 32768^2 image needs no 16 GiB float buffer, as oiiotool's would): a
// colour gradient with an alpha ramp, plus hashed noise of +-12 codes.
//   texkit_bench_makebig SIZE OUTPUT.png
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {
uint32_t hash(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352d;
    x ^= x >> 15;
    x *= 0x846ca68b;
    return x ^ (x >> 16);
}
}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: texkit_bench_makebig SIZE OUTPUT.png\n");
        return 2;
    }
    const int n = std::atoi(argv[1]);
    OIIO::ImageSpec spec(n, n, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    spec.attribute("png:compressionLevel", 1);  // the input's encoding is not what is measured
    auto out = OIIO::ImageOutput::create(argv[2]);
    if (!out || !out->open(argv[2], spec)) {
        std::fprintf(stderr, "texkit_bench_makebig: cannot write %s\n", argv[2]);
        return 1;
    }
    std::vector<uint8_t> row(size_t(n) * 4);
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            const uint32_t h = hash(uint32_t(y) * 65537u + uint32_t(x));
            const int g[4] = {255 * x / n, 255 * y / n, 255 - 255 * x / n, 128 + 127 * y / n};
            for (int c = 0; c < 4; ++c) {
                const int v = g[c] + int((h >> (8 * c)) % 25) - 12;
                row[size_t(x) * 4 + c] = uint8_t(v < 0 ? 0 : v > 255 ? 255 : v);
            }
        }
        if (!out->write_scanline(y, 0, OIIO::TypeDesc::UINT8, row.data()))
            return 1;
    }
    return out->close() ? 0 : 1;
}
