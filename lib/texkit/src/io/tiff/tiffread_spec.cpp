// The spec of a TIFF directory as OpenImageIO 2.4's TIFF reader makes it
// (src/tiff.imageio/tiffinput.cpp, readspec()): the same fields, the same
// attributes in the same order with the same types. Its tag lookups are
// done the same way, through libtiff's field descriptions, so that a tag's
// libtiff type decides what it becomes, as it does there. What that reader
// derives by means this file does not reproduce is refused beforehand
// (unsupported_reason(), tiffsupport.cpp) and goes to the OpenImageIO
// plugin; the tags are looked up as there (tifftags.cpp).
#include "tiffread_spec.h"
#include "tifferrors.h"
#include "tifftags.h"

#include "texkit/core/strutil.h"

#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace texkit::tiffread {

namespace {

// OpenImageIO's "TIFF" tag table (tiffutils.h tag_table("TIFF")), in order.
const TagInfo kTiffTags[] = {
    {270, "ImageDescription", TIFF_ASCII}, {274, "Orientation", TIFF_SHORT},
    {282, "XResolution", TIFF_RATIONAL},   {283, "YResolution", TIFF_RATIONAL},
    {296, "ResolutionUnit", TIFF_SHORT},   {271, "Make", TIFF_ASCII},
    {272, "Model", TIFF_ASCII},            {305, "Software", TIFF_ASCII},
    {315, "Artist", TIFF_ASCII},           {33432, "Copyright", TIFF_ASCII},
    {306, "DateTime", TIFF_ASCII},         {269, "DocumentName", TIFF_ASCII},
    {285, "tiff:PageName", TIFF_ASCII},    {297, "tiff:PageNumber", TIFF_SHORT},
    {316, "HostComputer", TIFF_ASCII},     {33302, "textureformat", TIFF_ASCII},
    {33303, "wrapmodes", TIFF_ASCII},      {33304, "fovcot", TIFF_FLOAT},
    {65537, "CompressionQuality", TIFF_LONG}, {65557, "tiff:zipquality", TIFF_LONG},
    {700, "tiff:XMLPacket", TIFF_ASCII},
};

// The entries of its "Exif" table that can name a field of an image
// directory this reader accepts (the rest are EXIF-only tags, refused there,
// or typeless), in order.
const TagInfo kExifImageTags[] = {
    {530, "Exif:YCbCrSubsampling", TIFF_SHORT}, {531, "Exif:YCbCrPositioning", TIFF_SHORT},
    {274, "Orientation", TIFF_SHORT},           {282, "XResolution", TIFF_RATIONAL},
    {283, "YResolution", TIFF_RATIONAL},        {296, "ResolutionUnit", TIFF_SHORT},
    {270, "ImageDescription", TIFF_ASCII},      {271, "Make", TIFF_ASCII},
    {272, "Model", TIFF_ASCII},                 {305, "Software", TIFF_ASCII},
    {315, "Artist", TIFF_ASCII},                {33432, "Copyright", TIFF_ASCII},
    {306, "DateTime", TIFF_ASCII},
};

// OpenImageIO 2.4's ImageSpec(w, h, n) channel names: Y; R G; R G B;
// R G B A; then channel4, channel5, ...
void default_channel_names(ImageSpec& spec) {
    spec.channelnames.clear();
    spec.alpha_channel = -1;
    spec.z_channel = -1;
    if (spec.nchannels == 1) {
        spec.channelnames.push_back("Y");
        return;
    }
    static const char* const rgba[] = {"R", "G", "B", "A"};
    for (int c = 0; c < spec.nchannels; ++c)
        spec.channelnames.push_back(c < 4 ? std::string(rgba[c]) : "channel" + std::to_string(c));
    if (spec.nchannels >= 4)
        spec.alpha_channel = 3;
}

// The photometric, planar, compression and strip attributes, then the
// alpha channel from ExtraSamples, as readspec() sets them.
void read_layout(TIFF* tif, bool keep_unassociated, ImageSpec& spec, SpecFlags& flags) {
    uint16_t photometric = spec.nchannels == 1 ? PHOTOMETRIC_MINISBLACK : PHOTOMETRIC_RGB;
    TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &photometric);
    spec.attribute("tiff:PhotometricInterpretation", int(photometric));
    uint16_t planar = PLANARCONFIG_CONTIG;
    TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &planar);
    spec.attribute("tiff:PlanarConfiguration", int(planar));
    spec.attribute("planarconfig", planar == PLANARCONFIG_SEPARATE ? "separate" : "contig");
    uint16_t compression = 0;
    TIFFGetFieldDefaulted(tif, TIFFTAG_COMPRESSION, &compression);
    spec.attribute("tiff:Compression", int(compression));
    static const std::pair<int, const char*> kNames[] = {{COMPRESSION_NONE, "none"}, {COMPRESSION_LZW, "lzw"},
                                                         {COMPRESSION_ADOBE_DEFLATE, "zip"},
                                                         {COMPRESSION_DEFLATE, "zip"},
                                                         {COMPRESSION_PACKBITS, "packbits"}};
    for (const auto& [code, name] : kNames)
        if (code == compression)
            spec.attribute("compression", name);
    if (!spec.tile_width) {
        int rows = -1;
        TIFFGetField(tif, TIFFTAG_ROWSPERSTRIP, &rows);
        if (rows > 0)
            spec.attribute("tiff:RowsPerStrip", rows);
    }
    uint16_t* info = nullptr;
    uint16_t extra = 0;
    TIFFGetField(tif, TIFFTAG_EXTRASAMPLES, &extra, &info);  // (not libtiff's guess of them)
    bool unassociated = false;
    if (extra) {
        const int colour = photometric == PHOTOMETRIC_MINISBLACK ? 1 : 3;
        for (int i = 0, c = colour; i < extra && c < spec.nchannels; ++i, ++c) {
            if (info[i] == EXTRASAMPLE_ASSOCALPHA) {
                spec.alpha_channel = c;
            } else if (info[i] == EXTRASAMPLE_UNASSALPHA) {
                spec.alpha_channel = c;
                unassociated = true;
                if (keep_unassociated)
                    spec.attribute("oiio:UnassociatedAlpha", 1);
            } else if (spec.alpha_channel == c) {
                spec.channelnames[size_t(c)] = "channel" + std::to_string(c);
                spec.alpha_channel = -1;
            }
        }
        if (spec.alpha_channel >= 0) {
            spec.channelnames[size_t(spec.alpha_channel)] = "A";
            if (spec.nchannels == 2 && spec.alpha_channel == 1)
                spec.channelnames[0] = "Y";
        }
    }
    if (unassociated)
        spec.attribute("tiff:UnassociatedAlpha", 1);
    flags.convert_alpha = spec.alpha_channel >= 0 && unassociated && !keep_unassociated;
}

// Size, windows, tiles and pixel type (OpenImageIO: every level).
void read_geometry(TIFF* tif, bool read_meta, ImageSpec& spec) {
    uint32_t width = 0, height = 0, depth = 0;
    uint16_t spp = 0;
    TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &width);
    TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &height);
    TIFFGetFieldDefaulted(tif, TIFFTAG_IMAGEDEPTH, &depth);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &spp);
    if (read_meta) {
        spec = ImageSpec(int(width), int(height), int(spp), TypeUInt8);
        default_channel_names(spec);
    } else {
        spec.width = int(width);
        spec.height = int(height);
        spec.depth = int(depth);
        spec.nchannels = int(spp);
    }
    spec.x = spec.y = spec.z = 0;  // (image offsets are refused)
    spec.full_x = spec.full_y = spec.full_z = 0;
    spec.full_width = spec.width;
    spec.full_height = spec.height;
    spec.full_depth = spec.depth;
    uint32_t fw = 0, fh = 0;
    if (TIFFGetField(tif, TIFFTAG_PIXAR_IMAGEFULLWIDTH, &fw) == 1 &&
        TIFFGetField(tif, TIFFTAG_PIXAR_IMAGEFULLLENGTH, &fh) == 1 && fw > 0 && fh > 0) {
        spec.full_width = int(fw);
        spec.full_height = int(fh);
    }
    uint32_t tw = 0, th = 0, td = 0;
    if (TIFFIsTiled(tif)) {
        TIFFGetField(tif, TIFFTAG_TILEWIDTH, &tw);
        TIFFGetField(tif, TIFFTAG_TILELENGTH, &th);
        TIFFGetFieldDefaulted(tif, TIFFTAG_TILEDEPTH, &td);
    }
    spec.tile_width = int(tw);
    spec.tile_height = int(th);
    spec.tile_depth = int(td);
    uint16_t bits = 8, sampleformat = SAMPLEFORMAT_UINT;
    TIFFGetField(tif, TIFFTAG_BITSPERSAMPLE, &bits);
    spec.attribute("oiio:BitsPerSample", int(bits));
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &sampleformat);
    spec.set_format(pixel_type(bits, sampleformat));
}

// The EXIF directory's colour space, and oiio:ColorSpace "sRGB" unless it
// says uncalibrated (0xffff); directory dir is current again afterwards.
void read_exif(Handle& h, int dir, ImageSpec& spec) {
    TIFF* tif = h.get();
    toff_t offset = 0;
    if (!TIFFGetField(tif, TIFFTAG_EXIFIFD, &offset))
        return;
    h.forget_directory();
    if (TIFFReadEXIFDirectory(tif, offset)) {
        find_tag(tif, spec, kExifColorSpace);
        if (spec.get_int_attribute("Exif:ColorSpace") != 0xffff)
            spec.attribute("oiio:ColorSpace", "sRGB");
    }
    h.set_directory(dir);
}

// Strutil::excise_string_after_head(): the word after head, taken out of s
// with the blanks after it.
std::string excise_after(std::string& s, const std::string& head) {
    const size_t at = s.find(head);
    if (at == std::string::npos)
        return {};
    size_t end = at + head.size();
    const size_t word = end;
    while (end < s.size() && !std::strchr(" \t\r\n", s[end]))
        ++end;
    std::string result = s.substr(word, end - word);
    while (end < s.size() && std::strchr(" \t\n\r\f\v", s[end]))
        ++end;
    s = s.substr(0, at) + s.substr(end);
    return result;
}

// maketx's hints out of ImageDescription, then OpenImageIO's texture
// metadata sanity check.
void read_description_hints(ImageSpec& spec) {
    std::string desc = spec.get_string_attribute("ImageDescription");
    bool updated = false;
    const std::string cc = excise_after(desc, "oiio:ConstantColor=");
    if (!cc.empty()) {
        spec.attribute("oiio:ConstantColor", cc);
        updated = true;
    }
    const std::string ac = excise_after(desc, "oiio:AverageColor=");
    if (!ac.empty()) {
        spec.attribute("oiio:AverageColor", ac);
        updated = true;
    }
    std::string sha = excise_after(desc, "oiio:SHA-1=");
    if (sha.empty())
        sha = excise_after(desc, "SHA-1=");
    if (!sha.empty()) {
        spec.attribute("oiio:SHA-1", sha);
        updated = true;
    }
    if (updated) {
        if (desc.find_first_not_of(" \t\n\r\f\v") != std::string::npos)
            spec.attribute("ImageDescription", desc);
        else
            spec.erase_attribute("ImageDescription");
    }
    const std::string software = spec.get_string_attribute("Software");
    if (spec.get_string_attribute("textureformat").empty() || spec.tile_width == 0 ||
        (!istarts_with(software, "OpenImageIO") && !istarts_with(software, "maketx"))) {
        spec.erase_attribute("oiio::ConstantColor");
        spec.erase_attribute("oiio::AverageColor");
        spec.erase_attribute("oiio:SHA-1");
    }
}

// What readspec() reads only with read_meta, after the layout.
void read_metadata(Handle& h, int dir, ImageSpec& spec, SpecFlags& flags) {
    TIFF* tif = h.get();
    short unit = -1;
    TIFFGetField(tif, TIFFTAG_RESOLUTIONUNIT, &unit);
    if (unit == RESUNIT_NONE)
        spec.attribute("ResolutionUnit", "none");
    else if (unit == RESUNIT_INCH)
        spec.attribute("ResolutionUnit", "in");
    else if (unit == RESUNIT_CENTIMETER)
        spec.attribute("ResolutionUnit", "cm");
    const float xdensity = spec.get_float_attribute("XResolution", 0.0f);
    const float ydensity = spec.get_float_attribute("YResolution", 0.0f);
    if (xdensity != 0.0f && ydensity != 0.0f)
        spec.attribute("PixelAspectRatio", ydensity / xdensity);
    get_matrix_attribute(tif, spec, "worldtocamera", TIFFTAG_PIXAR_MATRIX_WORLDTOCAMERA);
    get_matrix_attribute(tif, spec, "worldtoscreen", TIFFTAG_PIXAR_MATRIX_WORLDTOSCREEN);
    get_int_attribute(tif, spec, "tiff:subfiletype", TIFFTAG_SUBFILETYPE);
    char* format = nullptr;
    TIFFGetField(tif, TIFFTAG_PIXAR_TEXTUREFORMAT, &format);
    if (format)
        flags.emulate_mipmap = true;
    if (format && std::strcmp(format, "Shadow") == 0)
        for (auto& name : spec.channelnames)
            name = "z";
    uint32_t icc_size = 0;
    unsigned char* icc = nullptr;
    TIFFGetField(tif, TIFFTAG_ICCPROFILE, &icc_size, &icc);
    if (icc_size && icc)
        spec.attribute("ICCProfile", TypeDesc(TypeDesc::UINT8, int(icc_size)), icc);
    read_exif(h, dir, spec);
    read_description_hints(spec);
}

}  // namespace

std::unique_ptr<Handle> Handle::open(const std::string& path) {
    std::unique_ptr<Handle> h(new Handle);
    h->tif_ = open_tiff_quietly(path, "rm", &h->error_);
    if (!h->tif_)
        return nullptr;
    h->dir_ = 0;
    return h;
}

Handle::~Handle() {
    if (tif_)
        TIFFClose(tif_);
}

bool Handle::set_directory(int dir) {
    if (dir == dir_)
        return true;
    dir_ = -1;
    if (dir < 0 || !TIFFSetDirectory(tif_, tdir_t(dir)))
        return false;
    dir_ = dir;
    return true;
}

std::string Handle::take_error() {
    std::string e;
    e.swap(error_);
    return e;
}

void read_directory_spec(Handle& h, int dir, bool read_meta, bool keep_unassociated, ImageSpec& spec,
                         SpecFlags& flags) {
    TIFF* tif = h.get();
    read_geometry(tif, read_meta, spec);
    if (read_meta) {
        for (const TagInfo& t : kTiffTags)
            find_tag(tif, spec, t);
        for (const TagInfo& t : kExifImageTags)
            find_tag(tif, spec, t);
    }
    read_layout(tif, keep_unassociated, spec, flags);
    if (read_meta)
        read_metadata(h, dir, spec, flags);
}

}  // namespace texkit::tiffread
