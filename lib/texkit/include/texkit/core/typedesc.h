// The type of a pixel value or of an attribute: texkit's own, with the
// names, the layout and the spelling of OpenImageIO's TypeDesc, so that the
// plugin (oiioplugin.cpp) converts between the two field by field and the
// words written into files ("uint8", "float", "matrix") stay the same.
//
// A TypeDesc is a base type (UINT8 ... DOUBLE, STRING, PTR), an aggregate
// (scalar, vec2-4, matrix33/44) and an array length (0: not an array).
#pragma once

#include <cstddef>
#include <string>

namespace texkit {

struct TypeDesc {
    enum BASETYPE : unsigned char {
        UNKNOWN, NONE, UINT8, INT8, UINT16, INT16, UINT32, INT32, UINT64, INT64,
        HALF, FLOAT, DOUBLE, STRING, PTR, LASTBASE
    };
    enum AGGREGATE : unsigned char { SCALAR = 1, VEC2 = 2, VEC3 = 3, VEC4 = 4, MATRIX33 = 9, MATRIX44 = 16 };
    enum VECSEMANTICS : unsigned char {
        NOSEMANTICS = 0, COLOR, POINT, VECTOR, NORMAL, TIMECODE, KEYCODE, RATIONAL, BOX
    };

    unsigned char basetype = UNKNOWN;
    unsigned char aggregate = SCALAR;
    unsigned char vecsemantics = NOSEMANTICS;
    unsigned char reserved = 0;
    int arraylen = 0;

    constexpr TypeDesc() = default;
    constexpr TypeDesc(BASETYPE b, AGGREGATE a = SCALAR, VECSEMANTICS v = NOSEMANTICS, int n = 0)
        : basetype(b), aggregate(a), vecsemantics(v), arraylen(n) {}
    constexpr TypeDesc(BASETYPE b, int n) : basetype(b), arraylen(n) {}
    constexpr TypeDesc(BASETYPE b, AGGREGATE a, int n) : basetype(b), aggregate(a), arraylen(n) {}

    // Bytes of one base value, one element (a base value times the
    // aggregate), and the whole (an element times the array length).
    size_t basesize() const;
    size_t elementsize() const { return basesize() * aggregate; }
    size_t numelements() const { return arraylen > 0 ? size_t(arraylen) : 1; }
    size_t basevalues() const { return numelements() * aggregate; }
    size_t size() const { return elementsize() * numelements(); }
    bool is_array() const { return arraylen != 0; }
    bool is_unknown() const { return basetype == UNKNOWN; }
    bool is_floating_point() const { return basetype == HALF || basetype == FLOAT || basetype == DOUBLE; }
    bool is_signed() const;
    TypeDesc elementtype() const { return TypeDesc(BASETYPE(basetype), AGGREGATE(aggregate), VECSEMANTICS(vecsemantics)); }
    TypeDesc scalartype() const { return TypeDesc(BASETYPE(basetype)); }

    // OpenImageIO's words: "uint8", "half", "float", "matrix", "float[4]", ...
    const char* c_str() const;

    friend constexpr bool operator==(TypeDesc a, TypeDesc b) {
        return a.basetype == b.basetype && a.aggregate == b.aggregate && a.arraylen == b.arraylen &&
               a.vecsemantics == b.vecsemantics;
    }
    friend constexpr bool operator!=(TypeDesc a, TypeDesc b) { return !(a == b); }
    // The same values, whatever their meaning (a matrix and float[16] are not).
    bool equivalent(TypeDesc b) const {
        return basetype == b.basetype && aggregate == b.aggregate &&
               (arraylen == b.arraylen || (arraylen < 0 && b.arraylen > 0) || (arraylen > 0 && b.arraylen < 0));
    }
};

inline constexpr TypeDesc TypeUnknown(TypeDesc::UNKNOWN);
inline constexpr TypeDesc TypeUInt8(TypeDesc::UINT8);
inline constexpr TypeDesc TypeUInt16(TypeDesc::UINT16);
inline constexpr TypeDesc TypeHalf(TypeDesc::HALF);
inline constexpr TypeDesc TypeFloat(TypeDesc::FLOAT);
inline constexpr TypeDesc TypeInt(TypeDesc::INT32);
inline constexpr TypeDesc TypeUInt(TypeDesc::UINT32);
inline constexpr TypeDesc TypeString(TypeDesc::STRING);
inline constexpr TypeDesc TypeMatrix33(TypeDesc::FLOAT, TypeDesc::MATRIX33);
inline constexpr TypeDesc TypeMatrix44(TypeDesc::FLOAT, TypeDesc::MATRIX44);
inline constexpr TypeDesc TypeMatrix = TypeMatrix44;
inline constexpr TypeDesc TypeVector(TypeDesc::FLOAT, TypeDesc::VEC3, TypeDesc::VECTOR);
inline constexpr TypeDesc TypeColor(TypeDesc::FLOAT, TypeDesc::VEC3, TypeDesc::COLOR);
inline constexpr TypeDesc TypeFloat2(TypeDesc::FLOAT, TypeDesc::VEC2);
inline constexpr TypeDesc TypeRational(TypeDesc::INT32, TypeDesc::VEC2, TypeDesc::RATIONAL);
inline constexpr TypeDesc TypeTimeCode(TypeDesc::UINT32, TypeDesc::SCALAR, TypeDesc::TIMECODE, 2);
inline constexpr TypeDesc TypeKeyCode(TypeDesc::INT32, TypeDesc::SCALAR, TypeDesc::KEYCODE, 7);
inline constexpr TypeDesc TypeBox2i(TypeDesc::INT32, TypeDesc::VEC2, TypeDesc::BOX, 2);
inline constexpr TypeDesc TypeBox2(TypeDesc::FLOAT, TypeDesc::VEC2, TypeDesc::BOX, 2);
inline constexpr TypeDesc TypeFloat4(TypeDesc::FLOAT, TypeDesc::VEC4);

}  // namespace texkit
