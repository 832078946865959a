// core/words.h: words that parse and print through one table.
#include "texkit/core/error.h"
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
