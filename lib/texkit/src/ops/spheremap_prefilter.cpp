// spheremap's prefiltered outputs (spheremap_prefilter.h).
#include "spheremap_prefilter.h"

#include "texkit/core/error.h"
#include "texkit/io/imageio.h"
#include "texkit/io/provenance.h"
#include "texkit/sys/files.h"
#include "texkit/version.h"

#include <cmath>
#include <fstream>

namespace texkit {

namespace {

// The DFG table's half vectors a texel: its error against a brute-force
// integration stays under 1e-3 at grazing n.v too (tests/unit/test_prefilter.cpp).
constexpr int kDfgSamples = 16384;

bool power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

// A level ROUND_DOWN half the size of img (a tiled file's next level), each
// texel the mean of the texels it covers.
Image halve(const Image& img) {
    const int w = std::max(1, img.width / 2), h = std::max(1, img.height / 2), nc = img.nchannels;
    const int fx = img.width / w, fy = img.height / h;
    Image out(w, h, nc);
    out.channelnames = img.channelnames;
    out.alpha_channel = img.alpha_channel;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < nc; ++c) {
                double sum = 0;
                for (int j = 0; j < fy; ++j)
                    for (int i = 0; i < fx; ++i)
                        sum += img.row(y * fy + j)[size_t(x * fx + i) * size_t(nc) + size_t(c)];
                out.row(y)[size_t(x) * size_t(nc) + size_t(c)] = float(sum / (fx * fy));
            }
    return out;
}

}  // namespace

// 1. (cont.) A GPU texture (KTX2, DDS): a map with its levels, in blocks.
void check_gpu_map(const SpheremapOptions& o) {
    if (o.encode.empty())
        throw UsageError("--encode", "a ." + extension_of(o.output) + " map is GPU blocks: say which, e.g. "
                                     "--encode bc6h (HDR; or astc:WxH in .ktx2, bc1, bc3, bc7 for 8-bit sRGB)");
    TextureLayout layout{texture_format_for(o.output)};
    layout.encode = o.encode;
    check_texture_layout(layout);  // and its container takes it
    const BlockCodec c = parse_block_format(o.encode).codec;
    if (c == BlockCodec::Bc4 || c == BlockCodec::Bc5)
        throw UsageError("--encode", "an environment is colour: bc6h or astc keep its range; bc1, bc3, bc7 hold "
                                     "it in 8-bit sRGB");
    if (!o.mip && o.prefilter != EnvPrefilter::Ggx)
        throw UsageError(o.output, std::string("a GPU texture holds its MIP levels: add --mip") +
                                       (o.tool == "spheremap" ? " (or --prefilter ggx)" : ""));
    if (!o.datatype.empty())
        throw UsageError("-d", "a GPU texture's blocks decide its type: drop -d");
}

// Float for half blocks (bc6h, and ASTC, which an environment gets as HDR
// ASTC), else 8-bit codes.
TypeDesc gpu_map_type(const SpheremapOptions& o) {
    const BlockFormat f = parse_block_format(o.encode);
    return f.codec == BlockCodec::Bc6h || f.codec == BlockCodec::Astc ? TypeDesc::FLOAT : TypeDesc::UINT8;
}

// The blocks of a GPU map, as the writer takes them.
void set_gpu_blocks(const SpheremapOptions& o, TypeDesc type, TextureWriteOptions& wo) {
    if (o.encode.empty())
        return;
    wo.blocks = parse_block_format(o.encode);
    wo.blocks.hdr = type.basetype == TypeDesc::FLOAT;
}

void check_prefilter_options(const SpheremapOptions& o) {
    if (o.dfg_table) {
        if (!o.input.empty() || !o.scene.empty())
            throw UsageError("--dfg-table", "makes the table alone; it reads no INPUT or --scene");
        if (o.dfg_table < 1 || o.dfg_table > 4096)
            throw UsageError("--dfg-table", "the table's size must be between 1 and 4096");
        if (o.prefilter != EnvPrefilter::None || !o.sh.empty() || o.mip)
            throw UsageError("--dfg-table", "makes the table alone; drop --prefilter, --sh and --mip");
        const std::string ext = extension_of(o.output);
        if (ext != "exr" && ext != "tif" && ext != "tiff")
            throw UsageError("-o", "the DFG table is two float channels: name an .exr or .tif");
        return;
    }
    if (!o.sh.empty() && extension_of(o.sh) != "json")
        throw UsageError("--sh", "writes JSON: name a .json file (got '" + o.sh + "')");
    if (o.prefilter == EnvPrefilter::Ggx) {
        if (o.mip)
            throw UsageError("--mip", "a GGX chain is MIP-mapped already: drop --mip");
        if (!power_of_two(o.size))
            throw UsageError("--size", "a GGX chain halves to 1 texel: give a power of two (got " +
                                           std::to_string(o.size) + ")");
        texture_format_for(is_face_pattern(o.output) ? cube_face_files(o.output)[0] : o.output);
    }
}

void run_dfg_table(const SpheremapOptions& o, const Log& log) {
    RunOutputs out({o.output}, o.common.depfile);
    const std::string options = "dfg=" + std::to_string(o.dfg_table) + " samples=" + std::to_string(kDfgSamples);
    out.set_provenance(Provenance{o.tool, kVersion, options, "none"});
    if (out.up_to_date(o.common.update)) {
        log.info(o.output + ": up to date");
        return;
    }
    const Image table = dfg_table(o.dfg_table, kDfgSamples, o.common.threads);
    ParamValueList attrs;
    attrs.attribute("texkit:dfg", "columns n.v, rows (from the top) roughness; R scale, G bias on F0 "
                                  "(GGX, height-correlated Smith, Schlick)");
    out.provenance().add_to(attrs);
    const ColorConfig config(o.common.colorconfig);
    write_flat(out.open(o.output).temp_path(), o.output, table, config, TypeDesc::FLOAT, "", true, attrs,
               o.common.threads);
    out.commit();
    log.info(o.output + ": the DFG table, " + std::to_string(o.dfg_table) + "x" + std::to_string(o.dfg_table));
}

namespace {

// The rows of the cells (a cosine lobe is wide: 128 rows keep irradiance
// and the harmonics within their tests' tolerances; a chain's cells are as
// fine as the environment's texels, to 1024 rows: coarser ones that the
// filter's own criterion allows for the lobe of level 1 still move a sun's
// peak there by 5%).
int prefilter_cell_rows(const SpheremapOptions& o, const EnvironmentMap& env) {
    return sphere_cell_rows(env, o.prefilter == EnvPrefilter::Ggx ? 1024 : 128);
}

// The finest level of env that cells of these rows look up: the coarsest
// whose texels are no larger than a cell (within 1%: a 2048-row map's cells
// of 1024 rows take its level 1, not 0.07% of level 0 with it).
int cell_source_level(const EnvironmentMap& env, int rows) {
    constexpr double kPi = 3.14159265358979323846;
    return int(std::floor(env.lod_for(kPi / rows) + 0.01));
}

}  // namespace

std::unique_ptr<SphereCells> prefilter_cells(const SpheremapOptions& o, const EnvironmentMap& env) {
    return std::make_unique<SphereCells>(env, prefilter_cell_rows(o, env), o.common.threads);
}

void write_sh(const SpheremapOptions& o, const SphereCells& cells, RunOutputs& out, ParamValueList& attrs) {
    const SphericalHarmonics9 sh = project_sh9(cells);
    std::vector<float> values(sh.coefficients.begin(), sh.coefficients.end());
    attrs.attribute("texkit:sh", TypeDesc(TypeDesc::FLOAT, int(values.size())), values.data());
    std::ofstream f(out.open(o.sh).temp_path(), std::ios::binary);
    f << sh9_json(sh, o.scene.empty() ? o.input : o.scene);
    if (!f.flush())
        throw Error(o.sh, "cannot be written");
}

void write_ggx_chain(const SpheremapOptions& o, const ColorConfig& config, std::unique_ptr<EnvironmentMap> env,
                     std::unique_ptr<SphereCells> cells, const EnvConvertOptions& co, TypeDesc type,
                     const std::string& colorspace, ParamValueList attrs, RunOutputs& out, const Log& log) {
    const std::vector<double> roughness = ggx_chain_roughness(ggx_chain_levels(o.size), ggx_chain_spread(o.size));
    const std::vector<float> r(roughness.begin(), roughness.end());
    attrs.attribute("texkit:prefilter", "ggx");
    attrs.attribute("texkit:roughness", TypeDesc(TypeDesc::FLOAT, int(r.size())), r.data());
    // One writer, or six (a % pattern's faces, as write_cube names them),
    // each taking every level as it is made.
    const bool six = is_face_pattern(o.output);
    const std::vector<std::string> names = six ? cube_face_files(o.output) : std::vector<std::string>{o.output};
    if (six) {
        attrs.attribute("textureformat", "Plain Texture");
        attrs.attribute("wrapmodes", "clamp,clamp");
    }
    std::vector<std::unique_ptr<TextureWriter>> writers;
    for (size_t f = 0; f < names.size(); ++f) {
        TextureWriteOptions wo = texture_write_options(TextureLayout{}, type, colorspace, false, o.common.threads);
        wo.format = texture_format_for(names[f]);
        set_gpu_blocks(o, type, wo);
        wo.attributes = attrs;
        if (six)
            wo.attributes.attribute("texkit:face", word_of(kCubeFaceWords, CubeFace(f)));
        writers.push_back(std::make_unique<TextureWriter>(out.open(names[f]).temp_path(), names[f], config, wo));
    }
    auto add = [&](const RowSource& level) {
        const int face = six ? level.height() / 6 : level.height();
        for (size_t f = 0; f < writers.size(); ++f)
            writers[f]->add_level(RowsWindow(level, int(f) * face, face));
    };
    // Level 0, the mirror, streamed a band at a time (the writer releases
    // each band it is past: BandConverter::band). Then the environment's
    // levels finer than the cells are let go before the cells are made
    // from the rest, and those go too: the rougher levels need only the
    // cells (the peak memory of a big lat-long chain: a 4096 x 2048 source
    // and its level 1 are never held beside the cells).
    add(EnvironmentRows(*env, co));
    if (!cells) {
        const int rows = prefilter_cell_rows(o, *env);
        const int finest = cell_source_level(*env, rows);
        const EnvironmentMap coarse = std::move(*env).coarser(finest);
        env.reset();
        cells = std::make_unique<SphereCells>(coarse, rows, o.common.threads);
    }
    env.reset();
    Image last;
    for (size_t k = 1; k < roughness.size(); ++k) {
        const ZonalFilter filter(*cells, ZonalLobe::Ggx, roughness[k]);
        EnvConvertOptions lk = co;
        lk.size = co.size >> k;
        lk.filter = &filter;
        last = render_filtered(lk);
        add(ImageRows(last));
        log.info("level " + std::to_string(k) + ": roughness " + std::to_string(roughness[k]) + ", " +
                 std::to_string(last.width) + "x" + std::to_string(last.height));
    }
    // A single file's chain runs to 1x1: a cube strip's past its 1x6 level
    // (and a lat-long map's past 2x1), the box means of the last one.
    while (!six && (last.width > 1 || last.height > 1)) {
        last = halve(last);
        add(ImageRows(last));
    }
    for (auto& w : writers)
        w->close();
}

}  // namespace texkit
