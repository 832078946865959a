// The replay driver: a main() for a fuzz target built without libFuzzer
// (with any compiler), which runs every file it is given, and every regular
// file under every folder it is given, through LLVMFuzzerTestOneInput once.
//   texkit_replay_TARGET [--ext a,b,...] [--not-ext a,b,...] PATH...
// --ext keeps only the files of those extensions under the folders that
// follow it, --not-ext drops them; a file named itself is always run. A finding
// crashes the driver as it crashes the fuzzer; ctest runs it on the seeds,
// the minimised crashes and the bad-file corpus (tests/cli/corrupt/corpus/).
// No input at all (every path empty or missing, or filtered out) is a
// failure: exit 1.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace fs = std::filesystem;

namespace {

std::set<std::string> words(const std::string& list) {
    std::set<std::string> out;
    std::stringstream s(list);
    for (std::string w; std::getline(s, w, ',');)
        if (!w.empty())
            out.insert(w);
    return out;
}

std::string extension(const fs::path& p) {
    std::string e = p.extension().string();
    return e.empty() ? e : e.substr(1);
}

struct Filter {
    std::set<std::string> only, skip;
    bool keeps(const fs::path& p) const {
        const std::string e = extension(p);
        return (only.empty() || only.count(e)) && !skip.count(e);
    }
};

// The regular files a path names (itself, or those under a folder, sorted so
// that a failure is reproducible); FIFOs and devices are never read.
void add_inputs(const std::string& path, const Filter& filter, std::vector<fs::path>& files) {
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) {
        files.push_back(path);
        return;
    }
    if (!fs::is_directory(path, ec))
        return;  // a corpus folder that does not exist yet is empty
    std::vector<fs::path> found;
    for (const auto& e : fs::recursive_directory_iterator(path, ec))
        if (e.is_regular_file(ec) && filter.keeps(e.path()))
            found.push_back(e.path());
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
}

}  // namespace

int main(int argc, char** argv) {
    Filter filter;
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if ((a == "--ext" || a == "--not-ext") && i + 1 < argc)
            (a == "--ext" ? filter.only : filter.skip) = words(argv[++i]);
        else
            add_inputs(a, filter, files);
    }
    for (const fs::path& f : files) {
        std::fprintf(stderr, "replay: %s\n", f.c_str());
        std::ifstream in(f, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    }
    // No input at all replayed nothing: a seed folder that moved, or a
    // filter that keeps nothing, would otherwise pass as "no finding".
    if (files.empty()) {
        std::fprintf(stderr, "replay: no input found under the paths given: nothing was replayed\n");
        return 1;
    }
    std::fprintf(stderr, "replay: %zu inputs, no finding\n", files.size());
    return 0;
}
