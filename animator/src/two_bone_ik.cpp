#include "two_bone_ik.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace liondance {

namespace {

// Any unit vector perpendicular to unit `v`.
glm::dvec3 anyPerpendicular(const glm::dvec3& v) {
  const glm::dvec3 axis = std::abs(v.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(v, axis));
}

}  // namespace

TwoBoneIkResult solveTwoBoneIk(const glm::dvec3& root, const glm::dvec3& target, double upper, double lower,
                               const glm::dvec3& bend) {
  const glm::dvec3 to_target = target - root;
  const double distance = glm::length(to_target);
  // Straight down when the target sits on the root: any direction keeps the lengths.
  const glm::dvec3 dir = distance > 1e-12 ? to_target / distance : glm::dvec3(0, 0, -1);

  // Keep the triangle strictly non-degenerate so that the square root below
  // never sees a negative number.
  const double eps = 1e-9;
  const double lo = std::abs(upper - lower) + eps;
  const double hi = upper + lower - eps;
  const double reach = std::clamp(distance, lo, hi);

  glm::dvec3 side = bend - glm::dot(bend, dir) * dir;
  const double side_length = glm::length(side);
  side = side_length > 1e-9 ? side / side_length : anyPerpendicular(dir);

  // Law of cosines: the middle joint's distance along root→end and off it.
  const double along = (upper * upper + reach * reach - lower * lower) / (2.0 * reach);
  const double off = std::sqrt(std::max(0.0, upper * upper - along * along));

  TwoBoneIkResult r;
  r.middle = root + dir * along + side * off;
  r.end = root + dir * reach;
  r.reached = distance >= lo && distance <= hi;
  if (r.reached) r.end = target;
  return r;
}

}  // namespace liondance
