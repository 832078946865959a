// The steps of run_mipgen() that its two ways of making the levels share:
// in memory (mipgen.cpp) and as a cascade of bands (mipgen_cascade.cpp).
// Private to those two files.
#pragma once

#include "texkit/sys/atomic.h"
#include "texkit/io/imageio.h"
#include "texkit/ops/mipgen.h"
#include "texkit/sys/progress.h"
#include "texkit/io/provenance.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace texkit::mipgen_detail {

// What the checks settle before a pixel is read. type and out_cs are the
// options' until settle_output_type() completes them from the source.
struct MipgenPlan {
    std::string format;                // "openexr" or "tiff"
    TypeDesc type;               // -d, else unknown until settled
    std::string out_cs;                // --out-colorspace, else "" until settled
    bool data = false;                 // --data or --normal-map: no colour conversion
    std::vector<std::string> outputs;  // the texture, the contact sheet, the depfile
};

// The run's outputs: temporaries, committed together at the end.
class Temporaries {
public:
    AtomicFile& add(const std::string& path) {
        files_.push_back(std::make_unique<AtomicFile>(path));
        return *files_.back();
    }
    void commit_all() {
        for (auto& f : files_)
            f->commit();
    }

private:
    std::vector<std::unique_ptr<AtomicFile>> files_;
};

// Wall-clock laps for the log: "read in 0.12 s".
class Laps {
public:
    std::string lap(const char* what) {
        char buf[64];
        const auto now = std::chrono::steady_clock::now();
        std::snprintf(buf, sizeof buf, "%s in %.2f s", what,
                      std::chrono::duration<double>(now - start_).count());
        start_ = now;
        return std::string(buf);
    }

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// The per-level views (--levels-out, --contact-sheet) need every level.
bool keeps_all_levels(const MipgenOptions& o);

// 2. How level 0 is read: linear, premultiplied, within the limits.
ReadOptions read_options(const MipgenOptions& o, bool data);

// The provenance the output records and -u compares, and the files it
// depends on.
Provenance make_provenance(const MipgenOptions& o, const ColorConfig& config,
                           const std::string& source_hash);
std::vector<std::string> dependencies(const MipgenOptions& o, const ColorConfig& config);
MipgenResult report_up_to_date(const MipgenOptions& o, const SourceInfo& info,
                               const std::vector<std::string>& deps, const Log& log);

// 4. The output type and colour space, and the texture's layout and
// metadata.
void settle_output_type(const MipgenOptions& o, const ColorConfig& config,
                        const SourceInfo& info, MipgenPlan& plan, const Log& log);
TextureWriteOptions texture_options(const MipgenOptions& o, const MipgenPlan& plan);

// 7. The depfile, then every temporary committed; what was made, logged.
void commit_outputs(const MipgenOptions& o, const std::vector<std::string>& outputs,
                    const std::vector<std::string>& deps, Temporaries& temps);
MipgenResult made(const MipgenOptions& o, const MipgenPlan& plan, const std::vector<LevelSize>& sizes,
                  const Log& log);

// The whole run as a cascade of bands, when it applies (else nullopt).
std::optional<MipgenResult> run_cascade(const MipgenOptions& o, const ColorConfig& config,
                                        MipgenPlan plan, Progress& progress, Laps& laps,
                                        const Log& log);

}  // namespace texkit::mipgen_detail
