#include "liondance/planner/geometry.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace liondance {

double pelvisHeight(double leg_length, double spacing) {
  const double half = 0.5 * spacing;
  const double square = leg_length * leg_length - half * half;
  return square > 0.0 ? std::sqrt(square) : 0.0;
}

glm::dvec2 facingOf(const glm::dvec3& left, const glm::dvec3& right) {
  const glm::dvec2 a(left.x - right.x, left.y - right.y);
  const double length = std::sqrt(a.x * a.x + a.y * a.y);
  if (length == 0.0) return glm::dvec2(0.0);
  return glm::dvec2(a.y, -a.x) / length;
}

double signedAngle(const glm::dvec2& from, const glm::dvec2& to) {
  const double cross = from.x * to.y - from.y * to.x;
  const double dot = from.x * to.x + from.y * to.y;
  double angle = std::atan2(cross, dot);
  if (angle <= -M_PI) angle = M_PI;
  return angle;
}

DancerStance stanceOf(const Scene& scene, PoleIndex left, PoleIndex right) {
  DancerStance s;
  s.left = poleTop(scene.poles[static_cast<std::size_t>(left)]);
  s.right = poleTop(scene.poles[static_cast<std::size_t>(right)]);
  s.spacing = glm::length(s.left - s.right);
  s.mid = 0.5 * (s.left + s.right);
  s.facing = facingOf(s.left, s.right);
  s.pelvis = s.mid + glm::dvec3(0.0, 0.0, pelvisHeight(scene.dancer.leg_length, s.spacing));
  return s;
}

}  // namespace liondance
