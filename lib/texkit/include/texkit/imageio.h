// Reading and writing images through OpenImageIO, with resource limits.
//
// read_image() checks the header against Limits before it allocates anything,
// converts the file's colour space to linear (color.h) unless told the image
// is data, and premultiplies alpha. write_texture() writes a tiled
// multi-resolution file: OpenEXR (MIPMAP_LEVELS, ROUND_DOWN) for .exr, TIFF
// for .tif/.tiff/.tx, converting back to the requested colour space and type.
// Neither creates the final file: callers write to a temporary path
// (atomic.h) and rename it into place.
#pragma once

#include "texkit/color.h"
#include "texkit/image.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/typedesc.h>

#include <cstdint>
#include <string>
#include <vector>

namespace texkit {

struct Limits {
    int64_t max_side = 65536;                  // pixels, per side
    int64_t max_bytes = int64_t(16) << 30;     // float pixels in memory
};

// What the file said about itself.
struct SourceInfo {
    std::string format;      // OIIO format name: "png", "openexr", "tiff", ...
    OIIO::TypeDesc type;     // the pixel type stored in the file
    std::string colorspace;  // canonical name in the config ("" for data)
    int nlevels = 1;         // MIP levels of subimage 0
    int width = 0, height = 0, nchannels = 0;
};

struct ReadOptions {
    Limits limits;
    bool data = false;          // never colour-convert (heights, normals, masks)
    std::string colorspace;     // what the input is, overriding the file
    int threads = 0;
};

// Reads level 0 of subimage 0. Throws Error(path, ...) on any failure:
// missing, empty, truncated, unreadable, over the limits.
Image read_image(const std::string& path, const ColorConfig& config,
                 const ReadOptions& opts, SourceInfo* info = nullptr);

// Reads only the header (and all attributes) of subimage 0, level 0. Throws.
OIIO::ImageSpec read_spec(const std::string& path);

// Guesses the colour space of a file from its header: its oiio:ColorSpace,
// else sRGB for integer pixels and linear for floating point.
std::string file_colorspace(const OIIO::ImageSpec& spec, const ColorConfig& config);

// Parses "uint8|uint16|half|float" (throws UsageError).
OIIO::TypeDesc parse_datatype(const std::string& word);
std::string to_string(OIIO::TypeDesc t);  // back to those words

struct TextureWriteOptions {
    OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
    std::string colorspace;        // the file's space; "" or data: no conversion
    bool data = false;
    int tile_w = 64, tile_h = 64;
    std::string compression = "zip";
    std::string format;            // OIIO format name; "" from the extension
    OIIO::ParamValueList attributes;  // written into every level
    int threads = 0;
};

// The OIIO format name for a texture path ("openexr" or "tiff"), or throws a
// UsageError naming the path.
std::string texture_format_for(const std::string& path);

// Writes the levels (level 0 first, each the ROUND_DOWN half of the one before)
// as one tiled multi-resolution file at path (a temporary); errors name
// final_path, whose extension picks the format unless opts.format is set.
void write_texture(const std::string& path, const std::string& final_path,
                   const std::vector<Image>& levels, const ColorConfig& config,
                   const TextureWriteOptions& opts);

// Writes one flat (scanline) image, format from the extension of final_path
// (path may be a temporary name). Converts linear -> colorspace unless data.
void write_flat(const std::string& path, const std::string& final_path,
                const Image& img, const ColorConfig& config,
                OIIO::TypeDesc type, const std::string& colorspace, bool data);

}  // namespace texkit
