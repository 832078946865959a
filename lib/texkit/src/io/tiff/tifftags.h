// Private to tiffread_spec.cpp, tiffsupport.cpp and tifftags.cpp: a TIFF
// directory's tags looked up as OpenImageIO 2.4's TIFF reader looks them up,
// through libtiff's field descriptions, so that a tag's libtiff type decides
// what attribute it becomes (tifftags.cpp).
#pragma once

#include "texkit/core/spec.h"

#include <tiffio.h>

#include <cstdint>

namespace texkit::tiffread {

struct TagInfo {
    uint32_t tag;
    const char* name;
    TIFFDataType type;
};

// The EXIF directory's colour space, the only tag read from it.
inline constexpr TagInfo kExifColorSpace = {40961, "Exif:ColorSpace", TIFF_SHORT};

// OpenImageIO's find_tag(): the tag as the table's type says, if libtiff
// describes it with that type.
void find_tag(TIFF* tif, ImageSpec& spec, const TagInfo& t);

// The tag as an int attribute, or as a matrix of floats, when libtiff
// hands it back without a count.
void get_int_attribute(TIFF* tif, ImageSpec& spec, const char* name, uint32_t tag);
void get_matrix_attribute(TIFF* tif, ImageSpec& spec, const char* name, uint32_t tag);

// The pixel type of BitsPerSample and SampleFormat (TypeUnknown for one
// OpenImageIO's reader would not give as it stores it).
TypeDesc pixel_type(int bits, int sampleformat);

}  // namespace texkit::tiffread
