#include "best_first_search.h"

#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_set>
#include <vector>

#include "search_run.h"

namespace liondance {
namespace {

struct Node {
  Configuration q;
  std::int64_t parent;  // index into the node list, -1 for the start
  Move move;            // the move from the parent to q
};

struct OpenEntry {
  double cost;
  std::uint64_t order;  // insertion order: the tie-breaker
  bool operator>(const OpenEntry& o) const { return cost > o.cost || (cost == o.cost && order > o.order); }
};

}  // namespace

Plan bestFirstSearch(const ConfigurationChecker& checker, const MoveGenerator& moves, const CostModel& cost,
                     const Configuration& start, const GoalRegion& goal, const SearchLimits& limits) {
  SearchRun run(start, goal);
  Plan& plan = run.plan();
  auto finish = [&run](SearchStatus status) { return run.finish(status); };
  if (const std::optional<SearchStatus> settled = run.settledBeforeSearch(checker)) return finish(*settled);
  // A foot whose start pole is not connected to its goal pole: nothing can reach the goal.
  if (!std::isfinite(cost.cost(start))) return finish(SearchStatus::kNoPath);

  std::vector<Node> nodes;
  std::unordered_set<Configuration, ConfigurationHash> visited;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
  nodes.push_back({start, -1, Move{}});
  visited.insert(start);
  open.push({cost.cost(start), 0});

  std::vector<Successor> successors;
  std::int64_t goal_node = -1;
  SearchStatus status = SearchStatus::kNoPath;
  while (goal_node < 0 && !open.empty()) {
    if (plan.stats.expanded >= limits.max_expansions) {
      status = SearchStatus::kGaveUp;
      break;
    }
    const std::uint64_t current = open.top().order;
    open.pop();
    ++plan.stats.expanded;
    successors.clear();
    moves.successors(nodes[current].q, successors);
    for (const Successor& s : successors) {
      if (!visited.insert(s.to).second) continue;
      const double c = cost.cost(s.to);
      if (!std::isfinite(c)) continue;  // a foot on a pole without potential
      nodes.push_back({s.to, static_cast<std::int64_t>(current), s.move});
      ++plan.stats.generated;
      const std::uint64_t index = nodes.size() - 1;
      open.push({c, index});
      if (goal.contains(s.to)) {
        goal_node = static_cast<std::int64_t>(index);
        break;
      }
    }
  }
  if (goal_node < 0) return finish(status);

  std::vector<std::int64_t> chain;
  for (std::int64_t n = goal_node; n >= 0; n = nodes[static_cast<std::size_t>(n)].parent) chain.push_back(n);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Node& node = nodes[static_cast<std::size_t>(*it)];
    plan.configurations.push_back(node.q);
    if (node.parent >= 0) plan.moves.push_back(node.move);
  }
  return finish(SearchStatus::kFound);
}

}  // namespace liondance
