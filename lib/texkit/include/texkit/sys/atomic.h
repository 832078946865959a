// Atomic output: an asset appears at its final path whole, or not at all.
//
// AtomicFile creates a temporary in the output's folder (".NAME.tmp-PID-N",
// O_EXCL) and holds an flock on it, the caller writes there (by name), and
// commit() fsyncs the file, renames it into place, fsyncs the folder and lets
// the lock go. Until commit() the temporary is registered for removal: the
// destructor removes it (errors, exceptions), and so do the SIGINT/SIGTERM
// handlers that install_signal_cleanup() sets up, before the signal's default
// action ends the process (exit status 128 + N).
//
// A SIGKILL leaves the temporary behind. The next AtomicFile for the same
// output sweeps such stale temporaries away: a ".NAME.tmp-PID-N" whose PID is
// no live process and whose lock no one holds (so a live writer's file, or
// one whose PID was reused, is never removed).
//
// An output named stdout_name() (pipes.h) is standard output: its temporary
// is in $TMPDIR, and commit() copies it to standard output and removes it.
//
// refuse_overwriting_inputs() compares device and inode, so an output that is
// an input under another name (a hard or symbolic link) is refused too.
#pragma once

#include <string>
#include <vector>

namespace texkit {

class AtomicFile {
public:
    explicit AtomicFile(std::string final_path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::string& temp_path() const { return temp_; }
    const std::string& final_path() const { return final_; }
    // fsync, rename into place, fsync the folder. Throws Error on failure.
    void commit();
    // Removes the temporary now (idempotent).
    void discard();

private:
    std::string final_;
    std::string temp_;
    int slot_ = -1;
    int fd_ = -1;  // holds the temporary's lock until it is renamed or removed
    bool done_ = false;

    void release();
};

// A temporary that is never committed (standard input kept in a file,
// pipes.h): removed by the destructor, at exit and on the signals that
// install_signal_cleanup() handles. The caller creates the file.
class ScratchFile {
public:
    explicit ScratchFile(std::string path);
    ~ScratchFile();
    ScratchFile(const ScratchFile&) = delete;
    ScratchFile& operator=(const ScratchFile&) = delete;
    const std::string& path() const { return path_; }

private:
    std::string path_;
    int slot_ = -1;
};

// When an AtomicFile was discarded by an exception and its temporary had
// reached the file size limit (ulimit -f) or filled its disk, says so
// ("the disk is full ..."); else "". run_tool adds it to the error line,
// since a codec's own message rarely says why its write failed.
std::string write_failure_note();

// Commits several files together: call after every one of them is written.
void commit_all(const std::vector<AtomicFile*>& files);

// Installs SIGINT, SIGTERM, SIGHUP and SIGPIPE handlers that remove every uncommitted
// temporary, then re-raise the signal, and ignores SIGXFSZ (a write past
// `ulimit -f` then fails with EFBIG and is reported). Idempotent.
void install_signal_cleanup();

// Throws Error(output, "is also an input ...") when output is the same file
// as one of inputs (same device and inode), or when two outputs collide.
void refuse_overwriting_inputs(const std::vector<std::string>& outputs,
                               const std::vector<std::string>& inputs);

}  // namespace texkit
