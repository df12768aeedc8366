#include "liondance/base/settings_table.h"

#include <gtest/gtest.h>

#include "liondance/base/input_error.h"

namespace liondance {
namespace {

enum class Colour { kRed, kBlue };
constexpr std::array<EnumName<Colour>, 2> kColourNames{{{Colour::kRed, "red"}, {Colour::kBlue, "blue"}}};

struct Toy {
  double speed = 1.5;
  double angle = 45.0;
  int count = 9;
  bool loud = false;
  Colour colour = Colour::kRed;
  double lo = 0.3, hi = 1.0;
  std::array<double, 2> weights{1.0, 2.0};
  glm::dvec3 at{0.0, 0.0, 1.0};
  glm::dvec3 tint{0.5, 0.5, 0.5};
};

SettingsTable<Toy> table(Wording wording) {
  return {"toy",
          wording,
          {
              number<&Toy::speed>("speed", "m/s", above(0.0), "how fast"),
              number<&Toy::angle>("angle", "degrees", inRange(1.0, 170.0, true, true), "how steep"),
              integer<&Toy::count>("count", "pixels", inRange(5, 64), "how many"),
              boolean<&Toy::loud>("loud", "", "whether it shouts"),
              choice<&Toy::colour, kColourNames>("colour", "which paint"),
              interval<&Toy::lo, &Toy::hi>("span", "m", atLeast(0.0), "from and to"),
              numbers<&Toy::weights>("weights", "", atLeast(0.0), "a_1, a_2", "0: automatic"),
              point<&Toy::at>("at", "m", "where").withDefault("above the {} origin"),
              colour<&Toy::tint>("tint", "its colour"),
          }};
}

std::string errorOf(const nlohmann::json& value, Wording wording = Wording::kWithValue) {
  try {
    ObjectReader r(value, "t.json", "/toy");
    Toy toy;
    readSettings(table(wording), r, toy);
    r.finish();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Validity first: each kind's message, in both wordings.
TEST(SettingsTableValidity, WithValueIsTheReadersWording) {
  EXPECT_EQ(errorOf({{"speed", 0}}), "t.json: /toy/speed: must be > 0 (got 0)");
  EXPECT_EQ(errorOf({{"angle", 170}}), "t.json: /toy/angle: must be in (1, 170) (got 170)");
  EXPECT_EQ(errorOf({{"count", 4}}), "t.json: /toy/count: must be in [5, 64] (got 4)");
  EXPECT_EQ(errorOf({{"loud", 1}}), "t.json: /toy/loud: must be true or false (got 1)");
  EXPECT_EQ(errorOf({{"colour", "green"}}),
            "t.json: /toy/colour: must be one of \"red\", \"blue\" (got \"green\")");
  EXPECT_EQ(errorOf({{"span", {2, 1}}}), "t.json: /toy/span: min must not exceed max (got [2, 1])");
  EXPECT_EQ(errorOf({{"weights", {1, -1}}}), "t.json: /toy/weights/1: must be >= 0 (0: automatic)");
  EXPECT_EQ(errorOf({{"tint", {1, -1, 0}}}),
            "t.json: /toy/tint: colour components must be >= 0 (linear RGB)");
  EXPECT_EQ(errorOf({{"sped", 1}}), "t.json: /toy/sped: unknown key \"sped\"; did you mean \"speed\"?");
}

TEST(SettingsTableValidity, WithUnitNamesTheUnit) {
  EXPECT_EQ(errorOf({{"speed", 0}}, Wording::kWithUnit), "t.json: /toy/speed: must be > 0");
  EXPECT_EQ(errorOf({{"angle", 1}}, Wording::kWithUnit), "t.json: /toy/angle: must be in (1, 170) degrees");
  EXPECT_EQ(errorOf({{"count", 65}}, Wording::kWithUnit), "t.json: /toy/count: must be 5..64 pixels");
}

TEST(SettingsTableValidity, FirstBadFieldInTableOrder) {
  EXPECT_EQ(errorOf({{"tint", {-1, 0, 0}}, {"speed", -1}}), "t.json: /toy/speed: must be > 0 (got -1)");
}

TEST(SettingsTable, ReadsAndWritesEveryField) {
  const nlohmann::json given = {{"speed", 2.0},          {"angle", 30.0},         {"count", 12},
                                {"loud", true},          {"colour", "blue"},      {"span", {0.1, 0.2}},
                                {"weights", {3.0, 4.0}}, {"at", {1.0, 2.0, 3.0}}, {"tint", {0.0, 1.0, 2.0}}};
  ObjectReader r(given, "t.json", "/toy");
  Toy toy;
  readSettings(table(Wording::kWithValue), r, toy);
  r.finish();
  EXPECT_EQ(toy.colour, Colour::kBlue);
  EXPECT_EQ(toy.hi, 0.2);
  nlohmann::json out;
  settingsToJson(table(Wording::kWithValue), toy, out);
  EXPECT_EQ(out, given);
}

TEST(SettingsTable, AbsentFieldsKeepTheirValue) {
  const nlohmann::json empty = nlohmann::json::object();
  ObjectReader r(empty, "t.json", "/toy");
  Toy toy;
  toy.speed = 3.0;
  readSettings(table(Wording::kWithValue), r, toy);
  EXPECT_EQ(toy.speed, 3.0);
  EXPECT_EQ(toy.count, 9);
}

TEST(SettingsTable, DocsFromTheDefaults) {
  const std::vector<SettingDoc> rows = describeSettings(table(Wording::kWithValue));
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows[0].name, "`toy.speed`");
  EXPECT_EQ(rows[0].range, "> 0");
  EXPECT_EQ(rows[0].default_value, "1.5");
  EXPECT_EQ(rows[1].range, "(1, 170)");
  EXPECT_EQ(rows[2].range, "integer [5, 64]");
  EXPECT_EQ(rows[4].range, "`red`, `blue`");
  EXPECT_EQ(rows[4].default_value, "`red`");
  EXPECT_EQ(rows[5].range, "[min, max], each >= 0");
  EXPECT_EQ(rows[6].default_value, "[1, 2]");
  EXPECT_EQ(rows[7].default_value, "above the [0, 0, 1] origin");
  EXPECT_EQ(settingsMarkdown({rows[0]}),
            "| field | unit | range | default | meaning |\n|---|---|---|---|---|\n"
            "| `toy.speed` | m/s | > 0 | 1.5 | how fast |\n");
}

}  // namespace
}  // namespace liondance
