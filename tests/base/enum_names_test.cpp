#include "liondance/base/enum_names.h"

#include <gtest/gtest.h>

#include "liondance/base/json.h"

namespace liondance {
namespace {

enum class Fruit { kApple, kPear, kPlum };
const std::array<EnumName<Fruit>, 3> kFruitNames{{{Fruit::kApple, "apple"}, {Fruit::kPear, "pear"}, {Fruit::kPlum, "plum"}}};

TEST(EnumNames, NamesAndParsesEveryValue) {
  for (const auto& entry : kFruitNames) {
    EXPECT_STREQ(nameOf(kFruitNames, entry.value), entry.name);
    EXPECT_EQ(parseName(kFruitNames, entry.name, "f", "/p"), entry.value);
  }
}

TEST(EnumNames, AnUnknownWordListsTheChoices) {
  try {
    parseName(kFruitNames, "fig", "f.json", "/fruit");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.json: /fruit: must be one of \"apple\", \"pear\", \"plum\" (got \"fig\")");
  }
}

TEST(EnumNames, TheObjectReaderUsesTheSameTable) {
  const nlohmann::json doc = {{"fruit", "pear"}, {"other", "kiwi"}};
  ObjectReader r(doc, "f.json", "");
  EXPECT_EQ(r.name("fruit", Fruit::kApple, kFruitNames), Fruit::kPear);
  EXPECT_EQ(r.name("absent", Fruit::kPlum, kFruitNames), Fruit::kPlum);
  try {
    r.name("other", Fruit::kApple, kFruitNames);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.json: /other: must be one of \"apple\", \"pear\", \"plum\" (got \"kiwi\")");
  }
}

}  // namespace
}  // namespace liondance
