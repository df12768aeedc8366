#include "cost_model.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "liondance/planner/geometry.h"

namespace liondance {

CostModel::CostModel(const Scene& scene, std::array<PotentialField, 4> fields, const Configuration& start,
                     const GoalRegion& goal)
    : scene_(scene),
      fields_(std::move(fields)),
      weights_(scene.planner.weights),
      scales_(scene.planner.scales) {
  start_potential_ = potential(start);
  start_facing_ = headStance(scene, start).facing;
  goal_facing_ = headStance(scene, goal.configuration).facing;  // the head's feet only

  const DancerLimits& d = scene.dancer;
  const double automatic[4] = {2.0 * std::max(d.foot_spacing_max - d.natural_foot_spacing,
                                              d.natural_foot_spacing - d.foot_spacing_min) +
                                   std::max(d.body_distance_max - d.natural_body_distance,
                                            d.natural_body_distance - d.body_distance_min),
                               M_PI, M_PI, std::isfinite(start_potential_) ? start_potential_ : 0.0};
  for (std::size_t i = 0; i < 4; ++i) {
    if (scales_[i] == 0.0) scales_[i] = automatic[i];
    if (!(scales_[i] > 0.0)) scales_[i] = 1.0;
  }
}

double CostModel::potential(const Configuration& q) const {
  double sum = 0.0;
  for (std::size_t foot = 0; foot < 4; ++foot) sum += fields_[foot].at(q[foot]);
  return sum;
}

double CostModel::potentialPercentage(const Configuration& q) const {
  if (!(start_potential_ > 0.0) || !std::isfinite(start_potential_)) return 0.0;
  return std::clamp(potential(q) / start_potential_, 0.0, 1.0);
}

CostTerms CostModel::terms(const Configuration& q) const {
  const DancerStance head = headStance(scene_, q), tail = tailStance(scene_, q);
  const DancerLimits& d = scene_.dancer;
  CostTerms t;
  t.f1 = std::abs(head.spacing - d.natural_foot_spacing) + std::abs(tail.spacing - d.natural_foot_spacing) +
         std::abs(glm::length(head.pelvis - tail.pelvis) - d.natural_body_distance);
  t.f4 = potential(q);
  const double p = potentialPercentage(q);
  t.f2 = p * std::abs(signedAngle(head.facing, start_facing_));
  t.f3 = (1.0 - p) * std::abs(signedAngle(head.facing, goal_facing_));
  return t;
}

double CostModel::cost(const Configuration& q) const {
  const double f4 = potential(q);
  if (!std::isfinite(f4)) return f4;  // a foot on a pole without potential
  const CostTerms t = terms(q);
  return weights_[0] * t.f1 / scales_[0] + weights_[1] * t.f2 / scales_[1] + weights_[2] * t.f3 / scales_[2] +
         weights_[3] * t.f4 / scales_[3];
}

}  // namespace liondance
