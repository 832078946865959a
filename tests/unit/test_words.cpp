// core/words.h and core/strutil.h: words that parse and print, and the string helpers.
#include "texkit/core/error.h"
#include "texkit/core/strutil.h"
#include "texkit/core/words.h"

#include <gtest/gtest.h>

using namespace texkit;

namespace {

enum class Fruit { Apple, Pear, Fig };
constexpr Word<Fruit> kFruitWords[] = {{Fruit::Apple, "apple"}, {Fruit::Pear, "pear"}, {Fruit::Fig, "fig"}};

}  // namespace

TEST(Words, ParseAndPrintThroughOneTable) {
    EXPECT_EQ(parse_word(kFruitWords, "pear", "--fruit"), Fruit::Pear);
    EXPECT_STREQ(word_of(kFruitWords, Fruit::Fig), "fig");
    EXPECT_EQ(words_of(kFruitWords), (std::vector<std::string>{"apple", "pear", "fig"}));
    EXPECT_EQ(word_list(kFruitWords), "apple, pear, fig");
    try {
        parse_word(kFruitWords, "Pear", "--fruit");  // words are exact
        ADD_FAILURE() << "'Pear' was taken";
    } catch (const UsageError& e) {
        EXPECT_EQ(e.subject(), "--fruit");
        EXPECT_EQ(e.message(), "--fruit: unknown value 'Pear' (use apple, pear, fig)");
    }
}

TEST(Error, MessageNamesItsSubject) {
    EXPECT_EQ(Error("in.png", "is empty").message(), "in.png: is empty");
    EXPECT_EQ(Error("", "no subject").message(), "no subject");
    const UsageError u("-o", "no output named");
    const Error& as_error = u;  // a usage error is an Error (exit 2 rather than 1)
    EXPECT_EQ(as_error.subject(), "-o");
}

TEST(StrUtil, PrefixesCaseAndFirstLines) {
    EXPECT_TRUE(starts_with("--completion=bash", "--completion"));
    EXPECT_FALSE(starts_with("--comp", "--completion"));
    EXPECT_TRUE(iequals("PNG", "png"));
    EXPECT_FALSE(iequals("png", "pn"));
    EXPECT_TRUE(istarts_with("OpenEXR file", "openexr"));
    EXPECT_EQ(first_line("first\nsecond"), "first");
    EXPECT_EQ(first_line(""), "unknown error");
    EXPECT_EQ(shortest(0.1), "0.1");
    EXPECT_EQ(shortest(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(shortest(0.1f), "0.1");
}
