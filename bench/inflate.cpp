// The PNG decoder's serial part (issue 20): the IDAT stream of a PNG
// inflated by zlib (what libspng uses) and by Intel ISA-L's igzip
// (isal_inflate, ISAL_ZLIB: the zlib wrapper and adler32 checked), to the
// same bytes. Prints each round's wall time.
//   texkit_bench_inflate INPUT.png [ROUNDS]
#include <isa-l/igzip_lib.h>
#include <zlib.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

// The concatenated IDAT data and the size of the filtered scanlines.
std::string idat_stream(const std::string& png, size_t& raw) {
    std::string z;
    auto u32 = [&](size_t p) {
        return uint32_t(uint8_t(png[p])) << 24 | uint32_t(uint8_t(png[p + 1])) << 16 |
               uint32_t(uint8_t(png[p + 2])) << 8 | uint32_t(uint8_t(png[p + 3]));
    };
    const uint32_t w = u32(16), h = u32(20);
    const int depth = uint8_t(png[24]), type = uint8_t(png[25]);
    const int channels = type == 6 ? 4 : type == 2 ? 3 : type == 4 ? 2 : 1;
    raw = size_t(h) * (1 + size_t(w) * size_t(channels) * size_t(depth / 8));
    for (size_t p = 8; p + 12 <= png.size();) {
        const uint32_t len = u32(p);
        if (!std::memcmp(&png[p + 4], "IDAT", 4))
            z.append(png, p + 8, len);
        p += 12 + size_t(len);
    }
    return z;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: texkit_bench_inflate INPUT.png [ROUNDS]\n");
        return 2;
    }
    std::ifstream f(argv[1], std::ios::binary);
    const std::string png((std::istreambuf_iterator<char>(f)), {});
    size_t raw = 0;
    const std::string z = idat_stream(png, raw);
    std::vector<unsigned char> a(raw + 64), b(raw + 64);
    for (int r = 0, rounds = argc > 2 ? std::atoi(argv[2]) : 3; r < rounds; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        uLongf n = uLongf(a.size());
        const int zrc = uncompress(a.data(), &n, reinterpret_cast<const Bytef*>(z.data()), uLong(z.size()));
        const double tz = seconds_since(t0);
        t0 = std::chrono::steady_clock::now();
        inflate_state s;
        isal_inflate_init(&s);
        s.next_in = reinterpret_cast<uint8_t*>(const_cast<char*>(z.data()));
        s.avail_in = uint32_t(z.size());
        s.next_out = b.data();
        s.avail_out = uint32_t(b.size());
        s.crc_flag = ISAL_ZLIB;
        const int irc = isal_inflate(&s);
        const double ti = seconds_since(t0);
        const bool same = zrc == Z_OK && irc == ISAL_DECOMP_OK && n == s.total_out && n == raw &&
                          std::memcmp(a.data(), b.data(), n) == 0;
        std::printf("%zu bytes: zlib %.3f s, isa-l %.3f s (%.2fx), %s\n", raw, tz, ti, tz / ti,
                    same ? "same bytes" : "DIFFERENT");
        if (!same)
            return 1;
    }
    return 0;
}
