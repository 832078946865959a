// The bands of a PNG's image data: rows filtered as libpng's default
// heuristic filters them, then deflated by libdeflate into one IDAT chunk a
// band, as part of one zlib stream (pngwrite.h says how).
#include "pngbands.h"

#include "texkit/io/deflate.h"

#include <libdeflate.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace texkit::pngwrite {

namespace {

// ---------------------------------------------------------------- filters

inline unsigned cost(unsigned char v) { return v < 128 ? v : 256u - v; }

inline unsigned char paeth(int a, int b, int c) {
    const int p = a + b - c;
    const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return (unsigned char)((pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c));
}

// The byte that filter T stores for x, from a (left), b (up), c (up-left).
template <int T>
inline unsigned char filtered(int x, int a, int b, int c) {
    if (T == 1)
        return (unsigned char)(x - a);
    if (T == 2)
        return (unsigned char)(x - b);
    if (T == 3)
        return (unsigned char)(x - ((a + b) >> 1));
    if (T == 4)
        return (unsigned char)(x - paeth(a, b, c));
    return (unsigned char)x;
}

// Filters one row with filter type T into dst (n bytes, no type byte);
// prev is the row above (zeros above the first). Returns the heuristic's
// sum, stopping early once it passes limit (the row is then not chosen).
// The limit is checked a block at a time so that the loops vectorise.
template <int T>
size_t apply_filter(const unsigned char* cur, const unsigned char* prev, size_t n, size_t bpp,
                    unsigned char* dst, size_t limit) {
    size_t sum = 0;
    const size_t head = std::min(bpp, n);
    for (size_t i = 0; i < head; ++i) {  // no pixel on the left
        dst[i] = filtered<T>(cur[i], 0, prev[i], 0);
        sum += cost(dst[i]);
    }
    constexpr size_t kBlock = 512;
    for (size_t i0 = head; i0 < n; i0 += kBlock) {
        const size_t i1 = std::min(n, i0 + kBlock);
        unsigned block = 0;
        for (size_t i = i0; i < i1; ++i) {
            dst[i] = filtered<T>(cur[i], cur[i - bpp], prev[i], prev[i - bpp]);
            block += cost(dst[i]);
        }
        sum += block;
        if (sum > limit)
            return sum;
    }
    return sum;
}

using FilterFn = size_t (*)(const unsigned char*, const unsigned char*, size_t, size_t,
                            unsigned char*, size_t);
constexpr FilterFn kFilters[5] = {apply_filter<0>, apply_filter<1>, apply_filter<2>,
                                  apply_filter<3>, apply_filter<4>};

// One row as libpng's default heuristic filters it: out gets the type byte
// and n filtered bytes; try_ is scratch of n bytes.
void filter_row(const unsigned char* cur, const unsigned char* prev, size_t n, size_t bpp,
                unsigned filters, unsigned char* out, Bytes& try_) {
    size_t best = kFilters[0](cur, prev, n, bpp, out + 1, SIZE_MAX);
    out[0] = 0;
    for (int t = 1; t <= 4; ++t) {
        if (!(filters & (1u << t)))
            continue;
        const size_t sum = kFilters[t](cur, prev, n, bpp, try_.data(), best);
        if (sum < best) {
            best = sum;
            out[0] = (unsigned char)t;
            std::memcpy(out + 1, try_.data(), n);
        }
    }
}

unsigned char zlib_flevel(int level) { return level < 2 ? 0 : level < 6 ? 1 : level == 6 ? 2 : 3; }

Bytes zlib_header(int level) {
    unsigned h = (0x78u << 8) | (unsigned(zlib_flevel(level)) << 6);
    h += 31 - h % 31;
    return {(unsigned char)(h >> 8), (unsigned char)h};
}

}  // namespace

unsigned allowed_filters(int width, int height) {
    unsigned f = 0x1f;  // bit t: filter type t
    if (height == 1)
        f &= ~((1u << 2) | (1u << 3) | (1u << 4));
    if (width == 1)
        f &= ~((1u << 1) | (1u << 3) | (1u << 4));
    return f;
}

// Rows [y0, y1) of the image, whose codes (file byte order) start at row
// codes_y0 in codes (which holds row y0 - 1 too, for the filters), filtered
// and deflated into one IDAT chunk.
Band encode_band(const Layout& L, const unsigned char* codes, int codes_y0, int y0, int y1) {
    const size_t stride = L.row_bytes + 1;
    thread_local Bytes filtered, try_, zeros;
    filtered.resize(size_t(y1 - y0) * stride);
    try_.resize(L.row_bytes);
    zeros.assign(L.row_bytes, 0);
    for (int y = y0; y < y1; ++y) {
        const unsigned char* cur = codes + size_t(y - codes_y0) * L.row_bytes;
        const unsigned char* prev = y > 0 ? cur - L.row_bytes : zeros.data();
        filter_row(cur, prev, L.row_bytes, L.bpp, L.filters, filtered.data() + size_t(y - y0) * stride,
                   try_);
    }
    Band b;
    b.length = filtered.size();
    b.adler = libdeflate_adler32(1, filtered.data(), b.length);
    // Room for the worst case at once: no reallocation as the band is deflated.
    b.chunk.reserve(8 + 2 + libdeflate_deflate_compress_bound(nullptr, b.length) + 8);
    b.chunk.resize(8);  // length and type, filled below
    if (y0 == 0) {
        const Bytes h = zlib_header(L.level);
        b.chunk.insert(b.chunk.end(), h.begin(), h.end());
    }
    deflate_band(filtered.data(), b.length, L.level, y1 == L.height, b.chunk);
    std::memcpy(b.chunk.data() + 4, "IDAT", 4);
    b.crc = libdeflate_crc32(0, b.chunk.data() + 4, b.chunk.size() - 4);
    return b;
}

// Closes a chunk whose bytes after the length are all in place: length, CRC.
void seal_chunk(Band& b) {
    const uint32_t n = uint32_t(b.chunk.size() - 8);
    for (int i = 0; i < 4; ++i)
        b.chunk[size_t(i)] = (unsigned char)(n >> (24 - 8 * i));
    put_u32(b.chunk, b.crc);
}

}  // namespace texkit::pngwrite
