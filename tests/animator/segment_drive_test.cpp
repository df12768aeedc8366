// Sampling one segment (segment_drive.h): feet in the SPEC's order, planted
// ankles over the pole tops, the swing's arc, and a jump that crouches, flies
// a parabola under gravity alone and lands at rest on the next configuration.

#include "segment_drive.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "lane_timeline.h"
#include "liondance/animator/animator.h"
#include "rig.h"
#include "test_scenes.h"
#include "timeline.h"

namespace liondance {
namespace {

using namespace liondance::test;

struct SegmentDriveLane : LaneTimeline {
  const Segment& first(SegmentKind kind) const {
    for (const Segment& s : timeline.segments)
      if (s.kind == kind && s.frame_count > 0) return s;
    ADD_FAILURE() << "no segment of that kind";
    return timeline.segments.front();
  }
};

TEST(SegmentDrive, FeetFollowTheSpecsOrder) {
  EXPECT_EQ(footOf(0, 0), kHeadLeft);
  EXPECT_EQ(footOf(0, 1), kHeadRight);
  EXPECT_EQ(footOf(1, 0), kTailLeft);
  EXPECT_EQ(footOf(1, 1), kTailRight);
}

TEST(SegmentDrive, SwingLiftIsZeroAtBothEndsAndOneMidway) {
  EXPECT_NEAR(swingLift(0.0), 0.0, 1e-15);
  EXPECT_NEAR(swingLift(1.0), 0.0, 1e-15);
  EXPECT_NEAR(swingLift(0.5), 1.0, 1e-15);
  EXPECT_NEAR(swingLift(-0.5), 0.0, 1e-15);  // clamped outside the swing
  EXPECT_NEAR(swingLift(1.5), 0.0, 1e-15);
  for (int i = 1; i < 100; ++i) {
    const double u = i / 100.0;
    EXPECT_GT(swingLift(u), 0.0);
    EXPECT_LE(swingLift(u), 1.0);
    EXPECT_NEAR(swingLift(u), swingLift(1.0 - u), 1e-12);
  }
}

TEST_F(SegmentDriveLane, PlantedAnklesSitAnkleHeightOverThePoleTops) {
  ASSERT_EQ(timeline.planted_ankles.size(), scene.poles.size());
  for (std::size_t i = 0; i < scene.poles.size(); ++i) {
    const glm::dvec3& a = ankleOn(timeline, static_cast<PoleIndex>(i));
    EXPECT_EQ(a.x, scene.poles[i].x);
    EXPECT_EQ(a.y, scene.poles[i].y);
    EXPECT_NEAR(a.z, scene.poles[i].height + settings.ankle_height, 1e-12);
  }
}

TEST_F(SegmentDriveLane, RestStandsOnTheConfiguration) {
  const Configuration q = plan.configurations.front();
  Rest rest;
  rest.pelvis = {1.0, 2.0, 3.0};
  rest.yaw = 0.4;
  const double yaw[4] = {0.1, 0.2, 0.3, 0.4};
  for (int dancer = 0; dancer < 2; ++dancer) {
    const DancerDrive d = restDrive(timeline, dancer, q, rest, yaw);
    EXPECT_EQ(d.pelvis, rest.pelvis);
    EXPECT_EQ(d.yaw, 0.4);
    EXPECT_EQ(d.crouch, 0.0);
    for (int side = 0; side < 2; ++side) {
      const int foot = footOf(dancer, side);
      EXPECT_EQ(d.feet[side].pole, q[foot]);
      EXPECT_EQ(d.feet[side].ankle, ankleOn(timeline, q[foot]));
      EXPECT_EQ(d.feet[side].yaw, yaw[foot]);
    }
  }
}

TEST_F(SegmentDriveLane, ASwingingFootLeavesItsPoleArcsToTheApexAndLandsOnTheNext) {
  int swings = 0;
  for (const Segment& seg : timeline.segments) {
    if (seg.kind != SegmentKind::kWalkPhase) continue;
    for (int foot = 0; foot < 4; ++foot) {
      if (seg.from[foot] == seg.to[foot]) continue;
      ++swings;
      const FootDrive lift = swingFoot(timeline, seg, foot, 0.0), land = swingFoot(timeline, seg, foot, 1.0);
      EXPECT_LT(glm::length(lift.ankle - ankleOn(timeline, seg.from[foot])), 1e-12);
      EXPECT_LT(glm::length(land.ankle - ankleOn(timeline, seg.to[foot])), 1e-12);
      EXPECT_NEAR(swingFoot(timeline, seg, foot, 0.5).ankle.z, seg.swing_apex[foot], 1e-12);
      EXPECT_EQ(swingFoot(timeline, seg, foot, 0.5).pole, kNoPole);
      EXPECT_NEAR(lift.yaw, seg.foot_yaw_from[foot], 1e-12);
      EXPECT_NEAR(std::remainder(land.yaw - seg.foot_yaw_to[foot], 2 * M_PI), 0.0, 1e-12);
      // Above both pole tops' ankles all the way (the apex is above them).
      const double low = std::min(ankleOn(timeline, seg.from[foot]).z, ankleOn(timeline, seg.to[foot]).z);
      for (int i = 1; i < 20; ++i) EXPECT_GT(swingFoot(timeline, seg, foot, i / 20.0).ankle.z, low) << i;
    }
  }
  EXPECT_GE(swings, 8);
}

TEST_F(SegmentDriveLane, AJumpFliesAParabolaUnderGravity) {
  const Segment& seg = first(SegmentKind::kJump);
  ASSERT_TRUE(seg.jump[0].jumps);
  const DancerJump& j = seg.jump[0];
  EXPECT_DOUBLE_EQ(jumpTotal(settings, seg), settings.jump_crouch_duration + settings.jump_push_duration +
                                                 seg.flight + settings.jump_landing_duration +
                                                 settings.jump_recovery_duration);
  // Before the crouch: at rest on `from`.
  const DancerDrive before = jumpDrive(timeline, seg, 0, 0.0);
  EXPECT_EQ(before.pelvis, seg.rest_from[0].pelvis);
  EXPECT_EQ(before.feet[0].pole, seg.from[kHeadLeft]);
  // In flight: off the poles, the pelvis's second difference is −g dt².
  const double takeoff = j.delay + settings.jump_crouch_duration + settings.jump_push_duration;
  const double dt = seg.flight / 10.0;
  for (int i = 1; i + 1 < 10; ++i) {
    const double t = takeoff + i * dt;
    const glm::dvec3 a = jumpDrive(timeline, seg, 0, t - dt).pelvis,
                     b = jumpDrive(timeline, seg, 0, t).pelvis,
                     c = jumpDrive(timeline, seg, 0, t + dt).pelvis;
    const glm::dvec3 second = a - 2.0 * b + c;
    EXPECT_NEAR(second.x, 0.0, 1e-9) << i;
    EXPECT_NEAR(second.y, 0.0, 1e-9) << i;
    EXPECT_NEAR(second.z, -settings.gravity * dt * dt, 1e-9) << i;
    EXPECT_EQ(jumpDrive(timeline, seg, 0, t).feet[0].pole, kNoPole) << i;
  }
  EXPECT_LT(glm::length(jumpDrive(timeline, seg, 0, takeoff + 1e-9).pelvis - j.takeoff), 1e-6);
  // After the recovery: at rest on `to`, standing.
  const DancerDrive after = jumpDrive(timeline, seg, 0, j.delay + jumpTotal(settings, seg) + 1e-9);
  EXPECT_LT(glm::length(after.pelvis - seg.rest_to[0].pelvis), 1e-6);
  EXPECT_NEAR(after.crouch, 0.0, 1e-6);
  EXPECT_EQ(after.feet[1].pole, seg.to[kHeadRight]);
  // Continuous throughout: no step faster than 10 m/s.
  const double step = 1.0 / 600.0;
  for (double t = 0.0; t + step <= seg.duration; t += step) {
    const double moved =
        glm::length(jumpDrive(timeline, seg, 0, t + step).pelvis - jumpDrive(timeline, seg, 0, t).pelvis);
    EXPECT_LT(moved, 10.0 * step) << t;
  }
  // The deepest crouch is lower than standing.
  const DancerDrive crouched = jumpDrive(timeline, seg, 0, j.delay + settings.jump_crouch_duration - 1e-9);
  EXPECT_NEAR(crouched.crouch, 1.0, 1e-6);
  EXPECT_LT(crouched.pelvis.z, seg.rest_from[0].pelvis.z);
}

TEST_F(SegmentDriveLane, SegmentDriveHoldsItsEndsOutsideTheSegment) {
  for (const Segment& seg : timeline.segments) {
    if (seg.frame_count == 0) continue;
    for (int dancer = 0; dancer < 2; ++dancer) {
      EXPECT_EQ(segmentDrive(timeline, seg, dancer, seg.start - 1.0).pelvis,
                segmentDrive(timeline, seg, dancer, seg.start).pelvis);
      EXPECT_EQ(segmentDrive(timeline, seg, dancer, seg.start + seg.duration + 1.0).pelvis,
                segmentDrive(timeline, seg, dancer, seg.start + seg.duration).pelvis);
    }
  }
}

}  // namespace
}  // namespace liondance
