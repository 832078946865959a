// The command line that spheremap and cubemap2sphere share: their options
// and their main, around run_spheremap (ops/spheremap.h).
#pragma once

#include "texkit/ops/spheremap.h"

#include <CLI/CLI.hpp>

#include <string>

namespace texkit {

// The options the two tools share, into app (Mapping, Output and Common
// groups); layout receives --layout's word.
void add_spheremap_options(CLI::App& app, SpheremapOptions& opts, std::string& layout);
// The tool once app holds its options: run_tool (cli.h) with --layout's
// word, '-' for standard input and output, and the check or the run.
int spheremap_main(const std::string& tool, CLI::App& app, int argc, char** argv, SpheremapOptions& opts,
                   const std::string& layout);

}  // namespace texkit
