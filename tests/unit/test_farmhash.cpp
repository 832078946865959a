// texkit's Fingerprint64 against OpenImageIO's, the values assets record.
#include "texkit/core/farmhash.h"

#include <OpenImageIO/hash.h>
#include <gtest/gtest.h>

#include <random>
#include <vector>

TEST(Farmhash, EqualsOpenImageIOsFingerprint64AtEveryLength) {
    std::mt19937_64 rng(20);
    std::vector<char> bytes(4096 + 7);
    for (char& c : bytes)
        c = char(rng());
    for (size_t len = 0; len <= 1024; ++len)
        for (size_t off : {size_t(0), size_t(3)})
            ASSERT_EQ(texkit::fingerprint64(bytes.data() + off, len),
                      OIIO::farmhash::Fingerprint64(bytes.data() + off, len))
                << "length " << len << " offset " << off;
    for (size_t len : {size_t(4095), size_t(4096), size_t(4097)})
        ASSERT_EQ(texkit::fingerprint64(bytes.data(), len), OIIO::farmhash::Fingerprint64(bytes.data(), len));
}
