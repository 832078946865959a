// TextureWriter's GPU containers (gpuwriter.h).
#include "gpuwriter.h"

#include "texkit/core/error.h"
#include "texkit/core/strutil.h"
#include "texkit/gpu/blocks.h"

namespace texkit::imageio {

namespace {

// The file's blocks: sRGB ones when colour is converted for a format that
// has them.
BlockFormat file_blocks(const ColorConfig& config, const TextureWriteOptions& opts) {
    BlockFormat f = opts.blocks;
    f.srgb = f.can_be_srgb() && converts_colour(config, opts.colorspace, opts.data);
    return f;
}

}  // namespace

GpuLevelWriter::GpuLevelWriter(std::string path, std::string final_path, const ColorConfig& config,
                               const TextureWriteOptions& opts)
    : path_(std::move(path)), final_path_(std::move(final_path)), opts_(opts),
      conv_(config, opts.colorspace, opts.data, opts.blocks.holds_halves() ? TypeFloat : TypeUInt8, true, opts.threads),
      encoder_(file_blocks(config, opts), opts.block_quality, opts.threads) {
    format_ = opts.format.empty() ? texture_format_for(final_path_) : opts.format;
    tex_.format = file_blocks(config, opts);
    for (const auto& p : opts.attributes)
        if (starts_with(p.name(), "texkit:") || p.name() == "wrapmodes")
            tex_.attributes.attribute(p.name(), p.get_string());
    cube_ = opts.attributes.get_string("textureformat") == "CubeFace Environment";
}

void GpuLevelWriter::add_level(const RowSource& img) {
    // A cube map (W x 6W, the faces top to bottom) is six faces of W x W.
    const int faces = cube_ && img.height() == 6 * img.width() ? 6 : 1, face_h = img.height() / faces;
    if (tex_.faces == 6 && faces == 1 && tex_.level_width(int(tex_.levels.size()) - 1) == 1)
        return;  // a strip's levels past its 1 x 1 faces (1 x 3, 1 x 1): a GPU cube map ends there
    if (tex_.levels.empty()) {
        tex_.width = img.width(), tex_.height = face_h, tex_.faces = faces;
        // (Blocks of four channels hold an RGB source too: a reader gives
        // back the source's channels.)
        tex_.attributes.attribute("texkit:channels", std::to_string(img.nchannels()));
    } else if (faces != tex_.faces || img.width() != tex_.level_width(int(tex_.levels.size())) ||
               face_h != tex_.level_height(int(tex_.levels.size()))) {
        throw Error(final_path_, "a level of " + std::to_string(img.width()) + "x" + std::to_string(img.height()) +
                                     " is not the half of the one before");
    }
    std::vector<uint8_t> level;
    for (int face = 0; face < faces; ++face)
        add_face(img, face * face_h, face_h, level);
    tex_.levels.push_back(std::move(level));
}

void GpuLevelWriter::add_face(const RowSource& img, int top, int rows_of_face, std::vector<uint8_t>& level) {
    const BlockFormat& f = tex_.format;
    // Bands of whole block rows: blocks never straddle two bands. (ASTC
    // takes a face at once: libastcenc shares one call's blocks between
    // the threads, and each call ends on its slowest one.)
    const int band = f.codec == BlockCodec::Astc ? rows_of_face : f.block_h * std::max(1, 256 / f.block_h);
    const int nc = img.nchannels();
    for (int y0 = top; y0 < top + rows_of_face; y0 += band) {
        const int y1 = std::min(top + rows_of_face, y0 + band);
        const void* rows = conv_.band(img, y0, y1);
        const BlockLevel blocks = f.holds_halves()
                                      ? encoder_.floats(static_cast<const float*>(rows), img.width(), y1 - y0, nc)
                                      : encoder_.codes(static_cast<const uint8_t*>(rows), img.width(), y1 - y0, nc);
        level.insert(level.end(), blocks.bytes.begin(), blocks.bytes.end());
    }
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
