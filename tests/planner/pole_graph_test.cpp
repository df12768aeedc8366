#include "pole_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "layout.h"
#include "liondance/base/json.h"

namespace liondance {
namespace {

std::vector<Pole> randomField(std::int64_t count, double side, std::uint64_t seed) {
  std::vector<Pole> poles;
  expandPoleEntry({{"generator", "random"},
                   {"count", count},
                   {"area", {0, 0, side, side}},
                   {"min_gap", 0.0},
                   {"seed", seed}},
                  "r.json", "", poles);
  return poles;
}

std::vector<PoleIndex> bruteForce(const std::vector<Pole>& poles, std::size_t i, double reach) {
  std::vector<PoleIndex> out;
  for (std::size_t j = 0; j < poles.size(); ++j)
    if (j != i && std::hypot(poles[i].x - poles[j].x, poles[i].y - poles[j].y) <= reach)
      out.push_back(static_cast<PoleIndex>(j));
  return out;
}

TEST(PoleGraph, MatchesBruteForceOnARandomField) {
  const std::vector<Pole> poles = randomField(1500, 20.0, 3);
  const PoleGraph graph(poles, 0.9, 2.0);
  ASSERT_EQ(graph.poleCount(), poles.size());
  for (std::size_t i = 0; i < poles.size(); ++i) {
    const PoleRange step = graph.stepNeighbours(static_cast<PoleIndex>(i));
    const PoleRange jump = graph.jumpNeighbours(static_cast<PoleIndex>(i));
    EXPECT_EQ(std::vector<PoleIndex>(step.begin(), step.end()), bruteForce(poles, i, 0.9)) << i;
    EXPECT_EQ(std::vector<PoleIndex>(jump.begin(), jump.end()), bruteForce(poles, i, 2.0)) << i;
  }
}

TEST(PoleGraph, ReachIsInclusiveAndHorizontal) {
  // 0.9 m apart horizontally, very different heights: still step neighbours.
  const std::vector<Pole> poles = {{0, 0, 1.0, 0.15}, {0.9, 0, 2.5, 0.15}, {1.8000001, 0, 1.0, 0.15}};
  const PoleGraph graph(poles, 0.9, 0.0);
  EXPECT_EQ(graph.stepNeighbours(0).size(), 1u);
  EXPECT_EQ(graph.stepNeighbours(1).size(), 1u);  // 2 is 0.9000001 away
  EXPECT_FALSE(graph.hasJumpLinks());
  EXPECT_EQ(graph.jumpNeighbours(0).size(), 0u);
}

TEST(PoleGraph, NegativeCoordinatesShareNoCellsWrongly) {
  const std::vector<Pole> poles = {{-0.1, -0.1, 1, 0.15}, {0.1, 0.1, 1, 0.15}, {-5, -5, 1, 0.15}};
  const PoleGraph graph(poles, 0.5, 0.0);
  EXPECT_EQ(graph.stepNeighbours(0).size(), 1u);
  EXPECT_EQ(graph.stepNeighbours(2).size(), 0u);
}

TEST(PoleGraph, TenThousandPolesLink) {
  const std::vector<Pole> poles = randomField(10000, 60.0, 9);
  const PoleGraph graph(poles, 0.9, 2.0);
  std::size_t links = 0;
  for (std::size_t i = 0; i < poles.size(); ++i)
    links += graph.jumpNeighbours(static_cast<PoleIndex>(i)).size();
  // ~π·2²·10000/3600 ≈ 35 neighbours per pole on average.
  EXPECT_GT(links, 10000u * 25u);
  EXPECT_LT(links, 10000u * 45u);
}

}  // namespace
}  // namespace liondance
