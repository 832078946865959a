#include "texkit/sys/atomic.h"

#include "texkit/sys/files.h"

#include "texkit/core/error.h"
#include "texkit/sys/pipes.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <exception>
#include <mutex>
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

// The name of a temporary: PREFIX PID "-" N, with nothing after it.
std::string temp_name(const std::string& prefix, unsigned n) {
    return prefix + std::to_string(::getpid()) + "-" + std::to_string(n);
}

// The PID of a temporary named PREFIX PID "-" N, or 0 when name is not one.
pid_t temp_pid(const std::string& name, const std::string& prefix) {
    if (name.compare(0, prefix.size(), prefix) != 0)
        return 0;
    const char* p = name.c_str() + prefix.size();
    char* end = nullptr;
    errno = 0;
    const long pid = std::strtol(p, &end, 10);
    if (end == p || *end != '-' || errno != 0 || pid <= 0 || pid != long(pid_t(pid)))
        return 0;
    const char* q = end + 1;
    if (*q < '0' || *q > '9')
        return 0;
    std::strtoul(q, &end, 10);
    return *end == '\0' ? pid_t(pid) : 0;
}

// Whether PID is a live process (one of another user counts: EPERM).
bool is_live(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

// Removes path when it is a regular file that no process holds the lock of,
// and still the same file when it is removed.
void remove_if_unlocked(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return;
    struct stat held, now;
    if (::fstat(fd, &held) == 0 && S_ISREG(held.st_mode) && ::flock(fd, LOCK_EX | LOCK_NB) == 0 &&
        ::lstat(path.c_str(), &now) == 0 && now.st_dev == held.st_dev && now.st_ino == held.st_ino)
        ::unlink(path.c_str());
    ::close(fd);
}

// Sweeps away the temporaries PREFIX PID-N in dir that killed runs left: the
// PID is no live process (a reused PID keeps its files, to be safe) and no
// writer holds the file's lock (AtomicFile holds it from creation to rename).
void sweep_stale_temporaries(const std::string& dir, const std::string& folder_prefix,
                             const std::string& prefix) {
    DIR* d = ::opendir(dir.c_str());
    if (!d)
        return;
    std::vector<std::string> stale;
    while (const dirent* e = ::readdir(d)) {
        const pid_t pid = temp_pid(e->d_name, prefix);
        if (pid > 0 && pid != ::getpid() && !is_live(pid))
            stale.push_back(folder_prefix + e->d_name);
    }
    ::closedir(d);
    for (const auto& path : stale)
        remove_if_unlocked(path);
}

// Creates a new temporary PREFIX PID-N (its folder_prefix + name) and locks it:
// the lock tells a sweep that the file is being written. A name that exists
// (a PID of a killed run, reused) is skipped for the next N.
int create_locked(const std::string& final_path, const std::string& folder_prefix,
                  const std::string& prefix, const std::string& suffix, std::string& temp,
                  int& slot) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
        temp = folder_prefix + temp_name(prefix, g_counter.fetch_add(1)) + suffix;
        slot = register_temp(temp);
        const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::flock(fd, LOCK_EX);
            return fd;
        }
        const int err = errno;
        unregister_temp(slot);
        slot = -1;
        if (err != EEXIST)
            throw Error(final_path, "cannot create a temporary file '" + temp + "': " + std::strerror(err));
    }
    throw Error(final_path, "cannot find a free temporary name like '" + temp + "'");
}

void check_output_folder(const std::string& final_path, const std::string& dir) {
    struct stat st;
    if (::stat(dir.c_str(), &st) != 0)
        throw Error(final_path, "cannot write into '" + dir + "': " + std::strerror(errno));
    if (!S_ISDIR(st.st_mode))
        throw Error(final_path, "'" + dir + "' is not a folder");
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw Error(final_path, "cannot write into '" + dir + "': " + std::strerror(errno));
    if (::stat(final_path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        throw Error(final_path, "is a folder; name a file to write");
}

// Why the write of a temporary failed, when the cause is the disk or the file
// size limit (errno is long gone by the time a codec reports an error):
// the file reached RLIMIT_FSIZE, or its file system has no space left. Only
// a temporary that holds something is asked about (a run that failed before
// writing failed for another reason).
std::string space_problem(const std::string& temp, const std::string& dir) {
    struct stat st;
    if (::stat(temp.c_str(), &st) != 0 || st.st_size == 0)
        return "";
    struct rlimit rl;
    if (::getrlimit(RLIMIT_FSIZE, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY &&
        rlim_t(st.st_size) >= rl.rlim_cur)
        return "the file is too large: it reached the file size limit of " +
               std::to_string(rl.rlim_cur / 1024) + " KiB (ulimit -f)";
    struct statvfs vfs;
    if (::statvfs(dir.c_str(), &vfs) == 0 && uint64_t(vfs.f_bavail) * vfs.f_frsize < 64 * 1024)
        return "the disk is full ('" + dir + "' has " + std::to_string(uint64_t(vfs.f_bavail) * vfs.f_frsize) +
               " bytes free)";
    return "";
}

std::mutex g_note_mutex;
std::string g_write_note;

void note_space_problem(const std::string& temp, const std::string& dir) {
    std::string why = space_problem(temp, dir);
    std::lock_guard<std::mutex> lock(g_note_mutex);
    if (g_write_note.empty())
        g_write_note = std::move(why);
}

}  // namespace

std::string write_failure_note() {
    std::lock_guard<std::mutex> lock(g_note_mutex);
    return g_write_note;
}

AtomicFile::AtomicFile(std::string final_path) : final_(std::move(final_path)) {
    if (final_.empty())
        throw UsageError("-o", "the output path is empty");
    refuse_dash_output(final_);
    if (is_stdout(final_)) {
        fd_ = create_locked(final_, temp_folder() + "/", "texkit-stdout-", "." + extension_of(final_),
                            temp_, slot_);
        return;
    }
    const std::string dir = folder_of(final_);
    check_output_folder(final_, dir);
    const std::string folder_prefix =
        dir == "." && final_.find('/') == std::string::npos ? std::string() : dir + "/";
    const std::string prefix = "." + basename_of(final_) + ".tmp-";
    sweep_stale_temporaries(dir, folder_prefix, prefix);
    fd_ = create_locked(final_, folder_prefix, prefix, "", temp_, slot_);
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::release() {
    unregister_temp(slot_);
    slot_ = -1;
    if (fd_ >= 0)
        ::close(fd_);  // the lock goes with it, after the temporary's name has gone
    fd_ = -1;
    done_ = true;
}

void AtomicFile::discard() {
    if (!done_) {
        if (std::uncaught_exceptions() > 0)  // the write (or the run) failed
            note_space_problem(temp_, is_stdout(final_) ? temp_folder() : folder_of(final_));
        ::unlink(temp_.c_str());
        release();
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
    release();
    fsync_path(folder_of(final_), true);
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
    // Past `ulimit -f`, write() fails with EFBIG instead of killing the
    // process, so the writer reports it and the temporary goes.
    ::signal(SIGXFSZ, SIG_IGN);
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
    return ::stat(folder_of(a).c_str(), &sa) == 0 && ::stat(folder_of(b).c_str(), &sb) == 0 &&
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
