#pragma once
// Derived quantities of a configuration (SPEC §2). Metres, world space, z up.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "liondance/planner/configuration.h"
#include "liondance/planner/scene.h"

namespace liondance {

/// Top centre P_i of pole i: where a foot on it stands.
inline glm::dvec3 poleTop(const Pole& p) { return {p.x, p.y, p.height}; }

/// Pelvis height over the feet's midpoint, eq. 4.10: sqrt(R² − (D/2)²).
/// Clamped to 0 when D ≥ 2R (scenes with d_u ≥ 2R are rejected on load).
double pelvisHeight(double leg_length, double spacing);

/// Facing of a dancer with feet at `left`, `right`: (a_y, −a_x) normalised,
/// a = (left − right)_xy. Zero when the feet coincide in xy.
glm::dvec2 facingOf(const glm::dvec3& left, const glm::dvec3& right);

/// Signed angle from `from` to `to`, radians, counter-clockwise positive, in (−π, π].
double signedAngle(const glm::dvec2& from, const glm::dvec2& to);

struct DancerStance {
  glm::dvec3 left, right;
  double spacing = 0.0;  ///< |left − right|, 3-D
  glm::dvec3 mid;        ///< (left + right) / 2
  glm::dvec2 facing;     ///< unit, or zero
  glm::dvec3 pelvis;     ///< mid + (0, 0, H), eq. 4.10
};

DancerStance stanceOf(const Scene& scene, PoleIndex left, PoleIndex right);
inline DancerStance headStance(const Scene& s, const Configuration& q) {
  return stanceOf(s, q[kHeadLeft], q[kHeadRight]);
}
inline DancerStance tailStance(const Scene& s, const Configuration& q) {
  return stanceOf(s, q[kTailLeft], q[kTailRight]);
}

}  // namespace liondance
