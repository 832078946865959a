#include "fuzz_common.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace texkit_fuzz {

namespace {

struct Scratch {
    std::string dir;
    Scratch() {
        const char* t = std::getenv("TMPDIR");
        std::string tmpl = std::string(t && *t ? t : "/tmp") + "/texkit-fuzz-XXXXXX";
        if (!::mkdtemp(tmpl.data()))
            finding("cannot make a scratch folder in " + tmpl);
        dir = tmpl;
    }
    ~Scratch() {
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
    }
};

}  // namespace

const std::string& scratch_dir() {
    static Scratch s;
    return s.dir;
}

std::string write_scratch(const std::string& name, const uint8_t* data, size_t size) {
    const std::string path = scratch_dir() + "/" + name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    out.close();
    if (!out)
        finding("cannot write " + path);
    return path;
}

std::string write_scratch(const std::string& name, const std::string& text) {
    return write_scratch(name, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

void finding(const std::string& what) {
    std::fprintf(stderr, "texkit fuzz finding: %s\n", what.c_str());
    std::fflush(stderr);
    std::abort();
}

}  // namespace texkit_fuzz
