// run_mipgen on a UDIM set (issue 25): every tile that exists read, the
// levels of all of them made together, level by level, so that each tile's
// filter reads its neighbours' texels across its edges (resample_across_tiles),
// and one texture written per tile, all committed together or none.
#include "mipgen_kind.h"
#include "mipgen_steps.h"
#include "mipgen_extras.h"

#include "texkit/core/error.h"
#include "texkit/core/hash.h"
#include "texkit/core/parallel.h"
#include "texkit/imaging/filter.h"
#include "texkit/io/imageio.h"
#include "texkit/io/udim.h"

#include <algorithm>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <future>
#include <map>
#include <mutex>

namespace texkit::mipgen_detail {

namespace {

// One tile of the set: its own options (input and output), plan, file and
// level 0.
struct UdimTileRun {
    UdimTile tile;
    MipgenOptions o;
    MipgenPlan plan;
    std::unique_ptr<RunInput> in;
    MipgenSource src;
    std::string hash;
};

// A level 0's size and channels: its codes', or its floats'.
struct Shape {
    int width, height, nchannels;
    bool operator!=(const Shape& o) const { return width != o.width || height != o.height || nchannels != o.nchannels; }
};
Shape shape_of(const MipgenSource& s) {
    return s.codes ? Shape{s.codes->width(), s.codes->height(), s.codes->nchannels()}
                   : Shape{s.img.width, s.img.height, s.img.nchannels};
}

// The tiles of a level, found by (u, v). Memory order runs down, texture
// space's t up (texspace.h): the tile below in memory is v - 1.
struct UdimLevel {
    std::map<std::pair<int, int>, const RowSource*> at;
    TileAt around(const UdimTile& t) const {
        return [this, t](int dx, int dy) -> const RowSource* {
            const auto it = at.find({t.u + dx, t.v - dy});
            return it == at.end() ? nullptr : it->second;
        };
    }
};

std::string size_words(const Shape& s) {
    return std::to_string(s.width) + "x" + std::to_string(s.height) + " with " + std::to_string(s.nchannels) +
           " channel(s)";
}

// 2a. Each tile's options, plan and header, in the set's order.
std::vector<UdimTileRun> open_tiles(const MipgenOptions& o, const ColorConfig& config, const Log& log) {
    std::vector<UdimTileRun> runs;
    for (const UdimTile& tile : find_udim_tiles(o.input)) {
        UdimTileRun r;
        r.tile = tile;
        r.o = o;
        r.o.input = tile.path;
        r.o.output = udim_tile_path(o.output, tile.u, tile.v);
        r.plan = check_options(r.o);
        check_colour_spaces(r.o, config, r.plan);
        r.in = std::make_unique<RunInput>(r.o.input, read_options(r.o, r.plan.data));
        settle_input_kind(r.o, *r.in, log);
        if (!r.o.env.empty())
            throw Error(tile.path, "records an environment (" + r.o.env +
                                       "); a UDIM tile is a plain texture: pyramid it on its own");
        runs.push_back(std::move(r));
    }
    return runs;
}

// 2b. Every tile read, several at once (a PNG decodes on one thread), in
// its codes where it can stay in them, prepared as a lone texture's level 0
// is, then checked against the first. The first tile in the set's order
// that fails is the error.
void read_tiles(const std::string& pattern, std::vector<UdimTileRun>& runs, const ColorConfig& config,
                Progress& progress, const Log& log) {
    CommonOptions quiet = runs[0].o.common;
    quiet.quiet = true, quiet.progress = false, quiet.verbose = false;
    std::vector<std::exception_ptr> failed(runs.size());
    std::mutex mutex;
    int done = 0;
    progress.update("reading tiles", 0, int(runs.size()));
    parallel_for(
        0, int64_t(runs.size()),
        [&](int64_t t) {
            UdimTileRun& r = runs[size_t(t)];
            try {
                Progress own("mipgen", quiet);
                Laps laps;
                r.src = read_source(r.o, *r.in, config, own, laps, log);
                r.hash = r.src.codes ? r.src.codes->hash() : hash_pixels(r.src.img);
                if (!r.src.codes)
                    prepare_level0(r.o, r.src, log);
            } catch (...) {
                failed[size_t(t)] = std::current_exception();
            }
            std::lock_guard<std::mutex> lock(mutex);
            progress.update("reading tiles", ++done, int(runs.size()));
        },
        parallel_options(runs[0].o.common.threads));
    for (const std::exception_ptr& e : failed)
        if (e)
            std::rethrow_exception(e);
    for (const UdimTileRun& r : runs)
        if (r.src.info.type != runs[0].src.info.type)
            log.warn(r.tile.path + ": is " + to_string(r.src.info.type) + ", the set's first tile " +
                     to_string(runs[0].src.info.type) + ": every texture of the set is written as the first "
                     "tile's type unless -d says another");
    const Shape first = shape_of(runs[0].src);
    for (const UdimTileRun& r : runs)
        if (shape_of(r.src) != first)
            throw Error(r.tile.path, "is " + size_words(shape_of(r.src)) + ", but tile " +
                                         udim_tile_name(pattern, runs[0].tile.u, runs[0].tile.v) + " (" +
                                         runs[0].tile.path + ") is " + size_words(first) +
                                         ": every tile of a UDIM set has one size and channel layout");
}

// The set's clamp range: the union of its tiles' (each float tile's own
// range; an 8/16-bit one's is zero and up), the same for every tile.
ChannelRange set_range(const std::vector<UdimTileRun>& runs) {
    ChannelRange all;
    for (const UdimTileRun& r : runs) {
        const ChannelRange& c = r.src.clamp;
        if (c.empty())
            return {};
        if (all.empty()) {
            all = c;
            continue;
        }
        for (size_t i = 0; i < all.lo.size(); ++i)
            all.lo[i] = std::min(all.lo[i], c.lo[i]), all.hi[i] = std::max(all.hi[i], c.hi[i]);
    }
    return all;
}

// The provenance of the set: the options and every tile by its number and
// pixels, so that a change to any tile (or a tile added or removed) dates
// every texture of the set, whose edges read their neighbours.
Provenance set_provenance(const MipgenOptions& o, const ColorConfig& config,
                          const std::vector<UdimTileRun>& runs) {
    std::string parts;
    for (const UdimTileRun& r : runs)
        parts += std::to_string(r.tile.u) + "," + std::to_string(r.tile.v) + "=" + r.hash + ";";
    return make_provenance(o, config, hash_string(parts));
}

// 5. The levels of every tile, level by level, each written in a second
// thread while the next is filtered.
void write_tile_levels(const MipgenOptions& o, const ColorConfig& config, std::vector<UdimTileRun>& runs,
                       const std::vector<TextureWriteOptions>& wo, const ChannelRange& range,
                       const std::vector<LevelSize>& sizes, RunOutputs& out, Progress& progress) {
    const size_t n = runs.size();
    std::vector<std::unique_ptr<TextureWriter>> writers;
    // Level 0 as read: in its codes (written back as they are) or floats.
    std::vector<std::unique_ptr<RowSource>> float_rows;
    std::vector<const RowSource*> views;
    for (UdimTileRun& r : runs) {
        writers.push_back(std::make_unique<TextureWriter>(out.open(r.o.output).temp_path(), r.o.output, config,
                                                          wo[writers.size()]));
        if (!r.src.codes)
            float_rows.push_back(std::make_unique<ImageRows>(r.src.img));
        views.push_back(r.src.codes ? static_cast<const RowSource*>(r.src.codes.get()) : float_rows.back().get());
    }
    // --alpha-coverage: each tile keeps its own level 0's, in the copies
    // written (the levels are filtered from each other as they are).
    const bool cover = o.alpha_coverage >= 0 && views[0]->alpha_channel() >= 0;
    std::vector<double> coverage;
    for (const UdimTileRun& r : runs)
        coverage.push_back(cover ? alpha_coverage(r.src.img, o.alpha_coverage) : 0.0);
    // The writers are independent: a level's tiles are written at once,
    // while the next level is filtered.
    std::vector<Image> shown;  // the scaled copies being written
    auto write_all = [&](std::vector<const RowSource*> level, const std::vector<Image>* images) {
        if (cover && images) {
            shown = *images;
            for (size_t t = 0; t < n; ++t)
                scale_alpha_to_coverage(shown[t], coverage[t], o.alpha_coverage, stored_alpha_type(o, wo[0]));
        }
        const bool scaled = cover && images;
        return std::async(std::launch::async, [&, level, scaled] {
            parallel_for(
                0, int64_t(n),
                [&](int64_t t) {
                    if (scaled)
                        writers[size_t(t)]->add_level(ImageRows(shown[size_t(t)]));
                    else
                        writers[size_t(t)]->add_level(*level[size_t(t)]);
                },
                parallel_options(o.common.threads));
        });
    };
    std::future<void> writing = write_all(views, nullptr);
    std::vector<Image> level;
    std::vector<std::unique_ptr<ImageRows>> level_rows;
    const WrapModes wrap = filter_wrap(o.mip.wrap);
    for (size_t k = 1; k < sizes.size(); ++k) {
        progress.update("levels", int(k), int(sizes.size()));
        UdimLevel at;
        for (size_t t = 0; t < n; ++t)
            at.at[{runs[t].tile.u, runs[t].tile.v}] = views[t];
        std::vector<Image> next;
        for (size_t t = 0; t < n; ++t) {
            next.push_back(resample_across_tiles(at.around(runs[t].tile), sizes[k].width, sizes[k].height,
                                                 o.mip.filter, wrap, o.common.threads));
            if (o.mip.normal_map)
                renormalize_encoded_normals(next.back());
            else
                clamp_to_range(next.back(), range);
        }
        writing.get();  // level k-1 is in the files
        if (k == 1)
            for (UdimTileRun& r : runs)
                r.src = MipgenSource{};  // level 0 is written and filtered from
        level = std::move(next);
        level_rows.clear();
        views.clear();
        for (const Image& img : level) {
            level_rows.push_back(std::make_unique<ImageRows>(img));
            views.push_back(level_rows.back().get());
        }
        writing = write_all(views, &level);
    }
    writing.get();
    for (auto& w : writers)
        w->close();
    progress.update("levels", int(sizes.size()), int(sizes.size()));
}

// The textures of the set's name whose tile is gone: left as they are (a
// run removes nothing it did not write), but said, since texrender would
// still read them.
void warn_orphans(const MipgenOptions& o, const std::vector<std::string>& outputs, const Log& log) {
    std::vector<UdimTile> existing;
    try {
        existing = find_udim_tiles(o.output);
    } catch (const Error&) {
        return;  // none yet
    }
    for (const UdimTile& t : existing)
        if (std::find(outputs.begin(), outputs.end(), t.path) == outputs.end())
            log.warn(t.path + ": a texture of this set whose tile " + udim_tile_path(o.input, t.u, t.v) +
                     " is gone: delete it, or texrender still reads it as the set's");
}

}  // namespace

// What a UDIM set's run refuses before reading a pixel.
void check_udim_options(const MipgenOptions& o) {
    if (!is_udim_pattern(o.output))
        throw UsageError("-o", o.input + " names a UDIM set: name each tile's texture with a tile token "
                                         "too, e.g. -o 'wood.<UDIM>.tx'");
    check_udim_pattern(o.input, "INPUT");
    check_udim_pattern(o.output, "-o");
    if (o.output == "-")
        throw UsageError("-o", "a UDIM set makes one texture a tile: it cannot go to standard output");
    // The tiles' format from the pattern's name, said of -o (not of a tile).
    try {
        texture_format_for(o.output);
    } catch (const UsageError& e) {
        throw UsageError("-o", "'" + o.output + "': " + e.what());
    }
    if (o.env == "cube" || o.env == "latlong")
        throw UsageError("--env" + std::string(o.env == "cube" ? "cube" : "latl"),
                         "a UDIM set is a plain texture, not an environment");
    if (keeps_all_levels(o))
        throw UsageError(o.levels_out.empty() ? "--contact-sheet" : "--levels-out",
                         "is for one texture, not a UDIM set: run mipgen on the tile alone");
    if (o.mip.source == MipSource::Level0)
        throw UsageError("--mip-source", "a UDIM set's levels are each made from the one before, across the "
                                         "tiles' edges: drop --mip-source level0");
    if (o.constant_color_detect || o.monochrome_detect || o.opaque_detect)
        throw UsageError(o.constant_color_detect ? "--constant-color-detect"
                         : o.monochrome_detect   ? "--monochrome-detect"
                                                 : "--opaque-detect",
                         "would give the tiles of a UDIM set different sizes or channels: run it on a tile alone");
    if (!o.mipimages.empty())
        throw UsageError("--mipimage", "names one texture's levels, not a UDIM set's");
    if (!o.common.depfile.empty() && is_udim_pattern(o.common.depfile))
        throw UsageError("--depfile", "one depfile covers the whole set: name it without a tile token");
}

MipgenResult run_udim_set(const MipgenOptions& o, const Log& log) {
    check_udim_options(o);
    // A set allocates and frees a level of every tile at a time: kept in
    // the heap (not handed back to the kernel and faulted in anew, about
    // 2 ms a MiB on the machines measured), the next levels reuse it. The
    // peak is the same (bench/README.md, UDIM sets).
#if defined(__GLIBC__)
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
    ColorConfig config(o.common.colorconfig);
    Progress progress("mipgen", o.common);
    Laps laps;
    std::vector<UdimTileRun> runs = open_tiles(o, config, log);
    read_tiles(o.input, runs, config, progress, log);
    std::vector<std::string> inputs, outputs;
    for (const UdimTileRun& r : runs)
        inputs.push_back(r.o.input), outputs.push_back(r.o.output);
    refuse_overwriting_inputs(outputs, inputs);
    log.info(o.input + ": " + std::to_string(runs.size()) + " tile(s), " + laps.lap("read"));
    warn_orphans(o, outputs, log);

    // -u stops here when every tile's texture records this set.
    const Provenance prov = set_provenance(o, config, runs);
    RunOutputs out(outputs, o.common.depfile);
    std::vector<std::string> deps = inputs;
    add_config_dependency(deps, config);
    out.set_inputs(deps);
    out.set_provenance(prov);
    if (out.up_to_date(o.common.update))
        return report_up_to_date(o, log);

    MipgenPlan plan = runs[0].plan;
    settle_output_type(runs[0].o, config, runs[0].src.info, plan, log);
    const ChannelRange range = set_range(runs);
    std::vector<TextureWriteOptions> wo;
    for (UdimTileRun& r : runs) {
        wo.push_back(texture_options(r.o, plan, *r.in));
        if (!range.empty())
            wo.back().attributes.attribute("texkit:clamp", clamp_words(range));
        wo.back().attributes.attribute("texkit:udim", udim_tile_name(o.input, r.tile.u, r.tile.v));
        prov.add_to(wo.back().attributes);
    }
    const Shape shape = shape_of(runs[0].src);
    const std::vector<LevelSize> sizes = level_sizes(shape.width, shape.height);
    write_tile_levels(o, config, runs, wo, range, sizes, out, progress);
    log.info(laps.lap("filtered and wrote the levels"));
    out.commit();
    progress.finish();
    log.info(o.output + ": " + std::to_string(runs.size()) + " texture(s), one a tile");
    return made(o, plan, sizes, log);
}

}  // namespace texkit::mipgen_detail
