// The cloth body's control points (cloth.h): `points` of them, evenly by
// length along the anchors' line from the back of the lion's head to the
// tail, each span sagging by `sag` per metre of its own length.

#include "cloth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "lane_timeline.h"
#include "liondance/animator/animator.h"
#include "poser.h"
#include "rig.h"
#include "test_scenes.h"
#include "timeline.h"

namespace liondance {
namespace {

using namespace liondance::test;

struct ClothLane : LaneTimeline {
  std::vector<int> frames() const {
    return {0, timeline.frame_count / 3, timeline.frame_count / 2, timeline.frame_count - 1};
  }
};

TEST_F(ClothLane, RunsFromBehindTheLionHeadToBehindTheTailDancer) {
  for (const int i : frames()) {
    const MotionFrame f = sampleFrame(rig, timeline, i);
    for (const double yaw : {0.0, 0.7, -2.0}) {
      const std::vector<glm::dvec3> p = clothPoints(rig, f, yaw, 17, 0.0);
      ASSERT_EQ(p.size(), 17u);
      const glm::dvec3 head_back =
          f.lion_head.position +
          f.lion_head.rotation * glm::dvec3(0.0, -rig.cloth.head_back_behind, rig.cloth.head_back_above);
      EXPECT_LT(glm::length(p.front() - head_back), 1e-12) << i;
      // tail_behind behind the tail pelvis along the upper body's facing (yaw 0 faces +y), tail_above up.
      const glm::dvec3 tail =
          f.tail.joints[kPelvis] + glm::dvec3(std::sin(yaw) * rig.cloth.tail_behind,
                                              -std::cos(yaw) * rig.cloth.tail_behind, rig.cloth.tail_above);
      EXPECT_LT(glm::length(p.back() - tail), 1e-12) << i << " yaw " << yaw;
    }
  }
}

TEST_F(ClothLane, PointsAreEvenByLengthAlongTheLine) {
  const MotionFrame f = sampleFrame(rig, timeline, timeline.frame_count / 2);
  const int n = 41;
  const std::vector<glm::dvec3> p = clothPoints(rig, f, 0.0, n, 0.0);
  // With no sag the points lie on the anchors' polyline, one step of its
  // length apart: a chord is the step on a straight span and shorter only
  // where it cuts one of the four inner corners.
  double chords = 0.0, longest = 0.0;
  for (int i = 1; i < n; ++i) {
    const double c = glm::length(p[static_cast<std::size_t>(i)] - p[static_cast<std::size_t>(i - 1)]);
    chords += c;
    longest = std::max(longest, c);
  }
  int at_step = 0;
  for (int i = 1; i < n; ++i)
    if (std::abs(glm::length(p[static_cast<std::size_t>(i)] - p[static_cast<std::size_t>(i - 1)]) - longest) <
        1e-9)
      ++at_step;
  EXPECT_GE(at_step, n - 1 - 4);
  EXPECT_LE(chords, longest * (n - 1) + 1e-9);
  EXPECT_GT(chords, 0.9 * longest * (n - 1));
  // Two points give the ends only.
  const std::vector<glm::dvec3> two = clothPoints(rig, f, 0.0, 2, 0.3);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_LT(glm::length(two[0] - p.front()), 1e-12);
  EXPECT_LT(glm::length(two[1] - p.back()), 1e-12);
}

TEST_F(ClothLane, SagOnlyLowersEachPointWithinItsSpan) {
  const MotionFrame f = sampleFrame(rig, timeline, timeline.frame_count / 3);
  const int n = 41;
  const std::vector<glm::dvec3> straight = clothPoints(rig, f, 0.3, n, 0.0);
  const std::vector<glm::dvec3> a = clothPoints(rig, f, 0.3, n, 0.2), b = clothPoints(rig, f, 0.3, n, 0.4);
  double total = 0.0;
  for (int i = 1; i < n; ++i)
    total += glm::length(straight[static_cast<std::size_t>(i)] - straight[static_cast<std::size_t>(i - 1)]);
  double deepest = 0.0;
  for (std::size_t i = 0; i < straight.size(); ++i) {
    EXPECT_EQ(a[i].x, straight[i].x) << i;
    EXPECT_EQ(a[i].y, straight[i].y) << i;
    const double drop_a = straight[i].z - a[i].z, drop_b = straight[i].z - b[i].z;
    EXPECT_GE(drop_a, -1e-12) << i;
    EXPECT_NEAR(drop_b, 2.0 * drop_a, 1e-12) << i;  // linear in sag
    EXPECT_LE(drop_a, 0.2 * total) << i;            // no span is longer than the whole
    deepest = std::max(deepest, drop_a);
  }
  EXPECT_NEAR(straight.front().z, a.front().z, 1e-12);
  EXPECT_NEAR(straight.back().z, a.back().z, 1e-12);
  EXPECT_GT(deepest, 0.01);
}

}  // namespace
}  // namespace liondance
