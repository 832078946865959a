#include "pngfast.h"

#include "texkit/core/error.h"

#include <isa-l/igzip_lib.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace texkit {

namespace {

uint32_t be32(const unsigned char* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// ISA-L's inflate runs AVX-512 code and may return with the vector
// registers' upper halves dirty, which makes every later SSE instruction of
// the thread pay a transition (BC4's SSE2 search ran at half speed after a
// PNG was read): vzeroupper, where the CPU has it.
void clean_upper_state() {
#if defined(__x86_64__) && defined(__GNUC__)
    static const bool avx = __builtin_cpu_supports("avx");
    if (avx)
        __asm__ volatile("vzeroupper" ::: "memory");
#endif
}

int paeth(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

}  // namespace

struct PngFastRows::Impl {
    static constexpr size_t kWindow = size_t(1) << 15;
    std::string path;
    std::FILE* file = nullptr;
    size_t row_bytes = 0;   // a scanline without its filter byte
    int bpp = 1;            // bytes a pixel, for the filters
    bool swap16 = false;    // 16-bit samples to host order
    int rows_left = 0;
    // The chunks: the one being read, and how much of its data is left.
    uint32_t chunk_left = 0;
    uLong crc = 0;
    bool in_idat = false, idat_done = false;
    std::vector<unsigned char> in;  // compressed bytes
    // The inflated scanlines (filter byte + row each), and where the next is.
    std::vector<unsigned char> raw;
    size_t raw_pos = 0, raw_end = 0;
    std::vector<unsigned char> prior, row;
    inflate_state z;

    ~Impl() {
        if (file)
            std::fclose(file);
    }
    [[noreturn]] void fail(const std::string& what) const { throw Error(path, "truncated or corrupt: " + what); }

    void read_exact(void* dst, size_t n) {
        if (std::fread(dst, 1, n, file) != n)
            fail("the file ends inside a chunk");
    }
    // The next chunk's header; its type's bytes are the CRC's first.
    void next_chunk(unsigned char type[4]) {
        unsigned char h[8];
        read_exact(h, 8);
        chunk_left = be32(h);
        if (chunk_left > 0x7fffffffu)
            fail("a chunk longer than 2^31 - 1 bytes");
        std::memcpy(type, h + 4, 4);
        crc = crc32(0L, h + 4, 4);
    }
    void check_crc() {
        unsigned char c[4];
        read_exact(c, 4);
        if (be32(c) != uint32_t(crc))
            fail("a chunk's CRC does not match");
    }
    // Skips to the first IDAT (the chunks before it are libspng's to read).
    void to_first_idat() {
        unsigned char sig[8];
        read_exact(sig, 8);
        for (;;) {
            unsigned char type[4];
            next_chunk(type);
            if (!std::memcmp(type, "IDAT", 4)) {
                in_idat = true;
                return;
            }
            if (!std::memcmp(type, "IEND", 4))
                fail("no image data");
            if (std::fseek(file, long(chunk_left) + 4, SEEK_CUR) != 0)
                fail("the file ends inside a chunk");
        }
    }
    // More compressed bytes from the IDAT chunks; false at their end.
    bool refill() {
        while (in_idat && chunk_left == 0) {
            check_crc();
            unsigned char type[4];
            next_chunk(type);
            in_idat = !std::memcmp(type, "IDAT", 4);
            if (!in_idat) {
                idat_done = true;
                after_idat(type);
                return false;
            }
        }
        if (!in_idat)
            return false;
        const size_t n = std::min<size_t>(chunk_left, size_t(1) << 18);
        in.resize(n);
        read_exact(in.data(), n);
        crc = crc32(crc, in.data(), uInt(n));
        chunk_left -= uint32_t(n);
        z.next_in = in.data();
        z.avail_in = uint32_t(n);
        return true;
    }
    // The chunks after the image data, to IEND: their CRCs.
    void after_idat(unsigned char type[4]) {
        std::vector<unsigned char> data;
        for (;;) {
            data.resize(chunk_left);
            if (chunk_left) {  // (crc32 of a null buffer is its initial value, not the crc)
                read_exact(data.data(), chunk_left);
                crc = crc32(crc, data.data(), uInt(chunk_left));
            }
            chunk_left = 0;
            check_crc();
            if (!std::memcmp(type, "IEND", 4))
                return;
            if (!std::memcmp(type, "IDAT", 4))
                fail("image data after other chunks");
            next_chunk(type);
        }
    }
    // Inflates into raw until it is full or the stream ends. ISA-L looks
    // back into the output it wrote (deflate's 32 KiB window), so what was
    // inflated is moved down with its last 32 KiB, never less.
    void inflate_more() {
        const size_t from = std::min(raw_pos, raw_end > kWindow ? raw_end - kWindow : size_t(0));
        std::memmove(raw.data(), raw.data() + from, raw_end - from);
        raw_end -= from, raw_pos -= from;
        while (raw_end < raw.size() && z.block_state != ISAL_BLOCK_FINISH) {
            // (With no input left, ISA-L may still hold inflated bytes that
            // did not fit the last time: the stream has ended only when a
            // call with room gives nothing.)
            const bool input = z.avail_in != 0 || refill();
            const size_t before = raw_end;
            z.next_out = raw.data() + raw_end;
            z.avail_out = uint32_t(raw.size() - raw_end);
            const int rc = isal_inflate(&z);
            clean_upper_state();
            if (rc < 0 || rc == ISAL_NEED_DICT)
                fail(rc == ISAL_INCORRECT_CHECKSUM ? "the image data's adler32 does not match"
                                                    : "the image data is not a valid zlib stream");
            raw_end = size_t(z.next_out - raw.data());
            if (!input && raw_end == before && z.block_state != ISAL_BLOCK_FINISH)
                fail("the image data ends before its last row");
        }
    }
    void unfilter(const unsigned char* src, int filter) {
        if (filter < 0 || filter > 4)
            fail("a scanline has filter type " + std::to_string(filter));
        switch (bpp) {  // (a constant pixel size lets the compiler keep a pixel in registers)
        case 1: return unfilter_row<1>(src, filter);
        case 2: return unfilter_row<2>(src, filter);
        case 3: return unfilter_row<3>(src, filter);
        case 4: return unfilter_row<4>(src, filter);
        case 6: return unfilter_row<6>(src, filter);
        case 8: return unfilter_row<8>(src, filter);
        default: return unfilter_row<0>(src, filter);
        }
    }
    // PNG's five filters undone on one row; B is bpp, or 0 for any.
    template <int B>
    void unfilter_row(const unsigned char* src, int filter) {
        unsigned char* r = row.data();
        const unsigned char* p = prior.data();
        const size_t n = row_bytes, b = B ? size_t(B) : size_t(bpp);
        switch (filter) {
        case 0: std::memcpy(r, src, n); break;
        case 1:
            std::memcpy(r, src, std::min(b, n));
            for (size_t i = b; i < n; ++i)
                r[i] = uint8_t(src[i] + r[i - b]);
            break;
        case 2:
            for (size_t i = 0; i < n; ++i)
                r[i] = uint8_t(src[i] + p[i]);
            break;
        case 3:
            for (size_t i = 0; i < std::min(b, n); ++i)
                r[i] = uint8_t(src[i] + p[i] / 2);
            for (size_t i = b; i < n; ++i)
                r[i] = uint8_t(src[i] + (r[i - b] + p[i]) / 2);
            break;
        default:
            for (size_t i = 0; i < std::min(b, n); ++i)
                r[i] = uint8_t(src[i] + p[i]);
            for (size_t i = b; i < n; ++i)
                r[i] = uint8_t(src[i] + paeth(r[i - b], p[i], p[i - b]));
            break;
        }
    }
};

bool PngFastRows::takes(const PngHeader& h) {
    return !h.interlaced && !h.has_trns && (h.bit_depth == 8 || h.bit_depth == 16) &&
           (h.color_type == 0 || h.color_type == 2 || h.color_type == 4 || h.color_type == 6);
}

PngFastRows::PngFastRows(const std::string& path, int width, int height, int channels, int bit_depth)
    : impl_(new Impl) {
    Impl& m = *impl_;
    m.path = path;
    m.file = std::fopen(path.c_str(), "rb");
    if (!m.file)
        throw Error(path, std::string("cannot open: ") + std::strerror(errno));
    m.bpp = channels * bit_depth / 8;
    m.row_bytes = size_t(width) * size_t(m.bpp);
    m.swap16 = bit_depth == 16;
    m.rows_left = height;
    m.prior.assign(m.row_bytes, 0);
    m.row.resize(m.row_bytes);
    // (Rows enough for a quarter MiB at a time: ISA-L is quickest with room.)
    m.raw.resize(Impl::kWindow + (m.row_bytes + 1) * std::max<size_t>(2, (size_t(1) << 18) / (m.row_bytes + 1)));
    isal_inflate_init(&m.z);
    m.z.crc_flag = ISAL_ZLIB;
    m.to_first_idat();
}

PngFastRows::~PngFastRows() = default;

void PngFastRows::read_row(unsigned char* out) {
    Impl& m = *impl_;
    if (m.rows_left <= 0)
        m.fail("a row past the last");
    if (m.raw_end - m.raw_pos < m.row_bytes + 1)
        m.inflate_more();
    if (m.raw_end - m.raw_pos < m.row_bytes + 1)
        m.fail("the image data ends before its last row");
    const unsigned char* src = m.raw.data() + m.raw_pos;
    m.unfilter(src + 1, src[0]);
    m.raw_pos += m.row_bytes + 1;
    --m.rows_left;
    std::swap(m.prior, m.row);  // (prior is now this row)
    const unsigned char* r = m.prior.data();
    if (!m.swap16) {
        std::memcpy(out, r, m.row_bytes);
        return;
    }
    for (size_t i = 0; i + 1 < m.row_bytes; i += 2) {
        const uint16_t v = uint16_t(r[i] << 8 | r[i + 1]);
        std::memcpy(out + i, &v, 2);
    }
}

void PngFastRows::finish() {
    Impl& m = *impl_;
    // The stream's end: ISA-L checks the adler32 there (bytes past the
    // rows, which libspng ignores, are read and dropped).
    while (m.z.block_state != ISAL_BLOCK_FINISH) {
        m.raw_pos = m.raw_end;
        m.inflate_more();
    }
    if (!m.idat_done) {
        // The rest of the last IDAT, then the chunks to IEND.
        while (m.refill())
            m.z.avail_in = 0;
    }
}

}  // namespace texkit
