#include "rules.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "liondance/planner/geometry.h"
#include "test_scenes.h"

namespace liondance {
namespace {

using test::sceneWith;
using test::squareOfFour;

const Configuration kQ{0, 1, 2, 3};

Rule ruleOf(const std::vector<Pole>& poles, Configuration q = kQ, DancerLimits limits = {}) {
  Scene s = sceneWith(poles);
  s.dancer = limits;
  return ConfigurationChecker(s).check(q);
}

TEST(Rules, TheBaseSquareIsLegal) { EXPECT_EQ(ruleOf(squareOfFour()), Rule::kNone); }

TEST(Rules, Rule1DistinctPoles) {
  EXPECT_EQ(ruleOf(squareOfFour(), {0, 1, 2, 0}), Rule::kDistinctPoles);
  EXPECT_EQ(ruleOf(squareOfFour(), {0, 1, 1, 3}), Rule::kDistinctPoles);
}

TEST(Rules, Rule2aCrossingFeetLines) {
  auto p = squareOfFour();
  p[2] = {0.0, 0.5, 1.5, 0.15};
  p[3] = {0.0, 1.5, 1.5, 0.15};  // the tail's line runs through the head's
  Scene s = sceneWith(p);
  const ConfigurationChecker checker(s);
  EXPECT_EQ(checker.check(kQ), Rule::kTailBehindHead);
  EXPECT_NE(checker.explain(kQ).find("(a)"), std::string::npos);
}

TEST(Rules, Rule2bTailBehindHeadBoundary) {
  // Tail on the head's own line, to the side: A'·C = 0, not > 0.
  auto p = squareOfFour();
  p[2] = {-1.25, 1.0, 1.5, 0.15};
  p[3] = {-0.75, 1.0, 1.5, 0.15};
  Scene s = sceneWith(p);
  EXPECT_EQ(ConfigurationChecker(s).check(kQ), Rule::kTailBehindHead);
  EXPECT_NE(ConfigurationChecker(s).explain(kQ).find("(b)"), std::string::npos);
  // One centimetre behind the head's line: legal by rule 2 (with arms long
  // enough that rule 5 does not decide: the tail stands beside the head).
  p[2].y = p[3].y = 0.99;
  DancerLimits long_arms;
  long_arms.arm_length = 1.2;
  long_arms.body_distance_max = 1.6;
  EXPECT_EQ(ruleOf(p, kQ, long_arms), Rule::kNone);
}

TEST(Rules, Rule2cSameFacingBoundary) {
  // Tail feet across the head's facing: A·B = 0.
  auto p = squareOfFour();
  p[2] = {0.0, 0.25, 1.5, 0.15};
  p[3] = {0.0, -0.25, 1.5, 0.15};
  Scene s = sceneWith(p);
  EXPECT_EQ(ConfigurationChecker(s).check(kQ), Rule::kTailBehindHead);
  EXPECT_NE(ConfigurationChecker(s).explain(kQ).find("(c)"), std::string::npos);
  p[2].x = -0.01;
  p[3].x = 0.01;  // turned just past perpendicular toward the head's way
  // Legal by the chapter's rule 2c; the facing limit beyond it (45° by
  // default) and the reach (rule 5) are opened up to show it.
  DancerLimits chapter;
  chapter.max_facing_difference_deg = 90.0;
  chapter.arm_length = 1.2;
  chapter.body_distance_max = 1.6;
  EXPECT_EQ(ruleOf(p, kQ, chapter), Rule::kNone);
  EXPECT_EQ(ruleOf(p), Rule::kTailBehindHead);
}

TEST(Rules, Rule3FootSpacingBoundaries) {
  DancerLimits limits;
  limits.foot_spacing_min = 0.5;  // exactly the square's spacing
  EXPECT_EQ(ruleOf(squareOfFour(), kQ, limits), Rule::kNone);
  limits.foot_spacing_min = 0.5000001;
  EXPECT_EQ(ruleOf(squareOfFour(), kQ, limits), Rule::kFootSpacing);
  limits = {};
  limits.foot_spacing_max = 0.5;
  EXPECT_EQ(ruleOf(squareOfFour(), kQ, limits), Rule::kNone);
  limits.foot_spacing_max = 0.4999999;
  EXPECT_EQ(ruleOf(squareOfFour(), kQ, limits), Rule::kFootSpacing);
}

TEST(Rules, Rule3CountsHeightInTheSpacing) {
  auto p = squareOfFour();
  p[1].height = 1.5 + 0.5;  // 3-D spacing sqrt(0.5² + 0.5²) = 0.707
  DancerLimits limits;
  limits.foot_spacing_max = 0.7;
  EXPECT_EQ(ruleOf(p, kQ, limits), Rule::kFootSpacing);
  limits.foot_spacing_max = 0.71;
  EXPECT_EQ(ruleOf(p, kQ, limits), Rule::kNone);
}

TEST(Rules, Rule4LevelFeetBoundary) {
  auto p = squareOfFour(1.0);
  p[3].height = 1.5;  // the tail's right foot 0.5 m higher (exact in binary)
  DancerLimits limits;
  limits.max_height_difference = 0.5;
  EXPECT_EQ(ruleOf(p, kQ, limits), Rule::kNone);
  limits.max_height_difference = 0.4999999;
  Scene s = sceneWith(p);
  s.dancer = limits;
  EXPECT_EQ(ConfigurationChecker(s).check(kQ), Rule::kLevelFeet);
  EXPECT_NE(ConfigurationChecker(s).explain(kQ).find("the tail dancer's"), std::string::npos);
}

TEST(Rules, Rule5CouplingBoundary) {
  auto p = squareOfFour();
  p[2].y = p[3].y = -0.5;  // pelves 1.5 m apart, exactly
  DancerLimits limits;
  limits.arm_length = 1.2;  // long enough that only the coarse bound decides
  limits.body_distance_max = 1.5;
  EXPECT_EQ(ruleOf(p, kQ, limits), Rule::kNone);
  limits.body_distance_max = 1.4999999;
  EXPECT_EQ(ruleOf(p, kQ, limits), Rule::kCoupling);
  limits = {};
  limits.arm_length = 1.2;
  limits.body_distance_max = 1.6;
  limits.body_distance_min = 1.5;
  EXPECT_EQ(ruleOf(p, kQ, limits), Rule::kNone);
  limits.body_distance_min = 1.5000001;
  EXPECT_EQ(ruleOf(p, kQ, limits), Rule::kCoupling);
}

TEST(Rules, Rule5UsesPelvisHeightsByEq410) {
  // Same feet midpoints, but the head's feet wide apart lower its pelvis.
  auto p = squareOfFour();
  p[2].y = p[3].y = 0.0;
  p[0].x = -0.45;
  p[1].x = 0.45;  // head spacing 0.9: H = sqrt(0.95² − 0.45²) = 0.8367
  const double tail_h = std::sqrt(0.95 * 0.95 - 0.25 * 0.25);
  const double expected = std::hypot(1.0, std::sqrt(0.95 * 0.95 - 0.45 * 0.45) - tail_h);
  DancerLimits limits;
  limits.body_distance_max = expected + 1e-9;
  EXPECT_EQ(ruleOf(p, kQ, limits), Rule::kNone);
  limits.body_distance_max = expected - 1e-9;
  EXPECT_EQ(ruleOf(p, kQ, limits), Rule::kCoupling);
}

TEST(Rules, FacingDifferenceBeyondTheChapter) {
  // The tail's feet turned 50° about their midpoint: rule 2c (under 90°)
  // allows it, the facing limit (45° by default) does not.
  auto p = squareOfFour();
  const double a = 50.0 * M_PI / 180.0;
  p[2] = {-0.25 * std::cos(a), -0.25 * std::sin(a), 1.5, 0.15};
  p[3] = {0.25 * std::cos(a), 0.25 * std::sin(a), 1.5, 0.15};
  Scene s = sceneWith(p);
  EXPECT_EQ(ConfigurationChecker(s).check(kQ), Rule::kTailBehindHead);
  EXPECT_NE(ConfigurationChecker(s).explain(kQ).find("facings differ by 50.0 degrees, more than "
                                                     "max_facing_difference_deg 45.0"),
            std::string::npos)
      << ConfigurationChecker(s).explain(kQ);
  s.dancer.max_facing_difference_deg = 50.0 + 1e-9;
  EXPECT_EQ(ConfigurationChecker(s).check(kQ), Rule::kNone);
  s.dancer.max_facing_difference_deg = 50.0 - 1e-9;
  EXPECT_EQ(ConfigurationChecker(s).check(kQ), Rule::kTailBehindHead);
}

TEST(Rules, Rule5TheTailReachesTheWaistWithNaturalArms) {
  // Pelves 1.21 m apart, the tail's poles 0.5 m lower: inside the coarse
  // bound (1.228), but the hands fall short of the waist with 0.67 m arms.
  auto p = squareOfFour();
  p[2].y = p[3].y = -0.1;
  p[2].height = p[3].height = 1.0;
  Scene s = sceneWith(p);
  const ConfigurationChecker checker(s);
  const DancerStance head = headStance(s, kQ), tail = tailStance(s, kQ);
  ASSERT_LT(glm::length(head.pelvis - tail.pelvis), s.dancer.body_distance_max);
  const auto grips = waistGrips(s.dancer, head.pelvis, head.facing);
  const TailReach reach =
      closestReach(s.dancer, tail.pelvis, towardGrips(tail.pelvis, grips, tail.facing), grips);
  ASSERT_GT(reach.distance, s.dancer.arm_length);
  EXPECT_EQ(checker.check(kQ), Rule::kCoupling);
  EXPECT_NE(checker.explain(kQ).find("more than arm_length 0.670"), std::string::npos) << checker.explain(kQ);
  // Exactly the arm that reaches makes it legal.
  s.dancer.arm_length = reach.distance + 1e-9;
  EXPECT_EQ(ConfigurationChecker(s).check(kQ), Rule::kNone);
  s.dancer.arm_length = reach.distance - 1e-9;
  EXPECT_EQ(ConfigurationChecker(s).check(kQ), Rule::kCoupling);
  // And a straighter back limit (less lean) needs a longer arm.
  s.dancer.arm_length = reach.distance + 1e-9;
  s.dancer.tail_max_lean_deg = reach.lean * 180.0 / M_PI - 10.0;
  EXPECT_EQ(ConfigurationChecker(s).check(kQ), Rule::kCoupling);
}

TEST(Rules, ClosestReachIsTheLeastOfTheFartherShoulderOverEveryLean) {
  // Against brute force: 20 000 leans, for poses of every kind (tail above,
  // below, beside and turned from the head).
  const DancerLimits d;
  unsigned seed = 12345;
  auto uniform = [&](double lo, double hi) {
    seed = seed * 1103515245u + 12345u;
    return lo + (hi - lo) * ((seed >> 8) & 0xFFFF) / 65535.0;
  };
  for (int k = 0; k < 200; ++k) {
    const glm::dvec3 head_pelvis(uniform(-0.4, 0.4), uniform(0.6, 1.4), uniform(1.5, 2.5));
    const double yaw = uniform(-1.0, 1.0);
    const auto grips = waistGrips(d, head_pelvis, {-std::sin(yaw), std::cos(yaw)});
    const glm::dvec3 tail_pelvis(0.0, 0.0, uniform(1.5, 2.5));
    const glm::dvec2 forward = towardGrips(tail_pelvis, grips, {0.0, 1.0});
    const TailReach r = closestReach(d, tail_pelvis, forward, grips);
    double brute = 1e9;
    for (int i = 0; i <= 20000; ++i) {
      const auto s = tailShoulders(d, tail_pelvis, forward, d.tail_max_lean_deg * M_PI / 180.0 * i / 20000.0);
      brute = std::min(brute, std::max(glm::length(s[0] - grips[0]), glm::length(s[1] - grips[1])));
    }
    EXPECT_LE(r.distance, brute + 1e-12) << k;
    EXPECT_NEAR(r.distance, brute, 1e-5) << k;
    const auto at = tailShoulders(d, tail_pelvis, forward, r.lean);
    EXPECT_NEAR(std::max(glm::length(at[0] - grips[0]), glm::length(at[1] - grips[1])), r.distance, 1e-9);
  }
}

TEST(Rules, LargestReachIsTheBestCase) {
  const DancerLimits d;
  const double largest = largestReach(d);
  EXPECT_NEAR(largest, 0.560985 + 0.667308, 1e-5);  // the README's numbers
  EXPECT_LE(d.body_distance_max, largest);          // the struct's rounded default
  EXPECT_NEAR(d.body_distance_max, largest, 1e-4);
  EXPECT_DOUBLE_EQ(DancerLimits::scaledDefaults(0.95).body_distance_max, largest);
  // The best case reaches at that distance: head straight ahead of the tail,
  // both facing +y, the head's pelvis placed so the arms are straight.
  const double theta = d.tail_max_lean_deg * M_PI / 180.0;
  const double across = 0.5 * (d.shoulder_width - d.waist_grip_width);
  const double arm = std::sqrt(d.arm_length * d.arm_length - across * across);
  const glm::dvec3 tail(0.0, 0.0, 2.0);
  const glm::dvec2 t(d.shoulder_height * std::sin(theta) + d.waist_grip_behind,
                     d.shoulder_height * std::cos(theta) - d.waist_grip_height);
  const glm::dvec2 unit = t / glm::length(t);
  const glm::dvec3 head = tail + glm::dvec3(0.0, t.x + arm * unit.x, t.y + arm * unit.y);
  EXPECT_NEAR(glm::length(head - tail), largest, 1e-9);
  const auto grips = waistGrips(d, head, {0.0, 1.0});
  EXPECT_NEAR(closestReach(d, tail, towardGrips(tail, grips, {0.0, 1.0}), grips).distance, d.arm_length,
              1e-6);
  // No pose farther apart reaches: random heights, sides and turns.
  unsigned seed = 777;
  auto uniform = [&](double lo, double hi) {
    seed = seed * 1103515245u + 12345u;
    return lo + (hi - lo) * ((seed >> 8) & 0xFFFF) / 65535.0;
  };
  int reached = 0;
  for (int k = 0; k < 20000; ++k) {
    const glm::dvec3 h(uniform(-1.3, 1.3), uniform(-0.2, 1.4), 2.0 + uniform(-1.3, 1.3));
    const double yaw = uniform(-1.5, 1.5);
    const auto g = waistGrips(d, h, {-std::sin(yaw), std::cos(yaw)});
    const glm::dvec2 forward = towardGrips(tail, g, {0.0, 1.0});
    if (closestReach(d, tail, forward, g).distance > d.arm_length) continue;
    ++reached;
    EXPECT_LE(glm::length(h - tail), largest + 1e-9) << k;
  }
  EXPECT_GT(reached, 100);  // the sample is not all out of reach
}

TEST(Rules, DancerFeetLegalPrunesOnlyWhatCheckRejects) {
  Scene s = sceneWith(squareOfFour());
  const ConfigurationChecker checker(s);
  EXPECT_TRUE(checker.dancerFeetLegal(0, 1));
  EXPECT_FALSE(checker.dancerFeetLegal(0, 0));
  EXPECT_FALSE(checker.dancerFeetLegal(0, 3));  // 1.118 m apart
}

TEST(Rules, Rule6NoWalkingBackwards) {
  // Six poles: rows at y = 0, 1 and 1 + d for the head's next stance.
  auto p = squareOfFour();
  p.push_back({-0.75, 1.0, 1.5, 0.15});   // 4: sideways of HL
  p.push_back({-0.25, 1.01, 1.5, 0.15});  // 5: 1 cm ahead of HL
  p.push_back({-0.25, 0.99, 1.5, 0.15});  // 6: 1 cm behind HL
  Scene s = sceneWith(p);
  // Head midpoint moving purely sideways: D · E = 0.
  EXPECT_FALSE(walksForward(s, {0, 1, 2, 3}, {4, 0, 2, 3}));
  EXPECT_TRUE(walksForward(s, {0, 1, 2, 3}, {5, 1, 2, 3}));
  EXPECT_FALSE(walksForward(s, {0, 1, 2, 3}, {6, 1, 2, 3}));
  // Only the tail moving: the head's midpoint stays, D = 0.
  EXPECT_FALSE(walksForward(s, {0, 1, 2, 3}, {0, 1, 6, 3}));
}

TEST(Rules, ExplainSaysLegal) {
  EXPECT_EQ(ConfigurationChecker(sceneWith(squareOfFour())).explain(kQ), "legal");
}

}  // namespace
}  // namespace liondance
