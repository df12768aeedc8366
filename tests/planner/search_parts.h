#pragma once
// What a planner unit test needs to call a search directly: the scene's pole
// graph, its checker and its move generator, built once, and the cost of
// eq. 4.9 toward a goal with the distance fields.

#include <array>
#include <cstddef>

#include "cost_model.h"
#include "liondance/planner/scene.h"
#include "moves.h"
#include "pole_graph.h"
#include "potential_field.h"
#include "rules.h"

namespace liondance::test {

struct SearchParts {
  explicit SearchParts(const Scene& s) : scene(s), graph(s), checker(s), moves(s, graph, checker) {}
  SearchParts(const SearchParts&) = delete;
  SearchParts& operator=(const SearchParts&) = delete;

  /// The cost from the scene's start toward `goal`, each foot's field spread
  /// by distance from its goal pole.
  CostModel costTo(const Configuration& goal) const {
    std::array<PotentialField, 4> fields;
    for (std::size_t f = 0; f < 4; ++f)
      fields[f] = PotentialField::spread(scene, graph, goal[f], PotentialMetric::kDistance);
    return CostModel(scene, std::move(fields), scene.start, goal);
  }

  const Scene& scene;
  const PoleGraph graph;
  const ConfigurationChecker checker;
  const MoveGenerator moves;
};

}  // namespace liondance::test
