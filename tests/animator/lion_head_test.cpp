// The lion's head (lion_head.h): it looks where the head dancer's hips will
// face head_lead s later, sways, nods after a landing and bobs with the steps;
// it is held ahead of and above the chest, the hands on either side of it.

#include "lion_head.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "liondance/animator/animator.h"
#include "rig.h"
#include "test_scenes.h"
#include "timeline.h"

namespace liondance {
namespace {

using namespace liondance::test;

constexpr double kPi = 3.14159265358979323846;

/// Yaw of a direction in the ground plane: 0 faces +y, counter-clockwise positive.
double yawOf(const glm::dvec3& v) { return std::atan2(-v.x, v.y); }
double wrapped(double a) { return std::remainder(a, 2 * kPi); }

struct LionHeadLane : ::testing::Test {
  Scene scene = laneScene();
  Plan plan = lanePlan(scene);
  AnimationSettings settings = still();
  Rig rig = buildRig(scene, plan, settings);
  Timeline timeline = buildTimeline(rig, scene, plan, settings);

  static AnimationSettings still() {
    AnimationSettings a;
    a.lion_head_sway_deg = 0.0;  // no working sway: the look alone
    return a;
  }
  HeadWork workAt(double t) const {
    const Segment& seg = timeline.segmentAtTime(t);
    return headWork(rig, timeline, seg, t, driveAt(timeline, 0, t));
  }
};

TEST_F(LionHeadLane, LooksWhereTheHipsWillFaceHeadLeadLater) {
  for (int i = 0; i < timeline.frame_count; i += 3) {
    const double t = i / timeline.fps;
    const Segment& seg = timeline.segmentAtTime(t);
    if (seg.kind == SegmentKind::kJump) continue;  // a landing nods the head: pitch
    const HeadWork w = workAt(t);
    const glm::dvec3 forward = w.rotation * glm::dvec3(0.0, 1.0, 0.0);
    EXPECT_NEAR(forward.z, 0.0, 1e-12) << t;
    const double look = driveAt(timeline, 0, t + settings.head_lead).yaw;
    EXPECT_NEAR(wrapped(yawOf(forward) - look), 0.0, 1e-9) << t;
    // The upper body turns head_torso_turn of the way from the hips to the look.
    const double hips = driveAt(timeline, 0, t).yaw;
    EXPECT_NEAR(wrapped(w.torso_yaw - hips - rig.body.head_torso_turn * wrapped(look - hips)), 0.0, 1e-9)
        << t;
  }
}

TEST_F(LionHeadLane, TheTorsoLeansMoreInACrouch) {
  for (int i = 0; i < timeline.frame_count; ++i) {
    const double t = i / timeline.fps;
    const DancerDrive head = driveAt(timeline, 0, t);
    const HeadWork w = workAt(t);
    EXPECT_NEAR(w.lean, (rig.body.head_lean_deg + rig.body.head_crouch_lean_deg * head.crouch) * kPi / 180.0,
                1e-12);
  }
}

TEST_F(LionHeadLane, NodsDownAfterALandingOnly) {
  double deepest = 0.0;
  for (const Segment& seg : timeline.segments) {
    if (seg.kind != SegmentKind::kJump || !seg.jump[0].jumps) continue;
    const double land = seg.start + seg.jump[0].delay + settings.jump_crouch_duration +
                        settings.jump_push_duration + seg.flight;
    const double before = land - 0.05,
                 after = land + 0.5 * (settings.jump_landing_duration + settings.jump_recovery_duration);
    EXPECT_NEAR((workAt(before).rotation * glm::dvec3(0, 1, 0)).z, 0.0, 1e-12);
    const double pitch = std::asin((workAt(after).rotation * glm::dvec3(0, 1, 0)).z);
    deepest = std::min(deepest, pitch);
  }
  // Half-way through the landing and recovery the nod is at its full depth.
  EXPECT_NEAR(deepest, -settings.lion_head_nod_deg * kPi / 180.0, 1e-9);
}

TEST_F(LionHeadLane, IsHeldAheadOfAndAboveTheChestBobbingWithTheSteps) {
  const glm::dvec3 chest(0.5, 1.0, 2.0);
  double most_bob = 0.0;
  for (const Segment& seg : timeline.segments) {
    if (seg.frame_count == 0) continue;
    for (int k = 0; k <= 8; ++k) {
      const double t = seg.start + seg.duration * k / 8.0;
      const HeadWork w = workAt(t);
      const LionHeadPose pose = poseLionHead(rig, timeline, seg, t, w, chest);
      const glm::dvec3 off = pose.position - chest;
      EXPECT_EQ(pose.rotation, w.rotation);
      EXPECT_NEAR(std::hypot(off.x, off.y), rig.lion_head.ahead_of_chest, 1e-12);
      EXPECT_NEAR(wrapped(yawOf(off) - w.torso_yaw), 0.0, 1e-9);
      const double bob = off.z - rig.lion_head.above_chest;
      EXPECT_LE(std::abs(bob), settings.lion_head_bob + 1e-12);
      if (seg.kind != SegmentKind::kWalkPhase || k == 0 || k == 8) {
        EXPECT_NEAR(bob, 0.0, 1e-12) << t;
      }
      most_bob = std::max(most_bob, std::abs(bob));
    }
  }
  EXPECT_GT(most_bob, 0.5 * settings.lion_head_bob);
}

TEST_F(LionHeadLane, TheHandsGripEitherSideBehindAndBelowTheHead) {
  LionHeadPose pose;
  pose.position = {1.0, 2.0, 3.0};
  const LionHeadDimensions& d = rig.lion_head;
  const glm::dvec3 left = lionHeadGrip(rig, pose, 0), right = lionHeadGrip(rig, pose, 1);
  EXPECT_LT(glm::length(left - glm::dvec3(1.0 - d.grip_half_width, 2.0 - d.grip_behind, 3.0 - d.grip_below)),
            1e-12);
  EXPECT_LT(glm::length(right - glm::dvec3(1.0 + d.grip_half_width, 2.0 - d.grip_behind, 3.0 - d.grip_below)),
            1e-12);
  // Turned with the head, a quarter turn counter-clockwise: (x, y, z) -> (−y, x, z) of the head's frame.
  pose.rotation = glm::angleAxis(kPi / 2, glm::dvec3(0, 0, 1));
  const glm::dvec3 l = lionHeadGrip(rig, pose, 0) - pose.position;
  EXPECT_NEAR(l.x, d.grip_behind, 1e-12);
  EXPECT_NEAR(l.y, -d.grip_half_width, 1e-12);
  EXPECT_NEAR(glm::length(lionHeadGrip(rig, pose, 0) - lionHeadGrip(rig, pose, 1)), 2 * d.grip_half_width,
              1e-12);
}

TEST(LionHead, SwaysByAtMostTheSwayAngle) {
  const Scene scene = laneScene();
  const Plan plan = lanePlan(scene);
  AnimationSettings swaying, still;
  still.lion_head_sway_deg = 0.0;
  const Rig rig = buildRig(scene, plan, swaying);
  const Timeline a = buildTimeline(rig, scene, plan, swaying), b = buildTimeline(rig, scene, plan, still);
  double most = 0.0;
  for (int i = 0; i < a.frame_count; ++i) {
    const double t = i / a.fps;
    const HeadWork wa = headWork(rig, a, a.segmentAtTime(t), t, driveAt(a, 0, t));
    const HeadWork wb = headWork(rig, b, b.segmentAtTime(t), t, driveAt(b, 0, t));
    const double angle = 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(wa.rotation, wb.rotation))));
    most = std::max(most, angle);
  }
  EXPECT_GT(most, 0.5 * swaying.lion_head_sway_deg * kPi / 180.0);
  EXPECT_LT(most, 1.2 * swaying.lion_head_sway_deg * kPi / 180.0);
}

}  // namespace
}  // namespace liondance
