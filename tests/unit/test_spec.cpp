// texkit's ImageSpec, TypeDesc and ParamValueList keep OpenImageIO's rules
// (spec.h): default channel names, type words and sizes, attribute lookup.
#include "texkit/io/oiioconvert.h"
#include "texkit/core/spec.h"

#include <gtest/gtest.h>

TEST(Spec, DefaultChannelNamesAreOpenImageIOs) {
    for (int n = 1; n <= 8; ++n) {
        const texkit::ImageSpec ours(4, 4, n, texkit::TypeUInt8);
        const OIIO::ImageSpec theirs(4, 4, n, OIIO::TypeUInt8);
        EXPECT_EQ(ours.channelnames, theirs.channelnames) << n << " channels";
        EXPECT_EQ(ours.alpha_channel, theirs.alpha_channel) << n << " channels";
    }
}

TEST(Spec, TypeWordsAndSizesAreOpenImageIOs) {
    using T = texkit::TypeDesc;
    for (texkit::TypeDesc t : {T(T::UINT8), T(T::INT8), T(T::UINT16), T(T::INT16), T(T::UINT32), T(T::INT32),
                               T(T::UINT64), T(T::INT64), T(T::HALF), T(T::FLOAT), T(T::DOUBLE), T(T::STRING),
                               texkit::TypeMatrix44, texkit::TypeMatrix33, texkit::TypeColor, texkit::TypeVector,
                               texkit::TypeFloat2, texkit::TypeFloat4, texkit::TypeRational, texkit::TypeTimeCode,
                               texkit::TypeKeyCode, texkit::TypeBox2i, texkit::TypeBox2, T(T::FLOAT, 16), T(T::UINT8, 3), T(T::FLOAT, -1),
                               T(T::DOUBLE, T::MATRIX44), T(T::HALF, T::VEC3, T::COLOR), T(T::UINT8, T::VEC4),
                               T(T::INT32, T::VEC3), T(T::FLOAT, T::VEC3, T::POINT, 2)}) {
        const OIIO::TypeDesc o = texkit::to_oiio(t);
        EXPECT_STREQ(t.c_str(), o.c_str());
        EXPECT_EQ(t.size(), o.size()) << o.c_str();
        EXPECT_EQ(t.is_floating_point(), o.is_floating_point()) << o.c_str();
        EXPECT_EQ(texkit::from_oiio(o), t) << o.c_str();
    }
}

TEST(Spec, AttributesAreFoundAsOpenImageIOFindsThem) {
    texkit::ImageSpec ours(8, 8, 3, texkit::TypeHalf);
    ours.attribute("oiio:ColorSpace", "sRGB");
    ours.attribute("Oiio:colorspace", "linear");  // replaces it: ImageSpec ignores case
    ours.attribute("count", 3);
    ours.attribute("gain", 0.5f);
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 3, 4, 1};
    ours.attribute("worldtocamera", texkit::TypeMatrix, m);
    const OIIO::ImageSpec theirs = texkit::to_oiio(ours);
    EXPECT_EQ(ours.extra_attribs.size(), theirs.extra_attribs.size());
    for (const char* name : {"OIIO:COLORSPACE", "count", "gain", "worldtocamera", "missing"}) {
        EXPECT_EQ(ours.get_string_attribute(name), theirs.get_string_attribute(name)) << name;
        EXPECT_EQ(ours.get_int_attribute(name, -7), theirs.get_int_attribute(name, -7)) << name;
        EXPECT_EQ(ours.get_float_attribute(name, -7), theirs.get_float_attribute(name, -7)) << name;
        const texkit::ParamValue* p = ours.find_attribute(name);
        const OIIO::ParamValue* q = theirs.find_attribute(name);
        ASSERT_EQ(p != nullptr, q != nullptr) << name;
        if (p) {
            EXPECT_EQ(p->get_string(), q->get_string()) << name;
        }
    }
    texkit::ParamValueList list;
    list.attribute("A", 1);
    EXPECT_FALSE(list.contains("a"));  // a ParamValueList minds case unless told
    EXPECT_TRUE(list.contains("a", texkit::TypeUnknown, false));
}
