// Where a file an OBJ or MTL names is (obj.h's find_file): as written, then
// as another system's path, each part exactly and then ignoring case.
#include "texkit/scene/obj.h"

#include "obj_detail.h"

#include <algorithm>
#include <filesystem>

namespace texkit {

namespace fs = std::filesystem;

std::string obj_as_written(const std::string& name, const std::string& dir) {
    return !name.empty() && name[0] == '/' ? name : dir + name;
}

bool obj_where_it_says(const std::string& found, const std::string& name, const std::string& dir) {
    std::string slashed = name;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    return found == obj_as_written(name, dir) || found == obj_as_written(slashed, dir);
}

namespace {

bool regular_file(const std::string& path) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

using obj_detail::same_ignoring_case;

// The entry of folder dir ("" or ending in '/') named name, ignoring case.
std::string entry_ignoring_case(const std::string& dir, const std::string& name) {
    std::error_code ec;
    for (fs::directory_iterator it(dir.empty() ? "." : dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string entry = it->path().filename().string();
        if (same_ignoring_case(entry, name))
            return dir + entry;
    }
    return "";
}

// rel ('/'-separated) under dir, each part matched exactly or else ignoring
// case; "" unless that is a regular file.
std::string path_ignoring_case(const std::string& dir, const std::string& rel) {
    std::string at = dir;
    size_t i = 0;
    while (i < rel.size()) {
        size_t j = rel.find('/', i);
        j = j == std::string::npos ? rel.size() : j;
        const std::string part = rel.substr(i, j - i);
        i = j + 1;
        if (part.empty() || part == ".")
            continue;
        std::error_code ec;
        std::string next = at + part;
        if (!fs::exists(next, ec) && (part == ".." || (next = entry_ignoring_case(at, part)).empty()))
            return "";
        at = next + (j < rel.size() ? "/" : "");
    }
    return regular_file(at) ? at : "";
}

}  // namespace

std::string find_file(const std::string& written, const std::string& dir) {
    std::string name = written;
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
        name = name.substr(1, name.size() - 2);
    if (name.empty())
        return "";
    if (regular_file(obj_as_written(name, dir)))
        return obj_as_written(name, dir);
    // Another system's path: its trailing parts next to dir, longest first
    // (for C:\Users\bob\tex\wood.png: Users/bob/tex/wood.png, ..., tex/wood.png,
    // wood.png), each exactly and then ignoring case.
    std::string slashed = name;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    for (size_t from = 0; from < slashed.size();) {
        const std::string rel = slashed.substr(from);
        if (rel[0] != '/') {
            if (regular_file(dir + rel))
                return dir + rel;
            const std::string found = path_ignoring_case(dir, rel);
            if (!found.empty())
                return found;
        }
        const size_t slash = slashed.find('/', from);
        from = slash == std::string::npos ? slashed.size() : slash + 1;
    }
    return "";
}

}  // namespace texkit
