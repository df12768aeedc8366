#include "liondance/planner/search.h"

#include <array>
#include <chrono>
#include <utility>

#include "best_first_search.h"
#include "cost_model.h"
#include "fewest_moves.h"
#include "moves.h"
#include "pole_graph.h"
#include "potential_field.h"
#include "rules.h"

namespace liondance {

Plan planScene(const Scene& scene) {
  const auto began = std::chrono::steady_clock::now();
  const PoleGraph graph(scene);
  const ConfigurationChecker checker(scene);
  const MoveGenerator moves(scene, graph, checker);
  std::array<PotentialField, 4> fields;
  for (std::size_t foot = 0; foot < 4; ++foot)
    fields[foot] = PotentialField::spread(scene, graph, scene.goal[foot], scene.planner.potential);
  const CostModel cost(scene, std::move(fields), scene.start, scene.goal);
  Plan plan;
  if (scene.planner.search == SearchKind::kFewestMoves) {
    const MoveDistance distance(graph, scene.goal);
    plan =
        fewestMovesSearch(checker, moves, cost, distance, scene.start, scene.goal,
                          scene.planner.max_expansions, {scene.planner.epsilon, scene.planner.epsilon_step});
  } else {
    SearchLimits limits;
    limits.max_expansions = scene.planner.max_expansions;
    plan = bestFirstSearch(checker, moves, cost, scene.start, scene.goal, limits);
  }
  plan.scene = scene.name;
  plan.overrides = scene.overrides;
  plan.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return plan;
}

}  // namespace liondance
