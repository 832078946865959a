// TextureWriter's GPU containers (gpuwriter.h).
#include "gpuwriter.h"

#include "texkit/core/error.h"
#include "texkit/core/strutil.h"
#include "texkit/gpu/blocks.h"

namespace texkit::imageio {

namespace {

bool half_blocks(const BlockFormat& f) { return f.codec == BlockCodec::Bc6h || (f.codec == BlockCodec::Astc && f.hdr); }

}  // namespace

GpuLevelWriter::GpuLevelWriter(std::string path, std::string final_path, const ColorConfig& config,
                               const TextureWriteOptions& opts)
    : path_(std::move(path)), final_path_(std::move(final_path)), opts_(opts),
      conv_(config, opts.colorspace, opts.data, half_blocks(opts.blocks) ? TypeFloat : TypeUInt8, true, opts.threads) {
    format_ = opts.format.empty() ? texture_format_for(final_path_) : opts.format;
    tex_.format = opts.blocks;
    tex_.format.srgb = tex_.format.can_be_srgb() && converts_colour(config, opts.colorspace, opts.data);
    for (const auto& p : opts.attributes)
        if (starts_with(p.name(), "texkit:"))
            tex_.attributes.attribute(p.name(), p.get_string());
}

void GpuLevelWriter::add_level(const RowSource& img) {
    const BlockFormat& f = tex_.format;
    if (tex_.levels.empty()) {
        tex_.width = img.width(), tex_.height = img.height();
    } else if (img.width() != tex_.level_width(int(tex_.levels.size())) ||
               img.height() != tex_.level_height(int(tex_.levels.size()))) {
        throw Error(final_path_, "a level of " + std::to_string(img.width()) + "x" + std::to_string(img.height()) +
                                     " is not the half of the one before");
    }
    // Bands of whole block rows: blocks never straddle two bands.
    const int band = f.block_h * std::max(1, 256 / f.block_h), nc = img.nchannels();
    std::vector<uint8_t> level;
    for (int y0 = 0; y0 < img.height(); y0 += band) {
        const int y1 = std::min(img.height(), y0 + band);
        const void* rows = conv_.band(img, y0, y1);
        const BlockLevel blocks =
            half_blocks(f) ? encode_level_floats(f, static_cast<const float*>(rows), img.width(), y1 - y0, nc,
                                                 opts_.block_quality, opts_.threads)
                           : encode_level_codes(f, static_cast<const uint8_t*>(rows), img.width(), y1 - y0, nc,
                                                opts_.block_quality, opts_.threads);
        level.insert(level.end(), blocks.bytes.begin(), blocks.bytes.end());
    }
    tex_.levels.push_back(std::move(level));
}

void GpuLevelWriter::close() {
    if (tex_.levels.empty())
        throw Error(final_path_, "nothing to write");
    if (format_ == "dds")
        write_dds(path_, final_path_, tex_);
    else
        write_ktx2(path_, final_path_, tex_, opts_.zstd);
}

}  // namespace texkit::imageio
