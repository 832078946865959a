#include "texkit/mipgen.h"

#include "texkit/atomic.h"
#include "texkit/error.h"
#include "texkit/files.h"
#include "texkit/imageio.h"
#include "texkit/progress.h"
#include "texkit/provenance.h"
#include "texkit/version.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/timer.h>

#include <sys/stat.h>

#include <algorithm>
#include <cstring>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <future>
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

OIIO::TypeDesc default_type(OIIO::TypeDesc in, const std::string& format) {
    const bool exr = format == "openexr";
    switch (in.basetype) {
    case OIIO::TypeDesc::UINT8: return exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8;
    case OIIO::TypeDesc::UINT16: return exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT16;
    case OIIO::TypeDesc::HALF: return OIIO::TypeDesc::HALF;
    default: return OIIO::TypeDesc::FLOAT;  // float, 32-bit ints, double: keep precision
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
      << " resize=" << to_string(resize) << " fixnan=" << to_string(fixnan);
    return s.str();
}

MipgenResult run_mipgen(const MipgenOptions& o, const Log& log) {
    // 1. Everything that can be checked before reading a pixel.
    if (o.input.empty())
        throw UsageError("INPUT", "no input image named");
    if (o.output.empty())
        throw UsageError("-o", "no output named");
    const std::string format = texture_format_for(o.output);
    check_compression(format, o.compression);
    if (o.tile_w <= 0 || o.tile_h <= 0 || o.tile_w > 4096 || o.tile_h > 4096)
        throw UsageError("--tile", "tile sizes must be between 1 and 4096, not " +
                                       std::to_string(o.tile_w) + "x" + std::to_string(o.tile_h));
    if (format == "tiff" && (o.tile_w % 16 || o.tile_h % 16))
        throw UsageError("--tile", "TIFF tiles must be multiples of 16, not " +
                                       std::to_string(o.tile_w) + "x" + std::to_string(o.tile_h));
    OIIO::TypeDesc type;
    if (!o.datatype.empty()) {
        type = parse_datatype(o.datatype);
        if (format == "openexr" && is_integer_type(type))
            throw UsageError("-d", "OpenEXR holds half or float, not " + o.datatype +
                                       "; use -d half|float, or write .tif/.tx");
    }
    if (!o.levels_out.empty())
        check_flat_format(level_filename(o.levels_out, 0));  // validates the pattern too
    if (!o.contact_sheet.empty())
        check_flat_format(o.contact_sheet);
    const bool data = o.data || o.mip.normal_map;
    ColorConfig config(o.common.colorconfig);
    std::string out_cs;
    if (!o.out_colorspace.empty()) {
        out_cs = config.resolve(o.out_colorspace);
        if (out_cs.empty())
            throw UsageError("--out-colorspace", "'" + o.out_colorspace +
                                                     "' is not a colour space of the OCIO config (" +
                                                     config.source() + ")");
    }
    if (!o.colorspace.empty() && config.resolve(o.colorspace).empty())
        throw UsageError("--colorspace", "'" + o.colorspace +
                                             "' is not a colour space of the OCIO config (" +
                                             config.source() + ")");
    std::vector<std::string> outputs = {o.output, o.contact_sheet, o.common.depfile};
    refuse_overwriting_inputs(outputs, {o.input});

    // 2. Read, check, repair.
    Progress progress("mipgen", o.common.progress || Progress::stderr_is_terminal());
    ReadOptions ro;
    ro.limits = o.common.limits;
    ro.data = data;
    ro.colorspace = o.colorspace;
    ro.threads = o.common.threads;
    SourceInfo info;
    progress.update("reading", 0, 1);
    OIIO::Timer timer;
    auto lap = [&timer](const char* what) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s in %.2f s", what, timer.lap());
        return std::string(buf);
    };
    // Level 0 stays in the file's own 8/16-bit codes when nothing has to
    // change it (no resize, no renormalising): a quarter of the memory of
    // float, and its codes can be written back as they are.
    std::unique_ptr<SourceCodes> codes;
    Image img;
    if (o.resize == ResizeMode::None && !o.mip.normal_map)
        codes = SourceCodes::read(o.input, config, ro, &info);
    if (!codes)
        img = read_image(o.input, config, ro, &info);
    progress.update("reading", 1, 1);
    log.info(o.input + ": " + std::to_string(info.width) + "x" + std::to_string(info.height) +
             " " + std::to_string(info.nchannels) + " channels, " + to_string(info.type) + ", " +
             (data ? std::string("data") : "colour space " + info.colorspace) + ", " +
             lap("read"));
    if (o.mip.normal_map && img.nchannels < 3)
        throw Error(o.input, "--normal-map needs an RGB image, this one has " +
                                 std::to_string(img.nchannels) + " channel(s)");

    // The colour config shapes the pixels too: its identity joins the options.
    Provenance prov{"mipgen", kVersion,
                    o.canonical() + " ocio=" + hash_string(config.source() + "\n" + config.cache_id()),
                    codes ? codes->hash() : hash_pixels(img)};
    std::vector<std::string> deps = {o.input};
    if (config.source() != "built-in")
        deps.push_back(config.source());
    // -u: up to date only when every requested output is there too.
    auto side_outputs_exist = [&] {
        if (!o.contact_sheet.empty() && !file_exists(o.contact_sheet))
            return false;
        if (!o.levels_out.empty()) {
            LevelSize s0 = power_of_two_size(info.width, info.height, o.resize);
            for (size_t k = 0; k < level_sizes(s0.width, s0.height).size(); ++k)
                if (!file_exists(level_filename(o.levels_out, int(k))))
                    return false;
        }
        return true;
    };
    if (o.common.update && side_outputs_exist() && up_to_date(o.output, deps, prov)) {
        log.info(o.output + ": up to date");
        if (!o.common.depfile.empty())  // the depfile is still wanted
            write_depfile(o.common.depfile, {o.output}, deps);
        MipgenResult r;
        r.skipped = true;
        return r;
    }

    // Integer pixels cannot be NaN or infinite.
    NonFinite bad = codes || is_integer_type(info.type) ? NonFinite{} : find_nonfinite(img);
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

    if (o.resize != ResizeMode::None) {
        LevelSize s = power_of_two_size(img.width, img.height, o.resize);
        if (s.width != img.width || s.height != img.height) {
            log.info("resizing " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                     " to " + std::to_string(s.width) + "x" + std::to_string(s.height));
            img = resample(img, s.width, s.height, o.mip.filter, filter_wrap(o.mip.wrap),
                           o.common.threads);
        }
    }
    if (o.mip.normal_map)
        renormalize_encoded_normals(img);

    ImageRows img_rows(img);
    const RowSource& level0 = codes ? static_cast<const RowSource&>(*codes) : img_rows;
    const std::vector<LevelSize> sizes = level_sizes(level0.width(), level0.height());
    const size_t nlevels = sizes.size();
    std::vector<std::string> level_names;
    if (!o.levels_out.empty()) {
        for (size_t k = 0; k < nlevels; ++k)
            level_names.push_back(level_filename(o.levels_out, int(k)));
        std::vector<std::string> all = outputs;
        all.insert(all.end(), level_names.begin(), level_names.end());
        refuse_overwriting_inputs(all, {o.input});
    }

    // 3. Output type and colour space.
    if (o.datatype.empty())
        type = default_type(info.type, format);
    if (out_cs.empty() && !data)
        out_cs = is_integer_type(type) ? info.colorspace : config.linear();
    if (data)
        out_cs.clear();
    if (format == "tiff" && type.basetype == OIIO::TypeDesc::HALF) {
        // libtiff has no half: OpenImageIO would silently write float.
        if (!o.datatype.empty())
            log.warn(o.output + ": TIFF cannot hold half floats; writing float (use .exr for half)");
        type = OIIO::TypeDesc::FLOAT;
    }
    if (!data && type.basetype == OIIO::TypeDesc::UINT8 && out_cs == config.linear())
        log.warn(o.output + ": 8-bit linear output bands in the darks; "
                            "consider --out-colorspace sRGB");

    TextureWriteOptions wo;
    wo.type = type;
    wo.colorspace = out_cs;
    wo.data = data;
    wo.tile_w = o.tile_w;
    wo.tile_h = o.tile_h;
    wo.compression = o.compression;
    wo.format = format;
    wo.threads = o.common.threads;
    wo.attributes.attribute("textureformat", "Plain Texture");
    wo.attributes.attribute("DateTime", file_datetime(o.input));
    wo.attributes.attribute("wrapmodes", to_string(o.mip.wrap));
    wo.attributes.attribute("oiio:ColorSpace", data ? std::string("raw") : out_cs);
    wo.attributes.attribute("texkit:colorspace", data ? std::string("raw") : out_cs);
    wo.attributes.attribute("texkit:filter", to_string(o.mip.filter));
    wo.attributes.attribute("texkit:mipsource", to_string(o.mip.source));
    if (o.mip.normal_map)
        wo.attributes.attribute("texkit:normalmap", 1);
    prov.add_to(wo.attributes);

    // 4. Filter the levels and write them as they come: each level is written
    // in a second thread while the next one is filtered (writing is one
    // stream, filtering is parallel), and a level is dropped once it is
    // written and filtered from, unless a per-level view still needs it.
    // Every level is computed the same way whatever the timing, so the bytes
    // do not depend on it.
    std::vector<std::unique_ptr<AtomicFile>> files;
    auto temp_for = [&](const std::string& path) -> AtomicFile& {
        files.push_back(std::make_unique<AtomicFile>(path));
        return *files.back();
    };
    const bool keep_all = !o.levels_out.empty() || !o.contact_sheet.empty();
    const bool keep_level0 = keep_all || o.mip.source == MipSource::Level0;
    if (codes && !keep_level0)
        codes->free_rows_when_done();  // each band, once written and filtered from
    AtomicFile& main = temp_for(o.output);
    TextureWriter writer(main.temp_path(), o.output, config, wo);
    std::vector<std::unique_ptr<Image>> levels(nlevels);  // levels[0] unused: level0
    const WrapModes fwrap = filter_wrap(o.mip.wrap);
    std::future<void> writing = std::async(std::launch::async, [&] { writer.add_level(level0); });
    for (size_t k = 1; k < nlevels; ++k) {
        progress.update("levels", int(k), int(nlevels));
        const bool from_previous = o.mip.source == MipSource::Previous && k > 1;
        auto next = std::make_unique<Image>(
            from_previous ? resample(ImageRows(*levels[k - 1]), sizes[k].width, sizes[k].height,
                                     o.mip.filter, fwrap, o.common.threads)
                          : resample(level0, sizes[k].width, sizes[k].height, o.mip.filter,
                                     fwrap, o.common.threads));
        if (o.mip.normal_map)
            renormalize_encoded_normals(*next);
        writing.get();  // level k-1 is in the file
        if (!keep_all && k >= 2)
            levels[k - 1].reset();
        if (!keep_level0 && k == 1)
            codes.reset();  // level 0 is written and level 1 made from it
        levels[k] = std::move(next);
        const Image& ready = *levels[k];
        writing = std::async(std::launch::async, [&writer, &ready] { writer.add_level(ImageRows(ready)); });
    }
    writing.get();
    writer.close();
    progress.update("levels", int(nlevels), int(nlevels));
    log.info(lap("filtered and wrote the levels"));

    if (codes && keep_all)
        img = codes->to_image(o.common.threads);  // the per-level views want an Image
    auto level_image = [&](size_t k) -> const Image& { return k == 0 ? img : *levels[k]; };
    // The same DateTime as the texture (the source's mtime), never the clock.
    OIIO::ParamValueList flat_attrs;
    flat_attrs.attribute("DateTime", file_datetime(o.input));
    for (size_t k = 0; k < level_names.size(); ++k) {
        AtomicFile& f = temp_for(level_names[k]);
        // Integer-only formats (PNG, JPEG, ...) get 16 or 8 bits, and colour
        // in sRGB rather than banded linear.
        // OpenEXR holds no integers: half, linear.
        OIIO::TypeDesc lt = type;
        std::string lcs = out_cs;
        const bool float_ok = holds_float(level_names[k]);
        if (!is_integer_type(type) && !float_ok) {
            lt = has_extension(level_names[k], {"png"}) ? OIIO::TypeDesc::UINT16
                                                        : OIIO::TypeDesc::UINT8;
            if (!data && lcs == config.linear())
                lcs = config.resolve("sRGB");
        } else if (is_integer_type(type) && has_extension(level_names[k], {"exr"})) {
            lt = OIIO::TypeDesc::HALF;
            if (!data)
                lcs = config.linear();
        }
        write_flat(f.temp_path(), level_names[k], level_image(k), config, lt, lcs, data,
                   flat_attrs);
    }
    if (!o.contact_sheet.empty()) {
        AtomicFile& f = temp_for(o.contact_sheet);
        std::vector<const Image*> all_levels;
        for (size_t k = 0; k < nlevels; ++k)
            all_levels.push_back(&level_image(k));
        Image sheet = contact_sheet(all_levels);
        std::string sheet_cs = data ? std::string() : config.resolve("sRGB");
        write_flat(f.temp_path(), o.contact_sheet, sheet, config, OIIO::TypeDesc::UINT8,
                   sheet_cs, data, flat_attrs);
    }
    if (!o.common.depfile.empty()) {
        AtomicFile& f = temp_for(o.common.depfile);
        write_text_file(f.temp_path(), o.common.depfile, depfile_text({o.output}, deps));
    }
    for (auto& f : files)
        f->commit();
    progress.finish();

    MipgenResult r;
    r.nlevels = int(nlevels);
    r.width = sizes[0].width;
    r.height = sizes[0].height;
    log.info(o.output + ": " + std::to_string(r.nlevels) + " levels, " + to_string(type) +
             ", " + (data ? std::string("data") : out_cs));
    return r;
}

}  // namespace texkit
