#include "texkit/ops/mipgen.h"
#include "mipgen_kind.h"
#include "mipgen_steps.h"
#include "mipgen_extras.h"
#include "texkit/io/udim.h"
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

namespace texkit {

ResizeMode parse_resize(const std::string& word) {
    return parse_word(kResizeWords, word, "--resize");
}

const char* to_string(ResizeMode r) { return word_of(kResizeWords, r); }

namespace {

int pow2_axis(int n, ResizeMode mode) {
    int64_t down = 1;
    while (down * 2 <= n)
        down *= 2;
    if (down == n || mode == ResizeMode::None)
        return n;
    const int64_t up = std::min<int64_t>(down * 2, int64_t(1) << 30);
    switch (mode) {
    case ResizeMode::Up: return int(up);
    case ResizeMode::Down: return int(down);
    case ResizeMode::Nearest: return int((n - down) < (up - n) ? down : up);
    default: return n;
    }
}

}  // namespace

LevelSize power_of_two_size(int w, int h, ResizeMode mode) {
    return {pow2_axis(w, mode), pow2_axis(h, mode)};
}

std::string level_filename(const std::string& pattern, int level) {
    auto pct = pattern.find('%');
    if (pct == std::string::npos)
        throw UsageError("--levels-out", "the pattern '" + pattern +
                                             "' needs %d for the level number, e.g. level_%d.png");
    size_t end = pct + 1;
    while (end < pattern.size() && std::isdigit((unsigned char)pattern[end]))
        ++end;
    const size_t digits = end - pct - 1;
    // %d, or %0Nd with N one digit.
    if (end >= pattern.size() || pattern[end] != 'd' || digits == 1 || digits > 2 ||
        (digits == 2 && pattern[pct + 1] != '0'))
        throw UsageError("--levels-out", "the pattern '" + pattern +
                                             "' must use %d or %0Nd for the level number");
    if (pattern.find('%', end) != std::string::npos)
        throw UsageError("--levels-out", "the pattern '" + pattern + "' has more than one %");
    char buf[32];
    std::string spec = pattern.substr(pct, end - pct + 1);
    std::snprintf(buf, sizeof buf, spec.c_str(), level);
    return pattern.substr(0, pct) + buf + pattern.substr(end + 1);
}

std::string MipgenOptions::canonical() const {
    std::ostringstream s;
    s << mip.to_string() << " colorspace=" << (colorspace.empty() ? "auto" : colorspace)
      << " outcolorspace=" << (out_colorspace.empty() ? "auto" : out_colorspace)
      << " data=" << (data ? 1 : 0) << " type=" << (datatype.empty() ? "auto" : datatype)
      << " tile=" << tile_w << "x" << tile_h << " compression=" << compression
      << " resize=" << to_string(resize) << " fixnan=" << to_string(fixnan)
      << " env=" << (env.empty() ? "none" : env);
    if (!encode.empty())
        s << " encode=" << parse_block_format(encode).word() << " zstd=" << zstd;
    // (Said only when given, so that the assets made before them stay up
    // to date.)
    if (constant_color_detect || monochrome_detect || opaque_detect)
        s << " detect=" << (constant_color_detect ? "c" : "") << (monochrome_detect ? "m" : "")
          << (opaque_detect ? "o" : "");
    if (alpha_coverage >= 0)
        s << " alphacoverage=" << alpha_coverage;
    if (!mipimages.empty())
        s << " mipimages=" << mipimages.size();  // (their pixels join the source's hash)
    return s.str();
}

namespace mipgen_detail {

// The per-level views (--levels-out, --contact-sheet) need every level.
bool keeps_all_levels(const MipgenOptions& o) {
    return !o.levels_out.empty() || !o.contact_sheet.empty();
}

// 1. Everything that can be checked before reading a pixel, up to the
// colour config.
MipgenPlan check_options(const MipgenOptions& o) {
    if (o.input.empty())
        throw UsageError("INPUT", "no input image named");
    if (o.output.empty())
        throw UsageError("-o", "no output named");
    if (is_udim_pattern(o.output))
        throw UsageError("-o", "names a UDIM set, but INPUT " + o.input +
                                   " is one image: name the set's tiles with the same token, e.g. "
                                   "mipgen 'wood.<UDIM>.png' -o 'wood.<UDIM>.tx'");
    MipgenPlan plan;
    plan.layout = {texture_format_for(o.output), o.tile_w, o.tile_h, o.compression, o.encode, o.zstd};
    check_texture_layout(plan.layout);
    if (is_gpu_format(plan.layout.format) && !o.datatype.empty())
        throw UsageError("-d", "a GPU texture's blocks decide its type: drop -d");
    if (is_gpu_format(plan.layout.format) && o.layout_given)
        throw UsageError("--tile", "a GPU texture has no tiles nor TIFF's or OpenEXR's compression: drop --tile "
                                   "and --compression (a .ktx2 takes --zstd)");
    if (is_gpu_format(plan.layout.format) && o.mip.normal_map) {
        const BlockCodec c = parse_block_format(o.encode).codec;
        if (c == BlockCodec::Bc4 || c == BlockCodec::Bc6h)
            throw UsageError("--encode", "a normal map needs two or more 8-bit channels: use bc5 (x and y; readers "
                                         "rebuild z), or bc1, bc3, bc7, astc");
    }
    if (!o.datatype.empty()) {
        plan.type = parse_datatype(o.datatype);
        if (plan.layout.format == "openexr" && is_integer_type(plan.type))
            throw UsageError("-d", "OpenEXR holds half or float, not " + o.datatype +
                                       "; use -d half|float, or write .tif/.tx");
    }
    if (!o.levels_out.empty())
        check_flat_format(level_filename(o.levels_out, 0));  // validates the pattern too
    if (!o.contact_sheet.empty())
        check_flat_format(o.contact_sheet);
    plan.data = o.data || o.mip.normal_map;
    // (Data is converted by no colour space: a space named with it would be
    // ignored, silently, which a user takes for a conversion made.)
    if (plan.data && (!o.colorspace.empty() || !o.out_colorspace.empty())) {
        const char* option = o.colorspace.empty() ? "--out-colorspace" : "--colorspace";
        throw UsageError(option, std::string(o.mip.normal_map ? "--normal-map" : "--data") +
                                     " textures are data, which no colour space converts: drop " + option);
    }
    if (!o.mipimages.empty() && o.mip.source == MipSource::Level0)
        throw UsageError("--mipimage", "the levels below an artist's level are made from it: drop --mip-source level0");
    if (o.alpha_coverage >= 0 && (o.alpha_coverage <= 0 || o.alpha_coverage >= 1))
        throw UsageError("--alpha-coverage", "the cut-off is an alpha between 0 and 1, exclusive (0.5 is the usual)");
    plan.outputs = {o.output, o.contact_sheet, o.common.depfile};
    return plan;
}

// 1. (cont.) The colour spaces named on the command line, in the config.
void check_colour_spaces(const MipgenOptions& o, const ColorConfig& config, MipgenPlan& plan) {
    if (!o.out_colorspace.empty()) {
        plan.out_cs = config.resolve(o.out_colorspace);
        if (plan.out_cs.empty())
            throw UsageError("--out-colorspace", "'" + o.out_colorspace +
                                                     "' is not a colour space of the OCIO config (" +
                                                     config.source() + ")");
    }
    if (!o.colorspace.empty() && config.resolve(o.colorspace).empty())
        throw UsageError("--colorspace", "'" + o.colorspace +
                                             "' is not a colour space of the OCIO config (" +
                                             config.source() + ")");
}

}  // namespace mipgen_detail

MipgenResult run_mipgen(const MipgenOptions& opts, const Log& log) {
    using namespace mipgen_detail;
    if (is_udim_pattern(opts.input))
        return run_udim_set(opts, log);
    // 1. Everything that can be checked before reading a pixel, and what
    // the input is: its header, its kind (an environment's layout settles
    // the wraps), how it is read.
    MipgenPlan plan = check_options(opts);
    ColorConfig config(opts.common.colorconfig);
    check_colour_spaces(opts, config, plan);
    std::vector<std::string> inputs = {opts.input};
    inputs.insert(inputs.end(), opts.mipimages.begin(), opts.mipimages.end());
    refuse_overwriting_inputs(plan.outputs, inputs);
    MipgenOptions o = opts;
    const RunInput in(o.input, read_options(o, plan.data));
    settle_input_kind(o, in, log);

    // 2. Read; -u stops here when the output is up to date.
    Progress progress("mipgen", o.common);
    Laps laps;
    if (auto r = run_cascade(o, in, config, plan, progress, laps, log))
        return *r;
    MipgenSource src = read_source(o, in, config, progress, laps, log);
    const std::vector<std::string> detected = apply_detections(o, src, log);
    const Provenance prov = make_provenance(o, config, src);
    // (-u: the texture records the provenance; the level images and the
    // contact sheet need only exist.)
    RunOutputs out(all_outputs(o, src.info), o.common.depfile);
    out.set_inputs(dependencies(o, config));
    out.set_provenance(prov, o.output);
    if (out.up_to_date(o.common.update))
        return report_up_to_date(o, log);

    // 3. Level 0 checked and repaired, resized, renormalised.
    prepare_level0(o, src, log);
    const std::vector<LevelSize> sizes = level_sizes(src.width(), src.height());
    const std::vector<std::string> level_names = level_files(o, plan, sizes.size());

    // 4. Output type and colour space.
    settle_output_type(o, config, src.info, plan, log);
    TextureWriteOptions wo = texture_options(o, plan, in);
    if (!src.clamp.empty())
        wo.attributes.attribute("texkit:clamp", clamp_words(src.clamp));
    if (!detected.empty()) {
        std::string words;
        for (const std::string& d : detected)
            words += (words.empty() ? "" : ",") + d;
        wo.attributes.attribute("texkit:detected", words);
    }
    if (o.alpha_coverage >= 0 && src.img.alpha_channel >= 0)
        wo.attributes.attribute("texkit:alphacoverage", o.alpha_coverage);
    else if (o.alpha_coverage >= 0)
        log.warn(o.input + ": has no alpha channel" + std::string(plan.data ? " (with --data no channel is alpha)" : "") +
                 ": --alpha-coverage changes nothing");
    prov.add_to(wo.attributes);

    // 5. The levels, filtered and written as they come.
    const auto levels = write_levels(o, config, wo, sizes, src, out, progress);
    log.info(laps.lap("filtered and wrote the levels"));

    // 6. The per-level views, 7. the depfile, and everything committed.
    write_level_views(o, config, plan, src, levels, level_names, in.datetime(), out);
    out.commit();
    progress.finish();

    return made(o, plan, sizes, log);
}

void check_mipgen_options(const MipgenOptions& o) {
    if (is_udim_pattern(o.input)) {
        mipgen_detail::check_udim_options(o);
        MipgenOptions tile = o;  // the first tile's names, for the checks of one texture
        tile.input = udim_tile_path(o.input, 0, 0), tile.output = udim_tile_path(o.output, 0, 0);
        mipgen_detail::check_options(tile);
        return;
    }
    const mipgen_detail::MipgenPlan plan = mipgen_detail::check_options(o);
    std::vector<std::string> inputs = {o.input};
    inputs.insert(inputs.end(), o.mipimages.begin(), o.mipimages.end());
    refuse_overwriting_inputs(plan.outputs, inputs);
}

}  // namespace texkit
