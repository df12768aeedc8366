#pragma once
// The fewest-moves search (`planner.search: "fewest_moves"`): A* over
// configurations with g = moves made and h = MoveDistance below, anytime in
// the manner of ARA* when ε > 1. README "The planner" states exactly what it
// counts and what it promises.

#include <cstdint>
#include <vector>

#include "cost_model.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/routine.h"
#include "moves.h"
#include "pole_graph.h"
#include "rules.h"

namespace liondance {

/// A lower bound on the moves from a configuration to the goal: the largest,
/// over the four feet, of the fewest pole-graph links (step or jump) from the
/// foot's pole to its goal pole. One move carries each foot over at most one
/// link (a walk moves a foot to itself or a step neighbour, in one of its
/// phases only; a jump to itself or a jump neighbour; a turn is only a label),
/// so the bound is admissible, and it falls by at most 1 per move, so it is
/// consistent. The four per-goal tables are breadth-first searches, built once.
class MoveDistance {
 public:
  static constexpr std::uint32_t kUnreachable = 0xFFFFFFFFu;

  /// For a region (GoalRegion::head_only) only the head's feet have tables.
  MoveDistance(const PoleGraph& graph, const GoalRegion& goal);
  MoveDistance(const PoleGraph& graph, const Configuration& goal)
      : MoveDistance(graph, GoalRegion::exactly(goal)) {}
  /// kUnreachable when some foot's pole is not linked to its goal pole.
  std::uint32_t at(const Configuration& q) const {
    std::uint32_t h = 0;
    for (std::size_t f = 0; f < 4; ++f) {
      const std::uint32_t d = hops_[f][static_cast<std::size_t>(q[f])];
      if (d > h) h = d;
    }
    return h;
  }
  /// Fewest links from pole `pole` to foot `foot`'s goal pole; kUnreachable if none.
  std::uint32_t hops(Foot foot, PoleIndex pole) const { return hops_[foot][static_cast<std::size_t>(pole)]; }

 private:
  std::array<std::vector<std::uint32_t>, 4> hops_;
};

/// The anytime schedule: the first ε and how much it falls after each solution.
struct AnytimeSchedule {
  double epsilon = 1.0;  ///< >= 1; 1 runs plain A* once
  double step = 0.5;     ///< > 0: the next round's ε is the bound proven less this
};

/// A* from `start` to `goal` with g = moves and f = g + ε·MoveDistance.
/// A configuration is closed when it is expanded; a shorter route to a
/// configuration replaces the longer one. Ties on f are broken by the cost
/// of eq. 4.9, then by the order of insertion into the open list. A round
/// ends when no open configuration has f below the goal's g. With ε > 1
/// each round's solution has at most ε × the fewest moves (ARA*'s bound,
/// min(ε, g(goal) / least g + h still open), is what is recorded); then ε
/// falls to that bound less `schedule.step` (down to 1) and the search goes
/// on from where it stopped
/// (ARA*: the open list is re-keyed, configurations improved after they were
/// closed are reopened). The plan is the last solution; `plan.search`
/// records every solution and the bound the plan carries. `gave_up` only
/// when `max_expansions` runs out before the first solution.
/// A goal region (GoalRegion::head_only) ends at the first configuration of
/// the region a round closes with the fewest moves; Plan::goal is that
/// configuration.
Plan fewestMovesSearch(const ConfigurationChecker& checker, const MoveGenerator& moves, const CostModel& cost,
                       const MoveDistance& distance, const Configuration& start, const GoalRegion& goal,
                       std::uint64_t max_expansions, const AnytimeSchedule& schedule = {});
inline Plan fewestMovesSearch(const ConfigurationChecker& checker, const MoveGenerator& moves,
                              const CostModel& cost, const MoveDistance& distance, const Configuration& start,
                              const Configuration& goal, std::uint64_t max_expansions,
                              const AnytimeSchedule& schedule = {}) {
  return fewestMovesSearch(checker, moves, cost, distance, start, GoalRegion::exactly(goal), max_expansions,
                           schedule);
}

}  // namespace liondance
