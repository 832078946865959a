// The words of pixel types ("uint8", "uint16", "half", "float") and the
// type of a flat output (imageio.h).
#include "texkit/io/imageio.h"

#include "texkit/core/error.h"
#include "texkit/sys/files.h"

namespace texkit {

TypeDesc flat_output_type(const std::string& output, const std::string& datatype) {
    const bool exr = has_extension(output, {"exr"}), png = has_extension(output, {"png"});
    TypeDesc type = !datatype.empty() ? parse_datatype(datatype)
                          : exr             ? TypeDesc::HALF
                          : png             ? TypeDesc::UINT8
                                            : TypeDesc::FLOAT;
    if (exr && is_integer_type(type))
        throw UsageError("-d", "OpenEXR holds half or float, not " + to_string(type));
    if (png && !is_integer_type(type))
        throw UsageError("-d", "PNG holds uint8 or uint16; write .exr or .tif for HDR");
    if (!exr && type.basetype == TypeDesc::HALF)
        type = TypeDesc::FLOAT;  // TIFF holds no half
    return type;
}

TypeDesc parse_datatype(const std::string& word) {
    if (word == "uint8")
        return TypeDesc::UINT8;
    if (word == "uint16")
        return TypeDesc::UINT16;
    if (word == "half")
        return TypeDesc::HALF;
    if (word == "float")
        return TypeDesc::FLOAT;
    throw UsageError("-d", "unknown data type '" + word + "' (use uint8, uint16, half or float)");
}

std::string to_string(TypeDesc t) {
    switch (t.basetype) {
    case TypeDesc::UINT8: return "uint8";
    case TypeDesc::UINT16: return "uint16";
    case TypeDesc::HALF: return "half";
    case TypeDesc::FLOAT: return "float";
    default: return t.c_str();
    }
}

}  // namespace texkit
