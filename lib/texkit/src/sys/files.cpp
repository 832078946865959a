#include "texkit/sys/files.h"

#include "texkit/core/error.h"
#include "texkit/sys/pipes.h"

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

std::string input_file_problem(const std::string& path) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0)
        return std::string("cannot open: ") + std::strerror(errno);
    const mode_t m = st.st_mode;
    const char* kind = S_ISREG(m)    ? nullptr
                       : S_ISDIR(m)  ? "a folder"
                       : S_ISFIFO(m) ? "a FIFO"
                       : S_ISCHR(m)  ? "a character device"
                       : S_ISBLK(m)  ? "a block device"
                       : S_ISSOCK(m) ? "a socket"
                                     : "no regular file";
    return kind ? std::string("is ") + kind + ", not a file" : std::string();
}

std::string named_file_problem(const std::string& path) {
    const std::string problem = input_file_problem(path);
    if (problem.empty())
        return problem;
    return !file_exists(path) ? "no such file '" + path + "'" : "'" + path + "' " + problem;
}

void check_regular_file(const std::string& path) {
    const std::string problem = input_file_problem(path);
    if (!problem.empty())
        throw Error(path, problem);
}

std::string read_bounded(const std::string& path, uint64_t max_bytes, const std::string& limit_key) {
    check_regular_file(path);
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path, std::string("cannot open: ") + std::strerror(errno));
    std::string text;
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, size_t(in.gcount()));
        if (text.size() > max_bytes)
            throw Error(path, "is over the limit of " + std::to_string(max_bytes >> 20) + " MiB (raise it with --limit " +
                                  limit_key + "=N)");
    }
    if (in.bad())
        throw Error(path, "could not be read (an I/O error)");
    return text;
}

std::string extension_of(const std::string& path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return "";
    std::string e = path.substr(dot + 1);
    for (auto& ch : e)
        ch = char(std::tolower((unsigned char)ch));
    return e;
}

bool has_extension(const std::string& path, std::initializer_list<const char*> exts) {
    const std::string e = extension_of(path);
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

std::string folder_of(const std::string& path) {
    const size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string(".") : slash == 0 ? std::string("/") : path.substr(0, slash);
}

std::string folder_prefix(const std::string& path) {
    const size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

}  // namespace texkit
