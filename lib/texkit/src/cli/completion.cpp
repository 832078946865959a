// The bash completion script of a tool, made from its CLI11 definitions (so
// that it cannot drift from them): every option, the words of its one_of()
// or wrap_mode(), colour spaces from the config, files for the other values
// and the operands, nothing after an option that takes a number.
#include "texkit/cli/cli.h"
#include "cli_detail.h"
#include "texkit/version.h"

#include <map>

namespace texkit {

using cli_detail::join;

namespace {

enum class Complete { Nothing, Words, ColourSpaces, Files };

std::string base_type_of(const CLI::Option* opt) {
    const std::string t = opt->get_type_name();
    return t.substr(0, t.find(':'));
}

Complete what_follows(CLI::Option* opt) {
    if (takes_colour_space(opt))
        return Complete::ColourSpaces;
    if (!option_words(opt).empty())
        return Complete::Words;
    const std::string t = base_type_of(opt);
    return t == "INT" || t == "UINT" || t == "FLOAT" || t == "KEY=N" ? Complete::Nothing : Complete::Files;
}

std::vector<std::string> names_of(const CLI::Option* opt) {
    std::vector<std::string> names;
    for (const auto& s : opt->get_snames())
        names.push_back("-" + s);
    for (const auto& l : opt->get_lnames())
        names.push_back("--" + l);
    return names;
}

// One "case" branch: the options (a|b) and what completes after them.
std::string case_branch(const std::string& options, const std::string& action) {
    return "        " + options + ")\n            " + action + "\n            return 0 ;;\n";
}

}  // namespace

std::string bash_completion(CLI::App& app, const std::string& tool) {
    const std::string fn = "_texkit_" + tool;
    std::vector<std::string> every;
    std::map<std::string, std::vector<std::string>> by_action;  // action -> options
    std::vector<std::pair<std::string, std::string>> word_cases;
    for (CLI::Option* opt : app.get_options()) {
        if (opt->get_positional())
            continue;
        const auto names = names_of(opt);
        every.insert(every.end(), names.begin(), names.end());
        if (opt->get_items_expected_max() == 0)
            continue;  // a flag
        switch (what_follows(opt)) {
        case Complete::Words:
            word_cases.emplace_back(join(names, "|"), join(option_words(opt), " "));
            break;
        case Complete::ColourSpaces: by_action["colour"].push_back(join(names, "|")); break;
        case Complete::Nothing: by_action["nothing"].push_back(join(names, "|")); break;
        case Complete::Files: by_action["files"].push_back(join(names, "|")); break;
        }
    }
    std::string s = "# bash completion for " + tool + " (texkit " + kVersion + "), made by `" + tool +
                    " --completion bash`\n# from its option definitions. Installed in "
                    "share/bash-completion/completions/; or: source <(" + tool + " --completion bash)\n";
    s += fn + "_colorspaces() {\n"
         "    local i config=\n"
         "    for ((i = 1; i + 1 < ${#COMP_WORDS[@]}; i++)); do\n"
         "        [[ ${COMP_WORDS[i]} == --colorconfig ]] && config=${COMP_WORDS[i+1]}\n"
         "    done\n"
         "    \"${COMP_WORDS[0]}\" --completion colorspaces ${config:+\"$config\"} 2>/dev/null\n"
         "}\n";
    s += fn + "() {\n"
         "    local cur=${COMP_WORDS[COMP_CWORD]} opt=\n"
         "    ((COMP_CWORD > 0)) && opt=${COMP_WORDS[COMP_CWORD-1]}\n"
         "    # --option=value: bash splits the word at '='.\n"
         "    if [[ $cur == = ]]; then\n"
         "        cur=\n"
         "    elif [[ $opt == = ]] && ((COMP_CWORD > 1)); then\n"
         "        opt=${COMP_WORDS[COMP_CWORD-2]}\n"
         "    fi\n"
         "    case $opt in\n";
    for (const auto& [options, words] : word_cases)
        s += case_branch(options, "COMPREPLY=($(compgen -W '" + words + "' -- \"$cur\"))");
    if (by_action.count("colour"))
        s += case_branch(join(by_action["colour"], "|"),
                         "local IFS=$'\\n'\n            COMPREPLY=($(compgen -W \"$(" + fn +
                             "_colorspaces)\" -- \"$cur\"))");
    if (by_action.count("nothing"))
        s += case_branch(join(by_action["nothing"], "|"), "COMPREPLY=()");
    if (by_action.count("files"))
        s += case_branch(join(by_action["files"], "|"),
                         "COMPREPLY=($(compgen -f -- \"$cur\"))\n            compopt -o filenames 2>/dev/null");
    s += "    esac\n"
         "    if [[ $cur == -* ]]; then\n"
         "        COMPREPLY=($(compgen -W '" + join(every, " ") + "' -- \"$cur\"))\n"
         "        return 0\n"
         "    fi\n"
         "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
         "    compopt -o filenames 2>/dev/null\n"
         "    return 0\n"
         "}\n"
         "complete -F " + fn + " " + tool + "\n";
    return s;
}

}  // namespace texkit
