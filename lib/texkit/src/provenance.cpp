#include "texkit/provenance.h"

#include "texkit/farmhash.h"
#include "texkit/pipes.h"
#include "texkit/parallel.h"

#include <fstream>
#include <iterator>

#include "texkit/atomic.h"
#include "texkit/files.h"
#include "texkit/imageio.h"


#include <fcntl.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>

namespace texkit {

namespace {

std::string hex64(uint64_t v) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)v);
    return buf;
}

}  // namespace

void Provenance::add_to(ParamValueList& attrs) const {
    attrs.attribute("texkit:tool", tool);
    attrs.attribute("texkit:version", version);
    attrs.attribute("texkit:options", options);
    attrs.attribute("texkit:sourcehash", source_hash);
}

std::string hash_bytes(const void* data, size_t total, const std::string& layout) {
    // Fixed 4 MiB chunks hashed in parallel, combined in order: the same value
    // whatever the thread count.
    const char* bytes = static_cast<const char*>(data);
    const size_t chunk = size_t(4) << 20;
    const size_t nchunks = (total + chunk - 1) / chunk;
    std::vector<uint64_t> parts(nchunks + 1);
    texkit::parallel_for(int64_t(0), int64_t(nchunks), [&](int64_t i) {
        size_t begin = size_t(i) * chunk;
        size_t len = std::min(chunk, total - begin);
        parts[size_t(i)] = fingerprint64(bytes + begin, len);
    }, parallel_options(0));
    parts[nchunks] = fingerprint64(layout.data(), layout.size());
    return hex64(fingerprint64(reinterpret_cast<const char*>(parts.data()),
                                               parts.size() * sizeof(uint64_t)));
}

std::string hash_pixels(const Image& img) {
    std::string layout = std::to_string(img.width) + "x" + std::to_string(img.height) + "x" +
                         std::to_string(img.nchannels) + ":float";
    for (const auto& n : img.channelnames)
        layout += ":" + n;
    return hash_bytes(img.pixels.data(), img.pixels.size() * sizeof(float), layout);
}

std::string hash_string(const std::string& s) {
    return hex64(fingerprint64(s.data(), s.size()));
}

bool up_to_date(const std::string& output, const std::vector<std::string>& inputs,
                const Provenance& p) {
    // Content, not file times: on a cluster the nodes' clocks differ, and a
    // file's time is the clock of whichever node wrote it (or of the file
    // server). The provenance holds the hash of what the output was made
    // from, so a time can only ever say "maybe changed", which the hash
    // answers anyway.
    struct stat out_st;
    if (::stat(output.c_str(), &out_st) != 0)
        return false;
    for (const auto& in : inputs) {
        struct stat in_st;
        if (::stat(in.c_str(), &in_st) != 0)
            return false;
    }
    try {
        ImageSpec spec = read_spec(output);
        return spec.get_string_attribute("texkit:tool") == p.tool &&
               spec.get_string_attribute("texkit:version") == p.version &&
               spec.get_string_attribute("texkit:options") == p.options &&
               spec.get_string_attribute("texkit:sourcehash") == p.source_hash;
    } catch (...) {
        return false;  // unreadable output: rebuild it
    }
}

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
    commit_with_depfile(std::vector<AtomicFile*>{&output}, depfile, deps);
}

void commit_with_depfile(const std::vector<AtomicFile*>& outputs, const std::string& depfile,
                         const std::vector<std::string>& deps) {
    std::unique_ptr<AtomicFile> dep;
    if (!depfile.empty()) {
        std::vector<std::string> targets;
        for (const AtomicFile* f : outputs)
            targets.push_back(f->final_path());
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

bool skip_when_up_to_date(bool update, const std::vector<std::string>& outputs,
                          const std::vector<std::string>& deps, const Provenance& p,
                          const std::string& depfile) {
    if (!update)
        return false;
    for (const auto& f : outputs)
        if (!up_to_date(f, deps, p))
            return false;
    mark_up_to_date(outputs, depfile, deps);
    return true;
}

void mark_up_to_date(const std::vector<std::string>& outputs, const std::string& depfile,
                     const std::vector<std::string>& deps) {
    for (const auto& f : outputs)
        if (::utimensat(AT_FDCWD, f.c_str(), nullptr, 0) != 0)
            throw Error(f, std::string("cannot set its time (up to date): ") + std::strerror(errno));
    if (!depfile.empty())
        write_depfile(depfile, outputs, deps);
}

namespace {

// What add_datetime() writes into OpenEXR and TIFF when no date is known.
constexpr const char* kNoDate = "1970:01:01 00:00:00";

}  // namespace

std::string output_datetime(const std::string& recorded) {
    const char* sde = std::getenv("SOURCE_DATE_EPOCH");
    if (!sde || !*sde)  // (empty is unset)
        return recorded == kNoDate ? std::string() : recorded;
    char* end = nullptr;
    errno = 0;
    const long long seconds = std::strtoll(sde, &end, 10);
    const bool digits = std::strspn(sde, "0123456789") == std::strlen(sde);
    if (!digits || errno || *end || seconds > 253402300799LL)
        throw UsageError("SOURCE_DATE_EPOCH", std::string("'") + sde +
                                                  "' is not a number of seconds since 1970-01-01 "
                                                  "00:00:00 UTC (0 to 253402300799)");
    const std::time_t t = std::time_t(seconds);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y:%m:%d %H:%M:%S", &tm);
    return buf;
}

void add_datetime(ParamValueList& attrs, const std::string& output,
                  const std::string& recorded) {
    std::string date = output_datetime(recorded);
    if (date.empty() && !has_extension(output, {"png"}))
        date = kNoDate;
    if (!date.empty())
        attrs.attribute("DateTime", date);
}

std::string recorded_datetime(const std::string& image) {
    if (image.empty() || image == "-")
        return "";  // standard input is read once, by the run itself
    try {
        return read_spec(image).get_string_attribute("DateTime");
    } catch (const std::exception&) {
        return "";
    }
}

std::string hash_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path, "cannot be read");
    // One read of the whole file where its size is known (a byte at a time
    // through a stream iterator took 0.8 s for a 100 MB OBJ); the same bytes,
    // so the same hash.
    std::vector<char> bytes;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size >= 0 && in) {
        bytes.resize(size_t(size));
        if (!in.read(bytes.data(), size))
            throw Error(path, "cannot be read");
    } else {
        in.clear();
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    return hash_bytes(bytes.data(), bytes.size(), "file");
}

std::string hash_files(const std::vector<std::string>& paths) {
    std::string sources;
    for (const auto& f : paths)
        sources += f + "=" + hash_file(f) + "\n";
    return hash_string(sources);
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
