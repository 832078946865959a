#include "mipgen_steps.h"
#include "mipgen_extras.h"
#include "mipgen_kind.h"

#include "texkit/imaging/cascade.h"
#include "texkit/sys/files.h"
#include "texkit/core/parallel.h"

#include <algorithm>

namespace texkit::mipgen_detail {

namespace {

// The cascade (cascade.h): level 0 decoded band by band in a thread of its
// own while the bands before are compressed into the file and filtered into
// the smaller levels, whose tiles are compressed as they complete. Memory
// stays a few bands, whatever the image's size. It takes the common case:
// an 8/16-bit scanline source kept in its codes (no resize, no normal map),
// levels each from the one before, no per-level views, a TIFF or OpenEXR
// output that a parallel writer covers (CascadeWriter::supports). Everything else is made in memory
// (write_levels), with the same pixels.
bool cascade_applies(const MipgenOptions& o, const MipgenPlan& plan) {
    return (plan.layout.format == "tiff" || plan.layout.format == "openexr") && o.resize == ResizeMode::None && cascade_fits_kind(o) &&
           !o.mip.normal_map && o.mip.source == MipSource::Previous && !keeps_all_levels(o) &&
           !reads_whole_source(o);
}

// What the header holds for the source's hash until it is known.
constexpr char kLateHash[] = "@texkit-pending@";

// The source's hash, for -u, from a first pass over the stream.
std::string stream_hash(SourceCodes& src) {
    int y0 = 0, y1 = 0;
    while (src.next_band(y0, y1))
        src.release_band(y0);
    return src.hash();
}

// Hands each band of the stream to the writer (level 0) and, as linear
// floats in small chunks, to the cascade (the other levels).
void pump_bands(SourceCodes& src, CascadeWriter& writer, MipCascade& cascade, int threads,
                Progress& progress) {
    constexpr int kChunk = 32;
    const size_t row_values = size_t(src.width()) * size_t(src.nchannels());
    std::vector<float> floats(size_t(kChunk) * row_values);
    int y0 = 0, y1 = 0;
    while (src.next_band(y0, y1)) {
        progress.update("rows", y0, src.height());
        writer.put_level0(y0, y1, src);
        for (int c0 = y0; c0 < y1; c0 += kChunk) {
            const int c1 = std::min(y1, c0 + kChunk);
            texkit::parallel_for(
                int64_t(c0), int64_t(c1),
                [&](int64_t y) {
                    std::vector<float> scratch;
                    const float* r = src.row(int(y), scratch);
                    std::copy(r, r + row_values, floats.data() + size_t(y - c0) * row_values);
                },
                parallel_options(threads));
            cascade.push_level0(c0, c1, floats.data());
        }
        src.release_band(y0);
    }
    progress.update("rows", src.height(), src.height());
}

}  // namespace

std::optional<MipgenResult> run_cascade(const MipgenOptions& o, const RunInput& in,
                                        const ColorConfig& config, MipgenPlan plan,
                                        Progress& progress, Laps& laps, const Log& log) {
    if (!cascade_applies(o, plan))
        return std::nullopt;
    const int band_rows = o.tile_h * std::max(1, 256 / o.tile_h);
    SourceInfo info;
    progress.update("reading", 0, 1);
    if (in.subimages() > 1)
        return std::nullopt;  // read_source() warns of it
    std::unique_ptr<SourceCodes> src = in.stream(config, &info, band_rows);
    if (!src)
        return std::nullopt;
    settle_output_type(o, config, info, plan, log);
    TextureWriteOptions wo = texture_options(o, plan, in);
    const ChannelRange clamp = clamps(o) ? zero_and_up(src->nchannels()) : ChannelRange{};
    if (!clamp.empty())
        wo.attributes.attribute("texkit:clamp", clamp_words(clamp));
    if (!CascadeWriter::supports(wo, o.output, *src))
        return std::nullopt;
    RunOutputs out({o.output}, o.common.depfile);
    out.set_inputs(dependencies(o, config));
    if (o.common.update && file_exists(o.output)) {
        out.set_provenance(make_provenance(o, config, stream_hash(*src)));
        if (out.up_to_date(true))
            return report_up_to_date(o, log);
        src = in.stream(config, &info, band_rows);
    }
    progress.update("reading", 1, 1);
    const std::vector<LevelSize> sizes = level_sizes(info.width, info.height);
    AtomicFile& main = out.open(o.output);
    // The provenance's source hash is known once every row is in: until
    // then a stand-in of its length (OpenEXR writes its header first).
    static_assert(sizeof(kLateHash) - 1 == kHashDigits, "a stand-in of a hash's length");
    make_provenance(o, config, kLateHash).add_to(wo.attributes);
    std::unique_ptr<CascadeWriter> writer =
        CascadeWriter::create(main.temp_path(), o.output, config, wo, sizes, *src);
    MipCascade cascade(sizes, src->nchannels(), o.mip.filter, filter_wrap(o.mip.wrap), clamp, *writer,
                       o.common.threads);
    pump_bands(*src, *writer, cascade, o.common.threads, progress);
    cascade.finish();
    ParamValueList late;
    make_provenance(o, config, src->hash()).add_to(late);
    writer->close(late);
    log.info(o.input + ": " + std::to_string(info.width) + "x" + std::to_string(info.height) +
             ", read, filtered and written band by band, " + laps.lap("all levels"));
    out.commit();
    progress.update("levels", int(sizes.size()), int(sizes.size()));
    progress.finish();
    return made(o, plan, sizes, log);
}

}  // namespace texkit::mipgen_detail
