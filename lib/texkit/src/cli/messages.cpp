// Usage errors in the house style: CLI11's parse errors rewritten as one
// line, "--option: what is wrong", with the nearest option suggested.
#include "texkit/cli/cli.h"

#include "cli_detail.h"

#include <algorithm>
#include <cctype>

namespace texkit::cli_detail {

namespace {

using Args = std::vector<std::string>;

std::vector<std::string> long_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* opt : app.get_options())
        for (const auto& l : opt->get_lnames())
            names.push_back("--" + l);
    return names;
}

bool is_flag(const CLI::Option* opt) { return opt->get_items_expected_max() == 0; }

bool is_long_name(const CLI::App& app, const std::string& name) {
    const auto names = long_names(app);
    return std::find(names.begin(), names.end(), "--" + name) != names.end();
}

std::string unknown_option(const CLI::App& app, const std::string& name) {
    const std::string hint = did_you_mean(name, long_names(app), "");
    return name + ": unknown option" + (hint.empty() ? " (see '" + app.get_name() + " --help')" : hint);
}

// The message for the first argument that looks like an option and is not
// one of app's, or "". Follows CLI11's reading: "--name[=value]"; "-abc" as
// flags -a -b then -c, whose value may follow in the same word; "-1" and
// "-.5" are values. A long name after one dash ("-wrap") is taken for a typo.
std::string first_unknown_option(const CLI::App& app, const Args& args) {
    for (const std::string& a : args) {
        if (a == "--")
            break;
        if (a.size() < 2 || a[0] != '-')
            continue;
        if (a[1] == '-') {
            const std::string name = a.substr(0, a.find('='));
            if (!app.get_option_no_throw(name))
                return unknown_option(app, name);
            continue;
        }
        if (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.')
            continue;
        if (a.size() > 2 && is_long_name(app, a.substr(1)))
            return a + ": unknown option (did you mean -" + a + "?)";
        for (size_t k = 1; k < a.size(); ++k) {
            const CLI::Option* opt = app.get_option_no_throw(std::string("-") + a[k]);
            if (!opt)
                return unknown_option(app, k == 1 ? a : std::string("-") + a[k]);
            if (!is_flag(opt))
                break;  // the rest of the word is its value
        }
    }
    return "";
}

// The option that a CLI11 message is about: the first word of it that names
// one of app's options (CLI11 names it by get_name(): --long, -s or INPUT).
CLI::Option* option_named_in(CLI::App& app, const std::string& message) {
    std::string word;
    for (size_t i = 0; i <= message.size(); ++i) {
        const char c = i < message.size() ? message[i] : ' ';
        if (std::isspace(static_cast<unsigned char>(c)) || c == ':' || c == '=' || c == ',') {
            if (!word.empty())
                if (CLI::Option* opt = app.get_option_no_throw(word))
                    return opt;
            word.clear();
        } else {
            word += c;
        }
    }
    return nullptr;
}

std::string base_type(const CLI::Option* opt) {
    const std::string t = opt->get_type_name();
    return t.substr(0, t.find(':'));
}

// What one value of opt is: "a whole number", "one of a, b, c", "a value".
std::string value_kind(CLI::Option* opt) {
    const std::string t = base_type(opt);
    if (t == "INT" || t == "UINT")
        return "a whole number";
    if (t == "FLOAT")
        return "a number";
    const auto words = option_words(opt);
    if (!words.empty())
        return "one of " + join(words);
    return "a value";
}

// "--size: '512x512' is not a whole number (give one, e.g. --size 512)".
std::string conversion_message(CLI::Option* opt) {
    const std::string name = opt->get_name();
    if (is_flag(opt))
        return name + ": is a switch and takes no value";
    const std::string kind = value_kind(opt);
    const bool whole = kind == "a whole number";
    for (const std::string& r : opt->results()) {
        double v;
        if (kind != "a number" && !whole)
            break;
        if (parse_number(r, whole, v).empty())
            continue;
        std::string msg = name + ": '" + r + "' is not " + kind;
        const size_t x = r.find_first_of("xX,");
        if (x != std::string::npos && x > 0 && parse_number(r.substr(0, x), whole, v).empty())
            msg += " (it takes one, e.g. " + name + " " + r.substr(0, x) + ")";
        return msg;
    }
    return name + ": a value of the wrong kind; it takes " + kind;
}

// How many values follow the last occurrence of opt in args.
size_t values_given(const CLI::Option* opt, const Args& args) {
    size_t given = 0;
    bool after = false;
    for (const std::string& a : args) {
        if (a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1])) && a[1] != '.') {
            after = opt->check_name(a.substr(0, a.find('=')));
            if (after)
                given = a.find('=') != std::string::npos ? 1 : 0;
        } else if (after) {
            ++given;
        }
    }
    return given;
}

// "--tile: needs 2 whole numbers, got 1"; "--output: needs a value".
std::string count_message(CLI::Option* opt, const Args& args) {
    const std::string name = opt->get_name();
    const int want = opt->get_items_expected_min();
    const std::string kind = value_kind(opt);
    if (want <= 1)
        return name + ": needs " + kind;
    const size_t got = std::min<size_t>(values_given(opt, args), size_t(want) - 1);
    std::string what = kind == "a whole number" ? "whole numbers" : kind == "a number" ? "numbers" : "values";
    return name + ": needs " + std::to_string(want) + " " + what + ", got " + std::to_string(got);
}

std::string positional_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* opt : app.get_options())
        if (opt->get_positional())
            names.push_back(opt->get_name(true));
    return names.empty() ? "no arguments but options" : "one " + join(names, " and one ");
}

// An argument that nothing takes: a second input, or a word after an option
// that takes one value ("--wrap periodic clamp").
std::string extra_message(CLI::App& app, const std::string& tool, const Args& args) {
    const Args extras = app.remaining();
    if (extras.empty())
        return "";
    const std::string& extra = extras.front();
    const auto at = std::find(args.begin(), args.end(), extra);
    if (at != args.end() && at - args.begin() >= 2) {
        const CLI::Option* opt = app.get_option_no_throw(*(at - 2));
        if (opt && !is_flag(opt) && !opt->get_positional() && opt->get_items_expected_max() == 1)
            return extra + ": unexpected argument after '" + *(at - 2) + " " + *(at - 1) + "' (" +
                   opt->get_name() + " takes one value)";
    }
    return extra + ": unexpected argument (" + tool + " takes " + positional_names(app) + ")";
}

}  // namespace

// The one line (without "TOOL: error: ") for a CLI11 parse error.
std::string usage_message(CLI::App& app, const std::string& tool, const CLI::ParseError& e,
                          const Args& args) {
    const std::string unknown = first_unknown_option(app, args);
    if (!unknown.empty())
        return unknown;
    const std::string what = e.what();
    CLI::Option* opt = option_named_in(app, what);
    if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
        const std::string msg = extra_message(app, tool, args);
        if (!msg.empty())
            return msg;
    } else if (dynamic_cast<const CLI::ValidationError*>(&e)) {
        return what;  // our validators: "--option: what is wrong"
    } else if (opt && dynamic_cast<const CLI::ConversionError*>(&e)) {
        return conversion_message(opt);
    } else if (opt && dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
        return count_message(opt, args);
    } else if (opt && dynamic_cast<const CLI::RequiredError*>(&e)) {
        return opt->get_name() + ": missing (see '" + tool + " --help')";
    }
    return what + " (see '" + tool + " --help')";
}

}  // namespace texkit::cli_detail
