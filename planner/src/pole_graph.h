#pragma once
// Pole neighbour links, built once when the scene loads (the chapter's first
// pruning stage, SPEC §4): j is a step neighbour of i when their horizontal
// distance is at most step_reach, a jump neighbour when at most jump_reach.
// Built with a spatial hash, so 10 000 poles link in milliseconds.

#include <cstddef>
#include <vector>

#include "liondance/planner/configuration.h"
#include "liondance/planner/scene.h"

namespace liondance {

/// A read-only run of pole indices, in increasing order.
struct PoleRange {
  const PoleIndex* first = nullptr;
  const PoleIndex* last = nullptr;
  const PoleIndex* begin() const { return first; }
  const PoleIndex* end() const { return last; }
  std::size_t size() const { return static_cast<std::size_t>(last - first); }
};

class PoleGraph {
 public:
  /// `jump_reach` <= 0 builds no jump links.
  PoleGraph(const std::vector<Pole>& poles, double step_reach, double jump_reach);
  /// The links the scene's move settings ask for.
  explicit PoleGraph(const Scene& scene);

  std::size_t poleCount() const { return step_offsets_.empty() ? 0 : step_offsets_.size() - 1; }
  /// Poles other than i within step_reach of i.
  PoleRange stepNeighbours(PoleIndex i) const { return range(step_offsets_, step_links_, i); }
  /// Poles other than i within jump_reach of i (step neighbours included);
  /// empty when the graph has no jump links.
  PoleRange jumpNeighbours(PoleIndex i) const { return range(jump_offsets_, jump_links_, i); }
  bool hasJumpLinks() const { return !jump_links_.empty(); }

 private:
  static PoleRange range(const std::vector<std::size_t>& offsets, const std::vector<PoleIndex>& links,
                         PoleIndex i) {
    if (offsets.empty()) return {};
    const auto k = static_cast<std::size_t>(i);
    return {links.data() + offsets[k], links.data() + offsets[k + 1]};
  }

  // Compressed rows: the neighbours of i are links[offsets[i] .. offsets[i + 1]).
  std::vector<std::size_t> step_offsets_, jump_offsets_;
  std::vector<PoleIndex> step_links_, jump_links_;
};

}  // namespace liondance
