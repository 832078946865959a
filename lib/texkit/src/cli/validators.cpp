// The validators of option definitions (cli.h): their messages in the house
// style, and the words they accept, which --completion offers.
#include "texkit/cli/cli.h"

#include "cli_detail.h"

#include "texkit/sys/files.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace texkit {

using cli_detail::join;

CLI::Validator one_of(std::vector<std::string> words, char stop) {
    const std::string desc = "{" + join(words, ",") + "}";
    return CLI::Validator(
        [words = std::move(words), stop](std::string& value) -> std::string {
            const std::string key = stop ? value.substr(0, value.find(stop)) : value;
            if (std::find(words.begin(), words.end(), key) != words.end())
                return "";
            return "'" + key + "' is not one of " + join(words) + did_you_mean(key, words);
        },
        desc, "words");
}

CLI::Validator wrap_mode(std::vector<std::string> words) {
    CLI::Validator check = one_of(words);
    return CLI::Validator(
        [check, words](std::string& value) -> std::string {
            const size_t comma = value.find(',');
            if (comma == std::string::npos)
                return check(value);
            const std::string s = value.substr(0, comma), t = value.substr(comma + 1);
            const bool known = std::count(words.begin(), words.end(), s) &&
                               std::count(words.begin(), words.end(), t);
            return "'" + value + "' is two modes; give one for both axes, or one for each with " +
                   (known ? "--swrap " + s + " --twrap " + t : std::string("--swrap and --twrap"));
        },
        "{" + join(words, ",") + "}", "words");
}

namespace cli_detail {

// The text as a whole number or a finite number, or an error message.
std::string parse_number(const std::string& text, bool whole, double& out) {
    const char* s = text.c_str();
    char* end = nullptr;
    errno = 0;
    if (whole) {
        const long long v = std::strtoll(s, &end, 10);
        out = double(v);
    } else {
        out = std::strtod(s, &end);
    }
    const bool ok = !text.empty() && end && *end == '\0' && errno == 0 && std::isfinite(out) &&
                    !std::isspace(static_cast<unsigned char>(text[0]));
    if (ok)
        return "";
    return "'" + text + "' is not " + (whole ? "a whole number" : "a number");
}

bool has_validator(CLI::Option* opt, const std::string& name) {
    try {
        return opt->get_validator(name) != nullptr;
    } catch (const CLI::OptionNotFound&) {
        return false;
    }
}

}  // namespace cli_detail

namespace {

using cli_detail::parse_number;

std::string number_text(double v) {
    if (v == std::floor(v) && std::fabs(v) < 1e15)
        return std::to_string((long long)v);
    std::ostringstream s;
    s << v;
    return s.str();
}

CLI::Validator range_check(double lo, double hi, bool whole) {
    const std::string type = whole ? "INT" : "FLOAT";
    return CLI::Validator(
        [lo, hi, whole](std::string& value) -> std::string {
            double v = 0;
            std::string err = parse_number(value, whole, v);
            if (err.empty() && (v < lo || v > hi))
                err = "must be between " + number_text(lo) + " and " + number_text(hi) + ", not " + value;
            return err;
        },
        type + " in [" + number_text(lo) + " - " + number_text(hi) + "]", "range");
}

}  // namespace

CLI::Validator whole_number(long long lo, long long hi) { return range_check(double(lo), double(hi), true); }

CLI::Validator number(double lo, double hi) { return range_check(lo, hi, false); }

CLI::Validator existing_file() {
    return CLI::Validator(
        [](std::string& path) -> std::string {
            if (!file_exists(path))
                return "'" + path + "' does not exist";
            const std::string problem = input_file_problem(path);
            return problem.empty() ? problem : "'" + path + "' " + problem;
        },
        "FILE", "file");
}

CLI::Validator colour_space() {
    return CLI::Validator([](std::string&) { return std::string(); }, "", "colorspace");
}

using cli_detail::has_validator;

// The words of one_of(), kept in its description "{a,b,c}".
std::vector<std::string> option_words(CLI::Option* opt) {
    if (!has_validator(opt, "words"))
        return {};
    const std::string desc = opt->get_validator("words")->get_description();
    std::vector<std::string> words;
    std::string w;
    for (char c : desc.substr(1, desc.size() >= 2 ? desc.size() - 2 : 0) + ",") {
        if (c != ',')
            w += c;
        else if (!w.empty())
            words.push_back(w), w.clear();
    }
    return words;
}

bool takes_colour_space(CLI::Option* opt) { return has_validator(opt, "colorspace"); }

}  // namespace texkit
