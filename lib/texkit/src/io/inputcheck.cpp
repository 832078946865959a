// What is checked of an input before a codec opens it (its kind, its size,
// a TIFF's structure, a GIF's canvas) and once its header is read (the
// limits).
#include "inputcheck.h"

#include "texkit/core/error.h"
#include "texkit/core/magic.h"
#include "texkit/io/imageio.h"
#include "texkit/sys/files.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <utility>

namespace texkit::imageio {

namespace {

// The first bytes of a file (fewer when it is shorter), for the magic checks.
struct FileHead {
    unsigned char b[10] = {0};
    size_t n = 0;
    explicit FileHead(const std::string& path) {
        if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
            n = std::fread(b, 1, sizeof b, f);
            std::fclose(f);
        }
    }
    // A GIF's logical screen (its canvas), 0 x 0 when it is no GIF.
    std::pair<int, int> gif_screen() const {
        if (n < sizeof b || std::memcmp(b, "GIF8", 4) != 0)
            return {0, 0};
        return {b[6] | (b[7] << 8), b[8] | (b[9] << 8)};
    }
};

int64_t file_size(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 ? int64_t(st.st_size) : 0;
}

}  // namespace

void check_input_file(const std::string& path, const Limits& lim) {
    check_regular_file(path);
    struct stat st;
    if (::stat(path.c_str(), &st) == 0 && st.st_size == 0)
        throw Error(path, "is empty (0 bytes)");
    const FileHead head(path);
    if (format_by_magic(head.b, head.n) == "tif")
        check_tiff_structure(path);
    const auto [w, h] = head.gif_screen();
    if (w > 0 || h > 0)
        check_limits(path, ImageSpec(std::max(w, 1), std::max(h, 1), 4, TypeDesc::UINT8), lim);
}

void check_limits(const std::string& path, const ImageSpec& spec, const Limits& lim) {
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw Error(path, "has no pixels (its header says " + std::to_string(spec.width) + "x" +
                              std::to_string(spec.height) + ", " + std::to_string(spec.nchannels) + " channels)");
    if (spec.nchannels > lim.max_channels)
        throw Error(path, "has " + std::to_string(spec.nchannels) + " channels, over the limit of " +
                              std::to_string(lim.max_channels) + " (raise it with --limit channels=N)");
    if (spec.width > lim.max_side || spec.height > lim.max_side)
        throw Error(path, "is " + std::to_string(spec.width) + "x" +
                              std::to_string(spec.height) + ", over the limit of " +
                              std::to_string(lim.max_side) +
                              " pixels per side (raise it with --max-side)");
    const double bytes = double(spec.width) * spec.height * spec.nchannels * 4.0;
    if (bytes > double(lim.max_bytes))
        throw Error(path, "needs " + std::to_string(int64_t(std::ceil(bytes / (1 << 20)))) +
                              " MiB as float pixels, over the limit of " +
                              std::to_string(lim.max_bytes >> 20) +
                              " MiB (raise it with --max-gib)");
    // A header that claims far more pixels than its file could hold is a
    // damaged (or hostile) file; a real image compresses 10000:1 rarely.
    const double pixels = double(spec.width) * double(spec.height);
    const int64_t size = file_size(path);
    if (size > 0 && pixels > double(size) * double(lim.max_pixels_per_byte))
        throw Error(path, "claims " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                              " pixels in a file of " + std::to_string(size) + " bytes, over " +
                              std::to_string(lim.max_pixels_per_byte) +
                              " pixels a byte (damaged? raise it with --limit pixels-per-byte=N)");
    if (spec.depth > 1)
        throw Error(path, "is a volume (depth > 1); only 2-D images are textures");
    if (spec.deep)
        throw Error(path, "holds deep pixels; only flat images are textures");
}

}  // namespace texkit::imageio
