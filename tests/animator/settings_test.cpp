#include <gtest/gtest.h>

#include "liondance/animator/animator.h"
#include "liondance/base/input_error.h"

namespace liondance {
namespace {

Scene sceneWith(const nlohmann::json& animation) {
  Scene s;
  s.file = "scenes/x.json";
  s.animation = animation;
  return s;
}

std::string errorOf(const nlohmann::json& animation) {
  try {
    parseAnimationSettings(sceneWith(animation));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AnimationSettingsValidity, UnknownKeyNamesFileAndField) {
  const std::string e = errorOf({{"fsp", 24}});
  EXPECT_NE(e.find("scenes/x.json"), std::string::npos) << e;
  EXPECT_NE(e.find("/animation/fsp"), std::string::npos) << e;
}

TEST(AnimationSettingsValidity, OutOfRange) {
  EXPECT_NE(errorOf({{"fps", 0}}).find("/animation/fps"), std::string::npos);
  EXPECT_NE(errorOf({{"fps", 1000}}).find("/animation/fps"), std::string::npos);
  EXPECT_NE(errorOf({{"gravity", -9.81}}).find("/animation/gravity"), std::string::npos);
  EXPECT_NE(errorOf({{"walk_phase_duration", "slow"}}).find("/animation/walk_phase_duration"),
            std::string::npos);
  EXPECT_NE(errorOf({{"body_points", 2}}).find("/animation/body_points"), std::string::npos);
  EXPECT_NE(errorOf(nlohmann::json::array()).find("/animation"), std::string::npos);
}

TEST(AnimationSettingsValidity, LegsMustReachR) {
  // R is 0.95 m by default.
  const std::string e = errorOf({{"thigh_length", 0.4}, {"shin_length", 0.4}});
  EXPECT_NE(e.find("/animation/thigh_length"), std::string::npos) << e;
  EXPECT_NE(e.find("leg_length"), std::string::npos) << e;
  EXPECT_EQ(errorOf({{"thigh_length", 0.5}, {"shin_length", 0.45}}), "");
}

TEST(AnimationSettings, DefaultsWhenAbsent) {
  const AnimationSettings s = parseAnimationSettings(sceneWith(nlohmann::json::object()));
  EXPECT_EQ(s.fps, 30.0);
  EXPECT_EQ(s.hold_start, AnimationSettings{}.hold_start);
  // Thigh and shin are left automatic: animate() fits them to the plan.
  EXPECT_EQ(s.thigh_length, 0.0);
  EXPECT_EQ(s.shin_length, 0.0);
}

TEST(AnimationSettings, ReadsEveryField) {
  const AnimationSettings s = parseAnimationSettings(
      sceneWith({{"fps", 60}, {"gravity", 5.0}, {"tail_delay", 0.1}, {"body_points", 12}}));
  EXPECT_EQ(s.fps, 60.0);
  EXPECT_EQ(s.gravity, 5.0);
  EXPECT_EQ(s.tail_delay, 0.1);
  EXPECT_EQ(s.body_points, 12);
}

TEST(AnimationSettings, PrintedSettingsParseToTheSame) {
  const AnimationSettings s = parseAnimationSettings(sceneWith({{"fps", 48}, {"swing_clearance", 0.2}}));
  const nlohmann::json printed = animationSettingsToJson(s);
  EXPECT_EQ(printed["fps"], 48.0);
  EXPECT_EQ(printed["thigh_length"], 0.0);
  EXPECT_EQ(animationSettingsToJson(parseAnimationSettings(sceneWith(printed))), printed);
}

}  // namespace
}  // namespace liondance
