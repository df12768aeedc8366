#pragma once
// Best-first search over configurations (SPEC §6, Fig. 4.4). It sees the
// problem only through a ConfigurationChecker, a MoveGenerator and a
// CostModel, so each can be tested alone and another search can reuse them.

#include <cstdint>

#include "cost_model.h"
#include "liondance/planner/plan.h"
#include "moves.h"
#include "rules.h"

namespace liondance {

struct SearchLimits {
  std::uint64_t max_expansions = 2'000'000;
};

/// Searches from `start` to the first configuration inserted that `goal`
/// contains (GoalRegion::contains: the whole configuration, or the head's
/// two feet). Ties in cost are broken by insertion order, so the same inputs
/// always give the same plan. `cost` must be built for the same goal.
Plan bestFirstSearch(const ConfigurationChecker& checker, const MoveGenerator& moves, const CostModel& cost,
                     const Configuration& start, const GoalRegion& goal, const SearchLimits& limits);
/// To one whole configuration.
inline Plan bestFirstSearch(const ConfigurationChecker& checker, const MoveGenerator& moves,
                            const CostModel& cost, const Configuration& start, const Configuration& goal,
                            const SearchLimits& limits) {
  return bestFirstSearch(checker, moves, cost, start, GoalRegion::exactly(goal), limits);
}

}  // namespace liondance
