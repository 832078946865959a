// core/suggest.h: the nearest word, for "did you mean ...?".
#include "texkit/core/suggest.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace texkit;

TEST(DidYouMean, NearWordsOneEditInThree) {
    const std::vector<std::string> wraps = {"black", "clamp", "periodic", "mirror"};
    EXPECT_EQ(did_you_mean("periodc", wraps), " (did you mean 'periodic'?)");
    EXPECT_EQ(did_you_mean("clmap", wraps), " (did you mean 'clamp'?)");  // a transposition
    EXPECT_EQ(did_you_mean("Mirror", wraps), " (did you mean 'mirror'?)");  // case only
    EXPECT_EQ(did_you_mean("repeat", wraps), "");                         // nothing near
    EXPECT_EQ(did_you_mean("periodic", wraps), "");                       // the word itself
    EXPECT_EQ(did_you_mean("", wraps), "");
}

TEST(DidYouMean, OptionsWithoutQuotesAndTies) {
    const std::vector<std::string> opts = {"--wrap", "--swrap", "--twrap", "--normal-map", "--filter"};
    EXPECT_EQ(did_you_mean("--wrp", opts, ""), " (did you mean --wrap?)");
    EXPECT_EQ(did_you_mean("--xwrap", opts, ""), "");  // --wrap, --swrap and --twrap are as near
    // Two equally near: both; a unique prefix: that one.
    EXPECT_EQ(did_you_mean("--uwrap", {"--swrap", "--twrap"}, ""), " (did you mean --swrap or --twrap?)");
    EXPECT_EQ(did_you_mean("--norm", opts, ""), " (did you mean --normal-map?)");
    EXPECT_EQ(did_you_mean("--fil", opts, ""), " (did you mean --filter?)");
    // A word and more: the word (a new user's spheremap --layout cubemap).
    EXPECT_EQ(did_you_mean("cubemap", {"sphere", "latlong", "cube"}), " (did you mean 'cube'?)");
    EXPECT_EQ(did_you_mean("latlongs", {"sphere", "latlong", "cube"}), " (did you mean 'latlong'?)");
}

TEST(DidYouMean, ThreeOrMoreEquallyNearSayNothing) {
    EXPECT_EQ(did_you_mean("ab", {"ax", "ay", "az"}), "");
}

// A word one edit past the limit is not near, even when it is the nearest:
// "cone" is two edits from "cube", and four letters allow one.
TEST(DidYouMean, NothingPastTheLimit) {
    EXPECT_EQ(did_you_mean("cone", {"plane", "cube", "sphere"}), "");
    EXPECT_EQ(did_you_mean("flor", {"floor", "ball"}), " (did you mean 'floor'?)");
    EXPECT_EQ(did_you_mean("materail", {"material", "name", "type"}), " (did you mean 'material'?)");
}
