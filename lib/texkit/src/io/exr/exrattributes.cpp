// OpenImageIO 2.4's put_parameter (src/openexr.imageio/exroutput.cpp): one
// attribute of a spec into an OpenEXR header, under OpenEXR's name for it
// (exr_meta_translation) and as the OpenEXR attribute type its TypeDesc
// says, or not at all.
#include "exrattributes.h"

#include "texkit/core/strutil.h"

#include <Imath/half.h>
#include <OpenEXR/ImfBoxAttribute.h>
#include <OpenEXR/ImfChromaticitiesAttribute.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFloatVectorAttribute.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfKeyCodeAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfRationalAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfStringVectorAttribute.h>
#include <OpenEXR/ImfTimeCodeAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <string_view>

namespace texkit::exrheader {

namespace {

// The value behind an attribute's data pointer, its bytes copied as
// OpenImageIO reinterprets them (no alignment assumed, no check made).
template <class T>
T value_at(const void* data, size_t i = 0) {
    T v;
    std::memcpy(static_cast<void*>(&v), static_cast<const unsigned char*>(data) + i * sizeof(T), sizeof(T));
    return v;
}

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

}  // namespace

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

}  // namespace texkit::exrheader
