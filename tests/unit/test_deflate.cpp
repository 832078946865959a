// deflate.h: bands deflated by libdeflate on their own, made non-final and
// byte-aligned, concatenate into one raw DEFLATE stream that zlib inflates
// back to the whole input, at every level and for every kind of block
// (stored at level 0 and for noise, fixed Huffman for tiny bands, dynamic
// for the rest), whatever bit a band's last block ends on.
#include "texkit/io/deflate.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace {

using Bytes = std::vector<unsigned char>;

// Inflates a raw DEFLATE stream whole; fails the test when zlib refuses it
// or it does not end exactly at its last byte.
Bytes inflate_raw(const Bytes& z, size_t expect) {
    Bytes out(expect + 16);
    z_stream s{};
    EXPECT_EQ(inflateInit2(&s, -15), Z_OK);
    s.next_in = const_cast<unsigned char*>(z.data());
    s.avail_in = uInt(z.size());
    s.next_out = out.data();
    s.avail_out = uInt(out.size());
    const int rc = inflate(&s, Z_FINISH);
    EXPECT_EQ(rc, Z_STREAM_END) << (s.msg ? s.msg : "");
    EXPECT_EQ(s.avail_in, 0u) << "bytes after the stream's end";
    out.resize(s.total_out);
    inflateEnd(&s);
    return out;
}

// Text-like bytes (compressible), noise (stored blocks) or one byte repeated.
Bytes sample(size_t n, int kind, uint32_t seed) {
    std::mt19937 rng(seed);
    Bytes b(n);
    for (size_t i = 0; i < n; ++i) {
        if (kind == 0)
            b[i] = (unsigned char)("the quick brown fox "[(i * 7 + rng() % 3) % 20]);
        else if (kind == 1)
            b[i] = (unsigned char)rng();
        else
            b[i] = 42;
    }
    return b;
}

// The input cut into bands of the given sizes (the last takes the rest),
// each deflated on its own, the last one final.
Bytes banded(const Bytes& in, const std::vector<size_t>& sizes, int level) {
    Bytes z;
    size_t at = 0;
    for (size_t k = 0; at < in.size(); ++k) {
        const size_t n = k < sizes.size() ? std::min(sizes[k], in.size() - at) : in.size() - at;
        texkit::deflate_band(in.data() + at, n, level, at + n == in.size(), z);
        at += n;
    }
    return z;
}

}  // namespace

TEST(Deflate, BandsMakeOneStreamAtEveryLevel) {
    for (int level : {0, 1, 3, 6, 7, 9, 12})
        for (int kind : {0, 1, 2}) {
            const Bytes in = sample(700000, kind, uint32_t(level * 10 + kind));
            const Bytes z = banded(in, {1, 2, 100, 65535, 65536, 300000, 5}, level);
            EXPECT_EQ(inflate_raw(z, in.size()), in) << "level " << level << ", kind " << kind;
        }
}

TEST(Deflate, EveryEndingBitOfABand) {
    // Small bands of different lengths end their last block on different
    // bits; each must be followed correctly by the next band.
    const Bytes in = sample(5000, 0, 7);
    for (size_t first = 1; first <= 64; ++first) {
        const Bytes z = banded(in, {first, 17, first + 3}, 6);
        ASSERT_EQ(inflate_raw(z, in.size()), in) << "first band " << first << " bytes";
    }
}

TEST(Deflate, AFinalBandIsLibdeflatesOwnStream) {
    const Bytes in = sample(10000, 0, 3);
    Bytes z;
    texkit::deflate_band(in.data(), in.size(), 6, true, z);
    EXPECT_EQ(inflate_raw(z, in.size()), in);
    Bytes nonfinal;
    texkit::deflate_band(in.data(), in.size(), 6, false, nonfinal);
    // The same blocks, then an empty stored block: its header's three bits
    // (in the last byte, or one byte more), LEN and NLEN.
    EXPECT_GE(nonfinal.size(), z.size() + 4);
    EXPECT_LE(nonfinal.size(), z.size() + 5);
    EXPECT_EQ(Bytes(nonfinal.end() - 4, nonfinal.end()), (Bytes{0, 0, 0xff, 0xff}));
}

TEST(Deflate, LevelOutsideLibdeflatesScaleIsAnError) {
    const Bytes in(10, 1);
    Bytes z;
    EXPECT_THROW(texkit::deflate_band(in.data(), in.size(), 13, true, z), std::runtime_error);
    EXPECT_EQ(texkit::thread_deflater(-1), nullptr);
    EXPECT_NE(texkit::thread_deflater(6), nullptr);
}
