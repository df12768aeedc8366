#include "liondance/animator/lion_parts.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace liondance {
namespace {

TEST(LionParts, PartsAreFoundByTheirNamePrefix) {
  EXPECT_EQ(lionHeadPart("lion_head.jaw"), LionHeadPart::kJaw);
  EXPECT_EQ(lionHeadPart("lion_head.jaw.tongue"), LionHeadPart::kJaw);
  EXPECT_EQ(lionHeadPart("lion_head.eyelid_left"), LionHeadPart::kEyelidLeft);
  EXPECT_EQ(lionHeadPart("lion_head.eyelid_right"), LionHeadPart::kEyelidRight);
  EXPECT_EQ(lionHeadPart("lion_head.eye_left"), LionHeadPart::kStill);
  EXPECT_EQ(lionHeadPart("x.lion_head.jaw"), LionHeadPart::kStill);
  EXPECT_EQ(lionHeadPart(""), LionHeadPart::kStill);
}

// Each part turns about +x through its pivot by its channel times its
// largest angle, the channel clamped to 0..1; a still part does not move.
TEST(LionParts, HingesTurnByTheClampedChannel) {
  EXPECT_DOUBLE_EQ(lionHeadHinge(LionHeadPart::kJaw, 0.5, 0.9).degrees, -0.5 * kLionJawOpenDeg);
  EXPECT_DOUBLE_EQ(lionHeadHinge(LionHeadPart::kJaw, 1.7, 0.0).degrees, -kLionJawOpenDeg);
  EXPECT_DOUBLE_EQ(lionHeadHinge(LionHeadPart::kEyelidLeft, 0.9, -3.0).degrees, 0.0);
  EXPECT_DOUBLE_EQ(lionHeadHinge(LionHeadPart::kEyelidRight, 0.0, 0.25).degrees, -0.25 * kLionEyelidShutDeg);
  EXPECT_EQ(lionHeadHinge(LionHeadPart::kEyelidRight, 0.0, 0.25).pivot, glm::dvec3(kLionEyeRight));
  const glm::dmat4 still = lionHeadPartTransform(LionHeadPart::kStill, 1.0, 1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_DOUBLE_EQ(still[c][r], c == r ? 1.0 : 0.0);
  // The pivot stays; a point 0.1 m ahead of the hinge goes down by 0.1 sin(35°).
  const glm::dmat4 jaw = lionHeadPartTransform(LionHeadPart::kJaw, 1.0, 0.0);
  const glm::dvec3 hinge(kLionJawHinge);
  EXPECT_LT(glm::length(glm::dvec3(jaw * glm::dvec4(hinge, 1.0)) - hinge), 1e-12);
  const glm::dvec3 ahead(jaw * glm::dvec4(hinge + glm::dvec3(0.0, 0.1, 0.0), 1.0));
  EXPECT_NEAR(ahead.z - hinge.z, -0.1 * std::sin(kLionJawOpenDeg * 3.14159265358979323846 / 180.0), 1e-12);
  EXPECT_NEAR(ahead.x, hinge.x, 1e-12);
}

TEST(LionParts, TheTorsoIsThickerThanTheLimbs) {
  EXPECT_EQ(dancerBoneRadius({kPelvis, kSpine}), kDancerTorsoRadius);
  EXPECT_EQ(dancerBoneRadius({kSpine, kChest}), kDancerTorsoRadius);
  EXPECT_EQ(dancerBoneRadius({kChest, kNeck}), kDancerLimbRadius);
  EXPECT_EQ(dancerBoneRadius({kLeftShoulder, kLeftElbow}), kDancerLimbRadius);
}

}  // namespace
}  // namespace liondance
