#pragma once
// Why a travel found no path (README "Why a travel fails"): a diagnostic
// pass run only after a search answered no_path, never during one.

#include <cstdint>

#include "cost_model.h"
#include "liondance/planner/plan.h"
#include "moves.h"

namespace liondance {

/// Explores every configuration reachable from `from` with potential (what
/// a complete search explores before it answers no_path; at most
/// `max_configurations`), keeps the one with the least Potential (the first
/// found of equal ones, breadth-first) as the closest, and counts the
/// candidate moves from it by why each is not taken (MoveGenerator::census).
/// `cost` is the travel's, built for `goal`; step and pointer are left for
/// the caller.
PlanFailure explainNoPath(const MoveGenerator& moves, const CostModel& cost, const Configuration& from,
                          const GoalRegion& goal, std::uint64_t max_configurations);

}  // namespace liondance
