#pragma once
// The planner's answer (SPEC §4–6) and its file format "liondance-plan/1.2"
// (under the rule of base/format_version.h).

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "liondance/base/enum_names.h"
#include "liondance/base/format_version.h"
#include "liondance/planner/configuration.h"
#include "liondance/planner/search_kind.h"

namespace liondance {

struct Scene;

/// The plan format versions this program reads, oldest first; it writes the
/// last. 1.1 adds "program" and "overrides"; 1.2 adds "search" (which
/// search made the plan, and the anytime search's bound and solutions).
constexpr FormatVersion kPlanFormat10{1, 0};
constexpr FormatVersion kPlanFormat11{1, 1};
constexpr FormatVersion kPlanFormat{1, 2};

enum class SearchStatus { kFound, kNoPath, kGaveUp, kInvalidStart, kInvalidGoal };
/// "found", "no_path", "gave_up", "invalid_start", "invalid_goal".
extern const std::array<EnumName<SearchStatus>, 5> kSearchStatusNames;
const char* toString(SearchStatus status);

enum class MoveType { kWalk, kJump };
/// "walk", "jump".
extern const std::array<EnumName<MoveType>, 2> kMoveTypeNames;
/// Which pair of feet moves in a walk's first phase.
enum class WalkOrder { kNone, kHeadLeftTailRightFirst, kHeadRightTailLeftFirst };
/// "HL+TR", "HR+TL" (kNone has no name: jumps carry no order).
extern const std::array<EnumName<WalkOrder>, 2> kWalkOrderNames;
/// The name, or "" for kNone.
const char* toString(WalkOrder order);

struct Move {
  MoveType type = MoveType::kWalk;
  WalkOrder order = WalkOrder::kNone;  ///< walks only
  Configuration via{};                 ///< walks only: the configuration between the two phases
  bool turn = false;                   ///< |facing_change_deg| > turn_threshold_deg
  /// Signed change of the head dancer's facing, degrees, counter-clockwise
  /// positive seen from above, in (-180, 180].
  double facing_change_deg = 0.0;
};

struct SearchStats {
  std::uint64_t expanded = 0;   ///< configurations removed from the open list
  std::uint64_t generated = 0;  ///< legal successors inserted
  double seconds = 0.0;         ///< wall time of the search
};

/// One solution of the fewest-moves search, in the order found: the anytime
/// search (ε > 1) finds several, each with at most ε × the fewest moves.
struct AnytimeSolution {
  double epsilon = 1.0;
  std::uint64_t moves = 0;
  std::uint64_t expanded = 0;  ///< expansions when it was found, counted from the start
};

/// Which search made a plan. Plans of versions 1.0 and 1.1 were all made by
/// the best-first search.
struct SearchRecord {
  SearchKind kind = SearchKind::kBestFirst;
  /// fewest_moves: the plan has at most ε × the fewest moves (1: the fewest).
  double epsilon = 1.0;
  /// fewest_moves: every solution found, the plan's last.
  std::vector<AnytimeSolution> solutions;
};

struct Plan {
  std::string scene;
  std::string program;                 ///< "liondance 0.2.0": what wrote it ("" in a 1.0 file)
  std::vector<std::string> overrides;  ///< the scene's --set overrides (Scene::overrides)
  SearchStatus status = SearchStatus::kNoPath;
  Configuration start{};
  Configuration goal{};
  /// From start to goal when found; empty otherwise.
  std::vector<Configuration> configurations;
  /// moves[k] takes configurations[k] to configurations[k + 1].
  std::vector<Move> moves;
  SearchStats stats;
  SearchRecord search;
};

/// The plan document. `stats.seconds` is null unless `with_timing`, so that
/// the same scene always gives a byte-identical file.
nlohmann::json planToJson(const Plan& plan, bool with_timing);
/// Parses a plan document and checks it against `scene` (pole indices in
/// range, moves and configurations consistent). Throws InputError.
Plan planFromJson(const nlohmann::json& document, const std::string& file, const Scene& scene);
Plan loadPlan(const std::string& path, const Scene& scene);

}  // namespace liondance
