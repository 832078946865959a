// run_mipgen's input (mipgen_steps.h): level 0 read, in its codes or as
// floats, its provenance and dependencies, and level 0 prepared for filtering.
#include "mipgen_steps.h"
#include "mipgen_kind.h"
#include "mipgen_extras.h"

#include "texkit/ops/mipgen.h"
#include "texkit/core/parallel.h"
#include "texkit/sys/atomic.h"
#include "texkit/imaging/cascade.h"
#include "texkit/core/error.h"
#include "texkit/sys/files.h"
#include "texkit/io/imageio.h"
#include "texkit/sys/progress.h"
#include "texkit/io/provenance.h"
#include "texkit/version.h"
#include "texkit/core/spec.h"
#include "texkit/core/strutil.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstring>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <future>
#include <optional>
#include <sstream>

namespace texkit::mipgen_detail {

// 2. Read level 0: linear, premultiplied, within the limits.
ReadOptions read_options(const MipgenOptions& o, bool data) {
    ReadOptions ro;
    ro.limits = o.common.limits;
    ro.data = data;
    ro.colorspace = o.colorspace;
    ro.threads = o.common.threads;
    ro.allow_nonfinite = true;  // (refused or repaired by --fixnan, with its own message)
    return ro;
}


MipgenSource read_source(const MipgenOptions& o, const RunInput& in, const ColorConfig& config,
                         Progress& progress, Laps& laps, const Log& log) {
    const bool data = in.read_options().data;
    MipgenSource src;
    if (in.subimages() > 1)
        log.warn(o.input + ": holds " + std::to_string(in.subimages()) +
                 " subimages (a point light's shadow map?); only the first is pyramided: write six % files "
                 "and pyramid each");
    progress.update("reading", 0, 1);
    // Level 0 stays in the file's own 8/16-bit codes when nothing has to
    // change it (no resize, no renormalising): a quarter of the memory of
    // float, and its codes can be written back as they are.
    if (o.resize == ResizeMode::None && !o.mip.normal_map && !reads_whole_source(o))
        src.codes = in.codes(config, &src.info);
    if (!src.codes)
        src.img = in.image(config, &src.info);
    progress.update("reading", 1, 1);
    const SourceInfo& info = src.info;
    log.info(o.input + ": " + std::to_string(info.width) + "x" + std::to_string(info.height) +
             " " + std::to_string(info.nchannels) + " channels, " + to_string(info.type) + ", " +
             (data ? std::string("data") : "colour space " + info.colorspace) + ", " +
             laps.lap("read"));
    if (o.mip.normal_map && src.img.nchannels < 3)
        throw Error(o.input, "--normal-map needs an RGB image, this one has " +
                                 std::to_string(src.img.nchannels) + " channel(s)");
    check_normal_map(o, in, src.img, log);
    if (clamps(o) && (src.codes || is_integer_type(info.type)))
        src.clamp = zero_and_up(src.codes ? src.codes->nchannels() : src.img.nchannels);
    src.mipimages = read_mipimages(o, config, data);
    return src;
}

// The provenance the output records and -u compares: the colour config
// shapes the pixels too, so its identity joins the options.
Provenance make_provenance(const MipgenOptions& o, const ColorConfig& config,
                           const std::string& source_hash) {
    return {"mipgen", kVersion,
            o.canonical() + " ocio=" + config_identity(config),
            source_hash};
}
Provenance make_provenance(const MipgenOptions& o, const ColorConfig& config,
                           const MipgenSource& src) {
    return make_provenance(o, config,
                           with_mipimages_hash(src.mipimages, src.codes ? src.codes->hash() : hash_pixels(src.img)));
}

std::vector<std::string> dependencies(const MipgenOptions& o, const ColorConfig& config) {
    std::vector<std::string> deps = {o.input};
    deps.insert(deps.end(), o.mipimages.begin(), o.mipimages.end());
    add_config_dependency(deps, config);
    return deps;
}

// 3. Level 0 as it will be filtered: NaN and Inf refused or repaired,
// resized to a power of two (--resize), normals renormalised.
void prepare_level0(const MipgenOptions& o, MipgenSource& src, const Log& log) {
    Image& img = src.img;
    // Integer pixels cannot be NaN or infinite.
    NonFinite bad =
        src.codes || is_integer_type(src.info.type) ? NonFinite{} : find_nonfinite(img);
    if (bad.count) {
        if (o.fixnan == FixNan::None)
            throw Error(o.input, "has " + std::to_string(bad.count) +
                                     " NaN or infinite value(s), the first at pixel (" +
                                     std::to_string(bad.x) + ", " + std::to_string(bad.y) +
                                     ") channel " + std::to_string(bad.c) +
                                     "; repair them with --fixnan black|box3");
        size_t n = fix_nonfinite(img, o.fixnan);
        log.warn(o.input + ": repaired " + std::to_string(n) + " NaN or infinite value(s) with " +
                 to_string(o.fixnan));
    }
    if (clamps(o) && src.clamp.empty())
        src.clamp = channel_range(img);  // a float source, repaired

    if (o.resize != ResizeMode::None) {
        LevelSize s = power_of_two_size(img.width, img.height, o.resize);
        if (s.width != img.width || s.height != img.height) {
            log.info("resizing " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                     " to " + std::to_string(s.width) + "x" + std::to_string(s.height));
            img = resample(img, s.width, s.height, o.mip.filter, filter_wrap(o.mip.wrap),
                           o.common.threads);
            clamp_to_range(img, src.clamp);
        }
    }
    if (o.mip.normal_map)
        renormalize_encoded_normals(img);
}

}  // namespace texkit::mipgen_detail
