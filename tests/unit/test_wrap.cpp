#include "texkit/core/error.h"
#include "texkit/imaging/wrap.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(Wrap, InsideIsIdentityForEveryMode) {
    for (Wrap w : {Wrap::Black, Wrap::Clamp, Wrap::Periodic, Wrap::Mirror})
        for (int i = 0; i < 5; ++i)
            EXPECT_EQ(wrap_index(w, i, 5), i) << to_string(w);
}

TEST(Wrap, Black) {
    EXPECT_EQ(wrap_index(Wrap::Black, -1, 4), -1);
    EXPECT_EQ(wrap_index(Wrap::Black, 4, 4), -1);
}

TEST(Wrap, Clamp) {
    EXPECT_EQ(wrap_index(Wrap::Clamp, -3, 4), 0);
    EXPECT_EQ(wrap_index(Wrap::Clamp, 7, 4), 3);
}

TEST(Wrap, Periodic) {
    EXPECT_EQ(wrap_index(Wrap::Periodic, -1, 4), 3);
    EXPECT_EQ(wrap_index(Wrap::Periodic, -4, 4), 0);
    EXPECT_EQ(wrap_index(Wrap::Periodic, -5, 4), 3);
    EXPECT_EQ(wrap_index(Wrap::Periodic, 4, 4), 0);
    EXPECT_EQ(wrap_index(Wrap::Periodic, 9, 4), 1);
}

TEST(Wrap, MirrorRepeatsTheEdgeTexelOnce) {
    // ... b a | a b c d | d c ...
    EXPECT_EQ(wrap_index(Wrap::Mirror, -1, 4), 0);
    EXPECT_EQ(wrap_index(Wrap::Mirror, -2, 4), 1);
    EXPECT_EQ(wrap_index(Wrap::Mirror, 4, 4), 3);
    EXPECT_EQ(wrap_index(Wrap::Mirror, 5, 4), 2);
    EXPECT_EQ(wrap_index(Wrap::Mirror, 8, 4), 0);  // a full period later
    EXPECT_EQ(wrap_index(Wrap::Mirror, -9, 4), 0);
}

TEST(Wrap, OneTexelAxis) {
    for (Wrap w : {Wrap::Clamp, Wrap::Periodic, Wrap::Mirror})
        for (int i = -3; i <= 3; ++i)
            EXPECT_EQ(wrap_index(w, i, 1), 0) << to_string(w) << " " << i;
}

TEST(Wrap, ParseAndPrintRoundTrip) {
    for (Wrap w : {Wrap::Black, Wrap::Clamp, Wrap::Periodic, Wrap::Mirror})
        EXPECT_EQ(parse_wrap(to_string(w)), w);
    WrapModes m = parse_wrapmodes("periodic,clamp");
    EXPECT_EQ(m.s, Wrap::Periodic);
    EXPECT_EQ(m.t, Wrap::Clamp);
    EXPECT_EQ(to_string(m), "periodic,clamp");
    EXPECT_EQ(to_string(parse_wrapmodes("mirror")), "mirror,mirror");
}

TEST(Wrap, UnknownWordIsAUsageError) {
    EXPECT_THROW(parse_wrap("repeat"), UsageError);
    EXPECT_THROW(parse_wrapmodes("clamp,wrap"), UsageError);
}
