// TIFF decoding: texkit's reader (tiffread.h, libtiff on texkit's threads)
// against OpenImageIO's, in one process: every MIP level of the file read
// as float, the median of N runs each, and whether the pixels agree.
//
//   texkit_bench_tiffdecode FILE.tx [RUNS]
#include "texkit/io/tiffread.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

// Every level as float into out (kept from run to run, so that only the
// first run pays for its pages); the seconds it took.
template <class Open>
double read_all(Open&& open, std::vector<float>& out) {
    size_t at = 0;
    const auto t0 = Clock::now();
    auto in = open();
    if (!in)
        return -1;
    for (int m = 0; in->seek_subimage(0, m); ++m) {
        const int w = in->spec().width, h = in->spec().height, c = in->spec().nchannels;
        const size_t n = size_t(w) * size_t(h) * size_t(c);
        if (out.size() < at + n)
            out.resize(at + n);
        if (!in->read_image(0, m, 0, c, texkit::TypeFloat, out.data() + at))
            return -1;
        at += n;
    }
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s FILE.tx [RUNS]\n", argv[0]);
        return 2;
    }
    const std::string path = argv[1];
    const int runs = argc > 2 ? std::atoi(argv[2]) : 5;
    std::vector<double> ours, theirs;
    std::vector<float> a, b;
    for (int r = 0; r < runs; ++r) {
        ours.push_back(read_all([&] { return texkit::open_tiff_input(path, true); }, a));
        // OpenImageIO's ImageInput has the same calls, with its own TypeDesc.
        struct Oiio {
            std::unique_ptr<OIIO::ImageInput> in;
            bool seek_subimage(int s, int m) { return in->seek_subimage(s, m); }
            const OIIO::ImageSpec& spec() const { return in->spec(); }
            bool read_image(int s, int m, int cb, int ce, texkit::TypeDesc, float* d) {
                return in->read_image(s, m, cb, ce, OIIO::TypeFloat, d);
            }
        };
        theirs.push_back(read_all(
            [&] {
                OIIO::ImageSpec config;
                config.attribute("oiio:UnassociatedAlpha", 1);
                auto in = OIIO::ImageInput::open(path, &config);
                return in ? std::make_unique<Oiio>(Oiio{std::move(in)}) : nullptr;
            },
            b));
    }
    if (ours.front() < 0 || theirs.front() < 0) {
        std::fprintf(stderr, "%s: cannot read (texkit %s, OpenImageIO %s)\n", path.c_str(),
                     ours.front() < 0 ? "fails" : "reads", theirs.front() < 0 ? "fails" : "reads");
        return 1;
    }
    std::printf("%s: %zu values, texkit %.3f s, OpenImageIO %.3f s (median of %d), pixels %s\n", path.c_str(),
                a.size(), median(ours), median(theirs), runs, a == b ? "identical" : "DIFFER");
    return a == b ? 0 : 1;
}
