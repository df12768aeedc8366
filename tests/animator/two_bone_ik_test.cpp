#include "two_bone_ik.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace liondance {
namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void expectLengths(const glm::dvec3& root, const TwoBoneIkResult& r, double upper, double lower) {
  EXPECT_NEAR(glm::length(r.middle - root), upper, 1e-9);
  EXPECT_NEAR(glm::length(r.end - r.middle), lower, 1e-9);
}

TEST(TwoBoneIkValidity, DegenerateInputsStayFinite) {
  const glm::dvec3 root(0, 0, 1);
  // Target on the root, bend along the chain, zero bend.
  for (const glm::dvec3& target : {root, root + glm::dvec3(0, 0, -0.3)})
    for (const glm::dvec3& bend : {glm::dvec3(0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0)}) {
      const TwoBoneIkResult r = solveTwoBoneIk(root, target, 0.5, 0.45, bend);
      EXPECT_TRUE(finite(r.middle) && finite(r.end));
      expectLengths(root, r, 0.5, 0.45);
    }
}

TEST(TwoBoneIk, ReachesATargetWithinReachExactly) {
  const glm::dvec3 root(0, 0, 1), target(0.1, 0.2, 0.2);
  const TwoBoneIkResult r = solveTwoBoneIk(root, target, 0.5, 0.5, {0, 1, 0});
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.end, target);
  expectLengths(root, r, 0.5, 0.5);
}

TEST(TwoBoneIk, BendsTowardsTheBendDirection) {
  const glm::dvec3 root(0, 0, 1), target(0, 0, 0.2);
  const TwoBoneIkResult r = solveTwoBoneIk(root, target, 0.5, 0.5, {0, 1, 0});
  EXPECT_GT(r.middle.y, 0.2);  // the knee goes forward (+y), not back
  EXPECT_NEAR(r.middle.x, 0.0, 1e-12);
}

TEST(TwoBoneIk, TooFarIsClampedStraight) {
  const glm::dvec3 root(0, 0, 1), target(0, 0, -5);
  const TwoBoneIkResult r = solveTwoBoneIk(root, target, 0.5, 0.4, {0, 1, 0});
  EXPECT_FALSE(r.reached);
  expectLengths(root, r, 0.5, 0.4);
  EXPECT_NEAR(r.end.z, 1.0 - 0.9, 1e-6);
}

TEST(TwoBoneIk, TooCloseIsClampedFolded) {
  const glm::dvec3 root(0, 0, 1), target(0, 0, 0.99);
  const TwoBoneIkResult r = solveTwoBoneIk(root, target, 0.5, 0.4, {0, 1, 0});
  EXPECT_FALSE(r.reached);
  EXPECT_TRUE(finite(r.middle) && finite(r.end));
  expectLengths(root, r, 0.5, 0.4);
}

TEST(TwoBoneIk, ManyTargetsNeverNaN) {
  for (int i = 0; i < 2000; ++i) {
    const double a = i * 0.37, b = i * 0.11;
    const glm::dvec3 target(2.5 * std::sin(a) * std::cos(b), 2.5 * std::cos(a),
                            2.5 * std::sin(b) * (i % 7) / 7.0);
    const glm::dvec3 bend(std::cos(b), std::sin(a), 0.0);
    const TwoBoneIkResult r = solveTwoBoneIk({0, 0, 0}, target, 0.45, 0.5, bend);
    ASSERT_TRUE(finite(r.middle) && finite(r.end)) << i;
    expectLengths({0, 0, 0}, r, 0.45, 0.5);
  }
}

}  // namespace
}  // namespace liondance
