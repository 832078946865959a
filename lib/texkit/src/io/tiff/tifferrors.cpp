#include "tifferrors.h"

#include <cstdarg>
#include <cstdio>

namespace texkit {

namespace {

int keep_first_error(TIFF*, void* user, const char*, const char* fmt, va_list ap) {
    auto* first = static_cast<std::string*>(user);
    if (first->empty()) {
        char buf[512];
        std::vsnprintf(buf, sizeof buf, fmt, ap);
        *first = buf;
    }
    return 1;
}

int drop_warning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

}  // namespace

TIFF* open_tiff_quietly(const std::string& path, const char* mode, std::string* first_error) {
    TIFFOpenOptions* o = TIFFOpenOptionsAlloc();
    TIFFOpenOptionsSetErrorHandlerExtR(o, keep_first_error, first_error);
    TIFFOpenOptionsSetWarningHandlerExtR(o, drop_warning, nullptr);
    TIFF* tif = TIFFOpenExt(path.c_str(), mode, o);
    TIFFOpenOptionsFree(o);
    return tif;
}

}  // namespace texkit
