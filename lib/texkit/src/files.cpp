#include "texkit/files.h"

#include "texkit/error.h"
#include "texkit/pipes.h"

#include <sys/stat.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace texkit {

bool file_exists(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0;
}

bool is_directory(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool has_extension(const std::string& path, std::initializer_list<const char*> exts) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return false;
    std::string e = path.substr(dot + 1);
    for (auto& ch : e)
        ch = char(std::tolower((unsigned char)ch));
    for (const char* x : exts)
        if (e == x)
            return true;
    return false;
}

bool holds_float(const std::string& path) {
    return has_extension(path, {"exr", "tif", "tiff", "tx", "hdr", "pfm"});
}

void check_flat_format(const std::string& path) {
    refuse_dash_output(path);
    if (is_stdout(path) && !has_extension(path, {"png", "tif", "tiff", "exr"}))
        throw UsageError("--format", "write images as png, tif, tiff or exr (formats that keep "
                                     "the values and the metadata)");
    if (!has_extension(path, {"png", "tif", "tiff", "exr"}))
        throw UsageError(path, "write images as .png, .tif, .tiff or .exr (formats that keep "
                               "the values and the metadata)");
}

void write_text_file(const std::string& path, const std::string& final_path,
                     const std::string& text) {
    std::ofstream f(path, std::ios::binary);
    f << text;
    f.close();
    if (!f)
        throw Error(final_path, std::string("cannot write: ") + std::strerror(errno));
}

}  // namespace texkit
