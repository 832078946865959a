// The floor of a PNG-writing tool: encoding alone, no filtering of the image
// and no colour work. Decodes INPUT (an 8- or 16-bit PNG) to its codes, then
// encodes them ROUNDS times each way and prints the fastest wall time, the
// CPU time of that run and the size:
//   oiio       OpenImageIO's PNG writer (libpng, zlib level 6)
//   texkit tN  texkit's parallel encoder (pngwrite.h) on N threads
// and, on the filtered stream of texkit's file (inflated back), what the
// deflate step alone costs when each band of the stream is compressed
//   zlib-dict      with zlib level 6 and the previous 32 KiB as dictionary
//                  (what pngwrite.cpp did until session 8)
//   libdeflate     with libdeflate level 6 and no dictionary (what
//                  pngwrite.cpp does, without deflate_band's block walk)
//   libdeflate-1   with libdeflate level 6, the whole stream as one band
// The band studies run on one thread.
//   texkit_bench_pngfloor INPUT.png SCRATCH_FOLDER [ROUNDS]
#include "texkit/io/oiioconvert.h"
#include "texkit/io/pngwrite.h"

#include <OpenImageIO/imageio.h>
#include <libdeflate.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace {

using Bytes = std::vector<unsigned char>;

double cpu_seconds() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Timing {
    double wall = 1e30, cpu = 0;
    size_t bytes = 0;
};

// Runs f rounds times; keeps the fastest wall time and that run's CPU time.
Timing time_it(int rounds, const std::function<size_t()>& f) {
    Timing best;
    for (int r = 0; r < rounds; ++r) {
        const auto w0 = std::chrono::steady_clock::now();
        const double c0 = cpu_seconds();
        const size_t n = f();
        const double cpu = cpu_seconds() - c0;
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        if (wall < best.wall)
            best = {wall, cpu, n};
    }
    return best;
}

void report(const char* what, const Timing& t, size_t reference) {
    std::printf("%-16s %8.3f s wall %8.3f s cpu %12zu bytes (%.4f of oiio)\n", what, t.wall, t.cpu,
                t.bytes, reference ? double(t.bytes) / double(reference) : 1.0);
}

size_t file_size(const std::string& path) {
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    return size_t(f.tellg());
}

// The concatenated IDAT data of a PNG file, inflated.
Bytes filtered_stream(const std::string& path, size_t expected) {
    std::ifstream f(path, std::ios::binary);
    const Bytes b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    Bytes z;
    for (size_t p = 8; p + 12 <= b.size();) {
        const size_t n = size_t(b[p]) << 24 | size_t(b[p + 1]) << 16 | size_t(b[p + 2]) << 8 | b[p + 3];
        if (std::equal(b.begin() + long(p) + 4, b.begin() + long(p) + 8, "IDAT"))
            z.insert(z.end(), b.begin() + long(p) + 8, b.begin() + long(p + 8 + n));
        p += 12 + n;
    }
    Bytes out(expected);
    uLongf len = uLongf(expected);
    uncompress(out.data(), &len, z.data(), uLong(z.size()));
    out.resize(len);
    return out;
}

size_t zlib_bands(const Bytes& s, size_t band) {
    size_t total = 2 + 4;  // zlib header and adler32
    Bytes out;
    for (size_t at = 0; at < s.size(); at += band) {
        const size_t n = std::min(band, s.size() - at);
        z_stream z{};
        deflateInit2(&z, 6, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY);
        const size_t dict = std::min<size_t>(at, 32768);
        if (dict)
            deflateSetDictionary(&z, s.data() + at - dict, uInt(dict));
        out.resize(deflateBound(&z, uLong(n)) + 64);
        z.next_in = const_cast<unsigned char*>(s.data() + at);
        z.avail_in = uInt(n);
        z.next_out = out.data();
        z.avail_out = uInt(out.size());
        deflate(&z, at + n == s.size() ? Z_FINISH : Z_SYNC_FLUSH);
        total += z.total_out;
        deflateEnd(&z);
    }
    return total;
}

size_t libdeflate_bands(const Bytes& s, size_t band) {
    libdeflate_compressor* c = libdeflate_alloc_compressor(6);
    size_t total = 2 + 4;
    Bytes out(libdeflate_deflate_compress_bound(c, band));
    for (size_t at = 0; at < s.size(); at += band) {
        const size_t n = std::min(band, s.size() - at);
        total += libdeflate_deflate_compress(c, s.data() + at, n, out.data(), out.size());
    }
    libdeflate_free_compressor(c);
    return total;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: texkit_bench_pngfloor INPUT.png SCRATCH_FOLDER [ROUNDS]\n");
        return 2;
    }
    const std::string dir = argv[2];
    const int rounds = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
    auto in = OIIO::ImageInput::open(argv[1]);
    if (!in) {
        std::fprintf(stderr, "texkit_bench_pngfloor: %s\n", OIIO::geterror().c_str());
        return 1;
    }
    OIIO::ImageSpec spec(in->spec().width, in->spec().height, in->spec().nchannels, in->spec().format);
    Bytes codes(spec.image_bytes());
    if (!in->read_image(0, 0, 0, spec.nchannels, spec.format, codes.data()))
        return 1;
    in.reset();
    std::printf("%dx%d, %d channels of %s, %d rounds, fastest\n", spec.width, spec.height,
                spec.nchannels, spec.format.c_str(), rounds);
    const std::string oiio_path = dir + "/floor_oiio.png", ours = dir + "/floor_texkit.png";
    const Timing oiio = time_it(rounds, [&] {
        auto out = OIIO::ImageOutput::create(oiio_path);
        out->open(oiio_path, spec);
        out->write_image(spec.format, codes.data());
        out->close();
        return file_size(oiio_path);
    });
    report("oiio", oiio, oiio.bytes);
    for (int threads : {1, 2}) {
        texkit::PngWriteOptions opts;
        opts.threads = threads;
        const Timing t = time_it(rounds, [&] {
            texkit::write_png(ours, ours, texkit::from_oiio(spec), codes.data(), opts);
            return file_size(ours);
        });
        report(threads == 1 ? "texkit t1" : "texkit t2", t, oiio.bytes);
    }
    const Bytes s = filtered_stream(ours, spec.image_bytes() + size_t(spec.height));
    const size_t band = size_t(texkit::default_png_band_rows(spec.width, spec.nchannels, texkit::from_oiio(spec.format))) *
                        (spec.scanline_bytes() + 1);
    std::printf("deflate alone, bands of %zu bytes, one thread:\n", band);
    report("zlib-dict", time_it(rounds, [&] { return zlib_bands(s, band); }), oiio.bytes);
    report("libdeflate", time_it(rounds, [&] { return libdeflate_bands(s, band); }), oiio.bytes);
    report("libdeflate-1", time_it(rounds, [&] { return libdeflate_bands(s, s.size()); }), oiio.bytes);
    return 0;
}
