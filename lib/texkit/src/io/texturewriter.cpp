// TextureWriter and write_texture (imageio.h): a tiled multi-resolution
// file written a level at a time, through texkit's TIFF and OpenEXR writers
// (tiffwrite.h, exrwrite.h) or OpenImageIO's; and the words of its options
// (compressions, texture formats).
#include "texkit/io/imageio.h"

#include "bandconverter.h"
#include "gpuwriter.h"
#include "texturelevel.h"

#include "texkit/core/error.h"
#include "texkit/core/strutil.h"
#include "texkit/io/codecs.h"
#include "texkit/io/exrwrite.h"
#include "texkit/io/tiffwrite.h"
#include "texkit/sys/files.h"
#include "texkit/sys/pipes.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace texkit {

namespace {

const char* const kTiffCompressions[] = {"none", "zip", "lzw", "packbits"};
const char* const kExrCompressions[] = {"none", "rle", "zip", "zips", "piz",
                                        "pxr24", "b44", "b44a", "dwaa", "dwab"};

}  // namespace

std::vector<std::string> compression_words() {
    std::vector<std::string> words(std::begin(kTiffCompressions), std::end(kTiffCompressions));
    for (const char* w : kExrCompressions)
        if (std::find(words.begin(), words.end(), w) == words.end())
            words.push_back(w);
    return words;
}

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
        throw UsageError("--compression", "'" + c + "' is not " +
                                              (format == "openexr" ? "an OpenEXR" : "a TIFF") +
                                              " compression (use " + words + ")");
}

namespace {

void check_tiles(const std::string& format, int tile_w, int tile_h) {
    if (tile_w < 1 || tile_h < 1 || tile_w > 4096 || tile_h > 4096)
        throw UsageError("--tile", "tile sizes must be between 1 and 4096, not " +
                                       std::to_string(tile_w) + "x" + std::to_string(tile_h));
    if (format == "tiff" && (tile_w % 16 || tile_h % 16))
        throw UsageError("--tile", "TIFF tiles must be multiples of 16, not " +
                                       std::to_string(tile_w) + "x" + std::to_string(tile_h));
}

}  // namespace

void check_texture_layout(const TextureLayout& layout) {
    if (!is_gpu_format(layout.format)) {
        if (!layout.encode.empty())
            throw UsageError("--encode", "makes GPU textures: name a .ktx2 or .dds output");
        if (layout.zstd)
            throw UsageError("--zstd", "supercompresses KTX2 textures: name a .ktx2 output");
        check_compression(layout.format, layout.compression);
        check_tiles(layout.format, layout.tile_w, layout.tile_h);
        return;
    }
    if (layout.encode.empty())
        throw UsageError("--encode", "a ." + layout.format + " texture is GPU blocks: say which, e.g. --encode bc7 "
                                     "(bc1, bc3, bc4, bc5, bc6h, bc7, astc:WxH[:PRESET])");
    const BlockFormat f = parse_block_format(layout.encode);
    if (layout.format == "dds" && f.codec == BlockCodec::Astc)
        throw UsageError("--encode", "DDS carries BC formats: write ASTC as .ktx2");
    if (layout.zstd < 0 || layout.zstd > 22)
        throw UsageError("--zstd", "Zstandard levels run from 1 to 22 (0: none)");
    if (layout.zstd && layout.format == "dds")
        throw UsageError("--zstd", "DDS has no supercompression: write .ktx2");
}

TextureWriteOptions texture_write_options(const TextureLayout& layout, TypeDesc type,
                                          const std::string& colorspace, bool data, int threads) {
    TextureWriteOptions wo;
    wo.type = type;
    wo.colorspace = colorspace;
    wo.data = data;
    wo.tile_w = layout.tile_w;
    wo.tile_h = layout.tile_h;
    wo.compression = layout.compression;
    wo.format = layout.format;
    wo.threads = threads;
    if (is_gpu_format(layout.format) && !layout.encode.empty())
        wo.blocks = parse_block_format(layout.encode);
    wo.zstd = layout.zstd;
    return wo;
}

std::string texture_format_for(const std::string& path) {
    std::string ext = extension_of(path);
    if (ext == "exr")
        return "openexr";
    if (ext == "tif" || ext == "tiff" || ext == "tx")
        return "tiff";
    if (ext == "ktx2" || ext == "dds")
        return ext;
    if (is_stdout(path))
        throw UsageError("--format", ext + " is not a texture format; use --format exr, tif, tx, ktx2 or dds");
    throw UsageError(path, "cannot tell the texture format from the name; use .exr, .tif, .tx, .ktx2 or .dds");
}

namespace imageio {

// The spec of one level of a tiled texture, as OpenImageIO's writers want it.
ImageSpec texture_level_spec(const RowSource& img, const TextureWriteOptions& opts,
                                   const std::string& format, bool first_level) {
    ImageSpec spec = make_spec(img, opts.type);
    spec.tile_width = opts.tile_w;
    spec.tile_height = opts.tile_h;
    spec.tile_depth = 1;
    spec.attribute("compression", opts.compression);
    // OpenImageIO's writers store levels only for a texture.
    spec.attribute("textureformat", "Plain Texture");
    if (format == "openexr") {
        spec.attribute("openexr:levelmode", 1);     // MIPMAP_LEVELS
        spec.attribute("openexr:roundingmode", 0);  // ROUND_DOWN
    }
    for (const auto& p : opts.attributes)
        spec.attribute(p.name(), p.type(), p.data());
    if (format == "tiff") {
        pack_description(spec, opts.attributes);
        // Classic TIFF ends at 4 GiB; the pyramid is 4/3 of level 0.
        if (first_level && double(spec.image_bytes()) * 4.0 / 3.0 > 3.5 * double(1u << 30))
            spec.attribute("tiff:bigtiff", 1);
    }
    return spec;
}

// TEXKIT_TIFF_WRITER=oiio writes tiled TIFF through OpenImageIO's own writer,
// one tile at a time: the reference the parallel writer is tested against.
bool oiio_tiff_forced() {
    const char* v = std::getenv("TEXKIT_TIFF_WRITER");
    return v && std::string(v) == "oiio";
}

}  // namespace imageio

using imageio::BandConverter;
using imageio::oiio_tiff_forced;
using imageio::texture_level_spec;
using imageio::write_exr_bands;

namespace {

// TIFF stores whole tiles, and OpenImageIO pads the edge tiles of a level
// with whatever its scratch memory holds. Handing it zero-padded tiles one by
// one keeps the file the same bytes from run to run.
bool write_padded_tiles(ImageOutput& out, int width, int y0, int y1, const void* band,
                        TypeDesc type) {
    const ImageSpec& spec = out.spec();
    const int tw = spec.tile_width, th = spec.tile_height, nc = spec.nchannels;
    const size_t px = type.size() * size_t(nc);
    const size_t band_row = px * size_t(width);
    std::vector<unsigned char> tile(px * size_t(tw) * size_t(th));
    const auto* src = static_cast<const unsigned char*>(band);
    for (int ty = y0; ty < y1; ty += th) {
        const int h = std::min(th, y1 - ty);
        for (int tx = 0; tx < width; tx += tw) {
            const int w = std::min(tw, width - tx);
            if (w < tw || h < th)
                std::fill(tile.begin(), tile.end(), 0);
            for (int y = 0; y < h; ++y)
                std::memcpy(tile.data() + size_t(y) * tw * px,
                            src + size_t(ty - y0 + y) * band_row + size_t(tx) * px, size_t(w) * px);
            if (!out.write_tile(tx, ty, 0, type, tile.data()))
                return false;
        }
    }
    return true;
}

}  // namespace

struct TextureWriter::Impl {
    std::string path, final_path, format;
    const ColorConfig& config;
    TextureWriteOptions opts;
    std::unique_ptr<ImageOutput> out;
    std::unique_ptr<TiledTiffWriter> tiff;  // TIFF with tiles deflated in parallel
    std::unique_ptr<BandConverter> conv;
    std::unique_ptr<ExrChunkWriter> exr;  // OpenEXR's parallel path (exrwrite.h)
    std::unique_ptr<imageio::GpuLevelWriter> gpu;  // KTX2 and DDS (gputexture.h)
    int nlevels = 0;
    bool closed = false;
    Impl(const ColorConfig& c) : config(c) {}

    // OpenEXR stores levels as MIP levels; TIFF as a chain of subimages
    // that readers treat as the levels of a "textureformat" file (as maketx
    // does).
    void open_oiio_level(const ImageSpec& spec) {
        if (!out)
            out = create_image_output(format, final_path);
        auto mode = nlevels == 0 ? ImageOutput::Create
                                 : (out->supports("mipmap") ? ImageOutput::AppendMIPLevel
                                                            : ImageOutput::AppendSubimage);
        if (!out->open(path, spec, mode))
            throw Error(final_path, "cannot write: " + first_line(out->geterror()));
    }
    bool write_exr_level(const ImageSpec& spec, const RowSource& img);
};

// OpenEXR through ExrChunkWriter, when it covers the spec (false: use
// OpenImageIO). The writer is made with level 0 and takes every level.
bool TextureWriter::Impl::write_exr_level(const ImageSpec& spec, const RowSource& img) {
    if (nlevels == 0)
        exr = ExrChunkWriter::create(path, final_path, {spec}, opts.threads);
    if (!exr)
        return false;
    write_exr_bands(*exr, 0, nlevels, img, *conv);
    ++nlevels;
    return true;
}

TextureWriter::TextureWriter(const std::string& path, const std::string& final_path,
                             const ColorConfig& config, const TextureWriteOptions& opts)
    : impl_(std::make_unique<Impl>(config)) {
    Impl& m = *impl_;
    m.path = path;
    m.final_path = final_path;
    m.opts = opts;
    m.format = opts.format.empty() ? texture_format_for(final_path) : opts.format;
    if (is_gpu_format(m.format)) {
        m.gpu = std::make_unique<imageio::GpuLevelWriter>(path, final_path, config, opts);
        return;
    }
    if (m.format == "openexr" && is_integer_type(opts.type))
        throw UsageError(final_path, "OpenEXR holds half or float, not " + to_string(opts.type) +
                                         "; use -d half|float or a .tif/.tx output");
    check_tiles(m.format, opts.tile_w, opts.tile_h);
    m.conv = std::make_unique<BandConverter>(config, opts.colorspace, opts.data, opts.type, false,
                                             opts.threads);
}

TextureWriter::~TextureWriter() {
    if (impl_ && impl_->out && !impl_->closed)
        impl_->out->close();  // the caller's AtomicFile removes what is left
}

void TextureWriter::add_level(const RowSource& img) {
    Impl& m = *impl_;
    if (m.gpu) {
        m.gpu->add_level(img);
        ++m.nlevels;
        return;
    }
    const TextureWriteOptions& opts = m.opts;
    ImageSpec spec = texture_level_spec(img, opts, m.format, m.nlevels == 0);
    if (m.format == "openexr" && m.write_exr_level(spec, img))
        return;
    if (m.nlevels == 0 && m.format == "tiff" && tiled_tiff_supports(spec) && !oiio_tiff_forced())
        m.tiff = std::make_unique<TiledTiffWriter>(m.path, m.final_path, opts.threads);
    if (m.tiff)
        m.tiff->begin_level(spec);
    else
        m.open_oiio_level(spec);
    // A band of whole tile rows at a time keeps memory small.
    const int band = std::max(opts.tile_h, 256 / opts.tile_h * opts.tile_h);
    for (int y0 = 0; y0 < img.height(); y0 += band) {
        int y1 = std::min(img.height(), y0 + band);
        const void* buf = m.conv->band(img, y0, y1);
        if (m.tiff) {
            m.tiff->write_band(y0, y1, buf);
            continue;
        }
        bool ok = m.format == "tiff"
                      ? write_padded_tiles(*m.out, img.width(), y0, y1, buf, m.conv->buffer_type())
                      : m.out->write_tiles(0, img.width(), y0, y1, 0, 1, m.conv->buffer_type(), buf);
        if (!ok)
            throw Error(m.final_path, "cannot write: " + first_line(m.out->geterror()));
    }
    if (m.tiff)
        m.tiff->end_level();
    ++m.nlevels;
}

void TextureWriter::close() {
    Impl& m = *impl_;
    if (m.nlevels == 0)
        throw Error(m.final_path, "nothing to write");
    m.closed = true;
    if (m.gpu) {
        m.gpu->close();
        return;
    }
    if (m.tiff) {
        m.tiff->close();
        return;
    }
    if (m.exr) {
        m.exr->finish();
        return;
    }
    if (!m.out->close())
        throw Error(m.final_path, "cannot finish writing: " + first_line(m.out->geterror()));
}

void write_texture(const std::string& path, const std::string& final_path,
                   const std::vector<Image>& levels, const ColorConfig& config,
                   const TextureWriteOptions& opts) {
    std::vector<ImageRows> rows;
    rows.reserve(levels.size());
    std::vector<const RowSource*> ptrs;
    for (const auto& l : levels) {
        rows.emplace_back(l);
        ptrs.push_back(&rows.back());
    }
    write_texture(path, final_path, ptrs, config, opts);
}

void write_texture(const std::string& path, const std::string& final_path,
                   const std::vector<const RowSource*>& levels, const ColorConfig& config,
                   const TextureWriteOptions& opts) {
    if (levels.empty())
        throw Error(final_path, "nothing to write");
    TextureWriter w(path, final_path, config, opts);
    for (const RowSource* l : levels)
        w.add_level(*l);
    w.close();
}

}  // namespace texkit
