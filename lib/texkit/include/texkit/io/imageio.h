// Reading and writing images (codecs.h picks the codec), with resource limits.
//
// read_image() checks the header against Limits before it allocates anything,
// converts the file's colour space to linear (color.h) unless told the image
// is data, and premultiplies alpha. write_texture() writes a tiled
// multi-resolution file: OpenEXR (MIPMAP_LEVELS, ROUND_DOWN) for .exr, TIFF
// for .tif/.tiff/.tx, converting back to the requested colour space and type.
// Neither creates the final file: callers write to a temporary path
// (atomic.h) and rename it into place.
#pragma once

#include "texkit/imaging/cascade.h"
#include "texkit/imaging/color.h"
#include "texkit/core/image.h"
#include "texkit/core/limits.h"
#include "texkit/imaging/mipmap.h"
#include "texkit/core/rows.h"
#include "texkit/io/codec.h"

#include "texkit/core/spec.h"
#include "texkit/gpu/blockformat.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace texkit {


// What the file said about itself.
struct SourceInfo {
    std::string format;      // OIIO format name: "png", "openexr", "tiff", ...
    TypeDesc type;     // the pixel type stored in the file
    std::string colorspace;  // canonical name in the config ("" for data)
    int nlevels = 1;         // MIP levels of subimage 0
    int width = 0, height = 0, nchannels = 0;
};

struct ReadOptions {
    Limits limits;
    bool data = false;          // never colour-convert (heights, normals, masks)
    std::string colorspace;     // what the input is, overriding the file
    int threads = 0;
    int subimage = 0;           // which subimage of a file that holds several
    // NaN and Inf pixels are refused (Error naming the first) unless the
    // caller repairs them itself (mipgen --fixnan) or they mean something
    // (+Inf: no surface, in a shadow map's depths).
    bool allow_nonfinite = false;
};

// Throws Error(path, "is truncated: strip 12 ends past the end of the file
// (at byte N of M)") and the like unless every strip and tile of every
// image of the TIFF lies inside the file and libtiff reads its directories
// without an error. OpenImageIO 2.4 would give zeros for what is missing;
// every TIFF read goes through this first (tiffcheck.cpp).
void check_tiff_structure(const std::string& path);

// How many subimages the file holds (a point light's shadow map: six).
int count_subimages(const std::string& path);

// Reads level 0 of opts.subimage. Throws Error(path, ...) on any failure:
// missing, empty, truncated, unreadable, over the limits.
Image read_image(const std::string& path, const ColorConfig& config,
                 const ReadOptions& opts, SourceInfo* info = nullptr);

// Every MIP level of opts.subimage (one level for a flat file), linear and
// premultiplied, level 0 first.
Pyramid read_pyramid(const std::string& path, const ColorConfig& config, const ReadOptions& opts);

// An 8- or 16-bit scanline image kept in its own codes: a quarter (or half)
// of the memory of a float image. Rows come out linear and premultiplied,
// converted through OCIO-built tables as they are asked for. A writer that
// wants the same type and colour space gets the codes themselves (codes()).
class SourceCodes final : public RowSource {
public:
    // Reads the file when it is an 8/16-bit scanline image whose colour can
    // be converted before premultiplying; returns null otherwise (use
    // read_image()). Throws Error like read_image().
    static std::unique_ptr<SourceCodes> read(const std::string& path, const ColorConfig& config,
                                             const ReadOptions& opts, SourceInfo* info);
    // The same source decoded as it is consumed, for memory that does not
    // grow with the image: a thread decodes bands of band_rows rows a few
    // bands ahead of next_band(), and release_band() frees one. Reading a
    // row before its band is out of next_band() is an error.
    static std::unique_ptr<SourceCodes> stream(const std::string& path, const ColorConfig& config,
                                               const ReadOptions& opts, SourceInfo* info,
                                               int band_rows);
    ~SourceCodes() override;
    // Waits for the next band and gives its rows [y0, y1); false after the
    // last. Throws Error(path, ...) when the file cannot be decoded.
    bool next_band(int& y0, int& y1);
    void release_band(int y0);

    int width() const override;
    int height() const override;
    int nchannels() const override;
    int alpha_channel() const override;
    const std::vector<std::string>& channelnames() const override;
    const float* row(int y, std::vector<float>& scratch) const override;
    bool codes(int y0, int y1, TypeDesc t, const std::string& cs, bool unassociated,
               void* dst) const override;

    void done_before(int y, Consumer who) const override;
    bool frees_rows() const override;
    // From now on, free the rows that both the writer and the filter are
    // past (done_before()); reading a freed row is an error.
    void free_rows_when_done();

    // Hash of the codes and layout (provenance.h); for a stream, once every
    // band is out of next_band().
    std::string hash() const;
    // The whole image as linear premultiplied floats.
    Image to_image(int threads = 0) const;

private:
    // The codes in bands, their code -> linear tables and a stream's
    // decoding thread (src/io/sourcecodes.h).
    struct Impl;
    explicit SourceCodes(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

// Reads only the header (and all attributes) of a subimage, level 0. Throws.
ImageSpec read_spec(const std::string& path, int subimage = 0);

// Guesses the colour space of a file from its header: its oiio:ColorSpace,
// else sRGB for integer pixels and linear for floating point.
std::string file_colorspace(const ImageSpec& spec, const ColorConfig& config);

// Whether pixels in colorspace are converted from linear (writing) or to it
// (reading): never for data, nor with no colour space, a data space of the
// config (raw) or linear itself. Every reader and writer asks this.
bool converts_colour(const ColorConfig& config, const std::string& colorspace, bool data);

// The pixel type for a flat output: -d's word, else half for .exr, uint8
// for .png, float otherwise (TIFF's half becomes float). Throws UsageError
// ("-d") for a type the format lacks.
TypeDesc flat_output_type(const std::string& output, const std::string& datatype);
inline bool is_integer_type(TypeDesc t) {
    return t.basetype == TypeDesc::UINT8 || t.basetype == TypeDesc::UINT16;
}

// Parses "uint8|uint16|half|float" (throws UsageError).
TypeDesc parse_datatype(const std::string& word);
std::string to_string(TypeDesc t);  // back to those words

struct TextureWriteOptions {
    TypeDesc type = TypeDesc::UINT8;
    std::string colorspace;        // the file's space; "" or data: no conversion
    bool data = false;
    int tile_w = 64, tile_h = 64;
    std::string compression = "zip";
    std::string format;            // OIIO format name; "" from the extension
    ParamValueList attributes;  // written into every level
    int threads = 0;
    // GPU textures ("ktx2", "dds"; gputexture.h): the blocks, the BC
    // encoders' quality, KTX2's Zstandard level (0: none).
    BlockFormat blocks;
    int block_quality = 1;
    int zstd = 0;
};

// How a texture's file is laid out, as --tile, --compression and the
// output's name say (mipgen, bumpnormal --mip; spheremap --mip takes the
// defaults).
struct TextureLayout {
    std::string format;  // "openexr", "tiff", "ktx2" or "dds" (texture_format_for)
    int tile_w = 64, tile_h = 64;
    std::string compression = "zip";  // TIFF's and OpenEXR's
    std::string encode = "";          // a GPU texture's blocks (--encode; blockformat.h)
    int zstd = 0;                     // KTX2's Zstandard level (--zstd), 0 none
};

// Whether a texture format is a GPU container (KTX2, DDS: gputexture.h).
inline bool is_gpu_format(const std::string& format) { return format == "ktx2" || format == "dds"; }

// Throws UsageError for a compression the format lacks (check_compression,
// "--compression"), tiles outside 1 to 4096 or, in a TIFF, not multiples of
// 16 ("--tile"); a GPU texture without --encode, a block format its
// container lacks (ASTC in DDS), --zstd outside 0..22 or on a DDS, and
// --encode on a TIFF or OpenEXR.
void check_texture_layout(const TextureLayout& layout);

// The writer's options for a texture laid out as layout, of pixels of type
// in colorspace (none for data), on threads; its attributes are the
// caller's to add.
TextureWriteOptions texture_write_options(const TextureLayout& layout, TypeDesc type,
                                          const std::string& colorspace, bool data, int threads);

// Every compression either texture format takes (TIFF's and OpenEXR's), for
// the command line; check_compression() then checks it against the format.
std::vector<std::string> compression_words();
// Throws UsageError("--compression", ...) unless c is a compression of the
// format ("openexr": none rle zip zips piz pxr24 b44 b44a dwaa dwab; "tiff":
// none zip lzw packbits; other formats take no compression option).
void check_compression(const std::string& format, const std::string& c);

// The OIIO format name for a texture path ("openexr" or "tiff"), or throws a
// UsageError naming the path.
std::string texture_format_for(const std::string& path);

// Writes a tiled multi-resolution file one level at a time, so a caller can
// drop each level once it is written (and compute the next meanwhile).
class TextureWriter {
public:
    // path: where to write (a temporary); final_path names the file in
    // errors and, unless opts.format is set, picks the format.
    TextureWriter(const std::string& path, const std::string& final_path,
                  const ColorConfig& config, const TextureWriteOptions& opts);
    ~TextureWriter();
    // Level 0 first, then each the ROUND_DOWN half of the one before.
    void add_level(const RowSource& level);
    void close();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// A tiled pyramid (TIFF or OpenEXR) written as a MipCascade (cascade.h)
// makes it, for memory that does not grow with the image. Level 0's tiles go
// to the file as their rows come (put_level0, top to bottom); the tiles of
// the other levels are compressed as soon as their tile row is complete and
// held, in an unnamed temporary file beside the output (memory if the file
// system has none), until they follow level 0 at close(), in file order.
class CascadeWriter : public CascadeSink {
public:
    // Whether a cascade writer covers these options (else use TextureWriter):
    // a TIFF that TiledTiffWriter writes, or a half/float OpenEXR that
    // ExrChunkWriter writes.
    static bool supports(const TextureWriteOptions& opts, const std::string& final_path,
                         const RowSource& shape);
    // sizes: every level, level 0 first; shape: level 0's channels (its rows
    // are not read here). Creates path (a temporary; errors name final_path).
    static std::unique_ptr<CascadeWriter> create(const std::string& path,
                                                 const std::string& final_path,
                                                 const ColorConfig& config,
                                                 const TextureWriteOptions& opts,
                                                 const std::vector<LevelSize>& sizes,
                                                 const RowSource& shape);
    // Rows [y0, y1) of level 0 from src: whole tile rows, after the ones before.
    virtual void put_level0(int y0, int y1, const RowSource& src) = 0;
    // Writes the smaller levels and finishes the file, with late_attributes
    // (what is known only once every row is in: the source's hash) added to
    // every level. OpenEXR writes its header first: each late attribute
    // must be in opts.attributes already, a string of the same length (a
    // stand-in), which is replaced in place.
    virtual void close(const ParamValueList& late_attributes) = 0;
};

// Writes the levels (level 0 first, each the ROUND_DOWN half of the one before)
// as one tiled multi-resolution file at path (a temporary); errors name
// final_path, whose extension picks the format unless opts.format is set.
void write_texture(const std::string& path, const std::string& final_path,
                   const std::vector<const RowSource*>& levels, const ColorConfig& config,
                   const TextureWriteOptions& opts);
void write_texture(const std::string& path, const std::string& final_path,
                   const std::vector<Image>& levels, const ColorConfig& config,
                   const TextureWriteOptions& opts);

// Writes one flat (scanline) image, format from the extension of final_path
// (path may be a temporary name). Converts linear -> colorspace unless data.
// PNG is encoded by texkit's parallel encoder (pngwrite.h) on up to threads
// threads (0: all), the same bytes whatever the count; other formats by
// OpenImageIO.
void write_flat(const std::string& path, const std::string& final_path,
                const Image& img, const ColorConfig& config,
                TypeDesc type, const std::string& colorspace, bool data,
                const ParamValueList& attributes = {}, int threads = 0);
// The same from rows, which may be computed as they are asked for.
void write_flat(const std::string& path, const std::string& final_path,
                const RowSource& img, const ColorConfig& config,
                TypeDesc type, const std::string& colorspace, bool data,
                const ParamValueList& attributes = {}, int threads = 0);

// Writes data images (no colour conversion) as the subimages of one file
// (OpenEXR, TIFF), each with its own attributes; one image writes any
// format. Throws UsageError for a format that holds one image only.
void write_data_subimages(const std::string& path, const std::string& final_path,
                          const std::vector<const Image*>& images,
                          const std::vector<ParamValueList>& attributes, TypeDesc type);

}  // namespace texkit
