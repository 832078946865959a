// Private to the writers (texturewriter.cpp, cascadewriters.cpp,
// flatwrite.cpp): the band converter, which turns linear premultiplied rows
// into what a file stores, and what every writer does with a spec
// (bandconverter.cpp).
#pragma once

#include "texkit/core/image.h"
#include "texkit/core/rows.h"
#include "texkit/core/spec.h"
#include "texkit/imaging/color.h"
#include "texkit/io/exrwrite.h"
#include "texkit/io/imageio.h"

#include <algorithm>
#include <string>
#include <vector>

namespace texkit::imageio {

// Turns rows [y0, y1) of a linear, premultiplied image into what the file
// stores: integer codes through an Encoder, or floats (converted by OCIO when
// the file's space is not linear). Returns a pointer to the band, which may
// be the image's own memory when nothing needs converting. Whether the
// colour is converted to `to` is converts_colour()'s to say.
class BandConverter {
public:
    BandConverter(const ColorConfig& config, const std::string& to, bool data,
                  TypeDesc type, bool unassociated, int threads)
        : config_(config), to_(to), convert_(converts_colour(config, to, data)), type_(type),
          unassociated_(unassociated), threads_(threads),
          encoder_(config, convert_ ? to : std::string()) {}

    // Rows [y0, y1) of img as the file stores them; img is told that the
    // writer is done with the rows before y1 (RowSource::done_before()).
    const void* band(const RowSource& img, int y0, int y1);
    // The same, img told nothing (rows gathered apart from their source).
    const void* convert_band(const RowSource& img, int y0, int y1);

    TypeDesc buffer_type() const { return is_integer_type(type_) ? type_ : TypeFloat; }

private:
    const ColorConfig& config_;
    std::string to_;
    bool convert_;
    TypeDesc type_;
    bool unassociated_;
    int threads_;
    Encoder encoder_;
    std::vector<unsigned char> codes_;
    PixelBuffer floats_;
};

// TIFF has no free-form attributes: carry texkit's in the ImageDescription,
// one "name=value" a line (maketx does the same with its oiio:SHA-1);
// read_spec() turns them back.
void pack_description(ImageSpec& spec, const ParamValueList& attributes);

// The spec of a file that holds img's layout in type.
ImageSpec make_spec(const RowSource& img, TypeDesc type);

// One level of an OpenEXR part in bands of whole chunks (at most 256 rows
// and about 4 MiB of floats, at least one chunk), so that only a band is
// converted at a time; ExrChunkWriter compresses a band while the next one
// is made. (Each chunk is compressed alone: the bands change no byte.)
// band(y0, y1) gives the rows as floats, row_floats of them a row.
template <class Band>
void write_exr_bands(ExrChunkWriter& exr, int part, int level, int height, size_t row_floats, Band band) {
    constexpr size_t kBandFloats = size_t(1) << 20;
    const int chunk = exr.chunk_rows(part);
    const int by_size = int(std::min<size_t>(256, kBandFloats / std::max<size_t>(1, row_floats)));
    const int rows = std::max(chunk, by_size / chunk * chunk);
    for (int y0 = 0; y0 < height; y0 += rows) {
        const int y1 = std::min(height, y0 + rows);
        exr.add_rows(part, level, y0, y1, band(y0, y1));
    }
}

// The same, the rows converted by conv.
void write_exr_bands(ExrChunkWriter& exr, int part, int level, const RowSource& img,
                     BandConverter& conv);

}  // namespace texkit::imageio
