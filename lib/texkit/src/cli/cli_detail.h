// What the cli layer's files share (validators.cpp, options.cpp,
// messages.cpp, run_tool.cpp, completion.cpp). Private to them.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace texkit::cli_detail {

inline std::string join(const std::vector<std::string>& words, const std::string& sep = ", ") {
    std::string s;
    for (const auto& w : words)
        s += (s.empty() ? "" : sep) + w;
    return s;
}

// The text as a whole number or a finite number, or an error message.
std::string parse_number(const std::string& text, bool whole, double& out);

// Whether opt has the validator of that name (one_of()'s "words",
// colour_space()'s "colorspace").
bool has_validator(CLI::Option* opt, const std::string& name);

// The one line (without "TOOL: error: ") for a CLI11 parse error
// (messages.cpp): CLI11's message in the house style.
std::string usage_message(CLI::App& app, const std::string& tool, const CLI::ParseError& e,
                          const std::vector<std::string>& args);

}  // namespace texkit::cli_detail
