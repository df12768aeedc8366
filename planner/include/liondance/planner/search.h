#pragma once
// The planner's entry point: a scene in, a plan out. The searches themselves
// (best-first, SPEC §6, and fewest-moves A*) and the pole graph, rules, moves
// and cost model they run on are private to the planner.

#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"

namespace liondance {

/// Plans a whole scene: builds the pole graph, the potential fields and the
/// cost model from the scene's settings and runs the search it names
/// (`planner.search`: best-first, or fewest-moves).
Plan planScene(const Scene& scene);

}  // namespace liondance
