#pragma once
// The planner's answer (SPEC §4–6) and its file format "liondance-plan/1.2"
// (under the rule of base/format_version.h).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "liondance/base/enum_names.h"
#include "liondance/base/format_version.h"
#include "liondance/planner/configuration.h"
#include "liondance/planner/routine.h"
#include "liondance/planner/search_kind.h"

namespace liondance {

struct Scene;

/// The plan format versions this program reads, oldest first; it writes the
/// last. 1.1 adds "program" and "overrides"; 1.2 adds "search" (which
/// search made the plan, and the anytime search's bound and solutions).
constexpr FormatVersion kPlanFormat10{1, 0};
constexpr FormatVersion kPlanFormat11{1, 1};
constexpr FormatVersion kPlanFormat12{1, 2};
/// 1.3 adds "steps" (a routine's steps as planned) and "failure" (why a
/// travel found no path). A plan with neither is still written as 1.2, byte
/// for byte as before.
constexpr FormatVersion kPlanFormat{1, 3};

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

/// One routine step as planned (plan format 1.3). A travel (and the green's
/// approach) owns moves [first_move, first_move + move_count); a gesture or a
/// hold owns none and is played on configurations[configuration].
struct PlanStep {
  int step = 0;  ///< index into Scene::routine->steps
  StepKind kind = StepKind::kHold;
  int configuration = 0;  ///< index into Plan::configurations where the step begins
  int first_move = 0;
  int move_count = 0;
};

/// Why a candidate move from a configuration is not taken (README "Why a
/// travel fails"): the first condition it breaks, each dancer's own feet
/// first, then the pair, then rule 6; kNoPotential: a legal move that puts a
/// foot on a pole with no potential (not linked to its goal pole).
enum class Rejection {
  kDistinctPoles,     ///< rule 1: two feet on one pole
  kFootSpacing,       ///< rule 3
  kLevelFeet,         ///< rule 4
  kTailBehindHead,    ///< rule 2 (a), (b) or (c)
  kFacingDifference,  ///< the facings differ by more than max_facing_difference_deg
  kReach,             ///< rule 5: the coarse body_distance bound or the arms
  kBackwards,         ///< rule 6
  kNoPotential,
};
constexpr std::size_t kRejectionCount = 8;
/// "distinct_poles", "foot_spacing", "level_feet", "tail_behind_head",
/// "facing_difference", "reach", "backwards", "no_potential".
extern const std::array<EnumName<Rejection>, kRejectionCount> kRejectionNames;

/// Why a travel found no path (plan format 1.3's "failure"; status no_path).
struct PlanFailure {
  int step = -1;        ///< the routine step that failed; -1: the scene's one travel (no routine)
  std::string pointer;  ///< "/routine/steps/3", or "/goal" without a routine
  /// Where the travel was going: the step's `to` or `head_on` (the scene's
  /// goal without a routine; for a green, the approach measured: the one
  /// whose head poles have the least potential from `from`).
  GoalRegion goal;
  /// The configuration the travel began from (the end of the previous step).
  Configuration from{};
  /// The feet whose pole in `from` has no potential (is not linked to the
  /// foot's goal pole): nothing can reach the goal then.
  std::vector<Foot> unlinked;
  /// Of every configuration reachable from `from`, the one with the least
  /// Potential (the first found of equal ones): where the search got closest.
  Configuration closest{};
  /// Share of the way: 1 − Potential(closest) / Potential(from), in [0, 1].
  double progress = 0.0;
  std::uint64_t reachable = 0;  ///< configurations reachable from `from` (with potential)
  /// Candidate moves from `closest` (every walk in both orders and every
  /// jump the scene allows, each moved foot staying or going to a neighbour)
  /// by the reason each is not taken.
  std::array<std::uint64_t, kRejectionCount> rejected{};
  /// Legal moves from `closest` (they lead only to configurations no closer).
  std::uint64_t legal = 0;
  /// A sentence when there was nothing to search (a green no head stance reaches).
  std::string note;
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
  /// A routine's steps in order (empty without a routine); together their
  /// moves are `moves`, in order.
  std::vector<PlanStep> steps;
  /// Why the travel (or the routine step) failed: status no_path only.
  std::optional<PlanFailure> failure;
};

/// The plan document. `stats.seconds` is null unless `with_timing`, so that
/// the same scene always gives a byte-identical file.
nlohmann::json planToJson(const Plan& plan, bool with_timing);
/// Parses a plan document and checks it against `scene` (pole indices in
/// range, moves and configurations consistent). Throws InputError.
Plan planFromJson(const nlohmann::json& document, const std::string& file, const Scene& scene);
Plan loadPlan(const std::string& path, const Scene& scene);

}  // namespace liondance
