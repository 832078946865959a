// TIFF read by texkit itself, on libtiff (issue 20): the spec, the
// attributes and the pixels that OpenImageIO 2.4's TIFF reader gives, to the
// bit, with no OpenImageIO in the process.
//
// It reads strips and tiles of 8/16/32-bit unsigned integers, half and
// float, 1 to N channels in contiguous planes, compressed with none, zip
// (with or without predictor 2 or 3), LZW or PackBits. A file whose
// directories carry "textureformat" is one subimage of MIP levels, as
// OpenImageIO presents it (seek_subimage(0, m) is directory m); any other
// file's directories are subimages. The attributes come in OpenImageIO's
// order with its types: oiio:BitsPerSample, the TIFF tags (ImageDescription,
// Orientation, XResolution, ..., DateTime, textureformat, wrapmodes,
// fovcot), tiff:PhotometricInterpretation, planarconfig, compression,
// tiff:RowsPerStrip, the alpha's association, the Pixar matrices, the ICC
// profile, the EXIF colour space and oiio:ColorSpace, and the maketx hints
// taken out of ImageDescription.
//
// Everything else is declined (open_tiff_input() returns null and the
// OpenImageIO plugin reads the file): palette, CMYK, YCbCr and other
// photometrics, JPEG and other compressions, separate planes, bit depths
// under 8, signed or 64-bit samples, volumes, image offsets, and tags whose
// meaning OpenImageIO derives in ways this reader does not reproduce (XMP,
// IPTC, EXIF fields other than ColorSpace, unknown tags).
//
// read_image() decodes the strips or tiles on texkit's threads
// (parallel.h), one libtiff handle a thread; libtiff inflates with
// libdeflate. A strip or tile that does not decode fails the read, with
// libtiff's reason in geterror().
#pragma once

#include "texkit/io/codec.h"

#include <memory>
#include <string>

namespace texkit {

// The file as a texkit ImageInput, or null when it is a TIFF variant this
// reader declines (or no TIFF libtiff can open). unassociated: OpenImageIO's
// "oiio:UnassociatedAlpha" hint (keep unassociated alpha as stored; without
// it such pixels come out premultiplied, as OpenImageIO gives them).
std::unique_ptr<ImageInput> open_tiff_input(const std::string& path, bool unassociated);

}  // namespace texkit
