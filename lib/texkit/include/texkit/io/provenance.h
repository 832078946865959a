// Provenance: what made an asset, so a later step can check what it was given.
//
// Every asset carries
//     texkit:tool        the tool that made it ("mipgen")
//     texkit:version     texkit's version
//     texkit:options     the canonical string of the options that shape pixels
//     texkit:sourcehash  a 64-bit hash of the source pixels, as hex
// and -u/--update skips the work when an existing output carries the same
// four values, whatever the files' times say (nodes of a cluster disagree on
// the clock); it then sets the outputs' times to now, so that make, which ran
// the rule because some prerequisite is newer, sees them made.
//
// Dates: an output carries the DateTime of add_datetime(), never the clock
// nor a file's time, so that the same inputs give the same bytes.
#pragma once

#include "texkit/core/hash.h"    // the hashes the provenance records
#include "texkit/core/spec.h"
#include "texkit/imaging/color.h"
#include "texkit/sys/depfile.h"  // what -u writes when it skips

#include <string>
#include <vector>

namespace texkit {

struct Provenance {
    std::string tool;
    std::string version;
    std::string options;
    std::string source_hash;
    void add_to(ParamValueList& attrs) const;
};


// The colour config in a provenance: its identity (a hash of where it was
// read from and OCIO's cache id), which texkit:options records as ocio=, and
// the file it was read from, a dependency of every output (none for the
// built-in config).
std::string config_identity(const ColorConfig& config);
void add_config_dependency(std::vector<std::string>& deps, const ColorConfig& config);

// True when output and every input exist, and output carries exactly this
// provenance (file times are not compared).
bool up_to_date(const std::string& output, const std::vector<std::string>& inputs,
                const Provenance& p);

// -u found the outputs up to date: their times are set to now (a rule that
// make ran because a prerequisite is newer than them is then done, and is
// not run again at the next make), and the depfile (when named) is written
// again, with the outputs as its targets.
void mark_up_to_date(const std::vector<std::string>& outputs, const std::string& depfile,
                     const std::vector<std::string>& deps);

// The date an output records, "YYYY:MM:DD hh:mm:ss" in UTC: the time of
// SOURCE_DATE_EPOCH when it is set (reproducible-builds.org), else recorded
// (the source image's own DateTime), else "" (no date is known; so is a
// recorded 1970:01:01 00:00:00, what add_datetime writes for none). Never
// the clock nor a file's time. Throws UsageError("SOURCE_DATE_EPOCH", ...) when
// the variable is set but not a whole number of seconds from 0 to
// 253402300799 (the end of 9999); set but empty is unset.
std::string output_datetime(const std::string& recorded = "");
// Sets the DateTime of attrs, the attributes of the file output, to
// output_datetime(recorded). With no date known, a PNG gets none (no tIME
// chunk), and OpenEXR and TIFF files 1970:01:01 00:00:00: without one,
// OpenImageIO would write the clock's into them.
void add_datetime(ParamValueList& attrs, const std::string& output,
                  const std::string& recorded = "");

}  // namespace texkit
