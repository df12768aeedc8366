#include "failure.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_set>
#include <vector>

namespace liondance {

PlanFailure explainNoPath(const MoveGenerator& moves, const CostModel& cost, const Configuration& from,
                          const GoalRegion& goal, std::uint64_t max_configurations) {
  PlanFailure f;
  f.goal = goal;
  f.from = from;
  f.closest = from;
  for (std::size_t foot = 0; foot < 4; ++foot)
    if (!cost.field(static_cast<Foot>(foot)).reachable(from[foot]))
      f.unlinked.push_back(static_cast<Foot>(foot));
  const double start_potential = cost.potential(from);
  if (std::isfinite(start_potential)) {
    std::unordered_set<Configuration, ConfigurationHash> seen{from};
    std::deque<Configuration> queue{from};
    double best = start_potential;
    std::vector<Successor> successors;
    while (!queue.empty() && seen.size() <= max_configurations) {
      const Configuration q = queue.front();
      queue.pop_front();
      successors.clear();
      moves.successors(q, successors);
      for (const Successor& s : successors) {
        const double p = cost.potential(s.to);
        if (!std::isfinite(p) || !seen.insert(s.to).second) continue;
        queue.push_back(s.to);
        if (p < best) {
          best = p;
          f.closest = s.to;
        }
      }
    }
    f.reachable = seen.size();
    f.progress = start_potential > 0.0 ? std::clamp(1.0 - best / start_potential, 0.0, 1.0) : 0.0;
  }
  const MoveCensus census =
      moves.census(f.closest, [&cost](const Configuration& q) { return std::isfinite(cost.potential(q)); });
  f.rejected = census.rejected;
  f.legal = census.legal;
  return f;
}

}  // namespace liondance
