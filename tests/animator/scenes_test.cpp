// Believability, as numbers, over every scene in scenes/ that has a path.

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>

#include <gtest/gtest.h>

#include <unistd.h>

#include "../shipped_scenes.h"
#include "liondance/animator/animator.h"
#include "liondance/animator/motion_io.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "motion_checks.h"

namespace liondance {
namespace {

using namespace liondance::test;

std::vector<std::string> sceneFiles() { return test::shippedSceneFiles(LIONDANCE_SCENES_DIR); }

struct Animated {
  Scene scene;
  Plan plan;
  AnimationSettings settings;
  Motion motion;
};

/// Each scene is planned and animated once for all the checks.
const Animated& animated(const std::string& file) {
  static std::map<std::string, std::unique_ptr<Animated>> cache;
  auto& slot = cache[file];
  if (!slot) {
    slot = std::make_unique<Animated>();
    slot->scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/" + file);
    slot->plan = planScene(slot->scene);
    slot->settings = parseAnimationSettings(slot->scene);
    if (slot->plan.status == SearchStatus::kFound)
      slot->motion = animate(slot->scene, slot->plan, slot->settings);
  }
  return *slot;
}

class EveryScene : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    a_ = &animated(GetParam());
    if (a_->plan.status != SearchStatus::kFound) GTEST_SKIP() << GetParam() << " has no path";
  }
  const Animated* a_ = nullptr;
};

TEST_P(EveryScene, PlantedFeetMoveLessThanATenthOfAMillimetre) {
  EXPECT_LT(plantedFootDrift(a_->motion), 1e-4);
}
TEST_P(EveryScene, LandingsWithinACentimetreOfThePoleTopCentre) {
  EXPECT_LT(landingError(a_->scene, a_->motion, a_->settings.ankle_height), 0.01);
}
TEST_P(EveryScene, BonesKeepTheirLengthWithinAMillimetre) { EXPECT_LT(boneLengthChange(a_->motion), 1e-3); }
TEST_P(EveryScene, NoJointFasterThan8MetresPerSecond) { EXPECT_LE(fastestJoint(a_->motion), 8.0); }
TEST_P(EveryScene, TailHandsWithin5CentimetresOfTheHeadWaist) {
  EXPECT_LE(handsFromWaist(a_->scene, a_->motion), 0.05);
}
TEST_P(EveryScene, EveryArmTheDancersArmLengthWithinAMillimetre) {
  EXPECT_LE(armLengthError(a_->scene, a_->motion), 1e-3);
}
TEST_P(EveryScene, FacingDifferenceWithinTheLimit) {
  EXPECT_LE(largestFacingDifferenceDeg(a_->scene, a_->plan), a_->scene.dancer.max_facing_difference_deg);
  EXPECT_LE(framesFacingDifferenceDeg(a_->motion), a_->scene.dancer.max_facing_difference_deg + 1e-6);
}
TEST_P(EveryScene, NoFootBelowAPoleTopOrInsideAPole) {
  EXPECT_LE(footBelowPoleTop(a_->scene, a_->motion), 1e-9);
}
TEST_P(EveryScene, RestPelvisMatchesEquation410WithinAMillimetre) {
  EXPECT_LT(restPelvisError(a_->scene, a_->motion), 1e-3);
}
TEST_P(EveryScene, EveryNumberIsFinite) { EXPECT_TRUE(allFinite(a_->motion)); }
TEST_P(EveryScene, EveryMoveIsPlayed) {
  int moves_seen = 0;
  for (const MotionEvent& e : a_->motion.events) moves_seen = std::max(moves_seen, e.move + 1);
  EXPECT_EQ(moves_seen, static_cast<int>(a_->plan.moves.size()));
  EXPECT_EQ(a_->motion.frames.front().head.contact_left, a_->plan.configurations.front()[kHeadLeft]);
  EXPECT_EQ(a_->motion.frames.back().tail.contact_right, a_->plan.configurations.back()[kTailRight]);
}
TEST_P(EveryScene, SameInputGivesAByteIdenticalFile) {
  const Motion again = animate(a_->scene, a_->plan, a_->settings);
  // This process's own folder: two test runs at once (a CI job beside a
  // developer's) must not write each other's files.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("liondance_rerun_" + std::to_string(::getpid()) + "_" + GetParam());
  std::filesystem::create_directories(dir);
  saveMotion((dir / "a.json").string(), a_->motion);
  saveMotion((dir / "b.json").string(), again);
  EXPECT_EQ(std::filesystem::file_size(dir / "a.json"), std::filesystem::file_size(dir / "b.json"));
  EXPECT_EQ(motionToText(again), motionToText(a_->motion));
  std::filesystem::remove_all(dir);
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param.substr(0, info.param.size() - 5);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, EveryScene, ::testing::ValuesIn(sceneFiles()), testName);

}  // namespace
}  // namespace liondance
