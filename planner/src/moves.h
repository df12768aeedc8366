#pragma once
// Moves between configurations (SPEC §4): walks in both phase orders and
// jumps, each checked against rules 1–5 at every configuration it passes
// through (a walk's via with the dancers' mid-step body facings for the
// extensions from the body: ConfigurationChecker::checkVia) and rule 6 over
// the whole move; labelled a turn when the head's facing changes by more
// than the scene's threshold.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "liondance/planner/plan.h"
#include "pole_graph.h"
#include "rules.h"

namespace liondance {

struct Successor {
  Configuration to{};
  Move move;
};

/// Every candidate move from one configuration by why it is not taken
/// (MoveGenerator::census).
struct MoveCensus {
  std::array<std::uint64_t, kRejectionCount> rejected{};
  std::uint64_t legal = 0;  ///< legal moves whose end has potential
};

class MoveGenerator {
 public:
  /// Keeps references; all must outlive the generator.
  MoveGenerator(const Scene& scene, const PoleGraph& graph, const ConfigurationChecker& checker);

  /// Appends every legal move from the legal configuration `from`: walks with
  /// phase order HL+TR first, then walks HR+TL first, then jumps (when the
  /// scene allows them). The same destination may appear more than once; the
  /// first occurrence is the preferred label. Deterministic order.
  void successors(const Configuration& from, std::vector<Successor>& out) const;

  /// Whether `move` legally takes `from` to `to` (used to check plans read
  /// from files); fills the turn label and facing change into `move`'s copy.
  bool isLegalMove(const Configuration& from, const Move& move, const Configuration& to) const;

  /// For diagnostics only (README "Why a travel fails"; not used by the
  /// searches): every candidate move from `from` — walks in both orders with
  /// each moved foot staying or going to any step neighbour, then, when the
  /// scene offers them from here, jumps with each foot staying or going to
  /// any jump neighbour — counted once, under the first condition it breaks
  /// (firstBreachVia at a walk's via, then firstBreach at its end, then rule
  /// 6), or kNoPotential when legal but `has_potential` says its end has
  /// none. Moves that change no foot are not moves and are not counted.
  MoveCensus census(const Configuration& from,
                    const std::function<bool(const Configuration&)>& has_potential) const;

  /// Labels a move from `from` to `to` with its facing change and turn flag.
  void labelTurn(const Configuration& from, const Configuration& to, Move& move) const;

 private:
  void walks(const Configuration& from, WalkOrder order, std::vector<Successor>& out) const;
  void jumps(const Configuration& from, std::vector<Successor>& out) const;

  const Scene& scene_;
  const PoleGraph& graph_;
  const ConfigurationChecker& checker_;
};

}  // namespace liondance
