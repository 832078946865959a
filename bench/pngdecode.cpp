// PNG decoding: OpenImageIO's reader (libpng) against libspng, to the same
// native codes (8-bit, or 16-bit in host byte order), checked equal.
//   oiio             ImageInput::read_scanlines, 256 rows a call, alpha kept
//                    unassociated (as texkit's SourceCodes reads)
//   spng-image       spng_decode_image, the whole image at once
//   spng-rows        SPNG_DECODE_PROGRESSIVE and spng_decode_row, a row at a time
// Prints the fastest wall time of ROUNDS runs and that run's CPU time.
//   texkit_bench_pngdecode INPUT.png [ROUNDS]
#include <OpenImageIO/imageio.h>
#include <spng.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <vector>

namespace {

using Bytes = std::vector<unsigned char>;

double cpu_seconds() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void time_it(const char* what, int rounds, const std::function<bool()>& f, double* base) {
    double best = 1e30, best_cpu = 0;
    for (int r = 0; r < rounds; ++r) {
        const auto w0 = std::chrono::steady_clock::now();
        const double c0 = cpu_seconds();
        if (!f()) {
            std::printf("%s failed\n", what);
            return;
        }
        const double cpu = cpu_seconds() - c0;
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        if (wall < best)
            best = wall, best_cpu = cpu;
    }
    if (*base == 0)
        *base = best;
    std::printf("%-12s %8.3f s wall %8.3f s cpu  %.3f of oiio\n", what, best, best_cpu, best / *base);
}

bool read_oiio(const char* path, Bytes& out) {
    OIIO::ImageSpec keep;  // PNG's own unassociated codes, as texkit reads them
    keep.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &keep);
    if (!in)
        return false;
    const OIIO::ImageSpec& s = in->spec();
    const size_t row = s.scanline_bytes();
    out.resize(row * size_t(s.height));
    for (int y = 0; y < s.height; y += 256)
        if (!in->read_scanlines(0, 0, y, std::min(s.height, y + 256), 0, 0, s.nchannels, s.format,
                                out.data() + size_t(y) * row))
            return false;
    return true;
}

bool read_spng(const char* path, Bytes& out, bool progressive) {
    FILE* f = std::fopen(path, "rb");
    if (!f)
        return false;
    spng_ctx* ctx = spng_ctx_new(0);
    spng_set_png_file(ctx, f);
    size_t size = 0;
    bool ok = spng_decoded_image_size(ctx, SPNG_FMT_PNG, &size) == 0;
    out.resize(size);
    if (ok && !progressive) {
        ok = spng_decode_image(ctx, out.data(), size, SPNG_FMT_PNG, 0) == 0;
    } else if (ok) {
        spng_ihdr ihdr;
        ok = spng_get_ihdr(ctx, &ihdr) == 0 &&
             spng_decode_image(ctx, nullptr, 0, SPNG_FMT_PNG, SPNG_DECODE_PROGRESSIVE) == 0;
        const size_t row = size / ihdr.height;
        int rc = 0;
        for (uint32_t y = 0; ok && y < ihdr.height && rc == 0; ++y)
            rc = spng_decode_row(ctx, out.data() + y * row, row);
        ok = ok && (rc == 0 || rc == SPNG_EOI);
    }
    spng_ctx_free(ctx);
    std::fclose(f);
    return ok;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: texkit_bench_pngdecode INPUT.png [ROUNDS]\n");
        return 2;
    }
    const int rounds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
    Bytes a, b, c;
    double base = 0;
    std::printf("%s, %d rounds, fastest\n", argv[1], rounds);
    time_it("oiio", rounds, [&] { return read_oiio(argv[1], a); }, &base);
    time_it("spng-image", rounds, [&] { return read_spng(argv[1], b, false); }, &base);
    time_it("spng-rows", rounds, [&] { return read_spng(argv[1], c, true); }, &base);
    if (a != b || a != c) {
        std::printf("the decoded codes differ\n");
        return 1;
    }
    std::printf("all three decode the same %zu bytes\n", a.size());
    return 0;
}
