// io/oiioconvert.h: texkit's ImageSpec, TypeDesc and attributes to
// OpenImageIO's and back, field by field.
#include "texkit/io/oiioconvert.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(OiioConvert, ASpecRoundTripsWithItsAttributes) {
    ImageSpec s(640, 480, 4, TypeDesc::HALF);
    s.x = 3, s.full_width = 700, s.tile_width = 64, s.tile_height = 32;
    s.channelnames = {"R", "G", "B", "A"};
    s.alpha_channel = 3;
    s.attribute("textureformat", "Plain Texture");
    s.attribute("texkit:level", 2);
    const float m[16] = {1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 4, 5, 6, 1};
    s.attribute("worldtocamera", TypeMatrix44, m);
    const float r[3] = {0, 0.5f, 1};
    s.attribute("texkit:roughness", TypeDesc(TypeDesc::FLOAT, 3), r);

    const OIIO::ImageSpec o = to_oiio(s);
    EXPECT_EQ(o.width, 640);
    EXPECT_EQ(o.format, OIIO::TypeDesc::HALF);
    EXPECT_EQ(o.tile_height, 32);
    EXPECT_EQ(o.alpha_channel, 3);
    EXPECT_EQ(o.get_string_attribute("textureformat"), "Plain Texture");
    EXPECT_EQ(o.get_int_attribute("texkit:level"), 2);
    const OIIO::ParamValue* pm = o.find_attribute("worldtocamera");
    ASSERT_NE(pm, nullptr);
    EXPECT_EQ(pm->type(), OIIO::TypeMatrix44);
    EXPECT_FLOAT_EQ(static_cast<const float*>(pm->data())[13], 5.0f);

    const ImageSpec back = from_oiio(o);
    EXPECT_EQ(back.width, 640);
    EXPECT_EQ(back.x, 3);
    EXPECT_EQ(back.full_width, 700);
    EXPECT_EQ(back.format, TypeDesc::HALF);
    EXPECT_EQ(back.channelnames, s.channelnames);
    EXPECT_EQ(back.alpha_channel, 3);
    EXPECT_EQ(back.get_string_attribute("textureformat"), "Plain Texture");
    const ParamValue* pr = back.find_attribute("texkit:roughness");
    ASSERT_NE(pr, nullptr);
    EXPECT_EQ(pr->type().arraylen, 3);
    EXPECT_EQ(pr->get_string(), "0, 0.5, 1");
}

TEST(OiioConvert, AnAlphaPastTheLastChannelIsFoundByName) {
    // OpenImageIO 2.4's GIF reader says alpha is channel 4 of 4.
    OIIO::ImageSpec o(8, 8, 4, OIIO::TypeDesc::UINT8);
    o.channelnames = {"R", "G", "B", "A"};
    o.alpha_channel = 4;
    EXPECT_EQ(from_oiio(o).alpha_channel, 3);
    o.channelnames = {"R", "G", "B", "X"};
    EXPECT_EQ(from_oiio(o).alpha_channel, -1);
}

TEST(OiioConvert, AttributeListsRoundTrip) {
    ParamValueList l;
    l.attribute("a", 7);
    l.attribute("b", "text");
    const ParamValueList back = from_oiio(to_oiio(l));
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].name(), "a");
    EXPECT_EQ(back[0].get_int(), 7);
    EXPECT_EQ(back[1].get_string(), "text");
}
