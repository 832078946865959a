// What the GPU containers share (gputexture.h, gpubytes.h).
#include "gpubytes.h"

#include "texkit/core/hash.h"
#include "texkit/io/gputexture.h"

#include <fstream>
#include <iterator>

namespace texkit {

namespace gpubytes {

std::vector<BlockFormat> known_block_formats() {
    std::vector<BlockFormat> all;
    for (const auto& w : kBlockCodecWords) {
        if (w.value == BlockCodec::Astc) {
            for (const char* size : {"4x4", "5x4", "5x5", "6x5", "6x6", "8x5", "8x6", "8x8", "10x5", "10x6", "10x8",
                                     "10x10", "12x10", "12x12"})
                for (int kind = 0; kind < 3; ++kind) {
                    BlockFormat f = parse_block_format(std::string("astc:") + size);
                    f.srgb = kind == 1;
                    f.hdr = kind == 2;
                    all.push_back(f);
                }
            continue;
        }
        BlockFormat f;
        f.codec = w.value;
        f.hdr = w.value == BlockCodec::Bc6h;
        all.push_back(f);
        if (f.can_be_srgb()) {
            f.srgb = true;
            all.push_back(f);
        }
    }
    return all;
}

void write_bytes(const std::string& path, const std::string& final_path, const std::vector<uint8_t>& bytes) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!f.flush())
        throw Error(final_path, "cannot be written");
}

std::vector<uint8_t> read_bytes(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f)
        throw Error(path, "cannot be opened");
    return std::vector<uint8_t>((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

}  // namespace gpubytes

GpuTexture read_ktx2(const gpubytes::Reader& r, bool header_only);
GpuTexture read_dds(const gpubytes::Reader& r, bool header_only);

namespace gpubytes {

GpuTexture read_texture(const Reader& r, bool header_only) {
    static const uint8_t kKtx2[12] = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n', 0x1A, '\n'};
    if (r.size() >= 12 && std::memcmp(r.at(0, 12, "identifier"), kKtx2, 12) == 0)
        return read_ktx2(r, header_only);
    if (r.size() >= 4 && std::memcmp(r.at(0, 4, "magic"), "DDS ", 4) == 0)
        return read_dds(r, header_only);
    throw Error(r.path(), "is neither a KTX2 nor a DDS file");
}

}  // namespace gpubytes

GpuTexture read_gpu_texture(const std::string& path) {
    return gpubytes::read_texture(gpubytes::Reader(path, gpubytes::read_bytes(path)), false);
}
GpuTexture read_gpu_texture_header(const std::string& path) {
    return gpubytes::read_texture(gpubytes::Reader(path, gpubytes::read_bytes(path)), true);
}

std::string provenance_fingerprint(const std::string& tool, const std::string& version, const std::string& options,
                                   const std::string& source_hash) {
    return hash_string(tool + '\n' + version + '\n' + options + '\n' + source_hash);
}

}  // namespace texkit
