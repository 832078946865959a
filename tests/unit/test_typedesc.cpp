// texkit's TypeDesc (core/typedesc.h): sizes, words and comparisons by
// hand, without OpenImageIO (test_spec.cpp holds the same words to
// OpenImageIO's c_str()).
#include "texkit/core/typedesc.h"
#include "texkit/io/imageio.h"  // parse_datatype, to_string

#include <gtest/gtest.h>

#include <string>

using namespace texkit;
using T = TypeDesc;

// Every base type: the bytes of one value, its word, signed or not.
TEST(TypeDesc, BaseTypesHaveTheirSizesAndWords) {
    struct Row {
        T::BASETYPE base;
        size_t bytes;
        const char* word;
        bool is_signed, floating;
    };
    const Row rows[] = {
        {T::UINT8, 1, "uint8", false, false},   {T::INT8, 1, "int8", true, false},
        {T::UINT16, 2, "uint16", false, false}, {T::INT16, 2, "int16", true, false},
        {T::UINT32, 4, "uint", false, false},   {T::INT32, 4, "int", true, false},
        {T::UINT64, 8, "uint64", false, false}, {T::INT64, 8, "int64", true, false},
        {T::HALF, 2, "half", true, true},       {T::FLOAT, 4, "float", true, true},
        {T::DOUBLE, 8, "double", true, true},   {T::STRING, sizeof(char*), "string", false, false},
        {T::PTR, sizeof(void*), "pointer", false, false},
        {T::UNKNOWN, 0, "unknown", false, false}, {T::NONE, 0, "void", false, false},
    };
    for (const Row& r : rows) {
        const T t(r.base);
        EXPECT_EQ(t.basesize(), r.bytes) << r.word;
        EXPECT_EQ(t.size(), r.bytes) << r.word;
        EXPECT_STREQ(t.c_str(), r.word);
        EXPECT_EQ(t.is_signed(), r.is_signed) << r.word;
        EXPECT_EQ(t.is_floating_point(), r.floating) << r.word;
        EXPECT_FALSE(t.is_array()) << r.word;
        EXPECT_EQ(t.numelements(), 1u) << r.word;
    }
    EXPECT_TRUE(TypeUnknown.is_unknown());
    EXPECT_FALSE(TypeFloat.is_unknown());
}

// Aggregates and arrays: an element is the base times the aggregate, the
// whole an element times the array length; the words are OpenImageIO's.
TEST(TypeDesc, AggregatesAndArraysMultiplyTheirSizes) {
    struct Row {
        T type;
        size_t element, size, basevalues;
        const char* word;
    };
    const Row rows[] = {
        {TypeMatrix44, 64, 64, 16, "matrix"},
        {TypeMatrix33, 36, 36, 9, "matrix33"},
        {T(T::DOUBLE, T::MATRIX44), 128, 128, 16, "matrixd"},
        {TypeColor, 12, 12, 3, "color"},
        {T(T::HALF, T::VEC3, T::COLOR), 6, 6, 3, "colorh"},
        {TypeVector, 12, 12, 3, "vector"},
        {TypeFloat2, 8, 8, 2, "float2"},
        {TypeFloat4, 16, 16, 4, "float4"},
        {T(T::UINT8, T::VEC4), 4, 4, 4, "float4uc"},
        {T(T::INT32, T::VEC3), 12, 12, 3, "float3i"},
        {TypeRational, 8, 8, 2, "rational2i"},
        {TypeTimeCode, 4, 8, 2, "timecode"},
        {TypeKeyCode, 4, 28, 7, "keycode"},
        {TypeBox2i, 8, 16, 4, "box2i"},
        {TypeBox2, 8, 16, 4, "box2"},
        {T(T::FLOAT, 16), 4, 64, 16, "float[16]"},
        {T(T::UINT8, 3), 1, 3, 3, "uint8[3]"},
        {T(T::FLOAT, T::VEC3, T::POINT, 2), 12, 24, 6, "point[2]"},
    };
    for (const Row& r : rows) {
        EXPECT_EQ(r.type.elementsize(), r.element) << r.word;
        EXPECT_EQ(r.type.size(), r.size) << r.word;
        EXPECT_EQ(r.type.basevalues(), r.basevalues) << r.word;
        EXPECT_STREQ(r.type.c_str(), r.word);
    }
    // An array of unknown length: one element's size, "[]" in its word.
    const T open(T::FLOAT, -1);
    EXPECT_TRUE(open.is_array());
    EXPECT_EQ(open.size(), 4u);
    EXPECT_STREQ(open.c_str(), "float[]");
}

// The same compound word is the same pointer each time (interned), and an
// element or scalar type drops what the whole adds.
TEST(TypeDesc, ElementAndScalarTypes) {
    const T points(T::FLOAT, T::VEC3, T::POINT, 4);
    EXPECT_EQ(points.elementtype(), T(T::FLOAT, T::VEC3, T::POINT));
    EXPECT_EQ(points.scalartype(), TypeFloat);
    EXPECT_EQ(TypeMatrix.elementtype(), TypeMatrix44);
    EXPECT_EQ(TypeMatrix.scalartype(), TypeFloat);
    EXPECT_EQ(points.c_str(), T(T::FLOAT, T::VEC3, T::POINT, 4).c_str());
}

// == compares every field; equivalent() ignores the meaning of a vector and
// lets an array of unknown length match one of any length.
TEST(TypeDesc, EqualityAndEquivalence) {
    EXPECT_EQ(TypeColor, T(T::FLOAT, T::VEC3, T::COLOR));
    EXPECT_NE(TypeColor, TypeVector);
    EXPECT_TRUE(TypeColor.equivalent(TypeVector));
    EXPECT_NE(TypeMatrix44, T(T::FLOAT, 16));
    EXPECT_FALSE(TypeMatrix44.equivalent(T(T::FLOAT, 16)));  // a matrix and float[16] are not
    EXPECT_TRUE(T(T::FLOAT, -1).equivalent(T(T::FLOAT, 7)));
    EXPECT_TRUE(T(T::FLOAT, 7).equivalent(T(T::FLOAT, -1)));
    EXPECT_FALSE(T(T::FLOAT, 7).equivalent(T(T::FLOAT, 8)));
    EXPECT_FALSE(TypeFloat.equivalent(TypeHalf));
    EXPECT_NE(TypeUInt, TypeInt);
}

// The pixel types a tool's -d takes read back from their own words.
TEST(TypeDesc, PixelTypeWordsRoundTrip) {
    for (const T t : {TypeUInt8, TypeUInt16, TypeHalf, TypeFloat}) {
        EXPECT_EQ(parse_datatype(t.c_str()), t) << t.c_str();
        EXPECT_EQ(to_string(t), t.c_str());
    }
}
