#include "texkit/progress.h"

#include <unistd.h>

#include <cstdio>

namespace texkit {

Progress::Progress(std::string tool, bool enabled)
    : tool_(std::move(tool)), enabled_(enabled), tty_(stderr_is_terminal()) {}

Progress::~Progress() { finish(); }

bool Progress::stderr_is_terminal() { return ::isatty(2) == 1; }

void Progress::update(const std::string& what, int done, int total) {
    if (!enabled_)
        return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (tty_) {
        std::fprintf(stderr, "\r%s: %s %d/%d\033[K", tool_.c_str(), what.c_str(), done, total);
        dirty_ = true;
    } else {
        std::fprintf(stderr, "%s: %s %d/%d\n", tool_.c_str(), what.c_str(), done, total);
    }
    std::fflush(stderr);
}

void Progress::finish() {
    if (!enabled_)
        return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (dirty_) {
        std::fputc('\n', stderr);
        dirty_ = false;
    }
}

}  // namespace texkit
