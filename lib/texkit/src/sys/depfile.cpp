#include "texkit/sys/depfile.h"

#include "texkit/sys/atomic.h"
#include "texkit/sys/files.h"
#include "texkit/sys/pipes.h"

#include <memory>

namespace texkit {

namespace {

std::string make_escape(const std::string& path) {
    std::string r;
    for (char c : path) {
        if (c == ' ' || c == '#' || c == '\\' || c == ':')
            r += '\\';
        if (c == '$')
            r += '$';
        r += c;
    }
    return r;
}

}  // namespace

void commit_with_depfile(AtomicFile& output, const std::string& depfile,
                         const std::vector<std::string>& deps) {
    commit_with_depfile(std::vector<AtomicFile*>{&output}, depfile, {output.final_path()}, deps);
}

void commit_with_depfile(const std::vector<AtomicFile*>& outputs, const std::string& depfile,
                         const std::vector<std::string>& targets, const std::vector<std::string>& deps) {
    std::unique_ptr<AtomicFile> dep;
    if (!depfile.empty()) {
        dep = std::make_unique<AtomicFile>(depfile);
        write_text_file(dep->temp_path(), depfile, depfile_text(targets, deps));
    }
    commit_all(outputs);
    if (dep)
        dep->commit();
}

void write_depfile(const std::string& depfile, const std::vector<std::string>& targets,
                   const std::vector<std::string>& deps) {
    AtomicFile f(depfile);
    write_text_file(f.temp_path(), depfile, depfile_text(targets, deps));
    f.commit();
}

std::string depfile_text(const std::vector<std::string>& targets,
                         const std::vector<std::string>& deps) {
    std::string s;
    for (size_t i = 0; i < targets.size(); ++i)
        s += (i ? " " : "") + make_escape(targets[i]);
    s += ":";
    // Standard input is no file make can name (pipes.h).
    std::vector<std::string> files;
    for (const auto& d : deps)
        if (!is_spooled_stdin(d))
            files.push_back(d);
    for (const auto& d : files)
        s += " " + make_escape(d);
    s += "\n";
    // Empty rules for the dependencies, so a deleted input does not break
    // make; not for names with '%', which would make them pattern rules.
    for (const auto& d : files)
        if (d.find('%') == std::string::npos)
            s += make_escape(d) + ":\n";
    return s;
}

}  // namespace texkit
