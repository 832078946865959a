// A TIFF's structure checked with libtiff before OpenImageIO reads it:
// OpenImageIO 2.4 fills the strips and tiles it cannot read with zeros and
// says nothing, so a truncated file would come out with black pixels.
#include "texkit/io/imageio.h"
#include "tifferrors.h"

#include "texkit/core/error.h"

#include <sys/stat.h>
#include <tiffio.h>

#include <cstdarg>
#include <cstdio>
#include <vector>

namespace texkit {

namespace {

// libtiff's first error, kept instead of printed.
struct TiffErrors {
    std::string first;
};

class TiffHandle {
public:
    TiffHandle(const std::string& path, TiffErrors& errors) {
        tif_ = open_tiff_quietly(path, "r", &errors.first);
    }
    ~TiffHandle() {
        if (tif_)
            TIFFClose(tif_);
    }
    TiffHandle(const TiffHandle&) = delete;
    TiffHandle& operator=(const TiffHandle&) = delete;
    TIFF* get() const { return tif_; }

private:
    TIFF* tif_ = nullptr;
};

// Every strip (or tile) of the current directory inside the file.
void check_striles(TIFF* tif, const std::string& path, int dir, uint64_t size) {
    const char* what = TIFFIsTiled(tif) ? "tile" : "strip";
    const std::string of = dir > 0 ? " of image " + std::to_string(dir) : "";
    const uint32_t n = TIFFNumberOfStrips(tif);
    for (uint32_t i = 0; i < n; ++i) {
        const uint64_t off = TIFFGetStrileOffset(tif, i), count = TIFFGetStrileByteCount(tif, i);
        if (off == 0 || count == 0)
            throw Error(path, std::string("is damaged: ") + what + " " + std::to_string(i) + of +
                                  " has no data (offset " + std::to_string(off) + ", " + std::to_string(count) +
                                  " bytes)");
        if (off > size || count > size - off)
            throw Error(path, std::string("is truncated: ") + what + " " + std::to_string(i) + of +
                                  " ends past the end of the file (at byte " + std::to_string(off + count) +
                                  " of " + std::to_string(size) + ")");
    }
}

// Bytes of one value of a TIFF field type (0: a type this check skips).
uint64_t type_size(uint64_t type) {
    static const uint64_t sizes[] = {0, 1, 1, 2, 4, 8, 1, 1, 2, 4, 8, 4, 8, 4, 0, 0, 8, 8, 8};
    return type < sizeof sizes / sizeof sizes[0] ? sizes[type] : 0;
}

// The directory at the current offset, its entries, the values they keep
// out of line and the offset of the next directory, all inside the file:
// libtiff takes a short last directory as the end of the list and a value
// past the end as a warning, so a file cut by one byte would read as whole.
void check_directory_extent(TIFF* tif, const std::string& path, int dir, uint64_t size) {
    const uint64_t at = TIFFCurrentDirOffset(tif);
    const bool big = TIFFIsBigTIFF(tif), msb = TIFFIsBigEndian(tif);
    const uint64_t count_bytes = big ? 8 : 2, entry = big ? 20 : 12, word = big ? 8 : 4;
    auto fail = [&](uint64_t end) {
        throw Error(path, "is truncated: the directory of image " + std::to_string(dir) +
                              " ends past the end of the file (at byte " + std::to_string(end) +
                              " of " + std::to_string(size) + ")");
    };
    std::vector<unsigned char> d;
    auto read_at = [&](uint64_t off, uint64_t n) {
        if (off > size || n > size - off)
            fail(off + n);
        d.resize(n);
        std::FILE* f = std::fopen(path.c_str(), "rb");
        const bool ok = f && std::fseek(f, long(off), SEEK_SET) == 0 && std::fread(d.data(), 1, n, f) == n;
        if (f)
            std::fclose(f);
        if (!ok)
            fail(off + n);
    };
    auto number = [&](size_t at_byte, uint64_t n) {
        uint64_t v = 0;
        for (uint64_t i = 0; i < n; ++i)  // in the file's byte order
            v |= uint64_t(d[at_byte + i]) << (8 * (msb ? n - 1 - i : i));
        return v;
    };
    read_at(at, count_bytes);
    const uint64_t n = number(0, count_bytes);
    read_at(at, count_bytes + n * entry + word);
    for (uint64_t e = 0; e < n; ++e) {
        const size_t p = size_t(count_bytes + e * entry);
        const uint64_t count = number(p + 4, word), off = number(p + 4 + word, word);
        if (count > size)  // (more values than the file has bytes; and no overflow below)
            fail(off);
        const uint64_t bytes = type_size(number(p + 2, 2)) * count;
        if (bytes > word && (off > size || bytes > size - off))
            fail(off + bytes);
    }
}

}  // namespace

void check_tiff_structure(const std::string& path) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0)
        throw Error(path, "cannot open");
    const uint64_t size = uint64_t(st.st_size);
    TiffErrors errors;
    TiffHandle tif(path, errors);
    if (!tif.get())
        throw Error(path, "is not a readable TIFF: " + (errors.first.empty() ? "libtiff cannot open it" : errors.first));
    int dir = 0;
    do {
        if (!errors.first.empty())
            break;
        check_directory_extent(tif.get(), path, dir, size);
        check_striles(tif.get(), path, dir++, size);
    } while (TIFFReadDirectory(tif.get()));
    if (!errors.first.empty())
        throw Error(path, "is damaged: " + errors.first);
}

}  // namespace texkit
