// core/parse.h: vectors from an option's text.
#include "texkit/core/error.h"
#include "texkit/core/parse.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(Parse, Vec3TakesThreeFiniteNumbers) {
    const Imath::V3d v = parse_vec3("1,-2.5,3e2", "--at", "X,Y,Z");
    EXPECT_EQ(v, Imath::V3d(1, -2.5, 300));
    EXPECT_EQ(parse_vec3(" 0, 0 ,0", "--at", "X,Y,Z"), Imath::V3d(0, 0, 0));
}

TEST(Parse, Vec3RefusesWhatItIsNotAndNamesTheOption) {
    for (const char* bad : {"1,2", "1,2,3,4", "1;2;3", "a,b,c", "1,2,nan", "1,inf,3", "", "1,2,3x"}) {
        try {
            parse_vec3(bad, "--cubemap-at", "X,Y,Z");
            ADD_FAILURE() << "'" << bad << "' was taken";
        } catch (const UsageError& e) {
            EXPECT_EQ(e.subject(), "--cubemap-at");
            EXPECT_EQ(std::string(e.what()), "'" + std::string(bad) + "' is not X,Y,Z");
        }
    }
}
