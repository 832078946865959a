// Little-endian bytes for the GPU containers (ktx2.cpp, dds.cpp).
#pragma once

#include "texkit/core/error.h"
#include "texkit/gpu/blockformat.h"
#include "texkit/io/gputexture.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace texkit::gpubytes {

inline void put32(std::vector<uint8_t>& b, uint32_t v) {
    for (int i = 0; i < 4; ++i)
        b.push_back(uint8_t(v >> (8 * i)));
}
inline void put64(std::vector<uint8_t>& b, uint64_t v) {
    for (int i = 0; i < 8; ++i)
        b.push_back(uint8_t(v >> (8 * i)));
}
inline void pad_to(std::vector<uint8_t>& b, size_t alignment) {
    while (b.size() % alignment)
        b.push_back(0);
}

// Reads a file's bytes, bounds-checked, naming the file in errors.
class Reader {
public:
    Reader(std::string path, std::vector<uint8_t> bytes) : path_(std::move(path)), bytes_(std::move(bytes)) {}
    const std::string& path() const { return path_; }
    size_t size() const { return bytes_.size(); }
    const uint8_t* at(uint64_t offset, uint64_t length, const char* what) const {
        if (offset > bytes_.size() || length > bytes_.size() - offset)
            throw Error(path_, std::string("is cut short: its ") + what + " runs past the end of the file");
        return bytes_.data() + offset;
    }
    uint32_t u32(uint64_t offset, const char* what) const {
        const uint8_t* p = at(offset, 4, what);
        return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
    }
    uint64_t u64(uint64_t offset, const char* what) const {
        return uint64_t(u32(offset, what)) | uint64_t(u32(offset + 4, what)) << 32;
    }

private:
    std::string path_;
    std::vector<uint8_t> bytes_;
};

// A KTX2 or DDS texture from its file's bytes (gputexture.h's readers):
// the header alone, or with every level's data.
GpuTexture read_texture(const Reader& r, bool header_only);

// Every format texkit writes, for a container's number back to its format.
std::vector<BlockFormat> known_block_formats();

// Writes bytes to path (a temporary), naming final_path in errors.
void write_bytes(const std::string& path, const std::string& final_path, const std::vector<uint8_t>& bytes);
std::vector<uint8_t> read_bytes(const std::string& path);

}  // namespace texkit::gpubytes
