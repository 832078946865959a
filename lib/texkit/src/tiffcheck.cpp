// A TIFF's structure checked with libtiff before OpenImageIO reads it:
// OpenImageIO 2.4 fills the strips and tiles it cannot read with zeros and
// says nothing, so a truncated file would come out with black pixels.
#include "texkit/imageio.h"

#include "texkit/error.h"

#include <sys/stat.h>
#include <tiffio.h>

#include <cstdarg>
#include <cstdio>

namespace texkit {

namespace {

// libtiff's first error, kept instead of printed.
struct TiffErrors {
    std::string first;
};

int keep_error(TIFF*, void* user, const char*, const char* fmt, va_list ap) {
    auto* e = static_cast<TiffErrors*>(user);
    if (e->first.empty()) {
        char buf[512];
        std::vsnprintf(buf, sizeof buf, fmt, ap);
        e->first = buf;
    }
    return 1;
}

int drop_warning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

class TiffHandle {
public:
    TiffHandle(const std::string& path, TiffErrors& errors) {
        TIFFOpenOptions* o = TIFFOpenOptionsAlloc();
        TIFFOpenOptionsSetErrorHandlerExtR(o, keep_error, &errors);
        TIFFOpenOptionsSetWarningHandlerExtR(o, drop_warning, nullptr);
        tif_ = TIFFOpenExt(path.c_str(), "r", o);
        TIFFOpenOptionsFree(o);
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
        check_striles(tif.get(), path, dir++, size);
    } while (TIFFReadDirectory(tif.get()));
    if (!errors.first.empty())
        throw Error(path, "is damaged: " + errors.first);
}

}  // namespace texkit
