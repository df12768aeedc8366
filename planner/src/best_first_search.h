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

/// Searches from `start` to `goal`. Ties in cost are broken by insertion
/// order, so the same inputs always give the same plan.
Plan bestFirstSearch(const ConfigurationChecker& checker, const MoveGenerator& moves, const CostModel& cost,
                     const Configuration& start, const Configuration& goal, const SearchLimits& limits);

}  // namespace liondance
