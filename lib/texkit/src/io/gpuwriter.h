// TextureWriter's GPU containers (texturewriter.cpp): each level converted
// to the file's codes (straight alpha, sRGB for colour when the format has
// an _SRGB variant) or linear floats, in bands, encoded into blocks, and
// the container written at close (gputexture.h). A cube map's levels
// (textureformat "CubeFace Environment", W x 6W) are six faces each.
#pragma once

#include "bandconverter.h"

#include "texkit/gpu/blocks.h"
#include "texkit/io/gputexture.h"
#include "texkit/io/imageio.h"

namespace texkit::imageio {

class GpuLevelWriter {
public:
    GpuLevelWriter(std::string path, std::string final_path, const ColorConfig& config,
                   const TextureWriteOptions& opts);
    void add_level(const RowSource& img);
    void close();

private:
    std::string path_, final_path_, format_;
    TextureWriteOptions opts_;
    BandConverter conv_;
    GpuTexture tex_;
    LevelEncoder encoder_;
    bool cube_ = false;  // textureformat "CubeFace Environment": each level W x 6W, six faces
    void add_face(const RowSource& img, int top, int rows, std::vector<uint8_t>& level);
};

}  // namespace texkit::imageio
