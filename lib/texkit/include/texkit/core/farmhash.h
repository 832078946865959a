// Google's FarmHash Fingerprint64 (farmhashna::Hash64): the hash that
// OpenImageIO's farmhash::Fingerprint64 computes, with the same values, so
// that the source hashes recorded in existing assets stay valid for -u.
// Ported from farmhash.cc (MIT licence, Copyright (c) 2014 Google, Inc.);
// test_farmhash checks it against OpenImageIO's on every length to 1 KiB.
#pragma once

#include <cstddef>
#include <cstdint>

namespace texkit {

uint64_t fingerprint64(const void* data, size_t len);

}  // namespace texkit
