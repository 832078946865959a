// The steps of run_mipgen() (mipgen.cpp, the operation): its input
// (mipgen_read.cpp), its outputs (mipgen_write.cpp), and the levels made in
// memory or as a cascade of bands (mipgen_cascade.cpp). Private to them.
#pragma once

#include "texkit/sys/atomic.h"
#include "texkit/io/imageio.h"
#include "texkit/io/inputs.h"
#include "texkit/ops/mipgen.h"
#include "texkit/sys/progress.h"
#include "texkit/io/outputs.h"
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
    TextureLayout layout;              // the format ("openexr" or "tiff"), --tile, --compression
    TypeDesc type;                     // -d, else unknown until settled
    std::string out_cs;                // --out-colorspace, else "" until settled
    bool data = false;                 // --data or --normal-map: no colour conversion
    std::vector<std::string> outputs;  // the texture, the contact sheet, the depfile
    BlockFormat blocks;                // a GPU texture's (settle_gpu_type)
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

// Level 0: in its file's 8/16-bit codes when nothing has to change it,
// otherwise a float Image.
struct MipgenSource {
    SourceInfo info;                     // as the file says
    std::unique_ptr<SourceCodes> codes;  // level 0 in its codes, or null
    Image img;                           // level 0 as floats, when codes is null
    ChannelRange clamp;                  // the range levels are clamped to (clamp_range), or none
    std::vector<Image> mipimages;        // --mipimage's levels 1, 2, ..., as read
    int width() const { return codes ? codes->width() : img.width; }
    int height() const { return codes ? codes->height() : img.height; }
};

// 2. Level 0 read (in.read_options()), in its codes when nothing has to
// change it.
MipgenSource read_source(const MipgenOptions& o, const RunInput& in, const ColorConfig& config,
                         Progress& progress, Laps& laps, const Log& log);

// 3. Level 0 as it will be filtered: NaN and Inf refused or repaired,
// resized to a power of two (--resize), normals renormalised.
void prepare_level0(const MipgenOptions& o, MipgenSource& src, const Log& log);

// Every file a run writes besides the depfile: the texture, then the
// contact sheet and the per-level files when asked for.
std::vector<std::string> all_outputs(const MipgenOptions& o, const SourceInfo& info);

// The --levels-out file of every level, none of them an input.
std::vector<std::string> level_files(const MipgenOptions& o, const MipgenPlan& plan,
                                     size_t nlevels);

// 5. Filter the levels and write them as they come: each level is written
// in a second thread while the next one is filtered (writing is one
// stream, filtering is parallel), and a level is dropped once it is
// written and filtered from, unless a per-level view still needs it.
// Every level is computed the same way whatever the timing, so the bytes
// do not depend on it. Returns the levels kept (levels[0] is unused: level
// 0 is src's).
std::vector<std::unique_ptr<Image>> write_levels(const MipgenOptions& o, const ColorConfig& config,
                                                 const TextureWriteOptions& wo,
                                                 const std::vector<LevelSize>& sizes,
                                                 MipgenSource& src, RunOutputs& out,
                                                 Progress& progress);

// 6. The per-level views: --levels-out files and the --contact-sheet, dated
// as the texture (add_datetime() of the date the source records), never
// by the clock.
void write_level_views(const MipgenOptions& o, const ColorConfig& config, const MipgenPlan& plan,
                       MipgenSource& src, const std::vector<std::unique_ptr<Image>>& levels,
                       const std::vector<std::string>& level_names, const std::string& recorded,
                       RunOutputs& out);

// The per-level views (--levels-out, --contact-sheet) need every level.
bool keeps_all_levels(const MipgenOptions& o);

// 2. How level 0 is read: linear, premultiplied, within the limits.
ReadOptions read_options(const MipgenOptions& o, bool data);

// The provenance the output records and -u compares, and the files it
// depends on.
Provenance make_provenance(const MipgenOptions& o, const ColorConfig& config,
                           const std::string& source_hash);
Provenance make_provenance(const MipgenOptions& o, const ColorConfig& config, const MipgenSource& src);
std::vector<std::string> dependencies(const MipgenOptions& o, const ColorConfig& config);
MipgenResult report_up_to_date(const MipgenOptions& o, const Log& log);

// 4. The output type and colour space, and the texture's layout and
// metadata.
void settle_gpu_type(const MipgenOptions& o, const ColorConfig& config, const SourceInfo& info, MipgenPlan& plan,
                     const Log& log);
void settle_output_type(const MipgenOptions& o, const ColorConfig& config,
                        const SourceInfo& info, MipgenPlan& plan, const Log& log);
TextureWriteOptions texture_options(const MipgenOptions& o, const MipgenPlan& plan, const RunInput& in);

// 7. What was made, logged.
MipgenResult made(const MipgenOptions& o, const MipgenPlan& plan, const std::vector<LevelSize>& sizes,
                  const Log& log);

// 1. What can be checked before reading a pixel (mipgen.cpp), and the
// colour spaces named on the command line, in the config.
MipgenPlan check_options(const MipgenOptions& o);
void check_colour_spaces(const MipgenOptions& o, const ColorConfig& config, MipgenPlan& plan);

// A UDIM set's run (mipgen_udim.cpp): INPUT and -o hold a tile token
// (udim.h); and what it refuses before reading a pixel.
MipgenResult run_udim_set(const MipgenOptions& o, const Log& log);
void check_udim_options(const MipgenOptions& o);

// The whole run as a cascade of bands, when it applies (else nullopt).
std::optional<MipgenResult> run_cascade(const MipgenOptions& o, const RunInput& in,
                                        const ColorConfig& config, MipgenPlan plan,
                                        Progress& progress, Laps& laps, const Log& log);

}  // namespace texkit::mipgen_detail
