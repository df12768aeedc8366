#include "cost_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_scenes.h"

namespace liondance {
namespace {

// A lane of 6 rows; the lion starts on rows 0/2 and ends on rows 3/5.
struct Fixture {
  Scene scene = test::sceneWith(test::lanePairs(6), {4, 5, 0, 1}, {10, 11, 6, 7});
  CostModel model = make();
  CostModel make() const {
    const PoleGraph graph(scene);
    std::array<PotentialField, 4> fields;
    for (std::size_t f = 0; f < 4; ++f)
      fields[f] = PotentialField::spread(scene, graph, scene.goal[f], PotentialMetric::kDistance);
    return CostModel(scene, std::move(fields), scene.start, scene.goal);
  }
};

TEST(CostModel, PotentialIsTheSumOfTheFourFeet) {
  Fixture fx;
  // Every foot is 3 rows (1.5 m) from its goal pole, along the lane.
  EXPECT_DOUBLE_EQ(fx.model.potential(fx.scene.start), 4 * 1.5);
  EXPECT_DOUBLE_EQ(fx.model.potential(fx.scene.goal), 0.0);
}

TEST(CostModel, PotentialPercentageRunsFromOneToZero) {
  Fixture fx;
  EXPECT_DOUBLE_EQ(fx.model.potentialPercentage(fx.scene.start), 1.0);
  EXPECT_DOUBLE_EQ(fx.model.potentialPercentage(fx.scene.goal), 0.0);
  // Each foot one row (0.5 m) from its goal: 2.0 of 6.0.
  EXPECT_DOUBLE_EQ(fx.model.potentialPercentage({8, 9, 4, 5}), 2.0 / 6.0);
}

TEST(CostModel, AutomaticScales) {
  Fixture fx;
  // 2·max(1.0 − 0.5, 0.5 − 0.3) + max(r_u − 1.0, 1.0 − 0.6), r_u the
  // default coarse bound (1.2282 m, the largest reach): 0.4 wins.
  ASSERT_LT(fx.scene.dancer.body_distance_max - 1.0, 0.4);
  EXPECT_DOUBLE_EQ(fx.model.scales()[0], 2 * 0.5 + 0.4);
  EXPECT_DOUBLE_EQ(fx.model.scales()[1], M_PI);
  EXPECT_DOUBLE_EQ(fx.model.scales()[2], M_PI);
  EXPECT_DOUBLE_EQ(fx.model.scales()[3], 6.0);
}

TEST(CostModel, F1IsTheDistanceFromTheNaturalPosture) {
  Fixture fx;
  // Spacing 0.6 (natural 0.5) for both dancers, pelves 1.0 m apart (natural).
  EXPECT_NEAR(fx.model.terms(fx.scene.start).f1, 0.2, 1e-12);
  fx.scene.dancer.natural_foot_spacing = 0.6;
  EXPECT_NEAR(fx.make().terms(fx.scene.start).f1, 0.0, 1e-12);
  // Tail one row closer: pelves 0.5 m apart, 0.5 from natural.
  EXPECT_NEAR(fx.make().terms({4, 5, 2, 3}).f1, 0.5, 1e-12);
}

TEST(CostModel, AngleTermsTradeOffAlongThePath) {
  // The head turned 90° (feet one behind the other) partway along.
  Fixture fx;
  fx.scene.poles.push_back({0.0, 1.25, 1.5, 0.15});  // 12
  fx.scene.poles.push_back({0.0, 1.75, 1.5, 0.15});  // 13
  const CostModel m = fx.make();
  const Configuration q{12, 13, 0, 1};  // left foot behind the right: facing −x
  ASSERT_GT(m.potentialPercentage(q), 0.0);
  ASSERT_LT(m.potentialPercentage(q), 1.0);
  const CostTerms t = m.terms(q);
  const double p = m.potentialPercentage(q);
  EXPECT_NEAR(t.f2, p * M_PI / 2, 1e-12);
  EXPECT_NEAR(t.f3, (1 - p) * M_PI / 2, 1e-12);
}

TEST(CostModel, CostIsTheWeightedScaledSum) {
  Fixture fx;
  fx.scene.planner.weights = {2.0, 3.0, 5.0, 7.0};
  const CostModel m = fx.make();
  const Configuration q{6, 7, 2, 3};
  const CostTerms t = m.terms(q);
  const auto& k = m.scales();
  EXPECT_DOUBLE_EQ(m.cost(q), 2 * t.f1 / k[0] + 3 * t.f2 / k[1] + 5 * t.f3 / k[2] + 7 * t.f4 / k[3]);
}

TEST(CostModel, ExplicitScalesOverrideAutomaticOnes) {
  Fixture fx;
  fx.scene.planner.scales = {0.5, 0.0, 2.0, 0.0};
  const CostModel m = fx.make();
  EXPECT_EQ(m.scales()[0], 0.5);
  EXPECT_EQ(m.scales()[1], M_PI);
  EXPECT_EQ(m.scales()[2], 2.0);
}

TEST(CostModel, PoleWithoutPotentialCostsInfinity) {
  Fixture fx;
  fx.scene.poles.push_back({20.0, 0.0, 1.5, 0.15});  // 12, far away
  const CostModel m = fx.make();
  EXPECT_TRUE(std::isinf(m.cost({12, 5, 0, 1})));
}

}  // namespace
}  // namespace liondance
