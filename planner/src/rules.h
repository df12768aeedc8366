#pragma once
// Legality of one configuration, rules 1–5 (SPEC §3), and rule 6 (no walking
// backwards, eq. 4.3) for a move between two configurations.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "liondance/planner/configuration.h"
#include "liondance/planner/geometry.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"

namespace liondance {

enum class Rule : int {
  kNone = 0,                ///< legal
  kDistinctPoles = 1,       ///< rule 1
  kTailBehindHead = 2,      ///< rule 2 (a), (b) or (c)
  kFootSpacing = 3,         ///< rule 3
  kLevelFeet = 4,           ///< rule 4
  kCoupling = 5,            ///< rule 5
  kNoWalkingBackwards = 6,  ///< rule 6, moves only
};

/// "distinct poles", "tail behind head", ... "no walking backwards".
const char* ruleName(Rule rule);

/// For diagnostics (README "Why a travel fails"): the first condition a
/// configuration breaks, finer than Rule. Each dancer's own feet first (two
/// feet on one pole, foot spacing, level feet: head, then tail), then the
/// pair (one pole under both dancers, tail behind head, the facing limit,
/// the reach: rule 5's coarse bound or the arms). Empty when legal.
std::optional<Rejection> firstBreach(const Scene& scene, const Configuration& q);
/// The same for a walk's `via` from `from` to `to`, with the mid-step body
/// facings for the facing limit and the reach (as checkVia).
std::optional<Rejection> firstBreachVia(const Scene& scene, const Configuration& from,
                                        const Configuration& via, const Configuration& to);
/// Each dancer's own feet only (the first three conditions above) for the
/// pair (left, right); empty when they hold.
std::optional<Rejection> dancerFeetBreach(const Scene& scene, PoleIndex left, PoleIndex right);

class ConfigurationChecker {
 public:
  /// Keeps a reference to `scene`, which must outlive the checker.
  explicit ConfigurationChecker(const Scene& scene);

  /// The first rule (in the chapter's order) that `q` breaks; kNone when legal.
  /// Pole indices must be in range.
  Rule check(const Configuration& q) const;
  bool isLegal(const Configuration& q) const { return check(q) == Rule::kNone; }

  /// The first rule that a walk's `via` (between its phases, SPEC §4) from
  /// `from` to `to` breaks. As check(via), except that for the two
  /// extensions from the body, the facing limit and the reach (rule 5), each
  /// dancer's body faces midStepFacing of his feet-line facings in `from`
  /// and `to`; rule 2c keeps the feet-line facings.
  Rule checkVia(const Configuration& from, const Configuration& via, const Configuration& to) const;
  /// checkVia's rules that do not depend on where the walk ends: all but the
  /// facing limit and the reach. Move generation prunes with it.
  bool viaShapeLegal(const Configuration& via) const;
  /// The rest of checkVia, for a `via` that is viaShapeLegal: the facing
  /// limit and the reach with the body facings.
  bool viaBodyLegal(const Configuration& from, const Configuration& via, const Configuration& to) const;

  /// viaShapeLegal(via) with the via's stances given.
  bool viaShapeLegalWith(const Configuration& via, const DancerStance& head, const DancerStance& tail) const;
  /// isLegal(q) for a `q` whose stances are given (headStance(q), tailStance(q)):
  /// the same answer, with the cheap rules first. Move generation computes
  /// each moved dancer's stance once for many candidates.
  bool isLegalWith(const Configuration& q, const DancerStance& head, const DancerStance& tail) const;
  /// viaBodyLegal with the via's stances and both dancers' body facings in
  /// it (midStepFacing of their feet-line facings before and after) given.
  bool viaBodyLegalWith(const DancerStance& via_head, const DancerStance& via_tail,
                        const glm::dvec2& head_body, const glm::dvec2& tail_body) const;

  /// Rules 1, 3 and 4 for one dancer's two feet alone: a necessary condition
  /// that move generation uses to prune before checking whole configurations.
  bool dancerFeetLegal(PoleIndex left, PoleIndex right) const;

  /// A sentence saying which rule `q` breaks, for which dancer, and by how
  /// much; "legal" when it breaks none.
  std::string explain(const Configuration& q) const;

  const Scene& scene() const { return scene_; }

 private:
  const Scene& scene_;
  double facing_limit_cos_;        ///< cos of max_facing_difference_deg
  std::vector<glm::dvec2> leans_;  ///< (cos, sin) of a few leans the tail dancer may take
};

/// Rule 6, eq. 4.3: D · E > 0 with D the head's midpoint displacement (xy)
/// from `from` to `to`, E the head's facing in `from`.
bool walksForward(const Scene& scene, const Configuration& from, const Configuration& to);

}  // namespace liondance
