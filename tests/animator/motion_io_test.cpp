#include "liondance/animator/motion_io.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "liondance/base/version.h"

#include "liondance/animator/animator.h"
#include "liondance/base/format_version.h"
#include "liondance/base/input_error.h"
#include "test_scenes.h"

namespace liondance {
namespace {

Motion smallMotion() {
  const Scene scene = test::laneScene();
  return animate(scene, test::lanePlan(scene), AnimationSettings{});
}

/// The document as the one writer writes it, parsed.
nlohmann::json documentOf(const Motion& m) { return nlohmann::json::parse(motionToText(m)); }

std::string errorOf(const nlohmann::json& doc) {
  try {
    motionFromJson(doc, "m.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MotionIoValidity, RejectsWrongFormatJointsAndCounts) {
  const nlohmann::json good = documentOf(smallMotion());
  EXPECT_EQ(errorOf(good), "");
  nlohmann::json j = good;
  j["format"] = "liondance-motion/2";
  EXPECT_NE(errorOf(j).find("m.json: /format"), std::string::npos);
  j = good;
  j["joints"][3] = "nek";
  EXPECT_NE(errorOf(j).find("/joints/3"), std::string::npos);
  j = good;
  j["frame_count"] = 3;
  EXPECT_NE(errorOf(j).find("/frame_count"), std::string::npos);
  j = good;
  j["frames"][2]["head"]["joints"][4][1] = nullptr;  // how a NaN would come out
  EXPECT_NE(errorOf(j).find("/frames/2/head/joints/4/1"), std::string::npos);
  j = good;
  j["frames"][0]["tail"]["contact"]["left"] = -2;
  EXPECT_NE(errorOf(j).find("/frames/0/tail/contact/left"), std::string::npos);
  j = good;
  j["frames"][1].erase("lion_head");
  EXPECT_EQ(errorOf(j), "m.json: /frames/1: missing required key \"lion_head\"");
  j = good;
  j["bones"][2] = {"neck", "chest"};
  EXPECT_NE(errorOf(j).find("m.json: /bones/2: must be [\"chest\",\"neck\"]"), std::string::npos);
  j = good;
  j["events"][0]["type"] = "hop";
  EXPECT_NE(errorOf(j).find("m.json: /events/0/type: must be one of"), std::string::npos);
  j = good;
  j["frames"][4]["lion_head"]["rotation"] = {0.0, 0.0, 1.0};
  EXPECT_EQ(errorOf(j), "m.json: /frames/4/lion_head/rotation: must be a quaternion [x, y, z, w]");
  j = good;
  j["frames"][4]["lion_head"]["position"][2] = "up";
  EXPECT_NE(errorOf(j).find("m.json: /frames/4/lion_head/position/2: must be a number"), std::string::npos);
  j = good;
  j["frames"][3]["body"][8] = {1.0, 2.0};
  EXPECT_EQ(errorOf(j), "m.json: /frames/3/body/8: must be an array of 3 numbers [x, y, z]");
}

TEST(MotionIoValidity, RejectsUnknownKeysAtEveryLevelSuggestingTheNearest) {
  const nlohmann::json good = documentOf(smallMotion());
  struct Case {
    nlohmann::json::json_pointer parent;
    const char* key;
    const char* expected;
  };
  const Case cases[] = {
      {nlohmann::json::json_pointer(""), "frame_cont",
       "m.json: /frame_cont: unknown key \"frame_cont\"; did you mean \"frame_count\"?"},
      {nlohmann::json::json_pointer("/events/1"), "phse",
       "m.json: /events/1/phse: unknown key \"phse\"; did you mean \"phase\"?"},
      {nlohmann::json::json_pointer("/frames/5"), "tme",
       "m.json: /frames/5/tme: unknown key \"tme\"; did you mean \"time\"?"},
      {nlohmann::json::json_pointer("/frames/2/head"), "joint",
       "m.json: /frames/2/head/joint: unknown key \"joint\"; did you mean \"joints\"?"},
      {nlohmann::json::json_pointer("/frames/0/tail/contact"), "lefft",
       "m.json: /frames/0/tail/contact/lefft: unknown key \"lefft\"; did you mean \"left\"?"},
      {nlohmann::json::json_pointer("/frames/7/lion_head"), "positon",
       "m.json: /frames/7/lion_head/positon: unknown key \"positon\"; did you mean \"position\"?"},
      // Nothing close: no suggestion.
      {nlohmann::json::json_pointer("/frames/1"), "colour",
       "m.json: /frames/1/colour: unknown key \"colour\""},
  };
  for (const Case& c : cases) {
    nlohmann::json j = good;
    j[c.parent][c.key] = 1;
    EXPECT_EQ(errorOf(j), c.expected) << c.parent.to_string() << "/" << c.key;
  }
}

TEST(MotionIoValidity, RefusesANewerVersionNamingBoth) {
  nlohmann::json j = documentOf(smallMotion());
  j["format"] = "liondance-motion/1.4";
  EXPECT_EQ(errorOf(j),
            "m.json: /format: version 1.4 is newer than this program reads (1.3): upgrade liondance to read "
            "\"liondance-motion/1.4\"");
  j["format"] = "liondance-motion/2";
  EXPECT_EQ(errorOf(j),
            "m.json: /format: version 2.0 is newer than this program reads (1.3): upgrade liondance to read "
            "\"liondance-motion/2\"");
  j["format"] = "liondance-plan/1";
  EXPECT_NE(errorOf(j).find("m.json: /format: must be \"liondance-motion/1.3\""), std::string::npos);
  j.erase("format");
  EXPECT_EQ(errorOf(j), "m.json: missing required key \"format\"");
}

TEST(MotionIo, ReadsVersionOneZeroWrittenEitherWayWithItsOwnKeys) {
  const Motion m = smallMotion();
  nlohmann::json j = documentOf(m);
  j.erase("program");
  j.erase("overrides");
  for (auto& f : j["frames"]) {
    f["lion_head"].erase("jaw");
    f["lion_head"].erase("eyelids");
  }
  for (const char* format : {"liondance-motion/1", "liondance-motion/1.0"}) {
    j["format"] = format;
    EXPECT_EQ(errorOf(j), "") << format;
    EXPECT_EQ(motionFromJson(j, "m.json").frames.size(), m.frames.size()) << format;
  }
  j["overrides"] = nlohmann::json::array();  // a 1.1 key in a 1.0 file
  EXPECT_NE(errorOf(j).find("m.json: /overrides: unknown key"), std::string::npos) << errorOf(j);
}

TEST(MotionIo, VersionOneOneReadsWithTheExpressionAtRest) {
  Motion m = smallMotion();
  m.frames[1].lion_head.jaw = 0.5;
  nlohmann::json j = documentOf(m);
  EXPECT_EQ(j["frames"][1]["lion_head"]["jaw"], 0.5);
  j["format"] = "liondance-motion/1.1";
  for (auto& f : j["frames"]) {
    f["lion_head"].erase("jaw");
    f["lion_head"].erase("eyelids");
  }
  const Motion old = motionFromJson(j, "m.json");
  EXPECT_EQ(old.frames[1].lion_head.jaw, 0.0);
  EXPECT_EQ(old.frames[1].lion_head.eyelids, 0.0);
  j["frames"][1]["lion_head"]["jaw"] = 0.5;  // a 1.2 key in a 1.1 file
  EXPECT_NE(errorOf(j).find("m.json: /frames/1/lion_head/jaw: unknown key"), std::string::npos) << errorOf(j);
  j = documentOf(m);
  j["frames"][1]["lion_head"]["jaw"] = 1.5;
  EXPECT_NE(errorOf(j).find("/frames/1/lion_head/jaw"), std::string::npos) << errorOf(j);
  j["frames"][1]["lion_head"].erase("jaw");
  EXPECT_NE(errorOf(j).find("missing required key \"jaw\""), std::string::npos) << errorOf(j);
}

TEST(MotionIo, VersionOneOneRecordsTheProgramAndTheOverrides) {
  Motion m = smallMotion();
  m.overrides = {"/animation/fps=24"};
  const nlohmann::json j = documentOf(m);
  EXPECT_EQ(j["program"], std::string("liondance ") + kVersion);
  EXPECT_EQ(j["overrides"], nlohmann::json({"/animation/fps=24"}));
  const Motion back = motionFromJson(j, "m.json");
  EXPECT_EQ(back.overrides, m.overrides);
  EXPECT_EQ(back.program, std::string("liondance ") + kVersion);
}

TEST(MotionIo, WritesTheFormatWithTheVersioningRule) {
  const std::string text = motionToText(smallMotion());
  EXPECT_EQ(text.rfind("{\n  \"format\": \"" + formatString("motion", kMotionFormat12) + "\",\n", 0), 0u);
  EXPECT_EQ(formatString("motion", kMotionFormat12), "liondance-motion/1.2");
}

TEST(MotionIo, DocumentFollowsTheContract) {
  const Motion m = smallMotion();
  const nlohmann::json j = documentOf(m);
  EXPECT_EQ(j["format"], "liondance-motion/1.2");
  EXPECT_EQ(j["scene"], "test_lane");
  EXPECT_EQ(j["fps"], 30.0);
  EXPECT_EQ(j["frame_count"], m.frames.size());
  ASSERT_EQ(j["joints"].size(), static_cast<std::size_t>(kJointCount));
  EXPECT_EQ(j["joints"][0], "pelvis");
  EXPECT_EQ(j["joints"][18], "r_toe");
  const nlohmann::json& f = j["frames"][0];
  EXPECT_EQ(f["time"], 0.0);
  EXPECT_EQ(f["head"]["joints"].size(), static_cast<std::size_t>(kJointCount));
  EXPECT_TRUE(f["head"]["contact"]["left"].is_number_integer());
  EXPECT_EQ(f["lion_head"]["rotation"].size(), 4u);
  EXPECT_EQ(f["body"].size(), 9u);
  bool some_null = false;
  for (const auto& frame : j["frames"]) some_null = some_null || frame["head"]["contact"]["left"].is_null();
  EXPECT_TRUE(some_null);  // a foot in the air has contact null
  EXPECT_EQ(j["events"][0], nlohmann::json({{"frame", 0}, {"move", -1}, {"type", "hold"}, {"phase", 0}}));
}

TEST(MotionIo, RoundTripsWithinWritingPrecision) {
  const Motion m = smallMotion();
  const Motion back = motionFromJson(nlohmann::json::parse(motionToText(m)), "m.json");
  ASSERT_EQ(back.frames.size(), m.frames.size());
  EXPECT_EQ(back.events.size(), m.events.size());
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    for (int j = 0; j < kJointCount; ++j)
      EXPECT_LT(glm::length(back.frames[i].tail.joints[j] - m.frames[i].tail.joints[j]), 1e-5);
    EXPECT_EQ(back.frames[i].head.contact_left, m.frames[i].head.contact_left);
    EXPECT_NEAR(back.frames[i].lion_head.rotation.w, m.frames[i].lion_head.rotation.w, 1e-6);
  }
  // Written once more, the rounded motion gives the same text.
  EXPECT_EQ(motionToText(back), motionToText(m));
}

TEST(MotionIo, FileRoundTripIsByteIdentical) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("liondance_motion_io_round_trip_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  saveMotion(a, smallMotion());
  saveMotion(b, loadMotion(a));
  const auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
  };
  EXPECT_FALSE(bytes(a).empty());
  EXPECT_EQ(bytes(a), bytes(b));
  std::filesystem::remove_all(dir);
}

TEST(MotionIo, SaveWritesTheWholeFileAtomically) {
  const Motion m = smallMotion();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("liondance_motion_io_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "motion.json").string();
  saveMotion(path, m);
  const Motion back = loadMotion(path);
  EXPECT_EQ(back.frames.size(), m.frames.size());
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename(), "motion.json");  // no temporary left behind
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace liondance
