#include "liondance/base/json.h"

#include <gtest/gtest.h>

#include <fstream>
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

TEST(JsonFields, OverflowingNumberNamesItsFieldLineAndColumn) {
  EXPECT_EQ(errorOf([] { parseJsonText("{\"x\": 1e999}", "n.json"); }),
            "n.json: /x: the number 1e999 at line 1, column 7 is too large for a double (beyond +-1.8e308)");
  // Nested in objects and arrays, on a later line, negative.
  EXPECT_EQ(errorOf([] {
              parseJsonText("{\"a\": [1, {\"b\": 2}],\n \"p\": [{\"q\": [0, {}, -2e400]}]}", "n.json");
            }),
            "n.json: /p/0/q/2: the number -2e400 at line 2, column 22 is too large for a double (beyond "
            "+-1.8e308)");
  // At the top level: no field.
  EXPECT_EQ(errorOf([] { parseJsonText("  1E+309", "n.json"); }),
            "n.json: the number 1E+309 at line 1, column 3 is too large for a double (beyond +-1.8e308)");
  // A key with "/" and "~" is escaped in the pointer (RFC 6901).
  EXPECT_EQ(errorOf([] { parseJsonText("{\"a/b~\": 9e9999}", "n.json"); }),
            "n.json: /a~1b~0: the number 9e9999 at line 1, column 10 is too large for a double (beyond "
            "+-1.8e308)");
  // Underflow is not an error: it is zero.
  EXPECT_EQ(parseJsonText("{\"x\": 1e-999}", "n.json")["x"].get<double>(), 0.0);
}

TEST(JsonFields, TheParsedDocumentIsNlohmannsOwn) {
  const std::string text =
      R"({"a": [1, -2, 3.5, "s", true, null, {"b": []}], "c": {"d": {}}, "e": 18446744073709551615})";
  EXPECT_EQ(parseJsonText(text, "t.json"), nlohmann::json::parse(text));
}

TEST(JsonFields, AnEmptyTextIsNamedSo) {
  EXPECT_EQ(errorOf([] { parseJsonText("", "e.json"); }), "e.json: is empty");
  EXPECT_EQ(errorOf([] { parseJsonText(" \n\t\r\n", "e.json"); }),
            "e.json: holds only white space, no JSON value");
}

TEST(JsonFields, TextThatIsNotUtf8NamesTheByte) {
  // Latin-1 "e acute" (0xe9) where UTF-8 needs two bytes.
  EXPECT_EQ(errorOf([] { parseJsonText("{\"name\":\n \"caf\xe9\"}", "l.json"); }),
            "l.json: is not UTF-8 at byte 14 (line 2, column 6: 0xe9)");
  // Outside strings too.
  EXPECT_EQ(errorOf([] { parseJsonText("\x80{}", "l.json"); }),
            "l.json: is not UTF-8 at byte 0 (line 1, column 1: 0x80)");
  // A UTF-16 file says so.
  EXPECT_EQ(
      errorOf([] { parseJsonText(std::string("\xff\xfe{\0}\0", 6), "w.json"); }),
      "w.json: is not UTF-8 at byte 0 (line 1, column 1: 0xff); it starts with a UTF-16 byte order mark: "
      "save it as UTF-8");
  // Overlong forms, surrogates, past U+10FFFF and cut-off sequences are not UTF-8.
  for (const char* bad : {"\"\xc0\xaf\"", "\"\xe0\x80\xaf\"", "\"\xed\xa0\x80\"", "\"\xf4\x90\x80\x80\"",
                          "\"\xe2\x82\"", "\"\xf0\x9f\x98"})
    EXPECT_NE(errorOf([&] { parseJsonText(bad, "b.json"); }).find("b.json: is not UTF-8 at byte 1 "),
              std::string::npos)
        << bad;
  // Two, three and four byte sequences and a UTF-8 byte order mark are.
  EXPECT_EQ(
      parseJsonText("\xef\xbb\xbf\"\xc3\xa9\xe2\x82\xac\xf0\x9f\xa6\x81\"", "u.json").get<std::string>(),
      "\xc3\xa9\xe2\x82\xac\xf0\x9f\xa6\x81");
}

TEST(JsonFiles, ADirectoryAMissingFileAndAnEmptyFileAreNamedSo) {
  const std::string dir = ::testing::TempDir();
  EXPECT_EQ(errorOf([&] { readJsonFile(dir); }), dir + ": is a directory, not a file");
  EXPECT_EQ(errorOf([&] { readJsonFile(dir + "/no-such.json"); }),
            dir + "/no-such.json: cannot open the file for reading: No such file or directory");
  const std::string empty = dir + "/empty.json";
  { std::ofstream touch(empty); }
  EXPECT_EQ(errorOf([&] { readJsonFile(empty); }), empty + ": is empty");
  const std::string good = dir + "/good.json";
  { std::ofstream(good) << "{\"a\": 1}\n"; }
  EXPECT_EQ(readJsonFile(good)["a"], 1);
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
