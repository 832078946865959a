// core/limits.h: what inputs may hold, and --limit KEY=N.
#include "texkit/core/limits.h"

#include <gtest/gtest.h>

#include <string>

using namespace texkit;

TEST(Limits, EveryKeyOfTheListParsesWithItsUnit) {
    Limits l;
    EXPECT_EQ(parse_limit("channels=8", l), "");
    EXPECT_EQ(l.max_channels, 8);
    EXPECT_EQ(parse_limit("scene-mib=2", l), "");
    EXPECT_EQ(l.max_scene_bytes, int64_t(2) << 20);
    EXPECT_EQ(parse_limit("line-mib=3", l), "");
    EXPECT_EQ(l.max_line_bytes, int64_t(3) << 20);
    EXPECT_EQ(parse_limit("face-vertices=5", l), "");
    EXPECT_EQ(l.max_face_vertices, 5);
    EXPECT_EQ(parse_limit("json-depth=4", l), "");
    EXPECT_EQ(l.max_json_depth, 4);
    EXPECT_EQ(parse_limit("pixels-per-byte=7", l), "");
    EXPECT_EQ(l.max_pixels_per_byte, 7);
    // limit_keys() lists each of them with its default.
    const std::string keys = limit_keys();
    for (const char* k : {"channels (1024)", "pixels-per-byte (10000)", "json-depth (128)", "scene-mib (64)",
                          "face-vertices (65536)", "line-mib (1)"})
        EXPECT_NE(keys.find(k), std::string::npos) << k;
    const Limits d;
    EXPECT_EQ(d.max_channels, 1024);
    EXPECT_EQ(d.max_face_vertices, 65536);
}

TEST(Limits, BadValuesSayWhatIsWrongAndChangeNothing) {
    Limits l;
    EXPECT_EQ(parse_limit("channels", l), "give channels=N");
    EXPECT_NE(parse_limit("channels=0", l).find("must be a whole number from 1"), std::string::npos);
    EXPECT_NE(parse_limit("channels=-3", l).find("must be a whole number"), std::string::npos);
    EXPECT_NE(parse_limit("channels=2x", l).find("must be a whole number"), std::string::npos);
    EXPECT_NE(parse_limit("scene-mib=1048577", l).find("from 1 to 1048576"), std::string::npos);
    EXPECT_NE(parse_limit("chanels=3", l).find("'chanels' is not a limit; the limits are channels"),
              std::string::npos);
    EXPECT_EQ(l.max_channels, Limits{}.max_channels);
    EXPECT_EQ(l.max_scene_bytes, Limits{}.max_scene_bytes);
}
