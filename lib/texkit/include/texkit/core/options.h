// The options every tool shares (add_common_options in cli.h declares them on
// a command line): a plain struct, so that the operations below the command
// line take them without CLI11.
#pragma once

#include "texkit/core/limits.h"

#include <string>

namespace texkit {

struct CommonOptions {
    int threads = 0;          // 0: all cores
    bool quiet = false;       // -q: no warnings, no progress
    bool verbose = false;     // -v: explain, and log every stage with its time
    bool progress = false;    // --progress: even when stderr is no terminal
    bool update = false;      // -u: skip when up to date
    std::string colorconfig;  // --colorconfig
    std::string depfile;      // --depfile
    std::string format;       // --format: of -o - (standard output; pipes.h)
    bool check_args = false;  // --check-args: check the options, do nothing
    Limits limits;
};

}  // namespace texkit
