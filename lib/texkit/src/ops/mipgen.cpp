#include "texkit/ops/mipgen.h"
#include "mipgen_kind.h"
#include "mipgen_steps.h"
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

TypeDesc default_type(TypeDesc in, const std::string& format) {
    const bool exr = format == "openexr";
    switch (in.basetype) {
    case TypeDesc::UINT8: return exr ? TypeDesc::HALF : TypeDesc::UINT8;
    case TypeDesc::UINT16: return exr ? TypeDesc::HALF : TypeDesc::UINT16;
    case TypeDesc::HALF: return TypeDesc::HALF;
    default: return TypeDesc::FLOAT;  // float, 32-bit ints, double: keep precision
    }
}

// All levels side by side, bottom-aligned, over mid grey, for review.
Image contact_sheet(const std::vector<const Image*>& levels) {
    const Image& level0 = *levels[0];
    const int gap = 4;
    int w = 0;
    for (const Image* l : levels)
        w += l->width + gap;
    w -= gap;
    const int h = level0.height;
    const int nc_in = level0.nchannels;
    const int a = level0.alpha_channel;
    const int nc = nc_in >= 3 ? 3 : 1;
    Image sheet(w, h, nc);
    std::fill(sheet.pixels.begin(), sheet.pixels.end(), 0.18f);
    int x0 = 0;
    for (const Image* lp : levels) {
        const Image& l = *lp;
        const int y0 = h - l.height;
        for (int y = 0; y < l.height; ++y)
            for (int x = 0; x < l.width; ++x) {
                const float* p = l.at(x, y);
                float* d = sheet.at(x0 + x, y0 + y);
                const float alpha = a >= 0 ? p[a] : 1.0f;
                for (int c = 0; c < nc; ++c)
                    d[c] = p[c] + 0.18f * (1.0f - alpha);
            }
        x0 += l.width + gap;
    }
    return sheet;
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
    return s.str();
}

namespace mipgen_detail {

// Level 0: in its file's 8/16-bit codes when nothing has to change it,
// otherwise a float Image.
struct MipgenSource {
    SourceInfo info;                     // as the file says
    std::unique_ptr<SourceCodes> codes;  // level 0 in its codes, or null
    Image img;                           // level 0 as floats, when codes is null
    ChannelRange clamp;                  // the range levels are clamped to (clamp_range), or none
    int width() const { return codes ? codes->width() : img.width; }
    int height() const { return codes ? codes->height() : img.height; }
};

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
    MipgenPlan plan;
    plan.format = texture_format_for(o.output);
    check_compression(plan.format, o.compression);
    if (o.tile_w <= 0 || o.tile_h <= 0 || o.tile_w > 4096 || o.tile_h > 4096)
        throw UsageError("--tile", "tile sizes must be between 1 and 4096, not " +
                                       std::to_string(o.tile_w) + "x" + std::to_string(o.tile_h));
    if (plan.format == "tiff" && (o.tile_w % 16 || o.tile_h % 16))
        throw UsageError("--tile", "TIFF tiles must be multiples of 16, not " +
                                       std::to_string(o.tile_w) + "x" + std::to_string(o.tile_h));
    if (!o.datatype.empty()) {
        plan.type = parse_datatype(o.datatype);
        if (plan.format == "openexr" && is_integer_type(plan.type))
            throw UsageError("-d", "OpenEXR holds half or float, not " + o.datatype +
                                       "; use -d half|float, or write .tif/.tx");
    }
    if (!o.levels_out.empty())
        check_flat_format(level_filename(o.levels_out, 0));  // validates the pattern too
    if (!o.contact_sheet.empty())
        check_flat_format(o.contact_sheet);
    plan.data = o.data || o.mip.normal_map;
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


MipgenSource read_source(const MipgenOptions& o, const ImageSpec& in, const ColorConfig& config,
                         bool data, Progress& progress, Laps& laps, const Log& log) {
    const ReadOptions ro = read_options(o, data);
    MipgenSource src;
    int subimages = 1;
    try {
        subimages = count_subimages(o.input);
    } catch (const Error&) {
        // the read below says what is wrong with the file
    }
    if (subimages > 1)
        log.warn(o.input + ": holds " + std::to_string(subimages) +
                 " subimages (a point light's shadow map?); only the first is pyramided: write six % files "
                 "and pyramid each");
    progress.update("reading", 0, 1);
    // Level 0 stays in the file's own 8/16-bit codes when nothing has to
    // change it (no resize, no renormalising): a quarter of the memory of
    // float, and its codes can be written back as they are.
    if (o.resize == ResizeMode::None && !o.mip.normal_map)
        src.codes = SourceCodes::read(o.input, config, ro, &src.info);
    if (!src.codes)
        src.img = read_image(o.input, config, ro, &src.info);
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
    return make_provenance(o, config, src.codes ? src.codes->hash() : hash_pixels(src.img));
}

std::vector<std::string> dependencies(const MipgenOptions& o, const ColorConfig& config) {
    std::vector<std::string> deps = {o.input};
    add_config_dependency(deps, config);
    return deps;
}

// Every file a run writes besides the depfile: the texture, then the
// contact sheet and the per-level files when asked for.
std::vector<std::string> all_outputs(const MipgenOptions& o, const SourceInfo& info) {
    std::vector<std::string> files = {o.output};
    if (!o.contact_sheet.empty())
        files.push_back(o.contact_sheet);
    if (!o.levels_out.empty()) {
        LevelSize s0 = power_of_two_size(info.width, info.height, o.resize);
        for (size_t k = 0; k < level_sizes(s0.width, s0.height).size(); ++k)
            files.push_back(level_filename(o.levels_out, int(k)));
    }
    return files;
}

// -u: up to date only when every requested output is there too.
bool side_outputs_exist(const MipgenOptions& o, const SourceInfo& info) {
    for (const std::string& f : all_outputs(o, info))
        if (f != o.output && !file_exists(f))
            return false;
    return true;
}

MipgenResult report_up_to_date(const MipgenOptions& o, const SourceInfo& info,
                               const std::vector<std::string>& deps, const Log& log) {
    log.info(o.output + ": up to date");
    mark_up_to_date(all_outputs(o, info), o.common.depfile, deps);
    MipgenResult r;
    r.skipped = true;
    return r;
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

// The --levels-out file of every level, none of them an input.
std::vector<std::string> level_files(const MipgenOptions& o, const MipgenPlan& plan,
                                     size_t nlevels) {
    std::vector<std::string> level_names;
    if (!o.levels_out.empty()) {
        for (size_t k = 0; k < nlevels; ++k)
            level_names.push_back(level_filename(o.levels_out, int(k)));
        std::vector<std::string> all = plan.outputs;
        all.insert(all.end(), level_names.begin(), level_names.end());
        refuse_overwriting_inputs(all, {o.input});
    }
    return level_names;
}

// 4. Output type and colour space: what the options left open, from the
// source.
void settle_output_type(const MipgenOptions& o, const ColorConfig& config,
                        const SourceInfo& info, MipgenPlan& plan, const Log& log) {
    if (o.datatype.empty())
        plan.type = default_type(info.type, plan.format);
    if (plan.out_cs.empty() && !plan.data)
        plan.out_cs = is_integer_type(plan.type) ? info.colorspace : config.linear();
    if (plan.data)
        plan.out_cs.clear();
    if (plan.format == "tiff" && plan.type.basetype == TypeDesc::HALF) {
        // libtiff has no half: OpenImageIO would silently write float.
        if (!o.datatype.empty())
            log.warn(o.output + ": TIFF cannot hold half floats; writing float (use .exr for half)");
        plan.type = TypeDesc::FLOAT;
    }
    if (!plan.data && plan.type.basetype == TypeDesc::UINT8 &&
        plan.out_cs == config.linear())
        log.warn(o.output + ": 8-bit linear output bands in the darks; "
                            "consider --out-colorspace sRGB");
}

// The texture's layout and metadata: what a reader needs to know, and the
// provenance.
TextureWriteOptions texture_options(const MipgenOptions& o, const MipgenPlan& plan) {
    const bool data = plan.data;
    TextureWriteOptions wo;
    wo.type = plan.type;
    wo.colorspace = plan.out_cs;
    wo.data = data;
    wo.tile_w = o.tile_w;
    wo.tile_h = o.tile_h;
    wo.compression = o.compression;
    wo.format = plan.format;
    wo.threads = o.common.threads;
    const ImageSpec in = read_spec(o.input);
    add_kind_attributes(o, in, wo.attributes);
    add_datetime(wo.attributes, o.output, in.get_string_attribute("DateTime"));
    wo.attributes.attribute("oiio:ColorSpace", data ? std::string("raw") : plan.out_cs);
    wo.attributes.attribute("texkit:colorspace", data ? std::string("raw") : plan.out_cs);
    wo.attributes.attribute("texkit:filter", to_string(o.mip.filter));
    wo.attributes.attribute("texkit:mipsource", to_string(o.mip.source));
    if (o.mip.normal_map)
        wo.attributes.attribute("texkit:normalmap", 1);
    // A shadow map's camera and kind travel with its pyramid: texrender
    // looks EVSM moment maps up through it (shadowmap.h).
    for (const char* name : {"worldtocamera", "worldtoscreen", "texkit:shadow", "texkit:light", "texkit:object"})
        if (const ParamValue* p = in.find_attribute(name))
            wo.attributes.attribute(name, p->type(), p->data());
    return wo;
}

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
                                                 MipgenSource& src, Temporaries& temps,
                                                 Progress& progress) {
    const size_t nlevels = sizes.size();
    ImageRows img_rows(src.img);
    const RowSource& level0 = src.codes ? static_cast<const RowSource&>(*src.codes) : img_rows;
    const bool keep_all = keeps_all_levels(o);
    const bool keep_level0 = keep_all || o.mip.source == MipSource::Level0;
    if (src.codes && !keep_level0)
        src.codes->free_rows_when_done();  // each band, once written and filtered from
    AtomicFile& main = temps.add(o.output);
    TextureWriter writer(main.temp_path(), o.output, config, wo);
    std::vector<std::unique_ptr<Image>> levels(nlevels);  // levels[0] unused: level0
    std::future<void> writing = std::async(std::launch::async, [&] { writer.add_level(level0); });
    for (size_t k = 1; k < nlevels; ++k) {
        progress.update("levels", int(k), int(nlevels));
        const bool from_previous = o.mip.source == MipSource::Previous && k > 1;
        auto next = std::make_unique<Image>(
            from_previous ? next_level(ImageRows(*levels[k - 1]), sizes[k], o) : next_level(level0, sizes[k], o));
        if (o.mip.normal_map)
            renormalize_encoded_normals(*next);
        else
            clamp_to_range(*next, src.clamp);
        writing.get();  // level k-1 is in the file
        if (!keep_all && k >= 2)
            levels[k - 1].reset();
        if (!keep_level0 && k == 1)
            src.codes.reset();  // level 0 is written and level 1 made from it
        levels[k] = std::move(next);
        const Image& ready = *levels[k];
        writing = std::async(std::launch::async, [&writer, &ready] { writer.add_level(ImageRows(ready)); });
    }
    writing.get();
    writer.close();
    progress.update("levels", int(nlevels), int(nlevels));
    return levels;
}

// 6. The per-level views: --levels-out files and the --contact-sheet, dated
// as the texture (add_datetime() of the date the source records), never
// by the clock.
void write_level_views(const MipgenOptions& o, const ColorConfig& config, const MipgenPlan& plan,
                       MipgenSource& src, const std::vector<std::unique_ptr<Image>>& levels,
                       const std::vector<std::string>& level_names, const std::string& recorded,
                       Temporaries& temps) {
    const bool data = plan.data;
    const TypeDesc type = plan.type;
    Image& img = src.img;
    if (src.codes && keeps_all_levels(o))
        img = src.codes->to_image(o.common.threads);  // the per-level views want an Image
    auto level_image = [&](size_t k) -> const Image& { return k == 0 ? img : *levels[k]; };
    auto dated = [&](const std::string& file) {
        ParamValueList attrs;
        add_datetime(attrs, file, recorded);
        return attrs;
    };
    for (size_t k = 0; k < level_names.size(); ++k) {
        AtomicFile& f = temps.add(level_names[k]);
        // Integer-only formats (PNG, JPEG, ...) get 16 or 8 bits, and colour
        // in sRGB rather than banded linear.
        // OpenEXR holds no integers: half, linear.
        TypeDesc lt = type;
        std::string lcs = plan.out_cs;
        const bool float_ok = holds_float(level_names[k]);
        if (!is_integer_type(type) && !float_ok) {
            lt = has_extension(level_names[k], {"png"}) ? TypeDesc::UINT16
                                                        : TypeDesc::UINT8;
            if (!data && lcs == config.linear())
                lcs = config.resolve("sRGB");
        } else if (is_integer_type(type) && has_extension(level_names[k], {"exr"})) {
            lt = TypeDesc::HALF;
            if (!data)
                lcs = config.linear();
        }
        write_flat(f.temp_path(), level_names[k], level_image(k), config, lt, lcs, data,
                   dated(level_names[k]), o.common.threads);
    }
    if (!o.contact_sheet.empty()) {
        AtomicFile& f = temps.add(o.contact_sheet);
        std::vector<const Image*> all_levels;
        for (size_t k = 0; k < levels.size(); ++k)
            all_levels.push_back(&level_image(k));
        Image sheet = contact_sheet(all_levels);
        std::string sheet_cs = data ? std::string() : config.resolve("sRGB");
        write_flat(f.temp_path(), o.contact_sheet, sheet, config, TypeDesc::UINT8,
                   sheet_cs, data, dated(o.contact_sheet), o.common.threads);
    }
}

// 7. The depfile (every output its target), then every temporary
// committed.
void commit_outputs(const MipgenOptions& o, const std::vector<std::string>& outputs,
                    const std::vector<std::string>& deps, Temporaries& temps) {
    if (!o.common.depfile.empty()) {
        AtomicFile& f = temps.add(o.common.depfile);
        write_text_file(f.temp_path(), o.common.depfile, depfile_text(outputs, deps));
    }
    temps.commit_all();
}

// What was made, for the caller and the log.
MipgenResult made(const MipgenOptions& o, const MipgenPlan& plan, const std::vector<LevelSize>& sizes,
                  const Log& log) {
    MipgenResult r;
    r.nlevels = int(sizes.size());
    r.width = sizes[0].width;
    r.height = sizes[0].height;
    log.info(o.output + ": " + std::to_string(r.nlevels) + " levels, " + to_string(plan.type) +
             ", " + (plan.data ? std::string("data") : plan.out_cs));
    return r;
}

}  // namespace mipgen_detail

MipgenResult run_mipgen(const MipgenOptions& opts, const Log& log) {
    using namespace mipgen_detail;
    // 1. Everything that can be checked before reading a pixel, and what
    // the input is: an environment's layout settles the wraps.
    MipgenPlan plan = check_options(opts);
    ColorConfig config(opts.common.colorconfig);
    check_colour_spaces(opts, config, plan);
    refuse_overwriting_inputs(plan.outputs, {opts.input});
    MipgenOptions o = opts;
    const ImageSpec in = settle_input_kind(o, log);

    // 2. Read; -u stops here when the output is up to date.
    Progress progress("mipgen", o.common);
    Laps laps;
    if (auto r = run_cascade(o, config, plan, progress, laps, log))
        return *r;
    MipgenSource src = read_source(o, in, config, plan.data, progress, laps, log);
    const Provenance prov = make_provenance(o, config, src);
    const std::vector<std::string> deps = dependencies(o, config);
    if (o.common.update && side_outputs_exist(o, src.info) && up_to_date(o.output, deps, prov))
        return report_up_to_date(o, src.info, deps, log);

    // 3. Level 0 checked and repaired, resized, renormalised.
    prepare_level0(o, src, log);
    const std::vector<LevelSize> sizes = level_sizes(src.width(), src.height());
    const std::vector<std::string> level_names = level_files(o, plan, sizes.size());

    // 4. Output type and colour space.
    settle_output_type(o, config, src.info, plan, log);
    TextureWriteOptions wo = texture_options(o, plan);
    if (!src.clamp.empty())
        wo.attributes.attribute("texkit:clamp", clamp_words(src.clamp));
    prov.add_to(wo.attributes);

    // 5. The levels, filtered and written as they come.
    Temporaries temps;
    const auto levels = write_levels(o, config, wo, sizes, src, temps, progress);
    log.info(laps.lap("filtered and wrote the levels"));

    // 6. The per-level views, 7. the depfile, and everything committed.
    write_level_views(o, config, plan, src, levels, level_names, recorded_datetime(o.input),
                      temps);
    commit_outputs(o, all_outputs(o, src.info), deps, temps);
    progress.finish();

    return made(o, plan, sizes, log);
}

void check_mipgen_options(const MipgenOptions& o) {
    const mipgen_detail::MipgenPlan plan = mipgen_detail::check_options(o);
    refuse_overwriting_inputs(plan.outputs, {o.input});
}

}  // namespace texkit
