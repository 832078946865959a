#include "texkit/atomic.h"

#include "texkit/error.h"
#include "texkit/pipes.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace texkit {

namespace {

// The registry of uncommitted temporaries. It is the one piece of global
// state in texkit, because a signal handler can reach nothing else; it holds
// plain char arrays so the handler needs only unlink(), which is
// async-signal-safe.
constexpr int kSlots = 64;
constexpr int kPathMax = 4096;
char g_paths[kSlots][kPathMax];
std::atomic<int> g_used[kSlots];
std::atomic<unsigned> g_counter{0};

int register_temp(const std::string& path) {
    if (path.size() >= size_t(kPathMax))
        throw Error(path, "path is too long");
    for (int i = 0; i < kSlots; ++i) {
        int expected = 0;
        if (g_used[i].compare_exchange_strong(expected, 2)) {  // 2: being written
            std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
            g_used[i].store(1);
            return i;
        }
    }
    throw Error(path, "too many temporary files open at once");
}

void unregister_temp(int slot) {
    if (slot >= 0)
        g_used[slot].store(0);
}

extern "C" void cleanup_at_exit() {
    for (int i = 0; i < kSlots; ++i)
        if (g_used[i].load() == 1)
            ::unlink(g_paths[i]);
}

extern "C" void cleanup_handler(int sig) {
    for (int i = 0; i < kSlots; ++i)
        if (g_used[i].load() == 1)
            ::unlink(g_paths[i]);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

std::string dirname_of(const std::string& path) {
    auto slash = path.find_last_of('/');
    if (slash == std::string::npos)
        return ".";
    if (slash == 0)
        return "/";
    return path.substr(0, slash);
}

std::string basename_of(const std::string& path) {
    auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

void fsync_path(const std::string& path, bool directory) {
    int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
    if (fd < 0)
        throw Error(path, std::string("cannot open to sync: ") + std::strerror(errno));
    int rc = ::fsync(fd);
    int err = errno;
    ::close(fd);
    if (rc != 0 && !(directory && (err == EINVAL || err == EBADF)))
        throw Error(path, std::string("cannot sync to disk: ") + std::strerror(err));
}

}  // namespace

AtomicFile::AtomicFile(std::string final_path) : final_(std::move(final_path)) {
    if (final_.empty())
        throw UsageError("-o", "the output path is empty");
    refuse_dash_output(final_);
    if (is_stdout(final_)) {
        temp_ = temp_folder() + "/texkit-stdout-" + std::to_string(::getpid()) + "-" +
                std::to_string(g_counter.fetch_add(1)) + "." + extension_of(final_);
        slot_ = register_temp(temp_);
        return;
    }
    const std::string dir = dirname_of(final_);
    struct stat st;
    if (::stat(dir.c_str(), &st) != 0)
        throw Error(final_, "cannot write into '" + dir + "': " + std::strerror(errno));
    if (!S_ISDIR(st.st_mode))
        throw Error(final_, "'" + dir + "' is not a folder");
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw Error(final_, "cannot write into '" + dir + "': " + std::strerror(errno));
    if (::stat(final_.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        throw Error(final_, "is a folder; name a file to write");
    temp_ = (dir == "." && final_.find('/') == std::string::npos ? std::string() : dir + "/") +
            "." + basename_of(final_) + ".tmp-" + std::to_string(::getpid()) + "-" +
            std::to_string(g_counter.fetch_add(1));
    slot_ = register_temp(temp_);
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
    if (!done_) {
        ::unlink(temp_.c_str());
        unregister_temp(slot_);
        slot_ = -1;
        done_ = true;
    }
}

void AtomicFile::commit() {
    if (done_)
        throw Error(final_, "internal error: committed twice");
    if (is_stdout(final_)) {
        copy_to_stdout(temp_);
        discard();
        return;
    }
    fsync_path(temp_, false);
    if (::rename(temp_.c_str(), final_.c_str()) != 0)
        throw Error(final_, std::string("cannot move the finished file into place: ") +
                                std::strerror(errno));
    unregister_temp(slot_);
    slot_ = -1;
    done_ = true;
    fsync_path(dirname_of(final_), true);
}

ScratchFile::ScratchFile(std::string path) : path_(std::move(path)) {
    slot_ = register_temp(path_);
}

ScratchFile::~ScratchFile() {
    ::unlink(path_.c_str());
    unregister_temp(slot_);
}

void commit_all(const std::vector<AtomicFile*>& files) {
    for (AtomicFile* f : files)
        f->commit();
}

void install_signal_cleanup() {
    static std::atomic<bool> installed{false};
    if (installed.exchange(true))
        return;
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = cleanup_handler;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE})
        ::sigaction(sig, &sa, nullptr);
    // Some codecs call exit() on an error of their own (libjpeg's default);
    // their temporaries go too.
    std::atexit(cleanup_at_exit);
}

// True when a and b name the same file, existing or not: the same name in
// the same folder (compared by device and inode), so "./a.tx" is "a.tx".
static bool same_place(const std::string& a, const std::string& b) {
    if (a == b)
        return true;
    if (a.empty() || b.empty() || basename_of(a) != basename_of(b))
        return false;
    struct stat sa, sb;
    return ::stat(dirname_of(a).c_str(), &sa) == 0 && ::stat(dirname_of(b).c_str(), &sb) == 0 &&
           sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void refuse_overwriting_inputs(const std::vector<std::string>& outputs,
                               const std::vector<std::string>& inputs) {
    struct Id {
        dev_t dev;
        ino_t ino;
    };
    std::vector<std::pair<std::string, Id>> ins;
    for (const auto& in : inputs) {
        struct stat st;
        if (::stat(in.c_str(), &st) == 0)
            ins.push_back({in, {st.st_dev, st.st_ino}});
    }
    for (size_t i = 0; i < outputs.size(); ++i) {
        const std::string& out = outputs[i];
        if (out.empty())
            continue;
        for (size_t j = 0; j < i; ++j)
            if (same_place(outputs[j], out))
                throw UsageError(out, "is named as two different outputs");
        struct stat st;
        if (::stat(out.c_str(), &st) != 0)
            continue;
        for (const auto& [name, id] : ins)
            if (st.st_dev == id.dev && st.st_ino == id.ino)
                throw UsageError(out, name == out
                                          ? "is the input; refusing to overwrite it (name another output)"
                                          : "is the same file as the input '" + name +
                                                "'; refusing to overwrite it (name another output)");
    }
}

}  // namespace texkit
