#include "texkit/sys/pipes.h"

#include "texkit/sys/atomic.h"
#include "texkit/core/options.h"
#include "texkit/core/error.h"
#include "texkit/core/strutil.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <vector>

namespace texkit {

namespace {

constexpr const char* kStdoutPrefix = "<stdout>.";

// The temporary holding standard input, for the whole run.
struct Spool {
    std::mutex mutex;
    std::unique_ptr<ScratchFile> file;
    bool taken = false;
};

Spool& spool() {
    static Spool* s = new Spool;  // its file goes at exit (atomic.h's registry)
    return *s;
}

// Reads up to n bytes (fewer only at the end of the stream).
size_t read_fully(int fd, unsigned char* buf, size_t n, const char* subject) {
    size_t got = 0;
    while (got < n) {
        const ssize_t r = ::read(fd, buf + got, n - got);
        if (r == 0)
            break;
        if (r < 0) {
            if (errno == EINTR)
                continue;
            throw Error(subject, std::string("cannot be read: ") + std::strerror(errno));
        }
        got += size_t(r);
    }
    return got;
}

void write_fully(int fd, const unsigned char* buf, size_t n, const std::string& subject,
                 const char* doing) {
    while (n > 0) {
        const ssize_t w = ::write(fd, buf, n);
        if (w < 0) {
            if (errno == EINTR)
                continue;
            if (errno == EPIPE)
                throw Error(subject, "the reading end of the pipe closed before the output was "
                                     "written");
            throw Error(subject, std::string(doing) + std::strerror(errno));
        }
        buf += w;
        n -= size_t(w);
    }
}

}  // namespace

const std::vector<std::string>& stream_format_words() {
    static const std::vector<std::string> words = {"png", "tif", "tiff", "exr", "tx"};
    return words;
}

bool is_stdout(const std::string& path) { return starts_with(path, kStdoutPrefix); }

std::string stdout_name(const std::string& ext) { return kStdoutPrefix + ext; }

std::string temp_folder() {
    const char* t = std::getenv("TMPDIR");
    struct stat st;
    if (t && *t && ::stat(t, &st) == 0 && S_ISDIR(st.st_mode))
        return t;
    return "/tmp";
}

bool is_spooled_stdin(const std::string& path) {
    Spool& s = spool();
    std::lock_guard<std::mutex> lock(s.mutex);
    return s.file && s.file->path() == path;
}

void read_stdin_if_dash(std::string& input, const std::string& what) {
    if (input != "-")
        return;
    Spool& s = spool();
    std::lock_guard<std::mutex> lock(s.mutex);
    if (s.taken)
        throw UsageError(what, "'-' (standard input) is named twice; a run reads it once");
    s.taken = true;
    if (::isatty(0) == 1)
        throw UsageError(what, "'-' reads standard input, which is a terminal; pipe an image "
                               "into it (... | TOOL - ...) or name a file");
    unsigned char head[64];
    const size_t n = read_fully(0, head, sizeof head, "standard input");
    if (n == 0)
        throw Error("standard input", "is empty (did the command before the pipe fail?)");
    const std::string ext = format_by_magic(head, n);
    if (ext.empty())
        throw Error("standard input", "is not an image that its first bytes name (PNG, OpenEXR, "
                                      "TIFF, JPEG, Radiance HDR, PFM, BMP, GIF, PNM, PSD, DDS, "
                                      "WebP); name the file instead of piping it");
    install_signal_cleanup();
    const std::string path = temp_folder() + "/texkit-stdin-" + std::to_string(::getpid()) + "." + ext;
    s.file = std::make_unique<ScratchFile>(path);
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0)
        throw Error("standard input", "cannot be kept in " + temp_folder() + ": " +
                                          std::strerror(errno) + " (set TMPDIR to a folder "
                                          "with room)");
    try {
        const char* doing = "cannot be kept in TMPDIR: ";
        write_fully(fd, head, n, "standard input", doing);
        std::vector<unsigned char> buf(size_t(1) << 20);
        while (size_t got = read_fully(0, buf.data(), buf.size(), "standard input"))
            write_fully(fd, buf.data(), got, "standard input", doing);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0)
        throw Error("standard input", std::string("cannot be kept in TMPDIR: ") + std::strerror(errno));
    input = path;
}

void refuse_dash_output(const std::string& path) {
    if (path == "-")
        throw UsageError("-", "only -o can write standard output; name a file for the other "
                              "outputs");
}

void write_stdout_if_dash(std::string& output, const CommonOptions& common,
                          const std::string& default_ext) {
    if (output == "-" && ::isatty(1) == 1)
        throw UsageError("-o", "'-' writes standard output, which is a terminal; redirect it "
                               "(> FILE, | TOOL) or name a file");
    name_stdout_if_dash(output, common, default_ext);
}

void name_stdout_if_dash(std::string& output, const CommonOptions& common,
                         const std::string& default_ext) {
    if (output != "-") {
        if (!common.format.empty())
            throw UsageError("--format", "says the format of -o - (standard output); a file's "
                                         "name says its own (drop --format)");
        return;
    }
    if (common.update)
        throw UsageError("-u", "needs an output file to compare with (the content hashes it "
                               "records); standard output is none: drop -u or name an output file");
    if (!common.depfile.empty())
        throw UsageError("--depfile", "standard output is no file that make can name; name an "
                                      "output file");
    const std::string ext = common.format.empty() ? default_ext : common.format;
    if (ext.empty())
        throw UsageError("--format", "-o - needs the format to write: --format png, tif, exr "
                                     "or tx");
    output = stdout_name(ext);
}

std::string extension_among(const std::string& path, std::initializer_list<const char*> exts) {
    const std::string e = extension_of(path);
    for (const char* x : exts)
        if (e == x)
            return e;
    return "";
}

void refuse_stdin_scene(const std::string& path, const std::string& what) {
    if (path == "-")
        throw UsageError(what, "'-': a scene cannot come from standard input, since the paths "
                               "in it are relative to its file; name the scene's file");
}

void copy_to_stdout(const std::string& temp) {
    const int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw Error("standard output", std::string("cannot read back what was written: ") +
                                           std::strerror(errno));
    std::vector<unsigned char> buf(size_t(1) << 20);
    try {
        while (size_t got = read_fully(fd, buf.data(), buf.size(), "standard output"))
            write_fully(1, buf.data(), got, "standard output", "cannot be written: ");
    } catch (...) {
        ::close(fd);
        throw;
    }
    ::close(fd);
}

std::string name_streams(const std::string& line) {
    std::string r = line;
    {
        Spool& s = spool();
        std::lock_guard<std::mutex> lock(s.mutex);
        if (s.file)
            for (size_t at; (at = r.find(s.file->path())) != std::string::npos;)
                r.replace(at, s.file->path().size(), "standard input");
    }
    for (size_t at; (at = r.find(kStdoutPrefix)) != std::string::npos;) {
        size_t end = at + std::strlen(kStdoutPrefix);
        while (end < r.size() && std::isalnum((unsigned char)r[end]))
            ++end;
        r.replace(at, end - at, "standard output");
    }
    return r;
}

}  // namespace texkit
