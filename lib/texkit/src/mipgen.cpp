#include "texkit/mipgen.h"

#include "texkit/atomic.h"
#include "texkit/error.h"
#include "texkit/imageio.h"
#include "texkit/progress.h"
#include "texkit/provenance.h"
#include "texkit/version.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/timer.h>

#include <sys/stat.h>

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace texkit {

ResizeMode parse_resize(const std::string& word) {
    if (word == "none")
        return ResizeMode::None;
    if (word == "up")
        return ResizeMode::Up;
    if (word == "down")
        return ResizeMode::Down;
    if (word == "nearest")
        return ResizeMode::Nearest;
    throw UsageError("--resize", "unknown value '" + word + "' (use none, up, down or nearest)");
}

const char* to_string(ResizeMode r) {
    switch (r) {
    case ResizeMode::None: return "none";
    case ResizeMode::Up: return "up";
    case ResizeMode::Down: return "down";
    case ResizeMode::Nearest: return "nearest";
    }
    return "none";
}

namespace {

int pow2_axis(int n, ResizeMode mode) {
    int down = 1;
    while (down * 2 <= n)
        down *= 2;
    if (down == n || mode == ResizeMode::None)
        return n;
    int up = down * 2;
    switch (mode) {
    case ResizeMode::Up: return up;
    case ResizeMode::Down: return down;
    case ResizeMode::Nearest: return (n - down) < (up - n) ? down : up;
    default: return n;
    }
}

const char* const kTiffCompressions[] = {"none", "zip", "lzw", "packbits", "ccittrle"};
const char* const kExrCompressions[] = {"none", "rle", "zip", "zips", "piz",
                                        "pxr24", "b44", "b44a", "dwaa", "dwab"};

void check_compression(const std::string& format, const std::string& c) {
    bool ok = false;
    std::string words;
    auto scan = [&](const auto& list) {
        for (const char* w : list) {
            words += std::string(words.empty() ? "" : ", ") + w;
            ok = ok || c == w;
        }
    };
    if (format == "openexr")
        scan(kExrCompressions);
    else
        scan(kTiffCompressions);
    if (!ok)
        throw UsageError("--compression", "'" + c + "' is not a " +
                                              (format == "openexr" ? "OpenEXR" : "TIFF") +
                                              " compression (use " + words + ")");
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

bool is_integer_type(OIIO::TypeDesc t) {
    return t.basetype == OIIO::TypeDesc::UINT8 || t.basetype == OIIO::TypeDesc::UINT16;
}

// All levels side by side, bottom-aligned, over mid grey, for review.
Image contact_sheet(const Pyramid& levels) {
    const int gap = 4;
    int w = 0;
    for (const auto& l : levels)
        w += l.width + gap;
    w -= gap;
    const int h = levels[0].height;
    const int nc_in = levels[0].nchannels;
    const int a = levels[0].alpha_channel;
    const int nc = nc_in >= 3 ? 3 : 1;
    Image sheet(w, h, nc);
    std::fill(sheet.pixels.begin(), sheet.pixels.end(), 0.18f);
    int x0 = 0;
    for (const auto& l : levels) {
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

// The input's modification time, "YYYY:MM:DD HH:MM:SS" in UTC, for the
// DateTime tag: like maketx, and unlike "now", it keeps the bytes the same
// from run to run.
std::string source_datetime(const std::string& path) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0)
        return "";
    std::tm tm{};
    gmtime_r(&st.st_mtime, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y:%m:%d %H:%M:%S", &tm);
    return buf;
}

void write_text_file(const std::string& path, const std::string& final_path,
                     const std::string& text) {
    std::ofstream f(path, std::ios::binary);
    f << text;
    f.close();
    if (!f)
        throw Error(final_path, "cannot write");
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
    if (end >= pattern.size() || pattern[end] != 'd' || end - pct > 3)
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
    if (o.tile_w <= 0 || o.tile_h <= 0)
        throw UsageError("--tile", "tile sizes must be positive");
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
        level_filename(o.levels_out, 0);  // validates the pattern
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
    Image img = read_image(o.input, config, ro, &info);
    log.info(lap("read"));
    log.info(o.input + ": " + std::to_string(info.width) + "x" + std::to_string(info.height) +
             " " + std::to_string(info.nchannels) + " channels, " + to_string(info.type) + ", " +
             (data ? std::string("data") : "colour space " + info.colorspace));
    if (o.mip.normal_map && img.nchannels < 3)
        throw Error(o.input, "--normal-map needs an RGB image, this one has " +
                                 std::to_string(img.nchannels) + " channel(s)");

    Provenance prov{"mipgen", kVersion, o.canonical(), hash_pixels(img)};
    const std::vector<std::string> deps = {o.input};
    if (o.common.update && up_to_date(o.output, deps, prov)) {
        log.info(o.output + ": up to date");
        MipgenResult r;
        r.skipped = true;
        return r;
    }

    // Integer pixels cannot be NaN or infinite.
    NonFinite bad = is_integer_type(info.type) ? NonFinite{} : find_nonfinite(img);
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
            img = resample(img, s.width, s.height, o.mip.filter, o.mip.wrap, o.common.threads);
            if (o.mip.normal_map)
                renormalize_encoded_normals(img);
        }
    }

    // 3. The pyramid.
    MipOptions mo = o.mip;
    mo.threads = o.common.threads;
    Pyramid levels = build_pyramid(std::move(img), mo, [&](int done, int total) {
        progress.update("filtering levels", done, total);
    });
    log.info(lap("filtered the levels"));

    // 4. Output type and colour space.
    if (o.datatype.empty())
        type = default_type(info.type, format);
    if (out_cs.empty() && !data)
        out_cs = is_integer_type(type) ? info.colorspace : config.linear();
    if (data)
        out_cs.clear();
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
    wo.attributes.attribute("DateTime", source_datetime(o.input));
    wo.attributes.attribute("wrapmodes", to_string(o.mip.wrap));
    wo.attributes.attribute("oiio:ColorSpace", data ? std::string("raw") : out_cs);
    wo.attributes.attribute("texkit:filter", to_string(o.mip.filter));
    wo.attributes.attribute("texkit:mipsource", to_string(o.mip.source));
    if (o.mip.normal_map)
        wo.attributes.attribute("texkit:normalmap", 1);
    prov.add_to(wo.attributes);

    // 5. Write everything to temporaries, then commit them together.
    std::vector<std::unique_ptr<AtomicFile>> files;
    auto temp_for = [&](const std::string& path) -> AtomicFile& {
        files.push_back(std::make_unique<AtomicFile>(path));
        return *files.back();
    };
    progress.update("writing", 0, 1);
    AtomicFile& main = temp_for(o.output);
    write_texture(main.temp_path(), o.output, levels, config, wo);
    log.info(lap("wrote the texture"));

    if (!o.levels_out.empty()) {
        std::vector<std::string> names;
        for (size_t k = 0; k < levels.size(); ++k)
            names.push_back(level_filename(o.levels_out, int(k)));
        std::vector<std::string> all = outputs;
        all.insert(all.end(), names.begin(), names.end());
        refuse_overwriting_inputs(all, {o.input});
        for (size_t k = 0; k < levels.size(); ++k) {
            AtomicFile& f = temp_for(names[k]);
            write_flat(f.temp_path(), names[k], levels[k], config, type, out_cs, data);
        }
    }
    if (!o.contact_sheet.empty()) {
        AtomicFile& f = temp_for(o.contact_sheet);
        Image sheet = contact_sheet(levels);
        std::string sheet_cs = data ? std::string() : config.resolve("sRGB");
        write_flat(f.temp_path(), o.contact_sheet, sheet, config, OIIO::TypeDesc::UINT8,
                   sheet_cs, data);
    }
    if (!o.common.depfile.empty()) {
        AtomicFile& f = temp_for(o.common.depfile);
        write_text_file(f.temp_path(), o.common.depfile, depfile_text({o.output}, deps));
    }
    for (auto& f : files)
        f->commit();
    progress.finish();

    MipgenResult r;
    r.nlevels = int(levels.size());
    r.width = levels[0].width;
    r.height = levels[0].height;
    log.info(o.output + ": " + std::to_string(r.nlevels) + " levels, " + to_string(type) +
             ", " + (data ? std::string("data") : out_cs));
    return r;
}

}  // namespace texkit
