#include "texkit/io/assetkind.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace texkit;

TEST(AssetKind, RecordedKindsFromTheirAttributes) {
    texkit::ImageSpec s(8, 8, 3);
    EXPECT_EQ(recorded_kind(s).kind, AssetKind::Unknown);
    s.attribute("texkit:kind", "normal");
    EXPECT_EQ(recorded_kind(s).kind, AssetKind::NormalMap);
    EXPECT_EQ(recorded_kind(s).evidence, "texkit:kind=normal");
    s.attribute("texkit:kind", "slopes");
    EXPECT_EQ(recorded_kind(s).kind, AssetKind::BumpSlopes);
    s.attribute("texkit:envmap", "latlong");  // an environment wins over a kind
    EXPECT_EQ(recorded_kind(s).kind, AssetKind::Environment);
    texkit::ImageSpec m(8, 8, 3);
    m.attribute("texkit:normalmap", "1");  // mipgen --normal-map
    EXPECT_EQ(recorded_kind(m).kind, AssetKind::NormalMap);
    m.attribute("textureformat", "Shadow");
    EXPECT_EQ(recorded_kind(m).kind, AssetKind::ShadowMap);
    texkit::ImageSpec t(8, 8, 1);
    t.attribute("texkit:light", "key");
    EXPECT_EQ(recorded_kind(t).kind, AssetKind::ShadowTexture);
    texkit::ImageSpec e(8, 16, 3);
    e.attribute("textureformat", "LatLong Environment");
    EXPECT_EQ(recorded_kind(e).kind, AssetKind::Environment);
}

TEST(AssetKind, ContradictionNamesFileKindAndUse) {
    texkit::ImageSpec s(8, 8, 3);
    EXPECT_EQ(kind_contradiction("a.png", s, AssetKind::Colour), "");  // records nothing
    s.attribute("texkit:kind", "normal");
    EXPECT_EQ(kind_contradiction("a.png", s, AssetKind::NormalMap), "");
    EXPECT_EQ(kind_contradiction("a.png", s, AssetKind::Colour),
              "a.png: is a normal map (texkit:kind=normal), used as a colour texture");
}

TEST(AssetKind, NormalMapScore) {
    Image flat(40, 40, 3), colour(40, 40, 3), tilted(40, 40, 3);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            float* f = flat.at(x, y);
            f[0] = 0.5f, f[1] = 0.5f, f[2] = 1.0f;
            // A unit normal tilted by 40 degrees, as a normal map encodes it.
            const double a = 40 * M_PI / 180, phi = x * 0.3;
            float* t = tilted.at(x, y);
            t[0] = float((std::sin(a) * std::cos(phi) + 1) / 2);
            t[1] = float((std::sin(a) * std::sin(phi) + 1) / 2);
            t[2] = float((std::cos(a) + 1) / 2);
            float* c = colour.at(x, y);  // a brick red and a grey
            const bool odd = (x / 4 + y / 4) % 2;
            c[0] = odd ? 0.6f : 0.5f, c[1] = odd ? 0.25f : 0.5f, c[2] = odd ? 0.15f : 0.5f;
        }
    EXPECT_DOUBLE_EQ(normal_map_score(flat), 1.0);
    EXPECT_DOUBLE_EQ(normal_map_score(tilted), 1.0);
    EXPECT_LT(normal_map_score(colour), 0.1);
    EXPECT_EQ(normal_map_score(Image(4, 4, 1)), 0.0);  // one channel is no normal map
}
