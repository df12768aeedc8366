#pragma once
// Which search plans a scene: `planner.search` in the scene file, `plan
// --search` on the command line, `search.kind` in the plan file.

#include <array>

#include "liondance/base/enum_names.h"

namespace liondance {

enum class SearchKind {
  kBestFirst,    ///< the chapter's best-first search ordered by eq. 4.9 (SPEC §6); the default
  kFewestMoves,  ///< A* with g = moves made: a plan with the fewest moves (anytime when ε > 1)
};
/// "best_first", "fewest_moves".
inline constexpr std::array<EnumName<SearchKind>, 2> kSearchKindNames{
    {{SearchKind::kBestFirst, "best_first"}, {SearchKind::kFewestMoves, "fewest_moves"}}};

}  // namespace liondance
