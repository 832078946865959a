// GPU textures in their containers (issue 24): KTX2 (Khronos, KTX File
// Format Specification 2.0) and DDS with the DX10 header, written and read
// by texkit. The blocks are gpu/blocks.h's; a texture is its levels, each
// the ROUND_DOWN half of the one before, each holding `faces` images (1, or
// a cube map's 6 in OpenEXR's and Vulkan's order +x -x +y -y +z -z).
//
// KTX2: the header, the level index (level 0 first; the data is written
// smallest level first, each level aligned as the specification asks),
// the data format descriptor of the format (one basic block, as
// KTX-Software's createDFDCompressed writes it: colour model, BT.709
// primaries, sRGB or linear transfer, straight alpha, the block's samples),
// and key/value data: KTXorientation "rd" (rows top first), KTXwriter,
// wrapmodes (OpenImageIO's word, for texrender) and every texkit:*
// attribute as a string (the provenance that -u compares).
// Zstandard supercompression (scheme 2) compresses each level alone.
//
// DDS: "DDS ", the 124-byte header (caps, mip count, linear size of level
// 0, a cube's six faces) with the FourCC "DX10", then the DX10 header
// (DXGI format, 2D texture, the cube flag, straight alpha; left out for
// linear BC1 to BC5, which get the FourCC DXT1, DXT5, ATI1 and ATI2 that
// older readers such as OpenImageIO 2.4 know) and the data,
// face by face, each face's levels largest first. DDS has no place for
// text: texkit keeps a fingerprint of its provenance in the header's
// reserved words ("TXKT", 8 bytes, then a flag word whose bit 0 says a
// normal map), read back as texkit:provenancefingerprint (and
// texkit:normalmap 1). (Nor for wrap modes: a DDS asset takes
// its material's.)
#pragma once

#include "texkit/core/error.h"
#include "texkit/core/spec.h"
#include "texkit/gpu/blockformat.h"

#include <cstdint>
#include <string>
#include <vector>

namespace texkit {

// A container's format, or layout, that texkit does not decode (a DDS of
// uncompressed or legacy formats, a volume): a DDS reader may leave it to
// OpenImageIO. Anything else wrong with a file is an Error.
class UnsupportedGpuFormat : public Error {
public:
    using Error::Error;
};

struct GpuTexture {
    BlockFormat format;
    int width = 0, height = 0;
    int faces = 1;
    std::vector<std::vector<uint8_t>> levels;  // each: its faces' blocks, face after face
    bool premultiplied = false;                // the alpha convention of the codes
    ParamValueList attributes;                 // texkit:* and wrapmodes (strings)

    int level_width(int l) const { return std::max(1, width >> l); }
    int level_height(int l) const { return std::max(1, height >> l); }
    size_t face_bytes(int l) const { return format.level_bytes(level_width(l), level_height(l)); }
};

// path: where to write (a temporary); final_path names the file in errors.
// zstd_level 0 writes the levels as they are, 1 to 22 supercompresses them.
void write_ktx2(const std::string& path, const std::string& final_path, const GpuTexture& t, int zstd_level = 0);
void write_dds(const std::string& path, const std::string& final_path, const GpuTexture& t);

// Reads either container (by its first bytes). Throws Error(path, what is
// wrong) for a file that is not one, is cut short, or holds a format
// texkit does not decode.
GpuTexture read_gpu_texture(const std::string& path);
// The header only: size, levels, faces, format, attributes (no level data).
GpuTexture read_gpu_texture_header(const std::string& path);

// The fingerprint DDS keeps of a provenance's four strings (hex).
std::string provenance_fingerprint(const std::string& tool, const std::string& version, const std::string& options,
                                   const std::string& source_hash);

}  // namespace texkit

#include "texkit/io/codec.h"

#include <memory>

namespace texkit {

// A KTX2 or DDS file as an ImageInput (codecs.h reads it so): subimage 0,
// its levels as MIP levels, each decoded on the first read of it. Integer
// formats give 8-bit codes with oiio:ColorSpace "sRGB" (the _SRGB formats)
// or the recorded texkit:colorspace ("linear" when none); bc6h and HDR ASTC
// give linear floats. Channels: bc4 one (Y), bc5 two (R G) or, for a normal
// map (texkit:normalmap), three with z rebuilt as sqrt(1 - x^2 - y^2), bc1
// and bc6h three, the rest four (three when texkit:channels says the source
// had three). A cube map is one image of W x 6W, the
// faces top to bottom (textureformat "CubeFace Environment", envmap
// "cube"). Null when the file is neither container.
std::unique_ptr<ImageInput> open_gpu_input(const std::string& path);

}  // namespace texkit
