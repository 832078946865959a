#include "texkit/sys/log.h"

#include "texkit/sys/progress.h"  // write_stderr_line

namespace texkit {

void Log::warn(const std::string& msg) const {
    if (!quiet_)
        write_stderr_line(tool_ + ": warning: " + msg);
}

void Log::info(const std::string& msg) const {
    if (verbose_)
        write_stderr_line(tool_ + ": " + msg);
}

}  // namespace texkit
