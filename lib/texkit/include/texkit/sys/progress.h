// Progress on stderr for long work, the same in every tool:
//   - on a terminal, one line redrawn in place (at most ten times a second):
//     "mipgen: levels 3/7  43%  ETA 0:05", the ETA being the stage's
//     (elapsed * left / done), erased when the work is done;
//   - with --progress and stderr not a terminal (a log), plain lines, one at
//     each tenth of a stage and at its end: "mipgen: levels 3/7";
//   - otherwise nothing; -q keeps the terminal quiet too (--progress still
//     forces it);
//   - with -v, each stage's time when it ends: "mipgen: levels: 7/7 in 0.18 s".
// Thread-safe. Messages (Log, errors) go through write_stderr_line, which
// clears a progress line drawn on the terminal first.
#pragma once

#include "texkit/core/rows.h"

#include <atomic>
#include <string>

namespace texkit {

struct CommonOptions;

// True when stderr is a terminal; settled at the first call (run_tool makes
// it first, before any codec points descriptor 2 at /dev/null).
bool stderr_is_terminal();

// Writes one line to stderr (a descriptor of its own, so that a codec kept
// quiet does not swallow it), after clearing a drawn progress line.
void write_stderr_line(const std::string& line);

// "7s", "1:05", "1:02:03".
std::string format_eta(double seconds);

class Progress {
public:
    // Shown with common.progress, or on a terminal unless common.quiet;
    // stages logged with common.verbose.
    Progress(std::string tool, const CommonOptions& common);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // Reports "tool: what done/total"; a new what starts a new stage.
    void update(const std::string& what, int done, int total);
    void finish();
    bool enabled() const { return shown_ || verbose_; }
    static bool stderr_is_terminal() { return texkit::stderr_is_terminal(); }

    // The terminal line of a stage: "what done/total  43%  ETA 0:05" (no ETA
    // before the first unit of work is done, nor at the end).
    static std::string terminal_text(const std::string& what, int done, int total, double elapsed);

private:
    std::string tool_;
    bool shown_, verbose_, tty_;
    std::string stage_;        // the stage being reported
    double stage_start_ = 0;   // when it started: when the stage before it ended
    double last_event_ = 0;    // the last report (or the construction)
    double last_draw_ = -1e9;  // when the terminal line was last drawn
    int last_tenth_ = -1;      // the tenth last written to a log
    bool stage_ended_ = false;
};

// A RowSource that reports the rows a writer reads from it as a stage of
// progress ("writing rows 512/2048"); everything else is the source's.
class ProgressRows final : public RowSource {
public:
    ProgressRows(const RowSource& source, Progress& progress, std::string what)
        : src_(source), progress_(progress), what_(std::move(what)) {}
    int width() const override { return src_.width(); }
    int height() const override { return src_.height(); }
    int nchannels() const override { return src_.nchannels(); }
    int alpha_channel() const override { return src_.alpha_channel(); }
    const std::vector<std::string>& channelnames() const override { return src_.channelnames(); }
    const float* row(int y, std::vector<float>& scratch) const override {
        const float* r = src_.row(y, scratch);
        progress_.update(what_, rows_ += 1, height());
        return r;
    }
    void done_before(int y, Consumer who) const override { src_.done_before(y, who); }
    bool frees_rows() const override { return src_.frees_rows(); }
    bool codes(int y0, int y1, TypeDesc t, const std::string& cs, bool unassociated,
               void* dst) const override {
        const bool ok = src_.codes(y0, y1, t, cs, unassociated, dst);
        if (ok)
            progress_.update(what_, rows_ += y1 - y0, height());
        return ok;
    }

private:
    const RowSource& src_;
    Progress& progress_;
    std::string what_;
    mutable std::atomic<int> rows_{0};
};

}  // namespace texkit
