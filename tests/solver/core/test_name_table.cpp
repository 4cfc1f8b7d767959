#include "shard/core/name_table.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace shard {
namespace {

enum class Colour { red, green, blue };
constexpr NameTable<Colour, 3> kColourNames{
    {{{Colour::red, "red"}, {Colour::green, "green"}, {Colour::blue, "blue"}}}};
static_assert(is_complete(kColourNames, 3));
static_assert(kColourNames.name(Colour::green) == "green");
static_assert(kColourNames.find("blue") == Colour::blue);

TEST(NameTable, NamesAndFindsEveryValue) {
  EXPECT_EQ(kColourNames.name(Colour::red), "red");
  EXPECT_EQ(kColourNames.find("green"), Colour::green);
  EXPECT_EQ(kColourNames.find("Green"), std::nullopt);  // names are case-sensitive
  ASSERT_EQ(kColourNames.names().size(), 3u);
  EXPECT_EQ(kColourNames.names()[2], "blue");
  EXPECT_EQ(kColourNames.list(), "'red', 'green' or 'blue'");
}

TEST(NameTable, ParseSuggestsTheNearestNameOrListsThemAll) {
  EXPECT_EQ(kColourNames.parse("blue", "colour"), Colour::blue);
  try {
    kColourNames.parse("gren", "colour");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown colour 'gren'; did you mean 'green'?");
  }
  try {
    kColourNames.parse("purple", "colour");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown colour 'purple'; known: 'red', 'green' or 'blue'");
  }
}

TEST(NameTable, IsCompleteRefusesAMissingValueOrATwiceUsedName) {
  constexpr NameTable<Colour, 2> missing{{{{Colour::red, "red"}, {Colour::blue, "blue"}}}};
  EXPECT_FALSE(is_complete(missing, 3));
  constexpr NameTable<Colour, 3> twice{
      {{{Colour::red, "red"}, {Colour::green, "red"}, {Colour::blue, "blue"}}}};
  EXPECT_FALSE(is_complete(twice, 3));
  constexpr NameTable<Colour, 3> repeated_value{
      {{{Colour::red, "red"}, {Colour::red, "green"}, {Colour::blue, "blue"}}}};
  EXPECT_FALSE(is_complete(repeated_value, 3));
}

}  // namespace
}  // namespace shard
