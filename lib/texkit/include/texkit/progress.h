// Progress on stderr for long work: shown when stderr is a terminal (one line
// redrawn in place) or when forced with --progress (then, into a log, plain
// lines), never otherwise. Thread-safe.
#pragma once

#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>

namespace texkit {

class Progress {
public:
    Progress(std::string tool, bool enabled);
    ~Progress();
    // Reports "tool: what done/total".
    void update(const std::string& what, int done, int total);
    void finish();
    bool enabled() const { return enabled_; }
    // True when stderr is a terminal.
    static bool stderr_is_terminal();

private:
    std::string tool_;
    bool enabled_;
    bool tty_;
    bool dirty_ = false;
    std::FILE* out_ = nullptr;
    std::mutex mutex_;
};

}  // namespace texkit
