// The tools' operator new (sys/bigpages.h): a big block is advised for huge
// pages before it is touched, a small one is not.
#include "texkit/sys/bigpages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace {

// The VmFlags of the mapping that holds p (/proc/self/smaps), "" if none.
std::string vm_flags_of(const void* p) {
    std::ifstream smaps("/proc/self/smaps");
    const auto at = std::uintptr_t(p);
    bool inside = false;
    for (std::string line; std::getline(smaps, line);) {
        uintptr_t lo = 0, hi = 0;
        char dash = 0;
        std::istringstream range(line);
        if (line.find("VmFlags:") == 0) {
            if (inside)
                return line;
        } else if (range >> std::hex >> lo >> dash >> hi && dash == '-') {
            inside = lo <= at && at < hi;
        }
    }
    return "";
}

bool advised(const void* p) { return vm_flags_of(p).find(" hg") != std::string::npos; }

TEST(BigPages, BigBlocksAreAdvisedBeforeTheirFirstTouch) {
    if (!texkit::use_big_pages())
        GTEST_SKIP() << "a sanitizer owns operator new in this build";
    auto big = std::make_unique<char[]>(texkit::kBigAllocation);  // (value-initialised: touched after new)
    EXPECT_TRUE(advised(big.get() + texkit::kBigAllocation / 2)) << vm_flags_of(big.get());
    auto small = std::make_unique<char[]>(4096);
    EXPECT_FALSE(advised(small.get())) << vm_flags_of(small.get());
    // Memory from the replacement is ordinary memory to free and reuse.
    big.reset();
    auto again = std::make_unique<char[]>(texkit::kBigAllocation * 2);
    again[texkit::kBigAllocation * 2 - 1] = 1;
    EXPECT_TRUE(advised(again.get()));
}

}  // namespace
