// Which TIFF directories texkit reads itself (unsupported_reason(),
// tiffread_spec.h): the variants whose spec and pixels it reproduces as
// OpenImageIO 2.4's TIFF reader gives them; any other goes to the plugin.
#include "tiffread_spec.h"
#include "tifftags.h"

#include <string>

namespace texkit::tiffread {

namespace {

// Tags stored as libtiff "custom" values that this reader understands; any
// other (XMP, IPTC, Photoshop, GPS, unknown tags) sends the file to the plugin.
bool known_custom_tag(uint32_t tag) {
    static const uint32_t kTags[] = {269,   270,   271,   272,   285,   305,   306,  315, 316,
                                     33300, 33301, 33302, 33303, 33304, 33305, 33306, 33432,
                                     34665, 34675};
    for (uint32_t t : kTags)
        if (t == tag)
            return true;
    return false;
}

std::string why_not_pixels(TIFF* tif) {
    uint16_t bits = 8, sampleformat = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG;
    uint16_t compression = COMPRESSION_NONE, photometric = 0, spp = 1;
    uint32_t width = 0, height = 0, depth = 1, tile_depth = 1;
    TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &width);
    TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &height);
    TIFFGetFieldDefaulted(tif, TIFFTAG_IMAGEDEPTH, &depth);
    TIFFGetFieldDefaulted(tif, TIFFTAG_TILEDEPTH, &tile_depth);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &spp);
    TIFFGetField(tif, TIFFTAG_BITSPERSAMPLE, &bits);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &sampleformat);
    TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &planar);
    TIFFGetFieldDefaulted(tif, TIFFTAG_COMPRESSION, &compression);
    if (width == 0 || height == 0 || spp == 0)
        return "no pixels";
    uint32_t tw = 1, th = 1;
    if (TIFFIsTiled(tif) && (!TIFFGetField(tif, TIFFTAG_TILEWIDTH, &tw) ||
                             !TIFFGetField(tif, TIFFTAG_TILELENGTH, &th) || tw == 0 || th == 0))
        return "tiles of no size";
    if (depth != 1 || tile_depth != 1)
        return "a volume";
    if (pixel_type(bits, sampleformat) == TypeUnknown)
        return std::to_string(bits) + "-bit samples of format " + std::to_string(sampleformat);
    if (planar != PLANARCONFIG_CONTIG)
        return "separate planes";
    if (compression != COMPRESSION_NONE && compression != COMPRESSION_LZW &&
        compression != COMPRESSION_ADOBE_DEFLATE && compression != COMPRESSION_DEFLATE &&
        compression != COMPRESSION_PACKBITS)
        return "compression " + std::to_string(compression);
    if (TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &photometric) && photometric != PHOTOMETRIC_MINISBLACK &&
        photometric != PHOTOMETRIC_RGB)
        return "photometric " + std::to_string(photometric);
    float xpos = 0, ypos = 0;
    TIFFGetField(tif, TIFFTAG_XPOSITION, &xpos);
    TIFFGetField(tif, TIFFTAG_YPOSITION, &ypos);
    if (xpos != 0 || ypos != 0)
        return "an image offset";
    return {};
}

std::string why_not_tags(TIFF* tif) {
    for (int i = 0, n = TIFFGetTagListCount(tif); i < n; ++i) {
        const uint32_t tag = TIFFGetTagListEntry(tif, i);
        if (!known_custom_tag(tag))
            return "tag " + std::to_string(tag);
    }
    return {};
}

// The EXIF directory may hold the colour space, nothing else.
std::string why_not_exif(Handle& h, int dir) {
    TIFF* tif = h.get();
    toff_t offset = 0;
    if (!TIFFGetField(tif, TIFFTAG_EXIFIFD, &offset))
        return {};
    std::string why;
    h.forget_directory();
    if (!TIFFReadEXIFDirectory(tif, offset))
        why = "an unreadable EXIF directory";
    for (int i = 0, n = why.empty() ? TIFFGetTagListCount(tif) : 0; i < n; ++i)
        if (TIFFGetTagListEntry(tif, i) != kExifColorSpace.tag)
            why = "EXIF tag " + std::to_string(TIFFGetTagListEntry(tif, i));
    if (!h.set_directory(dir))
        why = "a directory that does not read again";
    return why;
}

}  // namespace

std::string unsupported_reason(Handle& h, int dir) {
    std::string why = why_not_pixels(h.get());
    if (why.empty())
        why = why_not_tags(h.get());
    if (why.empty())
        why = why_not_exif(h, dir);
    return why;
}

}  // namespace texkit::tiffread
