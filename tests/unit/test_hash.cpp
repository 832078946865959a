// core/hash.h: the hashes provenance records.
#include "helpers.h"
#include "texkit/core/hash.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace texkit;

TEST(Provenance, PixelHashSeesOneValueChange) {
    Image a = texkit_test::noise_image(300, 200, 4);
    Image b = a;
    EXPECT_EQ(hash_pixels(a), hash_pixels(b));
    b.pixels[12345] = std::nextafter(b.pixels[12345], 2.0f);
    EXPECT_NE(hash_pixels(a), hash_pixels(b));
    Image c(1, 2, 1), d(2, 1, 1);  // same values, other layout
    EXPECT_NE(hash_pixels(c), hash_pixels(d));
    EXPECT_EQ(hash_pixels(a).size(), 16u);
}

TEST(Hash, BytesAreThreadProofAndSeeTheirLayout) {
    // Past one 4 MiB chunk, so that the parts are hashed apart and combined.
    std::vector<unsigned char> big((size_t(9) << 20) + 17);
    for (size_t i = 0; i < big.size(); ++i)
        big[i] = static_cast<unsigned char>((i * 2654435761u) >> 13);
    const std::string h = hash_bytes(big.data(), big.size(), "layout");
    EXPECT_EQ(h.size(), kHashDigits);
    EXPECT_EQ(h, hash_bytes(big.data(), big.size(), "layout"));
    EXPECT_NE(h, hash_bytes(big.data(), big.size(), "another layout"));
    big[(size_t(5) << 20) + 3] ^= 1;  // one bit in the second chunk
    EXPECT_NE(h, hash_bytes(big.data(), big.size(), "layout"));
}

TEST(Hash, FilesHashTheirBytesAndTheirNames) {
    const std::string dir = texkit_test::scratch("hash_files");
    std::ofstream(dir + "/a") << "same bytes";
    std::ofstream(dir + "/b") << "same bytes";
    EXPECT_EQ(hash_file(dir + "/a"), hash_file(dir + "/b"));
    EXPECT_EQ(hash_file(dir + "/a"), hash_bytes("same bytes", 10, "file"));
    EXPECT_NE(hash_files({dir + "/a"}), hash_files({dir + "/b"}));  // the names count
    EXPECT_NE(hash_files({dir + "/a", dir + "/b"}), hash_files({dir + "/b", dir + "/a"}));
    EXPECT_THROW(hash_file(dir + "/missing"), Error);
    EXPECT_NE(hash_string("a"), hash_string("b"));
}
