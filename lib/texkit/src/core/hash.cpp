#include "texkit/core/hash.h"

#include "texkit/core/error.h"
#include "texkit/core/farmhash.h"
#include "texkit/core/parallel.h"

#include <cstdio>
#include <fstream>
#include <iterator>

namespace texkit {

namespace {

std::string hex64(uint64_t v) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)v);
    return buf;
}

}  // namespace
std::string hash_bytes(const void* data, size_t total, const std::string& layout) {
    // Fixed 4 MiB chunks hashed in parallel, combined in order: the same value
    // whatever the thread count.
    const char* bytes = static_cast<const char*>(data);
    const size_t chunk = size_t(4) << 20;
    const size_t nchunks = (total + chunk - 1) / chunk;
    std::vector<uint64_t> parts(nchunks + 1);
    texkit::parallel_for(int64_t(0), int64_t(nchunks), [&](int64_t i) {
        size_t begin = size_t(i) * chunk;
        size_t len = std::min(chunk, total - begin);
        parts[size_t(i)] = fingerprint64(bytes + begin, len);
    }, parallel_options(0));
    parts[nchunks] = fingerprint64(layout.data(), layout.size());
    return hex64(fingerprint64(reinterpret_cast<const char*>(parts.data()),
                                               parts.size() * sizeof(uint64_t)));
}

std::string hash_pixels(const Image& img) {
    std::string layout = std::to_string(img.width) + "x" + std::to_string(img.height) + "x" +
                         std::to_string(img.nchannels) + ":float";
    for (const auto& n : img.channelnames)
        layout += ":" + n;
    return hash_bytes(img.pixels.data(), img.pixels.size() * sizeof(float), layout);
}

std::string hash_string(const std::string& s) {
    return hex64(fingerprint64(s.data(), s.size()));
}
std::string hash_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path, "cannot be read");
    // One read of the whole file where its size is known (a byte at a time
    // through a stream iterator took 0.8 s for a 100 MB OBJ); the same bytes,
    // so the same hash.
    std::vector<char> bytes;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size >= 0 && in) {
        bytes.resize(size_t(size));
        if (!in.read(bytes.data(), size))
            throw Error(path, "cannot be read");
    } else {
        in.clear();
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    return hash_bytes(bytes.data(), bytes.size(), "file");
}

std::string hash_files(const std::vector<std::string>& paths) {
    std::string sources;
    for (const auto& f : paths)
        sources += f + "=" + hash_file(f) + "\n";
    return hash_string(sources);
}
}  // namespace texkit
