#include "texkit/progress.h"

#include <unistd.h>

#include <cstdio>

namespace texkit {

// The reports go to a stream of their own on stderr's file: a codec that is
// kept quiet meanwhile (QuietStderr in imageio.cpp points descriptor 2 at
// /dev/null while a thread decodes) does not silence them.
Progress::Progress(std::string tool, bool enabled)
    : tool_(std::move(tool)), enabled_(enabled), tty_(stderr_is_terminal()) {
    if (!enabled_)
        return;
    const int fd = ::dup(2);
    out_ = fd >= 0 ? ::fdopen(fd, "w") : nullptr;
    if (!out_) {
        if (fd >= 0)
            ::close(fd);
        out_ = stderr;
    }
}

Progress::~Progress() {
    finish();
    if (out_ && out_ != stderr)
        std::fclose(out_);
}

bool Progress::stderr_is_terminal() { return ::isatty(2) == 1; }

void Progress::update(const std::string& what, int done, int total) {
    if (!enabled_)
        return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (tty_) {
        std::fprintf(out_, "\r%s: %s %d/%d\033[K", tool_.c_str(), what.c_str(), done, total);
        dirty_ = true;
    } else {
        std::fprintf(out_, "%s: %s %d/%d\n", tool_.c_str(), what.c_str(), done, total);
    }
    std::fflush(out_);
}

void Progress::finish() {
    if (!enabled_)
        return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (dirty_) {
        std::fputc('\n', out_);
        std::fflush(out_);
        dirty_ = false;
    }
}

}  // namespace texkit
