// Stage 3, the poser: frame i sampled on its own is animate()'s frame i, and
// what it builds (lion's head, hands, cloth) follows the rig's dimensions.

#include "poser.h"
#include "cloth.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "lane_timeline.h"
#include "liondance/animator/animator.h"
#include "motion_checks.h"
#include "rig.h"
#include "test_scenes.h"
#include "timeline.h"

namespace liondance {
namespace {

using namespace liondance::test;

struct AnimatorPoserLane : LaneTimeline {};

void expectSameFrame(const MotionFrame& a, const MotionFrame& b, int i) {
  EXPECT_EQ(a.time, b.time) << i;
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(a.head.joints[j], b.head.joints[j]) << "frame " << i << " head joint " << kJointNames[j];
    EXPECT_EQ(a.tail.joints[j], b.tail.joints[j]) << "frame " << i << " tail joint " << kJointNames[j];
  }
  EXPECT_EQ(a.head.contact_left, b.head.contact_left) << i;
  EXPECT_EQ(a.head.contact_right, b.head.contact_right) << i;
  EXPECT_EQ(a.tail.contact_left, b.tail.contact_left) << i;
  EXPECT_EQ(a.tail.contact_right, b.tail.contact_right) << i;
  EXPECT_EQ(a.lion_head.position, b.lion_head.position) << i;
  EXPECT_EQ(a.lion_head.rotation, b.lion_head.rotation) << i;
  EXPECT_EQ(a.body, b.body) << i;
}

TEST_F(AnimatorPoserLane, SampledFrameIsAnimatesFrameExactly) {
  const Motion motion = animate(scene, plan, settings);
  ASSERT_EQ(motion.frames.size(), static_cast<std::size_t>(timeline.frame_count));
  // In any order: a frame depends on nothing but the rig, the timeline and i.
  for (int i = timeline.frame_count - 1; i >= 0; --i)
    expectSameFrame(sampleFrame(rig, timeline, i), motion.frames[static_cast<std::size_t>(i)], i);
}

TEST_F(AnimatorPoserLane, FrameTimeIsIOverFps) {
  for (int i : {0, 1, 17, timeline.frame_count - 1})
    EXPECT_EQ(sampleFrame(rig, timeline, i).time, i / settings.fps);
}

TEST_F(AnimatorPoserLane, PlantedFeetFollowTheTimeline) {
  for (int i = 0; i < timeline.frame_count; i += 7) {
    const MotionFrame f = sampleFrame(rig, timeline, i);
    for (int dancer = 0; dancer < 2; ++dancer) {
      const DancerDrive d = driveAtFrame(timeline, dancer, i);
      const DancerPose& pose = dancerOf(f, dancer);
      EXPECT_EQ(pose.joints[kPelvis], d.pelvis);
      for (int side = 0; side < 2; ++side) {
        EXPECT_EQ(contactOf(pose, side), d.feet[side].pole);
        // The rig's legs reach every planted foot: the ankle is where the timeline puts it.
        if (d.feet[side].pole != kNoPole) {
          EXPECT_LT(glm::length(pose.joints[ankleOf(side)] - d.feet[side].ankle), 1e-9) << i;
        }
      }
    }
  }
}

TEST_F(AnimatorPoserLane, LionHeadIsHeldAboveAndAheadOfTheChest) {
  // In the start hold the head does not bob: it sits exactly above_chest
  // over the chest, ahead_of_chest in front of it.
  const MotionFrame f = sampleFrame(rig, timeline, 0);
  const glm::dvec3 offset = f.lion_head.position - f.head.joints[kChest];
  EXPECT_NEAR(offset.z, rig.lion_head.above_chest, 1e-12);
  EXPECT_NEAR(std::hypot(offset.x, offset.y), rig.lion_head.ahead_of_chest, 1e-12);
  EXPECT_NEAR(glm::length(f.lion_head.rotation), 1.0, 1e-12);
  // Both hands on its sides, grip_half_width to either side.
  const double across = glm::length(f.head.joints[kLeftHand] - f.head.joints[kRightHand]);
  EXPECT_NEAR(across, 2 * rig.lion_head.grip_half_width, 1e-6);
}

TEST_F(AnimatorPoserLane, TailHandsHoldTheWaistWithinComfortableReach) {
  const double reach = rig.body.comfortable_reach * (rig.tail.upper_arm_length + rig.tail.forearm_length);
  for (int i = 0; i < timeline.frame_count; ++i) {
    EXPECT_LE(tailReachNeeded(rig, timeline, i), reach) << i;
    const MotionFrame f = sampleFrame(rig, timeline, i);
    const auto grips = waistGrips(f.head, rig.dancer);
    EXPECT_LT(glm::length(f.tail.joints[kLeftHand] - grips[0]), 1e-6) << i;
    EXPECT_LT(glm::length(f.tail.joints[kRightHand] - grips[1]), 1e-6) << i;
  }
}

TEST_F(AnimatorPoserLane, ClothRunsFromTheLionHeadToTheTail) {
  const MotionFrame f = sampleFrame(rig, timeline, 0);
  ASSERT_EQ(f.body.size(), static_cast<std::size_t>(settings.body_points));
  const ClothDimensions& c = rig.cloth;
  const glm::dvec3 first =
      f.lion_head.position + f.lion_head.rotation * glm::dvec3(0.0, -c.head_back_behind, c.head_back_above);
  EXPECT_LT(glm::length(f.body.front() - first), 1e-12);
  // The tail: tail_behind behind the tail dancer's pelvis, tail_above over it.
  const glm::dvec3 tail = f.body.back() - f.tail.joints[kPelvis];
  EXPECT_NEAR(tail.z, c.tail_above, 1e-12);
  EXPECT_NEAR(std::hypot(tail.x, tail.y), c.tail_behind, 1e-12);
  // More points, same ends; no sag puts the points on the anchors' line.
  const std::vector<glm::dvec3> many = clothPoints(rig, f, 0.0, 33, 0.0);
  ASSERT_EQ(many.size(), 33u);
  EXPECT_LT(glm::length(many.front() - first), 1e-12);
  const std::vector<glm::dvec3> sagging = clothPoints(rig, f, 0.0, 33, 0.5);
  for (std::size_t i = 1; i + 1 < many.size(); ++i) EXPECT_LE(sagging[i].z, many[i].z + 1e-12) << i;
  double most = 0.0;
  for (std::size_t i = 0; i < many.size(); ++i) most = std::max(most, many[i].z - sagging[i].z);
  EXPECT_GT(most, 0.05);
}

TEST_F(AnimatorPoserLane, LongerTailArmsLeanLess) {
  // The poser uses the rig it is given: where the fitted tail dancer bends
  // past its natural lean to hold the waist, longer arms need less of it.
  const auto leanOf = [](const DancerPose& p) {
    return std::acos(glm::normalize(p.joints[kChest] - p.joints[kSpine]).z);
  };
  int deepest = 0;
  double deepest_lean = 0.0;
  for (int i = 0; i < timeline.frame_count; ++i) {
    const double lean = leanOf(sampleFrame(rig, timeline, i).tail);
    if (lean > deepest_lean) {
      deepest_lean = lean;
      deepest = i;
    }
  }
  const double natural = (rig.body.tail_lean_deg + rig.body.tail_crouch_lean_deg) * 3.14159265358979 / 180.0;
  ASSERT_GT(deepest_lean, natural);
  Rig longer = rig;
  longer.tail.upper_arm_length *= 1.5;
  longer.tail.forearm_length *= 1.5;
  const MotionFrame a = sampleFrame(rig, timeline, deepest), b = sampleFrame(longer, timeline, deepest);
  EXPECT_LT(leanOf(b.tail), leanOf(a.tail) - 0.1);
  EXPECT_EQ(a.head.joints[kHeadJoint], b.head.joints[kHeadJoint]);  // the head dancer is unchanged
}

}  // namespace
}  // namespace liondance
