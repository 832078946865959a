// OpenEXR decoding: OpenImageIO's reader (OpenEXR's C++ library, its own
// threads) against texkit's (exrread.h: the C core's chunks on texkit's
// threads), the whole image read as float, checked equal. Prints the median
// wall time of ROUNDS runs, and its CPU time.
//   texkit_bench_exrdecode INPUT.exr [ROUNDS [oiio|texkit]]   (one reader alone: for a profile)
//   texkit_bench_exrdecode --make OUTPUT.exr W H   (half RGBA, zip, noise)
#include "texkit/io/codecs.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace {

double cpu_seconds() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The median of rounds runs of f (wall, and the CPU of that run).
void time_it(const char* what, int rounds, const std::function<bool()>& f, double* base) {
    std::vector<std::pair<double, double>> runs;
    for (int r = 0; r < rounds; ++r) {
        const auto w0 = std::chrono::steady_clock::now();
        const double c0 = cpu_seconds();
        if (!f()) {
            std::printf("%s failed\n", what);
            return;
        }
        const double cpu = cpu_seconds() - c0;
        runs.emplace_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count(), cpu);
    }
    std::sort(runs.begin(), runs.end());
    const auto [wall, cpu] = runs[runs.size() / 2];
    if (*base == 0)
        *base = wall;
    std::printf("%-8s median %7.3f s wall %7.3f s cpu  %.3f of oiio\n", what, wall, cpu, wall / *base);
}

bool read_oiio(const char* path, std::vector<float>& out) {
    auto in = OIIO::ImageInput::open(path);
    if (!in)
        return false;
    out.resize(in->spec().image_pixels() * size_t(in->spec().nchannels));
    return in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeFloat, out.data());
}

bool read_texkit(const char* path, std::vector<float>& out) {
    auto in = texkit::open_image_input(path, false);
    out.resize(in->spec().image_pixels() * size_t(in->spec().nchannels));
    return std::strcmp(in->format_name(), "openexr") == 0 &&
           in->read_image(0, 0, 0, in->spec().nchannels, texkit::TypeFloat, out.data());
}

int make(const char* path, int w, int h) {
    OIIO::ImageSpec spec(w, h, 4, OIIO::TypeHalf);
    spec.attribute("compression", "zip");
    std::vector<float> px(size_t(w) * size_t(h) * 4);
    std::mt19937 rng(1);
    for (size_t i = 0; i < px.size(); ++i)  // a smooth ramp with noise, as a photo compresses
        px[i] = float(i % (size_t(w) * 4)) / float(w * 4) + float(rng() % 256) / 2048.0f;
    auto out = OIIO::ImageOutput::create(path);
    return out && out->open(path, spec) && out->write_image(OIIO::TypeFloat, px.data()) && out->close() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 5 && std::strcmp(argv[1], "--make") == 0)
        return make(argv[2], std::atoi(argv[3]), std::atoi(argv[4]));
    if (argc < 2) {
        std::fprintf(stderr, "usage: texkit_bench_exrdecode INPUT.exr [ROUNDS]\n");
        return 2;
    }
    const int rounds = argc > 2 ? std::atoi(argv[2]) : 5;
    const std::string only = argc > 3 ? argv[3] : "";
    std::vector<float> a, b;
    double base = 0;
    if (only != "texkit")
        time_it("oiio", rounds, [&] { return read_oiio(argv[1], a); }, &base);
    if (only != "oiio")
        time_it("texkit", rounds, [&] { return read_texkit(argv[1], b); }, &base);
    if (!only.empty())
        return 0;
    const bool same = a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
    std::printf("same floats: %s\n", same ? "yes" : "NO");
    return same ? 0 : 1;
}
