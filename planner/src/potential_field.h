#pragma once
// One potential field per foot (SPEC §5, like Latombe's NF1): a wavefront
// from the foot's goal pole over the pole graph, 0 at the goal and growing
// outward. Poles not connected to the goal have no potential.

#include <array>
#include <limits>
#include <vector>

#include "liondance/planner/scene.h"
#include "pole_graph.h"

namespace liondance {

class PotentialField {
 public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

  /// Dijkstra from `goal` along step links, and jump links when the graph has
  /// them. kDistance weighs a link by the 3-D distance between pole tops;
  /// kHops by 1 (classic NF1).
  static PotentialField spread(const Scene& scene, const PoleGraph& graph, PoleIndex goal,
                               PotentialMetric metric);

  /// The four feet's fields for a goal: each fixed foot's spread from its
  /// goal pole; for a head-only region the tail's two feet get a flat field,
  /// 0 on every pole that has potential for HL or HR, none elsewhere.
  static std::array<PotentialField, 4> goalFields(const Scene& scene, const PoleGraph& graph,
                                                  const GoalRegion& goal, PotentialMetric metric);

  double at(PoleIndex i) const { return values_[static_cast<std::size_t>(i)]; }
  bool reachable(PoleIndex i) const { return at(i) != kUnreachable; }
  const std::vector<double>& values() const { return values_; }
  /// The largest finite potential.
  double maximum() const;

 private:
  std::vector<double> values_;
};

}  // namespace liondance
