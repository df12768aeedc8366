#pragma once
// The cost of a configuration (SPEC §5, eq. 4.5–4.9). Lower is better.

#include <array>
#include <utility>

#include <glm/vec2.hpp>

#include "liondance/planner/configuration.h"
#include "liondance/planner/scene.h"
#include "potential_field.h"

namespace liondance {

struct CostTerms {
  double f1 = 0.0;  ///< distance from the natural posture, metres (eq. 4.5)
  double f2 = 0.0;  ///< P · angle to the start facing, radians (eq. 4.6)
  double f3 = 0.0;  ///< (1 − P) · angle to the goal facing, radians (eq. 4.7)
  double f4 = 0.0;  ///< Potential(q): sum of the four feet's potentials (eq. 4.8)
};

class CostModel {
 public:
  /// `fields` in foot order [HL, HR, TL, TR], each spread from that foot's
  /// goal pole. Scales that the scene leaves at 0 are chosen so that each
  /// term divided by its scale lies in [0, 1] on the way from start to goal:
  ///   scale_1 = the largest f1 of any legal configuration,
  ///             2·max(d_u − s_nat, s_nat − d_l) + max(r_u − b_nat, b_nat − r_l);
  ///   scale_2 = scale_3 = π;
  ///   scale_4 = Potential(q_start).
  /// A scale that would be 0 becomes 1.
  ///
  /// For a goal region (GoalRegion::head_only) the fields of the two free
  /// feet are 0 wherever they have potential (PotentialField::goalFields), so
  /// Potential and P count the head's feet only, and f3's goal facing is the
  /// head dancer's facing on the region's two poles.
  CostModel(const Scene& scene, std::array<PotentialField, 4> fields, const Configuration& start,
            const GoalRegion& goal);
  CostModel(const Scene& scene, std::array<PotentialField, 4> fields, const Configuration& start,
            const Configuration& goal)
      : CostModel(scene, std::move(fields), start, GoalRegion::exactly(goal)) {}

  /// Potential(q); infinite when a foot stands on a pole without potential.
  double potential(const Configuration& q) const;
  /// P(q) = clamp(Potential(q) / Potential(q_start), 0, 1); 0 when the start's potential is 0.
  double potentialPercentage(const Configuration& q) const;
  CostTerms terms(const Configuration& q) const;
  /// GetCost(q) = Σ a_i · f_i(q) / scale_i (eq. 4.9); infinite when Potential(q) is.
  double cost(const Configuration& q) const;

  const std::array<double, 4>& scales() const { return scales_; }
  const std::array<double, 4>& weights() const { return weights_; }
  const PotentialField& field(Foot foot) const { return fields_[foot]; }

 private:
  const Scene& scene_;
  std::array<PotentialField, 4> fields_;
  std::array<double, 4> weights_;
  std::array<double, 4> scales_;
  double start_potential_;
  glm::dvec2 start_facing_, goal_facing_;
};

}  // namespace liondance
