#include "liondance/animator/motion_io.h"

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "liondance/animator/animator.h"
#include "liondance/base/input_error.h"
#include "test_scenes.h"

namespace liondance {
namespace {

Motion smallMotion() {
  const Scene scene = test::laneScene();
  return animate(scene, test::lanePlan(scene), AnimationSettings{});
}

std::string errorOf(const nlohmann::json& doc) {
  try {
    motionFromJson(doc, "m.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MotionIoValidity, RejectsWrongFormatJointsAndCounts) {
  const nlohmann::json good = motionToJson(smallMotion());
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
  EXPECT_NE(errorOf(j).find("/frames/1/lion_head"), std::string::npos);
}

TEST(MotionIo, DocumentFollowsTheContract) {
  const Motion m = smallMotion();
  const nlohmann::json j = motionToJson(m);
  EXPECT_EQ(j["format"], "liondance-motion/1");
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

TEST(MotionIo, SaveWritesTheWholeFileAtomically) {
  const Motion m = smallMotion();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "liondance_motion_io_test";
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
