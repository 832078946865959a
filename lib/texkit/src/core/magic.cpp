#include "texkit/core/magic.h"

#include <cctype>
#include <cstdio>
#include <cstring>

namespace texkit {

std::string format_by_magic(const unsigned char* b, size_t n) {
    auto is = [&](const char* magic, size_t len, size_t at = 0) {
        return n >= at + len && std::memcmp(b + at, magic, len) == 0;
    };
    if (is("\x89PNG\r\n\x1a\n", 8))
        return "png";
    if (is("\x76\x2f\x31\x01", 4))
        return "exr";
    if (is("II*\0", 4) || is("MM\0*", 4) || is("II+\0", 4) || is("MM\0+", 4))
        return "tif";
    if (is("\xff\xd8\xff", 3))
        return "jpg";
    if (is("#?RADIANCE", 10) || is("#?RGBE", 6))
        return "hdr";
    if ((is("PF", 2) || is("Pf", 2)) && n > 2 && std::isspace(b[2]))
        return "pfm";
    if (is("GIF87a", 6) || is("GIF89a", 6))
        return "gif";
    if (is("8BPS", 4))
        return "psd";
    if (is("\xabKTX 20\xbb\r\n\x1a\n", 12))
        return "ktx2";
    if (is("DDS ", 4))
        return "dds";
    if (is("RIFF", 4) && is("WEBP", 4, 8))
        return "webp";
    if (n > 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6' && std::isspace(b[2]))
        return "pnm";
    if (is("BM", 2) && n >= 14)
        return "bmp";
    return "";
}

std::string file_format(const std::string& path) {
    unsigned char head[16];
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f)
        return "";
    const size_t n = std::fread(head, 1, sizeof head, f);
    std::fclose(f);
    return format_by_magic(head, n);
}

}  // namespace texkit
