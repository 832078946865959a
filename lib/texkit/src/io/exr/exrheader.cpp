// OpenImageIO 2.4's rules for an OpenEXR header (src/openexr.imageio/
// exroutput.cpp: spec_to_header, figure_mip, put_parameter,
// sanity_check_channelnames), applied to texkit's ImageSpec, and OpenEXR's
// C++ library to write the header, as OpenImageIO has it written; each
// attribute as put_parameter puts it (exrattributes.cpp).
#include "texkit/io/exrheader.h"

#include "exrattributes.h"

#include "texkit/core/strutil.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfEnvmapAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <OpenEXR/ImfTiledOutputPart.h>

#include <algorithm>
#include <cstring>
#include <ctime>
#include <exception>

namespace texkit {

using exrheader::put_parameter;

namespace {

// Where OpenEXR writes the file: memory, as OpenImageIO's IOVecOutput.
class MemoryStream final : public Imf::OStream {
public:
    MemoryStream() : Imf::OStream("memory") {}
    void write(const char c[], int n) override {
        if (pos_ + size_t(n) > bytes.size())
            bytes.resize(pos_ + size_t(n));
        std::memcpy(bytes.data() + pos_, c, size_t(n));
        pos_ += size_t(n);
    }
    uint64_t tellp() override { return pos_; }
    void seekp(uint64_t pos) override { pos_ = size_t(pos); }
    std::vector<unsigned char> bytes;

private:
    size_t pos_ = 0;
};

// ---- The spec, as spec_to_header doctors it ----

// ImageSpec::decode_compression_metadata("zip", -1): "word" or
// "word:quality", and CompressionQuality. False for the forms left to
// OpenImageIO (an empty word, a quality that is not a plain number).
bool decode_compression(const ImageSpec& spec, std::string& comp, int& qual) {
    comp = spec.get_string_attribute("Compression", "zip");
    qual = -1;
    if (const ParamValue* q = spec.find_attribute("CompressionQuality")) {
        if (q->type() != TypeInt)
            return false;
        qual = q->get_int(-1);
    }
    const size_t colon = comp.find(':');
    if (colon == std::string::npos)
        return !comp.empty();
    const std::string digits = comp.substr(colon + 1);
    if (colon == 0 || digits.empty() || digits.size() > 6 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
        return false;
    qual = std::stoi(digits);
    comp.resize(colon);
    return true;
}

// The date OpenImageIO writes into a spec without one: the local time.
std::string local_datetime() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);
    return format_string("%4d:%02d:%02d %02d:%02d:%02d", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                         tm.tm_hour, tm.tm_min, tm.tm_sec);
}

// The attributes spec_to_header sets or changes before it translates them.
bool doctor_attributes(ImageSpec& spec) {
    std::string comp;
    int qual = -1;
    if (!decode_compression(spec, comp, qual))
        return false;
    // One channel in dwa works only in tiles of 16 and more, in powers of
    // two: OpenImageIO writes anything else (scanlines too) in zip.
    auto pow2 = [](int v) { return v >= 0 && (v & (v - 1)) == 0; };
    if (spec.nchannels == 1 && istarts_with(comp, "dwa") &&
        ((spec.tile_width < 16 && spec.tile_height < 16) || !pow2(spec.tile_width) ||
         !pow2(spec.tile_height)))
        comp = "zip";
    spec.attribute("compression", comp);
    // A dwa file records its level (OpenEXR's default, 45, unless given).
    if (istarts_with(comp, "dwa"))
        spec.attribute("openexr:dwaCompressionLevel", qual > 0 ? float(qual) : 45.0f);
    if (!spec.find_attribute("openexr:lineOrder"))
        spec.attribute("openexr:lineOrder", "increasingY");
    if (!spec.find_attribute("DateTime"))
        spec.attribute("DateTime", local_datetime());
    const float aspect = spec.get_float_attribute("PixelAspectRatio", 0.0f);
    const float xdensity = spec.get_float_attribute("XResolution", 0.0f);
    const float ydensity = spec.get_float_attribute("YResolution", 0.0f);
    if (aspect == 0.0f && xdensity != 0.0f && ydensity != 0.0f)
        spec.attribute("PixelAspectRatio", xdensity / ydensity);
    if (xdensity != 0.0f && ydensity != 0.0f && spec.get_string_attribute("ResolutionUnit") == "cm") {
        spec.attribute("XResolution", xdensity / 2.54f);
        spec.attribute("YResolution", ydensity / 2.54f);
    }
    return true;
}

// figure_mip: the tiles' level and rounding modes.
void figure_mip(const ImageSpec& spec, int& levelmode, int& roundingmode) {
    levelmode = Imf::ONE_LEVEL;
    roundingmode = spec.get_int_attribute("openexr:roundingmode", Imf::ROUND_DOWN);
    const std::string tf = spec.get_string_attribute("textureformat");
    if (iequals(tf, "Plain Texture") || iequals(tf, "CubeFace Environment") ||
        iequals(tf, "LatLong Environment"))
        levelmode = spec.get_int_attribute("openexr:levelmode", Imf::MIPMAP_LEVELS);
}

// sanity_check_channelnames (one-part files only): a missing or repeated
// name becomes "channelN", so that OpenEXR keeps every channel.
void rename_repeated_channels(ImageSpec& spec) {
    std::vector<std::string>& names = spec.channelnames;
    names.resize(size_t(spec.nchannels));
    for (size_t c = 1; c < names.size(); ++c)
        for (size_t i = 0; i < c; ++i)
            if (names[c].empty() || names[c] == names[i]) {
                names[c] = "channel" + std::to_string(c);
                break;
            }
}

// ---- The header ----

Imf::PixelType pixel_type(TypeDesc t) {
    if (t.basetype == TypeDesc::UINT32)
        return Imf::UINT;
    if (t.basetype == TypeDesc::FLOAT || t.basetype == TypeDesc::DOUBLE)
        return Imf::FLOAT;
    return Imf::HALF;
}

// spec_to_header for part `part` of `nparts`; false when these rules do
// not cover the spec.
bool make_header(ImageSpec spec, int part, int nparts, Imf::Header& header) {
    if (spec.deep || !doctor_attributes(spec))
        return false;
    const Imath::Box2i data_window(Imath::V2i(spec.x, spec.y),
                                   Imath::V2i(spec.width + spec.x - 1, spec.height + spec.y - 1));
    const Imath::Box2i display_window(
        Imath::V2i(spec.full_x, spec.full_y),
        Imath::V2i(spec.full_width + spec.full_x - 1, spec.full_height + spec.full_y - 1));
    header = Imf::Header(display_window, data_window);
    static const char* const default_names[] = {"R", "G", "B", "A"};
    spec.channelnames.resize(size_t(spec.nchannels));
    for (int c = 0; c < spec.nchannels; ++c) {
        std::string& n = spec.channelnames[size_t(c)];
        if (n.empty())
            n = c < 4 ? default_names[c] : "unknown " + std::to_string(c);
        const TypeDesc t = size_t(c) < spec.channelformats.size() ? spec.channelformats[size_t(c)]
                                                                  : spec.format;
        header.channels().insert(n.c_str(), Imf::Channel(pixel_type(t), 1, 1, false));
    }
    int levelmode = 0, roundingmode = 0;
    figure_mip(spec, levelmode, roundingmode);
    if (levelmode < Imf::ONE_LEVEL || levelmode > Imf::RIPMAP_LEVELS ||
        roundingmode < Imf::ROUND_DOWN || roundingmode > Imf::ROUND_UP)
        return false;
    const std::string tf = spec.get_string_attribute("textureformat");
    if (iequals(tf, "CubeFace Environment"))
        header.insert("envmap", Imf::EnvmapAttribute(Imf::ENVMAP_CUBE));
    else if (iequals(tf, "LatLong Environment"))
        header.insert("envmap", Imf::EnvmapAttribute(Imf::ENVMAP_LATLONG));
    if (spec.tile_width)
        header.setTileDescription(Imf::TileDescription(spec.tile_width, spec.tile_height,
                                                       Imf::LevelMode(levelmode),
                                                       Imf::LevelRoundingMode(roundingmode)));
    for (const ParamValue& p : spec.extra_attribs)
        put_parameter(p.name(), p.type(), p.data(), header);
    if (nparts > 1 && !header.hasName())
        header.insert("name", Imf::StringAttribute(format_string("subimage%02d", part)));
    if (nparts > 1)
        header.setType(spec.tile_width ? Imf::TILEDIMAGE : Imf::SCANLINEIMAGE);
    return true;
}

// A one-part file: what the stream holds once the file is opened (the
// header and the zeroed offset table).
std::vector<unsigned char> write_single(const Imf::Header& header, bool tiled) {
    MemoryStream os;
    std::vector<unsigned char> bytes;
    if (tiled) {
        Imf::TiledOutputFile file(os, header);
        bytes = os.bytes;
    } else {
        Imf::OutputFile file(os, header);
        bytes = os.bytes;
    }
    return bytes;
}

// Several parts: OpenImageIO opens the first part and, given no pixels,
// closes the file; what it leaves is the headers and the zeroed tables.
std::vector<unsigned char> write_parts(const std::vector<Imf::Header>& headers, bool first_tiled) {
    MemoryStream os;
    {
        Imf::MultiPartOutputFile file(os, headers.data(), int(headers.size()));
        if (first_tiled)
            Imf::TiledOutputPart part(file, 0);
        else
            Imf::OutputPart part(file, 0);
    }
    return os.bytes;
}

}  // namespace

std::vector<unsigned char> native_exr_header(const std::vector<ImageSpec>& parts) {
    for (const ImageSpec& s : parts)
        if (s.nchannels < 0)
            return {};
    if (parts.empty())
        return {};
    try {
        std::vector<Imf::Header> headers(parts.size());
        for (size_t p = 0; p < parts.size(); ++p) {
            ImageSpec spec = parts[p];
            if (parts.size() == 1)
                rename_repeated_channels(spec);
            if (!make_header(std::move(spec), int(p), int(parts.size()), headers[p]))
                return {};
        }
        if (parts.size() == 1)
            return write_single(headers[0], parts[0].tile_width != 0);
        return write_parts(headers, parts[0].tile_width != 0);
    } catch (const std::exception&) {  // OpenEXR refuses the headers
        return {};
    }
}

}  // namespace texkit
