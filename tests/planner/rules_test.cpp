#include "liondance/planner/rules.h"

#include <gtest/gtest.h>

#include <cmath>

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
  // One centimetre behind the head's line: legal.
  p[2].y = p[3].y = 0.99;
  EXPECT_EQ(ruleOf(p), Rule::kNone);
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
  EXPECT_EQ(ruleOf(p), Rule::kNone);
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
  limits.body_distance_max = 1.5;
  EXPECT_EQ(ruleOf(p, kQ, limits), Rule::kNone);
  limits.body_distance_max = 1.4999999;
  EXPECT_EQ(ruleOf(p, kQ, limits), Rule::kCoupling);
  limits = {};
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
