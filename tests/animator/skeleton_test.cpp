// The dancers' proportions (skeleton.h): the scene's arm length, shoulder
// height and width, everything else scaled with R, the legs as given; and
// the tail dancer's grips on the head dancer's waist, across his hips.

#include "skeleton.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace liondance {
namespace {

TEST(Skeleton, TheDefaultDancerHasTheDefaultProportions) {
  const DancerLimits d;
  ASSERT_EQ(d.leg_length, kReferenceLegLength);
  const SkeletonDimensions s = skeletonFor(d, 0.475, 0.475), ref;
  EXPECT_NEAR(s.hip_half_width, ref.hip_half_width, 1e-15);
  EXPECT_NEAR(s.spine_length, ref.spine_length, 1e-15);
  EXPECT_NEAR(s.chest_length, ref.chest_length, 1e-15);
  EXPECT_NEAR(s.neck_length, ref.neck_length, 1e-15);
  EXPECT_NEAR(s.head_length, ref.head_length, 1e-15);
  EXPECT_NEAR(s.shoulder_half_width, ref.shoulder_half_width, 1e-15);
  EXPECT_NEAR(s.shoulder_rise, ref.shoulder_rise, 1e-15);
  EXPECT_NEAR(s.upper_arm_length, ref.upper_arm_length, 1e-15);
  EXPECT_NEAR(s.forearm_length, ref.forearm_length, 1e-15);
  EXPECT_NEAR(s.toe_forward, ref.toe_forward, 1e-15);
  EXPECT_NEAR(s.toe_drop, ref.toe_drop, 1e-15);
  // The defaults agree with the planner's: the arm and the torso to the shoulders.
  EXPECT_NEAR(ref.upper_arm_length + ref.forearm_length, d.arm_length, 1e-15);
  EXPECT_NEAR(ref.spine_length + ref.chest_length + ref.shoulder_rise, d.shoulder_height, 1e-15);
  EXPECT_NEAR(2 * ref.shoulder_half_width, d.shoulder_width, 1e-15);
}

TEST(Skeleton, ASceneDancerKeepsItsReachLengthsAndScalesTheRest) {
  DancerLimits d;
  d.leg_length = 2 * kReferenceLegLength;
  d.arm_length = 1.0;
  d.shoulder_height = 0.6;
  d.shoulder_width = 0.5;
  const SkeletonDimensions s = skeletonFor(d, 0.8, 0.9), ref;
  // R doubled: the lengths that are not the planner's double.
  EXPECT_NEAR(s.hip_half_width, 2 * ref.hip_half_width, 1e-15);
  EXPECT_NEAR(s.neck_length, 2 * ref.neck_length, 1e-15);
  EXPECT_NEAR(s.head_length, 2 * ref.head_length, 1e-15);
  EXPECT_NEAR(s.toe_forward, 2 * ref.toe_forward, 1e-15);
  EXPECT_NEAR(s.toe_drop, 2 * ref.toe_drop, 1e-15);
  // The arm is the scene's, split in the defaults' ratio 31 : 36.
  EXPECT_NEAR(s.upper_arm_length + s.forearm_length, 1.0, 1e-15);
  EXPECT_NEAR(s.upper_arm_length / s.forearm_length, 31.0 / 36.0, 1e-12);
  // Pelvis to shoulders is the scene's shoulder_height, in the ratio 20 : 22 : 6.
  EXPECT_NEAR(s.spine_length + s.chest_length + s.shoulder_rise, 0.6, 1e-15);
  EXPECT_NEAR(s.spine_length, 0.6 * 20.0 / 48.0, 1e-15);
  EXPECT_NEAR(s.chest_length, 0.6 * 22.0 / 48.0, 1e-15);
  EXPECT_NEAR(s.shoulder_half_width, 0.25, 1e-15);
  // The legs as given.
  EXPECT_EQ(s.thigh_length, 0.8);
  EXPECT_EQ(s.shin_length, 0.9);
}

TEST(Skeleton, WaistGripsAreBehindAndAboveThePelvisAcrossTheHips) {
  const DancerLimits d;
  DancerPose head;
  head.joints[kPelvis] = {2.0, 1.0, 1.5};
  // Hips across x: the left at −x, so the dancer faces +y (SPEC §2's rule for feet).
  head.joints[kLeftHip] = {1.88, 1.0, 1.45};
  head.joints[kRightHip] = {2.12, 1.0, 1.45};
  const auto g = waistGrips(head, d);
  EXPECT_NEAR(g[0].x, 2.0 - d.waist_grip_width / 2, 1e-15);
  EXPECT_NEAR(g[1].x, 2.0 + d.waist_grip_width / 2, 1e-15);
  for (const auto& p : g) {
    EXPECT_NEAR(p.y, 1.0 - d.waist_grip_behind, 1e-15);
    EXPECT_NEAR(p.z, 1.5 + d.waist_grip_height, 1e-15);
  }
  // Turned to face −x: the left hip at −y.
  head.joints[kLeftHip] = {2.0, 0.88, 1.5};
  head.joints[kRightHip] = {2.0, 1.12, 1.5};  // a = (0, −0.24): faces (−1, 0)
  const auto t = waistGrips(head, d);
  EXPECT_NEAR(t[0].x, 2.0 + d.waist_grip_behind, 1e-15);
  EXPECT_NEAR(t[0].y, 1.0 - d.waist_grip_width / 2, 1e-15);
  EXPECT_NEAR(glm::length(t[0] - t[1]), d.waist_grip_width, 1e-15);
}

}  // namespace
}  // namespace liondance
