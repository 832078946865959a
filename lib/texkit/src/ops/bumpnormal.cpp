#include "texkit/ops/bumpnormal.h"
#include "texkit/core/strutil.h"

#include "texkit/sys/atomic.h"
#include "texkit/core/error.h"
#include "texkit/sys/files.h"
#include "texkit/io/imageio.h"
#include "texkit/io/inputs.h"
#include "texkit/imaging/mipmap.h"
#include "texkit/sys/progress.h"
#include "texkit/io/outputs.h"
#include "texkit/io/provenance.h"
#include "texkit/version.h"

#include "texkit/core/spec.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

namespace texkit {

std::string BumpnormalOptions::canonical() const {
    std::ostringstream s;
    s << "kind=" << word_of(kBumpKindWords, kind)
      << " source=" << (procedural.empty() ? std::string("image:") + word_of(kHeightChannelWords, channel)
                                           : parse_procedural(procedural).to_string() + "@" +
                                                 std::to_string(width) + "x" + std::to_string(height))
      << " kernel=" << word_of(kKernelWords, slopes.kernel) << " wrap=" << to_string(slopes.wrap)
      << " scale=" << shortest(slopes.scale) << " invert=" << (slopes.invert ? 1 : 0)
      << " directx=" << (directx ? 1 : 0) << " type=" << (datatype.empty() ? "auto" : datatype)
      << " mip=" << (mip ? 1 : 0) << " compression=" << compression;
    if (mip)
        s << " tile=" << tile_w << "x" << tile_h;
    if (!encode.empty())
        s << " encode=" << parse_block_format(encode).word();
    return s.str();
}

LevelSize parse_size(const std::string& text) {
    auto number = [&](const char* b, const char* e, int& v) {
        auto r = std::from_chars(b, e, v);
        return r.ec == std::errc() && r.ptr == e && v >= 1;
    };
    const auto x = text.find('x');
    int w = 0, h = 0;
    if (x == std::string::npos || !number(text.data(), text.data() + x, w) ||
        !number(text.data() + x + 1, text.data() + text.size(), h))
        throw UsageError("--size", "'" + text + "' is not WIDTHxHEIGHT with both at least 1, "
                                                "e.g. 1024x1024");
    return {w, h};
}

Image extract_height(const Image& img, HeightChannel channel, const std::string& name) {
    Image h(img.width, img.height, 1);
    const int nc = img.nchannels;
    int c = -1;
    switch (channel) {
    case HeightChannel::R: c = 0; break;
    case HeightChannel::G: c = 1; break;
    case HeightChannel::B: c = 2; break;
    case HeightChannel::A: {
        c = 3;
        for (size_t i = 0; i < img.channelnames.size(); ++i)
            if (img.channelnames[i] == "A")
                c = int(i);
        break;
    }
    case HeightChannel::Luminance: c = nc >= 3 ? -1 : 0; break;
    }
    if (c >= nc)
        throw UsageError("--channel", std::string("'") + word_of(kHeightChannelWords, channel) +
                                          "': " + name + " has only " + std::to_string(nc) +
                                          " channel(s)");
    for (size_t i = 0, n = img.npixels(); i < n; ++i) {
        const float* p = img.pixels.data() + i * nc;
        h.pixels[i] = c >= 0 ? p[c] : 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
    }
    return h;
}

namespace {

bool is_int(TypeDesc t) {
    return t.basetype == TypeDesc::UINT8 || t.basetype == TypeDesc::UINT16;
}

// What the checks settle before any work.
struct BumpnormalPlan {
    RunOutputs out;                   // -o, its input (INPUT, or none for --procedural), its provenance
    ProceduralSpec spec;              // --procedural, parsed
    TextureLayout layout;             // the format ("png", "openexr" or "tiff"); --mip's tiles, compression
    TypeDesc type;                    // the output's pixel type
};

// 1. The height's source: an image or --procedural (with --size), never
// both; the output not an input.
BumpnormalPlan check_source(const BumpnormalOptions& o) {
    if (o.input.empty() == o.procedural.empty())
        throw UsageError("INPUT", o.input.empty() ? "name a height image, or --procedural SPEC --size WxH"
                                                  : "give a height image or --procedural, not both");
    if (!o.procedural.empty() && (o.width <= 0 || o.height <= 0))
        throw UsageError("--size", "--procedural needs --size WIDTHxHEIGHT, e.g. --size 1024x1024");
    if (o.output.empty())
        throw UsageError("-o", "no output named");
    if (!o.input.empty() && (o.width > 0 || o.height > 0))
        throw UsageError("--size", "only with --procedural: the size of an image is its own");
    BumpnormalPlan plan;
    plan.out = RunOutputs({o.output}, o.common.depfile);
    plan.out.set_inputs(o.input.empty() ? std::vector<std::string>{} : std::vector<std::string>{o.input});
    if (!o.procedural.empty())
        plan.spec = parse_procedural(o.procedural);
    return plan;
}

// A GPU texture (KTX2, DDS): a normal map's MIP levels in 8-bit blocks
// (BC5 keeps x and y; texkit's reader rebuilds z).
void check_gpu_output(const BumpnormalOptions& o, const std::string& format) {
    if (!is_gpu_format(format))
        throw UsageError("--encode", "makes GPU textures: name a .ktx2 or .dds output, with --mip");
    if (!o.mip)
        throw UsageError(o.output, "a GPU texture holds its MIP levels: add --mip");
    if (o.kind != BumpKind::Normal)
        throw UsageError(o.output, "GPU blocks hold normal maps here, not slopes or heights; write .exr or .tif");
    if (!o.datatype.empty())
        throw UsageError("-d", "a GPU texture's blocks decide its type: drop -d");
    const BlockFormat f = parse_block_format(o.encode.empty() ? "bc5" : o.encode);
    if (f.codec == BlockCodec::Bc4 || f.codec == BlockCodec::Bc6h || f.hdr)
        throw UsageError("--encode", "a normal map needs two or more 8-bit channels: use bc5 (or bc1, bc3, bc7, astc)");
}

// 1. (cont.) The output: format, pixel type, tiles, scale and compression.
void check_output(const BumpnormalOptions& o, BumpnormalPlan& plan) {
    std::string format;
    if (!o.mip && has_extension(o.output, {"ktx2", "dds"}))
        throw UsageError(o.output, "a GPU texture holds its MIP levels: add --mip");
    if (o.mip) {
        format = texture_format_for(o.output);
    } else {
        check_flat_format(o.output);
        format = has_extension(o.output, {"png"})   ? "png"
                 : has_extension(o.output, {"exr"}) ? "openexr"
                                                    : "tiff";
    }
    plan.layout = {format, o.tile_w, o.tile_h, o.compression,
                   is_gpu_format(format) && o.encode.empty() ? std::string("bc5") : o.encode, 0};
    if (is_gpu_format(format) || !o.encode.empty())
        check_gpu_output(o, format);
    // Defaults: 8-bit normals (half where the format holds no integers), float
    // slopes and heights.
    TypeDesc type = !o.datatype.empty()  ? parse_datatype(o.datatype)
                    : is_gpu_format(format) ? TypeDesc::UINT8
                    : o.kind != BumpKind::Normal ? TypeDesc::FLOAT
                          : format == "openexr"        ? TypeDesc::HALF
                                                       : TypeDesc::UINT8;
    if (!holds_float(o.output) && !is_int(type))
        throw UsageError(o.output, o.kind == BumpKind::Slopes
                                       ? std::string("slopes are signed floats; write .exr or .tif")
                                       : "this format holds no " + to_string(type) +
                                             "; write .exr or .tif, or use -d uint8|uint16");
    if (o.kind == BumpKind::Slopes && is_int(type))
        throw UsageError("-d", "slopes are signed; use -d half or float");
    if (format == "openexr" && is_int(type))
        throw UsageError("-d", "OpenEXR holds half or float, not " + to_string(type));
    if (format == "tiff" && type.basetype == TypeDesc::HALF)
        type = TypeDesc::FLOAT;  // libtiff has no half
    plan.type = type;
    if (!std::isfinite(o.slopes.scale) || o.slopes.scale == 0.0f ||
        std::abs(o.slopes.scale) > 1.0e6f)
        throw UsageError("--scale", "must be a number other than 0, at most 1e6 in size");
    if (o.mip)
        check_texture_layout(plan.layout);  // its compression and tiles
    else if (format == "tiff" || format == "openexr")
        check_compression(format, o.compression);
    else if (o.compression != "zip")
        throw UsageError("--compression", "PNG takes no compression choice");
}

// 2. The height image, read as data within the limits (none for
// --procedural).
std::optional<RunInput> height_input(const BumpnormalOptions& o) {
    if (o.input.empty())
        return std::nullopt;
    ReadOptions ro;
    ro.limits = o.common.limits;
    ro.data = true;  // heights are data: never colour-converted
    ro.threads = o.common.threads;
    return RunInput(o.input, ro);
}

// 2. (cont.) Its height field: one channel.
Image read_height(const BumpnormalOptions& o, const RunInput& in) {
    ColorConfig config("", false);  // heights are data: no colour config is needed
    SourceInfo info;
    Image img = in.image(config, &info);
    const bool grey = img.nchannels == 1 &&
                      (o.channel == HeightChannel::Luminance || o.channel == HeightChannel::R);
    Image height = grey ? std::move(img) : extract_height(img, o.channel, o.input);
    // Integer pixels cannot be NaN or infinite.
    NonFinite bad = info.type.is_floating_point() ? find_nonfinite(height) : NonFinite{};
    if (bad.count)
        throw Error(o.input, "has " + std::to_string(bad.count) +
                                 " NaN or infinite height(s), the first at pixel (" +
                                 std::to_string(bad.x) + ", " + std::to_string(bad.y) + ")");
    return height;
}

// 2. The height field of --procedural, within the limits.
Image procedural_height(const BumpnormalOptions& o, const ProceduralSpec& spec, Progress& progress) {
    if (double(o.width) * o.height * 4.0 * 8 > double(o.common.limits.max_bytes) ||
        o.width > o.common.limits.max_side || o.height > o.common.limits.max_side)
        throw UsageError("--size", "over the limits (--max-side, --max-gib)");
    return make_height_field(spec, o.width, o.height, o.common.threads,
                             [&](int done, int rows) { progress.update("height rows", done, rows); });
}

BumpnormalResult report_up_to_date(const BumpnormalOptions& o, const Log& log) {
    log.info(o.output + ": up to date");
    BumpnormalResult r;
    r.skipped = true;
    return r;
}

// A normal map whose normals mostly lie nearly flat is edges and noise:
// a photo's heights change by much of their range between neighbours, and
// --scale 1 (a rise of 1 across the image is a slope of 1) makes that a
// slope of hundreds. The median slope over a grid of up to 256 x 256
// central differences inside the image; past 75 degrees (a slope of
// 3.73), a warning with the scale that makes the median 45 degrees.
void warn_if_steep(const BumpnormalOptions& o, const Image& height, const Log& log) {
    if (o.kind != BumpKind::Normal || height.width < 3 || height.height < 3)
        return;
    const int sx = std::max(1, (height.width - 2) / 256), sy = std::max(1, (height.height - 2) / 256);
    std::vector<float> slopes;
    for (int y = 1; y + 1 < height.height; y += sy)
        for (int x = 1; x + 1 < height.width; x += sx) {
            const float ds = (height.at(x + 1, y)[0] - height.at(x - 1, y)[0]) * 0.5f * float(height.width);
            const float dt = (height.at(x, y + 1)[0] - height.at(x, y - 1)[0]) * 0.5f * float(height.height);
            slopes.push_back(std::abs(o.slopes.scale) * std::sqrt(ds * ds + dt * dt));
        }
    auto mid = slopes.begin() + std::ptrdiff_t(slopes.size() / 2);
    std::nth_element(slopes.begin(), mid, slopes.end());
    const float median = *mid;
    if (!(median > 3.73f))
        return;
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%s: half the normals lean more than 75 degrees (a median slope of %.3g at --scale %g): the map "
                  "is mostly edges; --scale %.2g gives a median of 45 degrees",
                  o.output.c_str(), double(median), double(o.slopes.scale), double(o.slopes.scale / median));
    log.warn(buf);
}

// 3. The asset from the height: the height itself (scaled, inverted),
// or normals when they are MIP-mapped. Flat normals and slopes are left
// empty: write_asset() makes them from the heights a band of rows at a time.
Image make_asset(const BumpnormalOptions& o, const SlopeOptions& so, TypeDesc type,
                 const Image& height, const Log& log) {
    Image out;
    if (o.kind == BumpKind::Height) {
        out = height;
        const float k = so.invert ? -so.scale : so.scale;
        for (auto& v : out.pixels)
            v *= k;
        out.channelnames = {"h"};
        if (is_int(type)) {
            size_t clipped = 0;
            for (float v : out.pixels)
                clipped += (v < 0.0f || v > 1.0f);
            if (clipped)
                log.warn(o.output + ": " + std::to_string(clipped) +
                         " height(s) outside [0, 1] clamped by the integer type; use -d float with "
                         ".exr or .tif");
        }
    } else if (o.kind == BumpKind::Normal && o.mip) {
        out = normals_from_height(height, so, o.directx);
    } else {
        // Flat normals and slopes: written straight from the heights, a band
        // of rows at a time (NormalRows, SlopeRows).
    }
    out.alpha_channel = -1;
    return out;
}

// 4. What a reader needs to know: data, the kind, the kernel, the normal
// convention and the provenance.
ParamValueList asset_attributes(const BumpnormalOptions& o, const SlopeOptions& so,
                                const std::optional<RunInput>& in, const Provenance& prov) {
    ParamValueList attrs;
    add_datetime(attrs, o.output, in ? in->datetime() : "");
    attrs.attribute("textureformat", "Plain Texture");
    attrs.attribute("wrapmodes", to_string(so.wrap));
    attrs.attribute("oiio:ColorSpace", "raw");
    attrs.attribute("texkit:colorspace", "raw");
    attrs.attribute("texkit:kind", word_of(kBumpKindWords, o.kind));
    attrs.attribute("texkit:kernel", word_of(kKernelWords, so.kernel));
    if (o.kind == BumpKind::Normal)
        attrs.attribute("texkit:normalmap", o.directx ? "directx" : "opengl");
    prov.add_to(attrs);
    return attrs;
}

// 4. (cont.) --mip: the asset's pyramid as one tiled texture.
void write_mip_texture(const BumpnormalOptions& o, const BumpnormalPlan& plan,
                       const SlopeOptions& so, const Image& height, Image out, const ParamValueList& attrs,
                       const AtomicFile& main, const ColorConfig& raw_config, Progress& progress) {
    TextureWriteOptions wo = texture_write_options(plan.layout, plan.type, "", true, o.common.threads);
    wo.attributes = attrs;
    // Slopes carry moments (b3 >= b1^2 ...) that a kernel with negative
    // lobes would break: they are box-filtered, as LEAN-style moment maps
    // want. Normals and heights take the default filter.
    MipOptions mo;
    mo.filter = o.kind == BumpKind::Slopes ? FilterKind::Box : kDefaultFilter;
    wo.attributes.attribute("texkit:filter", to_string(mo.filter));
    mo.wrap = so.wrap;
    mo.normal_map = o.kind == BumpKind::Normal;
    mo.threads = o.common.threads;
    const auto level_progress = [&](int k, int n) { progress.update("levels", k, n); };
    if (o.kind == BumpKind::Slopes) {
        // Level 0 from the heights as it is read (a 4096^2 slopes texture
        // is 400 MB of floats that were only ever read twice).
        const SlopeRows slopes(height, so);
        const std::vector<Image> rest = build_levels(slopes, mo, level_progress);
        std::vector<ImageRows> rows;
        rows.reserve(rest.size());
        std::vector<const RowSource*> levels{&slopes};
        for (const Image& level : rest)
            levels.push_back(&rows.emplace_back(level));
        progress.update("writing", 0, 1);
        write_texture(main.temp_path(), o.output, levels, raw_config, wo);
        return;
    }
    Pyramid levels = build_pyramid(std::move(out), mo, level_progress);
    progress.update("writing", 0, 1);
    write_texture(main.temp_path(), o.output, levels, raw_config, wo);
}

// 4. (cont.) Write the asset (a temporary, committed with the depfile): a
// MIP texture, or one flat image (normals straight from the heights).
void write_asset(const BumpnormalOptions& o, BumpnormalPlan& plan, const SlopeOptions& so,
                 const Image& height, Image out, ParamValueList attrs, Progress& progress) {
    AtomicFile& main = plan.out.open(o.output);
    ColorConfig raw_config("", false);  // data only: no conversion happens
    if (o.mip) {
        write_mip_texture(o, plan, so, height, std::move(out), attrs, main, raw_config, progress);
        progress.update("writing", 1, 1);
    } else {
        if (plan.layout.format == "tiff" || plan.layout.format == "openexr")
            attrs.attribute("compression", o.compression);
        const NormalRows normals(height, so, o.directx);
        const SlopeRows slopes(height, so);
        const ImageRows image(out);
        const RowSource& rows = o.kind == BumpKind::Normal   ? static_cast<const RowSource&>(normals)
                                : o.kind == BumpKind::Slopes ? static_cast<const RowSource&>(slopes)
                                                             : image;
        write_flat(main.temp_path(), o.output, ProgressRows(rows, progress, "writing rows"), raw_config,
                   plan.type, "", true, attrs, o.common.threads);
    }
    plan.out.commit();
}

}  // namespace

BumpnormalResult run_bumpnormal(const BumpnormalOptions& o, const Log& log) {
    // 1. Everything that can be checked before any work.
    BumpnormalPlan plan = check_source(o);
    check_output(o, plan);

    // 2. The height field; -u stops here when the output is up to date.
    Progress progress("bumpnormal", o.common);
    progress.update(o.input.empty() ? "height rows" : "reading", 0, 1);
    const std::optional<RunInput> in = height_input(o);
    const Image height = in ? read_height(o, *in) : procedural_height(o, plan.spec, progress);
    if (in)
        progress.update("reading", 1, 1);
    const Provenance prov{"bumpnormal", kVersion, o.canonical(), hash_pixels(height)};
    plan.out.set_provenance(prov);
    if (plan.out.up_to_date(o.common.update))
        return report_up_to_date(o, log);

    // 3. The asset.
    SlopeOptions so = o.slopes;
    so.threads = o.common.threads;
    Image out = make_asset(o, so, plan.type, height, log);

    // 4. Write it, with what a reader needs to know.
    write_asset(o, plan, so, height, std::move(out), asset_attributes(o, so, in, prov), progress);
    warn_if_steep(o, height, log);  // (of a map written: a failed write says only its error)
    BumpnormalResult r;
    r.width = height.width;
    r.height = height.height;
    log.info(o.output + ": " + std::to_string(r.width) + "x" + std::to_string(r.height) + " " +
             word_of(kBumpKindWords, o.kind) + ", " + to_string(plan.type));
    return r;
}

void check_bumpnormal_options(const BumpnormalOptions& o) {
    BumpnormalPlan plan = check_source(o);
    check_output(o, plan);
}

}  // namespace texkit
