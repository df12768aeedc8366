#include "potential_field.h"

#include <functional>
#include <queue>
#include <utility>

#include <glm/geometric.hpp>

#include "liondance/planner/geometry.h"

namespace liondance {

PotentialField PotentialField::spread(const Scene& scene, const PoleGraph& graph, PoleIndex goal,
                                      PotentialMetric metric) {
  PotentialField field;
  field.values_.assign(scene.poles.size(), kUnreachable);
  if (goal < 0 || static_cast<std::size_t>(goal) >= scene.poles.size()) return field;

  // Dijkstra; ties pop in pole order, so the field never depends on heap layout.
  using Entry = std::pair<double, PoleIndex>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  field.values_[static_cast<std::size_t>(goal)] = 0.0;
  open.emplace(0.0, goal);
  const bool jumps = graph.hasJumpLinks();
  while (!open.empty()) {
    const auto [value, i] = open.top();
    open.pop();
    if (value > field.at(i)) continue;
    const glm::dvec3 p = poleTop(scene.poles[static_cast<std::size_t>(i)]);
    for (PoleIndex j : jumps ? graph.jumpNeighbours(i) : graph.stepNeighbours(i)) {
      const double link = metric == PotentialMetric::kHops
                              ? 1.0
                              : glm::length(poleTop(scene.poles[static_cast<std::size_t>(j)]) - p);
      const double candidate = value + link;
      if (candidate < field.at(j)) {
        field.values_[static_cast<std::size_t>(j)] = candidate;
        open.emplace(candidate, j);
      }
    }
  }
  return field;
}

std::array<PotentialField, 4> PotentialField::goalFields(const Scene& scene, const PoleGraph& graph,
                                                         const GoalRegion& goal, PotentialMetric metric) {
  std::array<PotentialField, 4> fields;
  for (std::size_t foot = 0; foot < goal.fixedFeet(); ++foot)
    fields[foot] = spread(scene, graph, goal.configuration[foot], metric);
  if (goal.head_only) {
    PotentialField flat;
    flat.values_.assign(scene.poles.size(), kUnreachable);
    for (std::size_t i = 0; i < flat.values_.size(); ++i)
      if (fields[kHeadLeft].values_[i] != kUnreachable || fields[kHeadRight].values_[i] != kUnreachable)
        flat.values_[i] = 0.0;
    fields[kTailLeft] = flat;
    fields[kTailRight] = flat;
  }
  return fields;
}

double PotentialField::maximum() const {
  double m = 0.0;
  for (double v : values_)
    if (v != kUnreachable && v > m) m = v;
  return m;
}

}  // namespace liondance
