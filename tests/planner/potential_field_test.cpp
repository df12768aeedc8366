#include "potential_field.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_scenes.h"

namespace liondance {
namespace {

// Four poles on a line 0.5 m apart, the third 0.3 m taller, and one far away.
Scene lineScene() {
  return test::sceneWith({{0.0, 0, 1.0, 0.15},
                          {0.5, 0, 1.0, 0.15},
                          {1.0, 0, 1.3, 0.15},
                          {1.5, 0, 1.3, 0.15},
                          {9.0, 0, 1.0, 0.15}});
}

TEST(PotentialField, DistanceAlongStepLinks) {
  Scene s = lineScene();
  s.moves.step_reach = 0.6;
  s.moves.jumps = false;
  const PoleGraph graph(s);
  const PotentialField f = PotentialField::spread(s, graph, 3, PotentialMetric::kDistance);
  const double slope = std::hypot(0.5, 0.3);
  EXPECT_DOUBLE_EQ(f.at(3), 0.0);
  EXPECT_DOUBLE_EQ(f.at(2), 0.5);
  EXPECT_DOUBLE_EQ(f.at(1), 0.5 + slope);
  EXPECT_DOUBLE_EQ(f.at(0), 1.0 + slope);
  EXPECT_FALSE(f.reachable(4));
  EXPECT_EQ(f.at(4), PotentialField::kUnreachable);
  EXPECT_DOUBLE_EQ(f.maximum(), 1.0 + slope);
}

TEST(PotentialField, HopsAreClassicNf1) {
  Scene s = lineScene();
  s.moves.step_reach = 0.6;
  s.moves.jumps = false;
  const PotentialField f = PotentialField::spread(s, PoleGraph(s), 3, PotentialMetric::kHops);
  EXPECT_EQ(f.values(), (std::vector<double>{3, 2, 1, 0, PotentialField::kUnreachable}));
}

TEST(PotentialField, JumpLinksSpreadWhenJumpsAreAllowed) {
  Scene s = lineScene();
  s.moves.step_reach = 0.6;
  s.moves.jump_reach = 1.1;
  const PotentialField hops = PotentialField::spread(s, PoleGraph(s), 3, PotentialMetric::kHops);
  EXPECT_EQ(hops.values(), (std::vector<double>{2, 1, 1, 0, PotentialField::kUnreachable}));
  // Distance: the straight jump 1 -> 3 is shorter than 1 -> 2 -> 3.
  const PotentialField d = PotentialField::spread(s, PoleGraph(s), 3, PotentialMetric::kDistance);
  EXPECT_DOUBLE_EQ(d.at(1), std::hypot(1.0, 0.3));
}

TEST(PotentialField, GoalOutOfRangeReachesNothing) {
  const Scene s = lineScene();
  const PotentialField f = PotentialField::spread(s, PoleGraph(s), 17, PotentialMetric::kDistance);
  for (double v : f.values()) EXPECT_EQ(v, PotentialField::kUnreachable);
}

}  // namespace
}  // namespace liondance
