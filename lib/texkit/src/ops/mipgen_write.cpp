// run_mipgen's outputs (mipgen_steps.h): the output type, the texture's
// layout and metadata, the levels filtered and written as they come, and the
// per-level views.
#include "mipgen_steps.h"
#include "mipgen_extras.h"
#include "mipgen_kind.h"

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

namespace {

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

// -u found the outputs up to date.
MipgenResult report_up_to_date(const MipgenOptions& o, const Log& log) {
    log.info(o.output + ": up to date");
    MipgenResult r;
    r.skipped = true;
    return r;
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
    if (is_gpu_format(plan.layout.format)) {
        settle_gpu_type(o, config, info, plan, log);
        return;
    }
    if (o.datatype.empty())
        plan.type = default_type(info.type, plan.layout.format);
    if (plan.out_cs.empty() && !plan.data)
        plan.out_cs = is_integer_type(plan.type) ? info.colorspace : config.linear();
    if (plan.data)
        plan.out_cs.clear();
    if (plan.layout.format == "tiff" && plan.type.basetype == TypeDesc::HALF) {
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

// A GPU texture: 8-bit codes, sRGB for colour in a format with an _SRGB
// variant and linear otherwise, or linear floats for half blocks (bc6h, and
// ASTC of a half or float source, which gets HDR ASTC).
// What the blocks cannot keep of the source, said once: channels they drop,
// alpha, a range past 1 in 8-bit blocks.
void warn_gpu_losses(const MipgenOptions& o, const SourceInfo& info, const BlockFormat& f, bool data,
                     const Log& log) {
    const int keeps = f.codec == BlockCodec::Bc4 ? 1 : f.codec == BlockCodec::Bc5 ? 2 : 3;
    const int colour = std::min(info.nchannels, 3) - (info.nchannels == 2 ? 1 : 0);
    if (!o.mip.normal_map && colour > keeps)
        log.warn(o.output + ": " + f.word() + " keeps " + std::to_string(keeps) + " of the source's " +
                 std::to_string(colour) + " colour channels; bc1, bc7 or astc keep all three");
    if (info.nchannels == 4 && (f.codec == BlockCodec::Bc1 || f.codec == BlockCodec::Bc6h))
        log.warn(o.output + ": " + f.word() + " drops the source's alpha; bc3, bc7 or astc keep it");
    if (!data && !is_integer_type(info.type) && !f.hdr)
        log.warn(o.output + ": " + f.word() + " holds 8-bit codes: the source's values above 1 are clamped; "
                 "bc6h or astc (HDR for a float source) keep its range");
}

void settle_gpu_type(const MipgenOptions& o, const ColorConfig& config, const SourceInfo& info, MipgenPlan& plan,
                     const Log& log) {
    BlockFormat& f = plan.blocks;
    f = parse_block_format(o.encode);
    f.hdr = f.codec == BlockCodec::Bc6h ||
            (f.codec == BlockCodec::Astc && !is_integer_type(info.type) && !plan.data);
    warn_gpu_losses(o, info, f, plan.data, log);
    const bool half = f.hdr;
    plan.type = half ? TypeDesc::FLOAT : TypeDesc::UINT8;
    if (plan.data)
        return;
    const std::string want = f.can_be_srgb() && !half ? config.resolve("sRGB") : config.linear();
    if (!plan.out_cs.empty() && plan.out_cs != want)
        throw UsageError("--out-colorspace", o.encode + " blocks hold " +
                                                 (want == config.linear() ? "linear" : "sRGB") +
                                                 " values: drop --out-colorspace or name " + want);
    plan.out_cs = want;
}

// The texture's layout and metadata: what a reader needs to know, and the
// provenance.
TextureWriteOptions texture_options(const MipgenOptions& o, const MipgenPlan& plan, const RunInput& input) {
    const bool data = plan.data;
    TextureWriteOptions wo = texture_write_options(plan.layout, plan.type, plan.out_cs, data, o.common.threads);
    wo.blocks = plan.blocks;
    const ImageSpec& in = input.spec();
    add_kind_attributes(o, in, wo.attributes);
    add_datetime(wo.attributes, o.output, input.datetime());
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
                                                 MipgenSource& src, RunOutputs& out,
                                                 Progress& progress) {
    const size_t nlevels = sizes.size();
    ImageRows img_rows(src.img);
    const RowSource& level0 = src.codes ? static_cast<const RowSource&>(*src.codes) : img_rows;
    const bool keep_all = keeps_all_levels(o);
    const bool keep_level0 = keep_all || o.mip.source == MipSource::Level0;
    if (src.codes && !keep_level0)
        src.codes->free_rows_when_done();  // each band, once written and filtered from
    AtomicFile& main = out.open(o.output);
    TextureWriter writer(main.temp_path(), o.output, config, wo);
    std::vector<std::unique_ptr<Image>> levels(nlevels);  // levels[0] unused: level0
    std::future<void> writing = std::async(std::launch::async, [&] { writer.add_level(level0); });
    // --alpha-coverage: the levels are filtered from each other as they
    // are, and written with their alpha scaled (never compounded).
    const bool cover = o.alpha_coverage >= 0 && level0.alpha_channel() >= 0;
    const double coverage = cover ? alpha_coverage(src.img, o.alpha_coverage) : 0.0;
    std::unique_ptr<Image> shown;  // the scaled copy being written
    for (size_t k = 1; k < nlevels; ++k) {
        progress.update("levels", int(k), int(nlevels));
        const bool from_previous = o.mip.source == MipSource::Previous && k > 1;
        auto next = std::make_unique<Image>(
            k <= src.mipimages.size() ? mipimage_level(o, src.mipimages, k, sizes[k], level0)
            : from_previous         ? next_level(ImageRows(*levels[k - 1]), sizes[k], o)
                                    : next_level(level0, sizes[k], o));
        if (o.mip.normal_map)
            renormalize_encoded_normals(*next);
        else
            clamp_to_range(*next, src.clamp);
        std::unique_ptr<Image> scaled;
        if (cover) {
            scaled = std::make_unique<Image>(*next);
            scale_alpha_to_coverage(*scaled, coverage, o.alpha_coverage, stored_alpha_type(o, wo));
        }
        writing.get();  // level k-1 is in the file
        if (!keep_all && k >= 2)
            levels[k - 1].reset();
        if (!keep_level0 && k == 1)
            src.codes.reset();  // level 0 is written and level 1 made from it
        levels[k] = std::move(next);
        shown = std::move(scaled);
        const Image& ready = shown ? *shown : *levels[k];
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
                       RunOutputs& out) {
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
        AtomicFile& f = out.open(level_names[k]);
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
        AtomicFile& f = out.open(o.contact_sheet);
        std::vector<const Image*> all_levels;
        for (size_t k = 0; k < levels.size(); ++k)
            all_levels.push_back(&level_image(k));
        Image sheet = contact_sheet(all_levels);
        std::string sheet_cs = data ? std::string() : config.resolve("sRGB");
        write_flat(f.temp_path(), o.contact_sheet, sheet, config, TypeDesc::UINT8,
                   sheet_cs, data, dated(o.contact_sheet), o.common.threads);
    }
}

// What was made, for the caller and the log.
MipgenResult made(const MipgenOptions& o, const MipgenPlan& plan, const std::vector<LevelSize>& sizes,
                  const Log& log) {
    MipgenResult r;
    r.nlevels = int(sizes.size());
    r.width = sizes[0].width;
    r.height = sizes[0].height;
    const std::string what = is_gpu_format(plan.layout.format)
                                 ? plan.blocks.word() + (plan.blocks.hdr ? " (HDR)" : "") + " blocks"
                                 : to_string(plan.type);
    log.info(o.output + ": " + std::to_string(r.nlevels) + " levels, " + what + ", " +
             (plan.data ? std::string("data") : plan.out_cs));
    return r;
}

}  // namespace texkit::mipgen_detail
