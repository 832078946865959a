// OpenImageIO 2.4's rules for an OpenEXR header (src/openexr.imageio/
// exroutput.cpp: spec_to_header, figure_mip, put_parameter,
// sanity_check_channelnames), applied to texkit's ImageSpec, and OpenEXR's
// C++ library to write the header, as OpenImageIO has it written.
#include "texkit/io/exrheader.h"

#include "texkit/core/strutil.h"

#include <Imath/half.h>
#include <OpenEXR/ImfBoxAttribute.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfChromaticitiesAttribute.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfEnvmapAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFloatVectorAttribute.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfKeyCodeAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfRationalAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfStringVectorAttribute.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <OpenEXR/ImfTiledOutputPart.h>
#include <OpenEXR/ImfTimeCodeAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>

#include <algorithm>
#include <cstring>
#include <ctime>
#include <exception>

namespace texkit {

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

// The value behind an attribute's data pointer, its bytes copied as
// OpenImageIO reinterprets them (no alignment assumed, no check made).
template <class T>
T value_at(const void* data, size_t i = 0) {
    T v;
    std::memcpy(static_cast<void*>(&v), static_cast<const unsigned char*>(data) + i * sizeof(T), sizeof(T));
    return v;
}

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

// ---- put_parameter: one attribute into the header ----

struct ExrName {
    const char* oiio;
    const char* exr;  // null: never written
    TypeDesc type;    // the type OpenEXR wants, or unknown for any
};

// OpenImageIO's exr_meta_translation.
const ExrName kExrNames[] = {
    {"worldtocamera", "worldToCamera", TypeMatrix},
    {"worldtoNDC", "worldToNDC", TypeMatrix},
    {"worldtoscreen", "worldToScreen", TypeMatrix},
    {"DateTime", "capDate", TypeString},
    {"ImageDescription", "comments", TypeString},
    {"description", "comments", TypeString},
    {"Copyright", "owner", TypeString},
    {"PixelAspectRatio", "pixelAspectRatio", TypeFloat},
    {"XResolution", "xDensity", TypeFloat},
    {"ExposureTime", "expTime", TypeFloat},
    {"FNumber", "aperture", TypeFloat},
    {"oiio:subimagename", "name", TypeString},
    {"openexr:dwaCompressionLevel", "dwaCompressionLevel", TypeFloat},
    {"smpte:TimeCode", "timeCode", TypeTimeCode},
    {"smpte:KeyCode", "keyCode", TypeKeyCode},
    {"YResolution", nullptr, TypeUnknown},
    {"planarconfig", nullptr, TypeUnknown},
    {"type", nullptr, TypeUnknown},
    {"tiles", nullptr, TypeUnknown},
    {"chunkCount", nullptr, TypeUnknown},
    {"maxSamplesPerPixel", nullptr, TypeUnknown},
    {"openexr:roundingmode", nullptr, TypeUnknown},
};

// The formats of Debian's OpenImageIO 2.4 build (its "format_list"): an
// attribute "FORMAT:..." of another format is not written.
const char* const kOiioFormats[] = {
    "bmp", "cineon", "dds", "dicom", "dpx", "ffmpeg", "fits", "gif", "hdr", "heif",
    "ico", "iff", "jpeg", "jpeg2000", "null", "openexr", "openvdb", "png", "pnm", "psd",
    "raw", "rla", "sgi", "softimage", "targa", "term", "tiff", "webp", "zfile"};

bool other_formats_attribute(const std::string& name) {
    const size_t colon = name.find(':');
    if (colon == std::string::npos)
        return false;
    const std::string_view prefix(name.data(), colon);
    if (iequals(prefix, "openexr"))
        return false;
    return std::any_of(std::begin(kOiioFormats), std::end(kOiioFormats),
                       [&](const char* f) { return iequals(prefix, f); });
}

Imf::Compression compression_of(const char* word) {
    static const std::pair<const char*, Imf::Compression> words[] = {
        {"none", Imf::NO_COMPRESSION},     {"deflate", Imf::ZIP_COMPRESSION},
        {"zip", Imf::ZIP_COMPRESSION},     {"rle", Imf::RLE_COMPRESSION},
        {"zips", Imf::ZIPS_COMPRESSION},   {"piz", Imf::PIZ_COMPRESSION},
        {"pxr24", Imf::PXR24_COMPRESSION}, {"b44", Imf::B44_COMPRESSION},
        {"b44a", Imf::B44A_COMPRESSION},   {"dwaa", Imf::DWAA_COMPRESSION},
        {"dwab", Imf::DWAB_COMPRESSION}};
    for (const auto& [w, c] : words)
        if (word && iequals(word, w))
            return c;
    return Imf::ZIP_COMPRESSION;
}

// The header's own fields that put_parameter sets from attributes: true
// when the attribute was one of them.
bool put_field(const std::string& xname, TypeDesc type, const void* data, Imf::Header& header) {
    if (type != TypeString)
        return false;
    const char* str = value_at<const char*>(data);
    if (iequals(xname, "Compression")) {
        header.compression() = compression_of(str);
        return true;
    }
    if (iequals(xname, "openexr:lineOrder")) {
        header.lineOrder() = Imf::INCREASING_Y;
        if (str && iequals(str, "randomY") && header.hasTileDescription())
            header.lineOrder() = Imf::RANDOM_Y;
        else if (str && iequals(str, "decreasingY"))
            header.lineOrder() = Imf::DECREASING_Y;
        return true;
    }
    return false;
}

Imf::StringVector strings_of(const void* data, size_t n) {
    const char* const* s = static_cast<const char* const*>(data);
    return Imf::StringVector(s, s + n);
}

template <class Attribute>
bool put(Imf::Header& h, const char* name, const Attribute& a) {
    h.insert(name, a);
    return true;
}

bool is_int(TypeDesc t) { return t.basetype == TypeDesc::INT32 || t.basetype == TypeDesc::UINT32; }

// Two or three values as a vector, of ints, floats or doubles (or strings).
template <class V2i, class V2f, class V2d>
bool put_vector(Imf::Header& h, const char* name, TypeDesc t, const void* data) {
    if (is_int(t))
        return put(h, name, Imf::TypedAttribute<V2i>(value_at<V2i>(data)));
    if (t.basetype == TypeDesc::FLOAT)
        return put(h, name, Imf::TypedAttribute<V2f>(value_at<V2f>(data)));
    if (t.basetype == TypeDesc::DOUBLE)
        return put(h, name, Imf::TypedAttribute<V2d>(value_at<V2d>(data)));
    return false;
}

// A 3x3 or 4x4 matrix of floats or doubles.
template <class Mf, class Md>
bool put_matrix(Imf::Header& h, const char* name, TypeDesc t, const void* data) {
    if (t.basetype == TypeDesc::FLOAT)
        return put(h, name, Imf::TypedAttribute<Mf>(value_at<Mf>(data)));
    if (t.basetype == TypeDesc::DOUBLE)
        return put(h, name, Imf::TypedAttribute<Md>(value_at<Md>(data)));
    return false;
}

// A value that is not an array: a number, a string, a vector or a matrix.
// (A scalar is told by its base type, whatever its semantics, as
// OpenImageIO compares a TypeDesc with a BASETYPE; a string must be plain.)
bool insert_single(const char* name, TypeDesc type, const void* data, Imf::Header& h) {
    const int b = type.basetype;
    if (type.aggregate == TypeDesc::SCALAR) {
        if (b == TypeDesc::INT32 || b == TypeDesc::UINT32)
            return put(h, name, Imf::IntAttribute(value_at<int>(data)));
        if (b == TypeDesc::INT16)
            return put(h, name, Imf::IntAttribute(value_at<short>(data)));
        if (b == TypeDesc::UINT16)
            return put(h, name, Imf::IntAttribute(value_at<unsigned short>(data)));
        if (b == TypeDesc::FLOAT)
            return put(h, name, Imf::FloatAttribute(value_at<float>(data)));
        if (b == TypeDesc::HALF)
            return put(h, name, Imf::FloatAttribute(float(value_at<Imath::half>(data))));
        if (type == TypeString && value_at<const char*>(data))
            return put(h, name, Imf::StringAttribute(value_at<const char*>(data)));
        if (b == TypeDesc::DOUBLE)
            return put(h, name, Imf::DoubleAttribute(value_at<double>(data)));
    }
    if (type.aggregate == TypeDesc::VEC2) {
        if (is_int(type) && type.vecsemantics == TypeDesc::RATIONAL)
            return put(h, name, Imf::RationalAttribute(
                                    Imf::Rational(value_at<int>(data), value_at<unsigned>(data, 1))));
        if (b == TypeDesc::STRING)
            return put(h, name, Imf::StringVectorAttribute(strings_of(data, 2)));
        return put_vector<Imath::V2i, Imath::V2f, Imath::V2d>(h, name, type, data);
    }
    if (type.aggregate == TypeDesc::VEC3) {
        if (b == TypeDesc::STRING)
            return put(h, name, Imf::StringVectorAttribute(strings_of(data, 3)));
        return put_vector<Imath::V3i, Imath::V3f, Imath::V3d>(h, name, type, data);
    }
    if (type.aggregate == TypeDesc::MATRIX33)
        return put_matrix<Imath::M33f, Imath::M33d>(h, name, type, data);
    if (type.aggregate == TypeDesc::MATRIX44)
        return put_matrix<Imath::M44f, Imath::M44d>(h, name, type, data);
    return false;
}

static_assert(sizeof(Imf::TimeCode) == 2 * sizeof(unsigned), "TimeCode is two words");
static_assert(sizeof(Imf::KeyCode) == 7 * sizeof(int), "KeyCode is seven ints");

// An array of a known length: codes, boxes, vectors and matrices spelt as
// arrays, chromaticities, strings and floats.
bool insert_array(const std::string& xname, TypeDesc type, const void* data, Imf::Header& h) {
    const char* name = xname.c_str();
    if (type == TypeTimeCode)  // copied as OpenImageIO does, unchecked
        return put(h, name, Imf::TimeCodeAttribute(value_at<Imf::TimeCode>(data)));
    if (type == TypeKeyCode)
        return put(h, name, Imf::KeyCodeAttribute(value_at<Imf::KeyCode>(data)));
    const bool f = type.basetype == TypeDesc::FLOAT, d = type.basetype == TypeDesc::DOUBLE;
    const int n = type.arraylen;
    if (n == 2 && type.aggregate == TypeDesc::VEC2 && is_int(type))
        return put(h, name, Imf::Box2iAttribute(value_at<Imath::Box2i>(data)));
    if (n == 2 && type.aggregate == TypeDesc::VEC2 && f)
        return put(h, name, Imf::Box2fAttribute(value_at<Imath::Box2f>(data)));
    if (type.aggregate == TypeDesc::SCALAR && (is_int(type) || f || d)) {
        if (n == 2)
            return put_vector<Imath::V2i, Imath::V2f, Imath::V2d>(h, name, type, data);
        if (n == 3)
            return put_vector<Imath::V3i, Imath::V3f, Imath::V3d>(h, name, type, data);
    }
    if (type.aggregate == TypeDesc::SCALAR && (f || d)) {
        if (n == 9)
            return put_matrix<Imath::M33f, Imath::M33d>(h, name, type, data);
        if (n == 16)
            return put_matrix<Imath::M44f, Imath::M44d>(h, name, type, data);
    }
    if (f && type.aggregate * n == 8 && iequals(xname, "chromaticities")) {
        auto v = [&](int i) {
            return Imath::V2f(value_at<float>(data, size_t(2 * i)), value_at<float>(data, size_t(2 * i + 1)));
        };
        return put(h, "chromaticities",
                   Imf::ChromaticitiesAttribute(Imf::Chromaticities(v(0), v(1), v(2), v(3))));
    }
    if (type.basetype == TypeDesc::STRING)
        return put(h, name, Imf::StringVectorAttribute(strings_of(data, type.basevalues())));
    if (f) {
        const float* p = static_cast<const float*>(data);
        return put(h, name, Imf::FloatVectorAttribute(Imf::FloatVector(p, p + type.basevalues())));
    }
    return false;
}

// put_parameter: the attribute under OpenEXR's name, or not at all.
bool put_parameter(const std::string& name, TypeDesc type, const void* data, Imf::Header& header) {
    if (name.empty() || !data)
        return false;
    std::string xname = name;
    TypeDesc exrtype = TypeUnknown;
    for (const ExrName& e : kExrNames)
        if (iequals(xname, e.oiio) || (e.exr && iequals(xname, e.exr))) {
            xname = e.exr ? e.exr : "";
            exrtype = e.type;
            break;
        }
    if (put_field(xname, type, data, header))
        return true;
    if (istarts_with(xname, "oiio:") && !iequals(xname, "oiio:ConstantColor") &&
        !iequals(xname, "oiio:AverageColor") && !iequals(xname, "oiio:SHA-1"))
        return false;
    if (other_formats_attribute(xname) || istarts_with(xname, "ICCProfile:") || xname.empty())
        return false;
    float as_float = 0.0f;
    if (exrtype == TypeFloat && type == TypeInt) {
        as_float = float(value_at<int>(data));
        data = &as_float;
        type = TypeFloat;
    } else if (exrtype == TypeMatrix && type == TypeDesc(TypeDesc::FLOAT, 16)) {
        type = TypeMatrix;
    }
    if (!exrtype.is_unknown() && !exrtype.equivalent(type))
        return false;
    try {
        if (type.arraylen == 0)
            return insert_single(xname.c_str(), type, data, header);
        return type.arraylen > 0 && insert_array(xname, type, data, header);
    } catch (const std::exception&) {  // a name already there with another type
        return false;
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
