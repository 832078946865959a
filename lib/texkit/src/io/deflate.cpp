#include "texkit/io/deflate.h"

#include <libdeflate.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace texkit {

namespace {

struct DeflaterDeleter {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// Where a raw DEFLATE stream's last block starts and where the stream ends,
// in bits from its first byte (bits fill a byte from its lowest).
struct StreamEnds {
    uint64_t last_header = 0;
    uint64_t end = 0;
};

// Inflates z[0, zn) a block at a time (zlib's Z_BLOCK, as zlib's
// examples/gzjoin.c walks a stream), noting where each block starts, and
// checks that it gives back in[0, n) exactly.
StreamEnds walk_blocks(const unsigned char* z, size_t zn, const unsigned char* in, size_t n) {
    thread_local std::vector<unsigned char> back;
    back.resize(n + 1);  // one byte more: a stream that inflates longer shows
    z_stream s{};
    if (inflateInit2(&s, -15) != Z_OK)
        throw std::runtime_error("zlib: cannot start an inflate stream");
    s.next_in = const_cast<unsigned char*>(z);
    s.avail_in = uInt(zn);
    s.next_out = back.data();
    s.avail_out = uInt(back.size());
    StreamEnds e;
    int rc = Z_OK;
    // At a block boundary (128) fewer than 8 bits are unused; after the last
    // block (64) that is the stream's end, before inflate skips to the byte.
    while ((rc = inflate(&s, Z_BLOCK)) == Z_OK) {
        if (!(s.data_type & 128))
            continue;
        const uint64_t at = 8 * uint64_t(s.total_in) - uint64_t(s.data_type & 7);
        if (s.data_type & 64)
            e.end = at;
        else
            e.last_header = at;
    }
    const bool same = rc == Z_STREAM_END && e.end > 0 && s.total_out == n &&
                      std::memcmp(back.data(), in, n) == 0;
    inflateEnd(&s);
    if (!same)
        throw std::runtime_error("deflate: a band does not inflate back to its bytes");
    return e;
}

}  // namespace

libdeflate_compressor* thread_deflater(int level) {
    if (level < 0 || level > 12)
        return nullptr;
    thread_local std::unique_ptr<libdeflate_compressor, DeflaterDeleter> made[13];
    if (!made[level])
        made[level].reset(libdeflate_alloc_compressor(level));
    return made[level].get();
}

void deflate_band(const unsigned char* in, size_t n, int level, bool final,
                  std::vector<unsigned char>& out) {
    libdeflate_compressor* c = thread_deflater(level);
    if (!c)
        throw std::runtime_error("libdeflate: cannot make a compressor at level " +
                                 std::to_string(level));
    const size_t start = out.size();
    out.resize(start + libdeflate_deflate_compress_bound(c, n));
    const size_t zn = libdeflate_deflate_compress(c, in, n, out.data() + start, out.size() - start);
    if (zn == 0)
        throw std::runtime_error("libdeflate: compression failed");
    out.resize(start + zn);
    if (final)
        return;
    unsigned char* z = out.data() + start;
    const StreamEnds e = walk_blocks(z, zn, in, n);
    if ((e.end + 7) / 8 != zn)
        throw std::runtime_error("deflate: a band's stream does not end at its last byte");
    z[e.last_header / 8] &= (unsigned char)~(1u << (e.last_header % 8));  // BFINAL off
    if (e.end % 8)
        z[e.end / 8] &= (unsigned char)((1u << (e.end % 8)) - 1);  // padding bits zero
    // An empty stored block: its header (BFINAL 0, BTYPE 00: three zero
    // bits), then zeros to the byte boundary, LEN 0 and NLEN 0xffff.
    out.resize(start + (e.end + 3 + 7) / 8, 0);
    const unsigned char stored[4] = {0x00, 0x00, 0xff, 0xff};
    out.insert(out.end(), stored, stored + 4);
}

}  // namespace texkit
