// Stage 1, the rig: proportions for R, automatic or given legs, and the tail
// dancer's arms fitted to the plan.

#include "rig.h"

#include <algorithm>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "liondance/animator/animator.h"
#include "liondance/base/input_error.h"
#include "motion_checks.h"
#include "rules.h"
#include "test_scenes.h"
#include "timeline.h"

namespace liondance {
namespace {

using namespace liondance::test;

Plan holdPlan(const Configuration& q) {
  Plan plan;
  plan.status = SearchStatus::kFound;
  plan.configurations = {q};
  return plan;
}

/// m: the longest hip-to-ankle distance of a planted foot in the motion.
double longestPlantedLeg(const Motion& m) {
  double longest = 0.0;
  for (const MotionFrame& f : m.frames)
    for (int d = 0; d < 2; ++d)
      for (int side = 0; side < 2; ++side) {
        const DancerPose& p = dancerOf(f, d);
        if (contactOf(p, side) == kNoPole) continue;
        const Joint hip = side == 0 ? kLeftHip : kRightHip;
        longest = std::max(longest, glm::length(p.joints[ankleOf(side)] - p.joints[hip]));
      }
  return longest;
}

// --- validity ------------------------------------------------------------------

TEST(AnimatorRigValidity, RejectsAPlanWithoutPath) {
  const Scene scene = laneScene();
  Plan plan;
  plan.status = SearchStatus::kNoPath;
  EXPECT_THROW(buildRig(scene, plan, AnimationSettings{}), InputError);
}

TEST(AnimatorRigValidity, UnfittedRigHasTheSettingsLegsAndEqualArms) {
  const Scene scene = laneScene();
  AnimationSettings s;
  s.thigh_length = 0.4;
  const Rig rig = unfittedRig(scene, s);
  EXPECT_EQ(rig.head.thigh_length, 0.4);
  EXPECT_EQ(rig.head.shin_length, 0.0);  // automatic: not known before the plan
  EXPECT_EQ(rig.tail.upper_arm_length, rig.head.upper_arm_length);
  EXPECT_EQ(rig.planted_reach, 0.0);
  EXPECT_DOUBLE_EQ(rig.tail.upper_arm_length + rig.tail.forearm_length, scene.dancer.arm_length);
}

// --- legs ----------------------------------------------------------------------

TEST(AnimatorRig, AutomaticLegsReachEveryPlantedFoot) {
  const Scene scene = laneScene();
  const Plan plan = lanePlan(scene);
  const AnimationSettings settings;
  const Rig rig = buildRig(scene, plan, settings);
  // The lane's left and right poles differ in height: the lower foot is
  // farther than R from the pelvis of eq. 4.10, so the legs grow past R.
  EXPECT_GT(rig.planted_reach, scene.dancer.leg_length);
  EXPECT_EQ(rig.head.thigh_length, rig.head.shin_length);
  EXPECT_DOUBLE_EQ(rig.head.thigh_length + rig.head.shin_length, rig.planted_reach + 1e-3);
  EXPECT_EQ(rig.tail.thigh_length, rig.head.thigh_length);
  EXPECT_EQ(rig.tail.shin_length, rig.head.shin_length);
  // Measured on the motion itself: every planted leg is within the chain,
  // and the longest is what the rig reports.
  const Motion motion = animate(scene, plan, settings);
  const double longest = longestPlantedLeg(motion);
  EXPECT_LE(longest, rig.head.thigh_length + rig.head.shin_length);
  EXPECT_NEAR(longest, rig.planted_reach, 1e-6);
}

TEST(AnimatorRig, AutomaticLegsAreAtLeastR) {
  // Standing on level poles only, nothing is farther than R.
  Scene scene = laneScene();
  for (Pole& p : scene.poles) p.height = 1.3;
  const Rig rig = buildRig(scene, holdPlan(rows(2, 0)), AnimationSettings{});
  EXPECT_LT(rig.planted_reach, scene.dancer.leg_length);
  EXPECT_DOUBLE_EQ(rig.head.thigh_length + rig.head.shin_length, scene.dancer.leg_length);
}

TEST(AnimatorRig, GivenLegsAreUsedAsTheyAre) {
  const Scene scene = laneScene();
  AnimationSettings s;
  s.thigh_length = 0.45;
  s.shin_length = 0.52;
  const Rig rig = buildRig(scene, lanePlan(scene), s);
  EXPECT_EQ(rig.head.thigh_length, 0.45);
  EXPECT_EQ(rig.head.shin_length, 0.52);
}

TEST(AnimatorRig, OneGivenLegPartLeavesTheRestToTheOther) {
  const Scene scene = laneScene();
  AnimationSettings s;
  s.thigh_length = 0.3;
  const Rig rig = buildRig(scene, lanePlan(scene), s);
  EXPECT_EQ(rig.head.thigh_length, 0.3);
  EXPECT_DOUBLE_EQ(rig.head.shin_length, rig.planted_reach + 1e-3 - 0.3);
  // Never shorter than a tenth of R.
  s.thigh_length = 5.0;
  EXPECT_DOUBLE_EQ(buildRig(scene, lanePlan(scene), s).head.shin_length, 0.1 * scene.dancer.leg_length);
}

// --- tail arms -------------------------------------------------------------------

TEST(AnimatorRig, TailArmsAreTheScenesArmLengthWhateverThePlan) {
  const Scene scene = laneScene();
  const AnimationSettings settings;
  // Pelvises 1 m apart: the arms reach the waist (rule 5 holds).
  const Rig near = buildRig(scene, holdPlan(rows(2, 0)), settings);
  EXPECT_DOUBLE_EQ(near.tail.upper_arm_length + near.tail.forearm_length, scene.dancer.arm_length);
  EXPECT_EQ(near.tail.upper_arm_length, near.head.upper_arm_length);
  EXPECT_LE(near.tail_reach_needed, scene.dancer.arm_length);
  // 1.5 m apart: rule 5 forbids the configuration, and a plan that holds it
  // anyway does not get longer arms: the reach it needs is measured, not met.
  const ConfigurationChecker checker(scene);
  EXPECT_EQ(checker.check(rows(3, 0)), Rule::kCoupling);
  const Rig far = buildRig(scene, holdPlan(rows(3, 0)), settings);
  EXPECT_EQ(far.tail.upper_arm_length, near.tail.upper_arm_length);
  EXPECT_EQ(far.tail.forearm_length, near.tail.forearm_length);
  EXPECT_GT(far.tail_reach_needed, scene.dancer.arm_length);
  EXPECT_LE(handsFromWaist(scene, animate(scene, holdPlan(rows(2, 0)), settings)), 1e-6);
  EXPECT_GT(handsFromWaist(scene, animate(scene, holdPlan(rows(3, 0)), settings)), 0.05);
}

TEST(AnimatorRig, ArmsAndTorsoAreTheScenesProportions) {
  Scene scene = laneScene();
  scene.dancer.arm_length = 0.8;
  scene.dancer.shoulder_height = 0.5;
  scene.dancer.shoulder_width = 0.4;
  const Rig rig = buildRig(scene, holdPlan(rows(2, 0)), AnimationSettings{});
  for (const SkeletonDimensions* d : {&rig.head, &rig.tail}) {
    EXPECT_DOUBLE_EQ(d->upper_arm_length + d->forearm_length, 0.8);
    EXPECT_NEAR(d->upper_arm_length / d->forearm_length, 0.31 / 0.36, 1e-12);
    EXPECT_DOUBLE_EQ(d->spine_length + d->chest_length + d->shoulder_rise, 0.5);
    EXPECT_DOUBLE_EQ(d->shoulder_half_width, 0.2);
  }
}

// --- scale ---------------------------------------------------------------------

TEST(AnimatorRig, EveryLengthScalesWithR) {
  Scene scene = laneScene();
  // As a scene file with only leg_length set parses: the proportions follow R.
  scene.dancer = DancerLimits::scaledDefaults(2 * kReferenceLegLength);
  const Rig rig = unfittedRig(scene, AnimationSettings{});
  const SkeletonDimensions skeleton;
  const LionHeadDimensions lion;
  const ClothDimensions cloth;
  EXPECT_DOUBLE_EQ(rig.scale, 2.0);
  EXPECT_DOUBLE_EQ(rig.head.spine_length, 2 * skeleton.spine_length);
  EXPECT_DOUBLE_EQ(rig.head.toe_forward, 2 * skeleton.toe_forward);
  EXPECT_DOUBLE_EQ(rig.head.upper_arm_length, 2 * skeleton.upper_arm_length);
  EXPECT_DOUBLE_EQ(rig.head.shoulder_half_width, 2 * skeleton.shoulder_half_width);
  EXPECT_DOUBLE_EQ(rig.lion_head.above_chest, 2 * lion.above_chest);
  EXPECT_DOUBLE_EQ(rig.lion_head.grip_half_width, 2 * lion.grip_half_width);
  EXPECT_DOUBLE_EQ(rig.cloth.tail_behind, 2 * cloth.tail_behind);
  EXPECT_DOUBLE_EQ(rig.cloth.head_back_behind, 2 * cloth.head_back_behind);
  // Postures are angles and ratios: they do not scale.
  EXPECT_EQ(rig.body.tail_lean_deg, BodyDimensions{}.tail_lean_deg);
}

TEST(AnimatorRig, FittingDoesNotChangeWhatTheTimelineUses) {
  // The timeline is built with the unfitted rig; its hips and feet must be
  // those of the fitted one.
  const Scene scene = laneScene();
  const Plan plan = lanePlan(scene);
  const AnimationSettings settings;
  const Rig unfitted = unfittedRig(scene, settings);
  const Rig fitted = buildRig(scene, plan, settings);
  EXPECT_EQ(unfitted.head.hip_half_width, fitted.head.hip_half_width);
  EXPECT_EQ(unfitted.head.toe_forward, fitted.head.toe_forward);
  EXPECT_EQ(unfitted.head.toe_drop, fitted.head.toe_drop);
}

}  // namespace
}  // namespace liondance
