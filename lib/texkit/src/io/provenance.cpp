#include "texkit/io/provenance.h"

#include "texkit/io/gputexture.h"

#include "texkit/core/error.h"
#include "texkit/io/imageio.h"
#include "texkit/sys/files.h"

#include <fcntl.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>

namespace texkit {

void Provenance::add_to(ParamValueList& attrs) const {
    attrs.attribute("texkit:tool", tool);
    attrs.attribute("texkit:version", version);
    attrs.attribute("texkit:options", options);
    attrs.attribute("texkit:sourcehash", source_hash);
}


std::string config_identity(const ColorConfig& config) {
    return hash_string(config.source() + "\n" + config.cache_id());
}

void add_config_dependency(std::vector<std::string>& deps, const ColorConfig& config) {
    if (config.source() != "built-in")
        deps.push_back(config.source());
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
        // (A DDS file keeps only the provenance's fingerprint: gputexture.h.)
        const std::string fingerprint = spec.get_string_attribute("texkit:provenancefingerprint");
        if (!fingerprint.empty())
            return fingerprint == provenance_fingerprint(p.tool, p.version, p.options, p.source_hash);
        return spec.get_string_attribute("texkit:tool") == p.tool &&
               spec.get_string_attribute("texkit:version") == p.version &&
               spec.get_string_attribute("texkit:options") == p.options &&
               spec.get_string_attribute("texkit:sourcehash") == p.source_hash;
    } catch (...) {
        return false;  // unreadable output: rebuild it
    }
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

}  // namespace texkit
