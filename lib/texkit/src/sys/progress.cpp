#include "texkit/sys/progress.h"

#include "texkit/core/options.h"
#include "texkit/sys/pipes.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>

namespace texkit {

namespace {

// stderr as the process started with it: a stream of its own on a duplicate
// of descriptor 2, so that a codec kept quiet meanwhile (QuietStderr in
// imageio.cpp points descriptor 2 at /dev/null while a thread decodes) does
// not silence the reports. One per process, like the terminal it stands for.
struct Stderr {
    std::mutex mutex;
    std::FILE* out = stderr;
    bool tty = false;
    bool line_drawn = false;  // a progress line is on the terminal

    Stderr() {
        tty = ::isatty(2) == 1;
        const int fd = ::dup(2);
        if (fd >= 0) {
            if (std::FILE* f = ::fdopen(fd, "w"))
                out = f;
            else
                ::close(fd);
        }
    }
    void clear_line() {
        if (line_drawn)
            std::fputs("\r\033[K", out);
        line_drawn = false;
    }
};

Stderr& stderr_state() {
    static Stderr* s = new Stderr;  // never destroyed: messages may come from any exit path
    return *s;
}

double now_seconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

bool stderr_is_terminal() { return stderr_state().tty; }

void write_stderr_line(const std::string& line) {
    Stderr& e = stderr_state();
    std::lock_guard<std::mutex> lock(e.mutex);
    e.clear_line();
    std::fputs(name_streams(line).c_str(), e.out);
    std::fputc('\n', e.out);
    std::fflush(e.out);
}

std::string format_eta(double seconds) {
    const long s = seconds < 0 ? 0 : long(seconds + 0.5);
    char buf[32];
    if (s < 60)
        std::snprintf(buf, sizeof buf, "%lds", s);
    else if (s < 3600)
        std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    return buf;
}

std::string Progress::terminal_text(const std::string& what, int done, int total, double elapsed) {
    std::string s = what + " " + std::to_string(done) + "/" + std::to_string(total);
    if (total <= 0)
        return s;
    s += "  " + std::to_string(int(100LL * done / total)) + "%";
    if (done > 0 && done < total)
        s += "  ETA " + format_eta(elapsed * double(total - done) / double(done));
    return s;
}

Progress::Progress(std::string tool, const CommonOptions& common)
    : tool_(std::move(tool)),
      shown_(common.progress || (stderr_is_terminal() && !common.quiet)),
      verbose_(common.verbose),
      tty_(stderr_is_terminal()),
      last_event_(now_seconds()) {}

Progress::~Progress() { finish(); }

void Progress::update(const std::string& what, int done, int total) {
    if (!shown_ && !verbose_)
        return;
    const double now = now_seconds();
    Stderr& e = stderr_state();
    std::lock_guard<std::mutex> lock(e.mutex);
    const bool new_stage = what != stage_;
    if (new_stage) {
        stage_ = what;
        stage_start_ = last_event_;  // the work began when the one before ended
        last_tenth_ = -1;
        stage_ended_ = false;
    }
    const bool end = done >= total && !stage_ended_;
    if (shown_ && tty_) {
        if (new_stage || end || now - last_draw_ >= 0.1) {
            std::fprintf(e.out, "\r%s: %s\033[K", tool_.c_str(),
                         terminal_text(what, done, total, now - stage_start_).c_str());
            e.line_drawn = true;
            last_draw_ = now;
        }
    } else if (shown_) {
        const int tenth = total > 0 ? int(10LL * done / total) : 0;
        if (new_stage || end || tenth > last_tenth_)  // reports from several threads may cross
            std::fprintf(e.out, "%s: %s %d/%d\n", tool_.c_str(), what.c_str(), done, total);
        last_tenth_ = std::max(last_tenth_, tenth);
    }
    if (end && verbose_) {
        e.clear_line();
        std::fprintf(e.out, "%s: %s: %d/%d in %.2f s\n", tool_.c_str(), what.c_str(), done, total,
                     now - stage_start_);
    }
    stage_ended_ = stage_ended_ || end;
    last_event_ = now;
    std::fflush(e.out);
}

void Progress::finish() {
    if (!shown_ || !tty_)
        return;
    Stderr& e = stderr_state();
    std::lock_guard<std::mutex> lock(e.mutex);
    e.clear_line();
    std::fflush(e.out);
}

}  // namespace texkit
