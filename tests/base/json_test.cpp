#include "liondance/base/json.h"

#include <gtest/gtest.h>

#include <limits>

namespace liondance {
namespace {

// Runs `body` and returns the InputError's message ("" when none was thrown).
template <typename F>
std::string errorOf(F&& body) {
  try {
    body();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonFields, NotAnObjectIsRejected) {
  const auto j = nlohmann::json::parse("[1, 2]");
  EXPECT_EQ(errorOf([&] { ObjectReader r(j, "f.json", "/dancer"); }),
            "f.json: /dancer: must be a JSON object (got [1,2])");
}

TEST(JsonFields, MalformedJsonNamesLineAndColumn) {
  const std::string message = errorOf([] { parseJsonText("{\n  \"a\": 1,\n  oops\n}", "bad.json"); });
  EXPECT_NE(message.find("bad.json: malformed JSON at line 3"), std::string::npos) << message;
}

TEST(JsonFields, NanLiteralIsExplained) {
  const std::string message = errorOf([] { parseJsonText("{\"x\": NaN}", "n.json"); });
  EXPECT_NE(message.find("NaN and Infinity are not JSON numbers"), std::string::npos) << message;
}

TEST(JsonFields, OverflowingNumberIsNotFinite) {
  EXPECT_EQ(
      errorOf([] { parseJsonText("{\"x\": 1e999}", "n.json"); }),
      "n.json: a number is not finite: [json.exception.out_of_range.406] number overflow parsing '1e999'");
}

TEST(JsonFields, InfinityBuiltInCodeIsNotFinite) {
  nlohmann::json j = {{"x", std::numeric_limits<double>::infinity()}};
  ObjectReader r(j, "n.json", "");
  EXPECT_EQ(errorOf([&] { r.number("x", 0.0); }), "n.json: /x: must be a finite number (got null)");
}

TEST(JsonFields, WrongTypeNamesTheField) {
  const auto j = nlohmann::json::parse(R"({"leg_length": "long"})");
  ObjectReader r(j, "s.json", "/dancer");
  EXPECT_EQ(errorOf([&] { r.positive("leg_length", 1.0); }),
            "s.json: /dancer/leg_length: must be a number (got \"long\")");
}

TEST(JsonFields, UnknownKeySuggestsTheNearest) {
  const auto j = nlohmann::json::parse(R"({"leg_lenght": 1.0})");
  ObjectReader r(j, "s.json", "/dancer");
  r.number("leg_length", 1.0);
  r.number("foot_spacing", 1.0);
  EXPECT_EQ(errorOf([&] { r.finish(); }),
            "s.json: /dancer/leg_lenght: unknown key \"leg_lenght\"; did you mean \"leg_length\"?");
}

TEST(JsonFields, UnknownKeyFarFromAnyGetsNoSuggestion) {
  const auto j = nlohmann::json::parse(R"({"zzzzzz": 1})");
  ObjectReader r(j, "s.json", "");
  r.number("leg_length", 1.0);
  EXPECT_EQ(errorOf([&] { r.finish(); }), "s.json: /zzzzzz: unknown key \"zzzzzz\"");
}

TEST(JsonFields, RangeMinAboveMax) {
  const auto j = nlohmann::json::parse(R"({"foot_spacing": [1.0, 0.3]})");
  ObjectReader r(j, "s.json", "/dancer");
  EXPECT_EQ(errorOf([&] {
              r.range("foot_spacing", {0, 1});
            }),
            "s.json: /dancer/foot_spacing: min must not exceed max (got [1, 0.3])");
}

TEST(JsonFields, IntegerBoundsAndFractions) {
  const auto j = nlohmann::json::parse(R"({"a": 2.5, "b": 0})");
  ObjectReader r(j, "s.json", "");
  EXPECT_NE(errorOf([&] { r.integer("a", 1, 1, 10); }).find("must be an integer"), std::string::npos);
  EXPECT_NE(errorOf([&] { r.integer("b", 1, 1, 10); }).find("must be in [1, 10]"), std::string::npos);
}

TEST(JsonFields, DefaultsWhenAbsent) {
  const auto j = nlohmann::json::parse("{}");
  ObjectReader r(j, "s.json", "");
  EXPECT_EQ(r.number("a", 3.5), 3.5);
  EXPECT_EQ(r.string("b", "x"), "x");
  EXPECT_TRUE(r.boolean("c", true));
  EXPECT_NO_THROW(r.finish());
}

TEST(JsonFields, PointerEscaping) {
  EXPECT_EQ(childPointer("/a", "b/c~d"), "/a/b~1c~0d");
  EXPECT_EQ(childPointer("/poles", std::size_t{3}), "/poles/3");
}

}  // namespace
}  // namespace liondance
