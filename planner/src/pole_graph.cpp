#include "pole_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace liondance {
namespace {

// Links every pair of poles within `reach` (horizontal distance) through a
// uniform hash grid of cell size `reach`: only the 3×3 cells around a pole
// can hold its neighbours.
void link(const std::vector<Pole>& poles, double reach, std::vector<std::size_t>& offsets,
          std::vector<PoleIndex>& links) {
  offsets.assign(poles.size() + 1, 0);
  links.clear();
  if (poles.empty() || !(reach > 0.0)) return;

  auto cellOf = [reach](double v) { return static_cast<std::int64_t>(std::floor(v / reach)); };
  auto key = [](std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xFFFFFFFFull);
  };
  std::unordered_map<std::uint64_t, std::vector<PoleIndex>> cells;
  cells.reserve(poles.size());
  for (std::size_t i = 0; i < poles.size(); ++i)
    cells[key(cellOf(poles[i].x), cellOf(poles[i].y))].push_back(static_cast<PoleIndex>(i));

  const double reach2 = reach * reach;
  std::vector<PoleIndex> found;
  for (std::size_t i = 0; i < poles.size(); ++i) {
    found.clear();
    const std::int64_t cx = cellOf(poles[i].x), cy = cellOf(poles[i].y);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        auto it = cells.find(key(cx + dx, cy + dy));
        if (it == cells.end()) continue;
        for (PoleIndex j : it->second) {
          if (static_cast<std::size_t>(j) == i) continue;
          const double ex = poles[static_cast<std::size_t>(j)].x - poles[i].x;
          const double ey = poles[static_cast<std::size_t>(j)].y - poles[i].y;
          if (ex * ex + ey * ey <= reach2) found.push_back(j);
        }
      }
    std::sort(found.begin(), found.end());
    links.insert(links.end(), found.begin(), found.end());
    offsets[i + 1] = links.size();
  }
}

}  // namespace

PoleGraph::PoleGraph(const std::vector<Pole>& poles, double step_reach, double jump_reach) {
  link(poles, step_reach, step_offsets_, step_links_);
  if (jump_reach > 0.0)
    link(poles, jump_reach, jump_offsets_, jump_links_);
  else
    jump_offsets_.assign(poles.size() + 1, 0);
}

PoleGraph::PoleGraph(const Scene& scene)
    : PoleGraph(scene.poles, scene.moves.step_reach, scene.moves.jumps ? scene.moves.jump_reach : 0.0) {}

}  // namespace liondance
