#pragma once
// Derived quantities of a configuration (SPEC §2). Metres, world space, z up.

#include <array>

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

/// Rule 5 from the body (SPEC §3): where the tail dancer's hands hold the
/// head dancer's waist, and how close his shoulders come to them.

/// The waist grips [left, right] of a head dancer with pelvis `pelvis` whose
/// hips face `facing` (unit, xy): waist_grip_width / 2 to each side,
/// waist_grip_height above the pelvis, waist_grip_behind behind it.
std::array<glm::dvec3, 2> waistGrips(const DancerLimits& dancer, const glm::dvec3& pelvis,
                                     const glm::dvec2& facing);

/// The tail dancer's shoulders [left, right] with pelvis `pelvis`, the upper
/// body facing `forward` (unit, xy) and leaning `lean` rad forward of
/// vertical, the back straight: shoulder_height along the torso, then
/// shoulder_width / 2 to each side.
std::array<glm::dvec3, 2> tailShoulders(const DancerLimits& dancer, const glm::dvec3& pelvis,
                                        const glm::dvec2& forward, double lean);

/// The direction the tail dancer's upper body faces to hold `grips`: from
/// `pelvis` towards their midpoint, in the ground plane; `fallback` (unit)
/// when the midpoint is straight above or below the pelvis.
glm::dvec2 towardGrips(const glm::dvec3& pelvis, const std::array<glm::dvec3, 2>& grips,
                       const glm::dvec2& fallback);

struct TailReach {
  double lean = 0.0;      ///< rad forward of vertical, in [0, tail_max_lean_deg]
  double distance = 0.0;  ///< m, the farther shoulder from its grip, leaning `lean`
};

/// The lean in [min_lean, tail_max_lean_deg] (rad) at which the tail
/// dancer's farther shoulder comes closest to its grip, the upper body facing
/// `forward`: exact (each shoulder's distance is a sinusoid of the lean, so
/// the least of the larger one lies at a shoulder's own closest lean, where
/// the two are equal, or at an end).
TailReach closestReach(const DancerLimits& dancer, const glm::dvec3& tail_pelvis, const glm::dvec2& forward,
                       const std::array<glm::dvec3, 2>& grips, double min_lean = 0.0);

/// m, the largest pelvis-to-pelvis distance at which the tail dancer can
/// hold the head dancer's waist in the best case (both facing the same way,
/// one behind the other, any heights): the torso leaning at the best lean
/// θ in [0, tail_max_lean] plus the arm straight,
///   max_θ |h·(sin θ, cos θ) + (b, −g)| + sqrt(a² − ((w_s − w_g)/2)²)
/// in the (forward, up) plane, with h shoulder_height, b waist_grip_behind,
/// g waist_grip_height, a arm_length, w_s shoulder_width, w_g
/// waist_grip_width (0 when the arm cannot reach across). 1.2283 m for the
/// defaults (θ = 90°: 0.5610 + 0.6673).
double largestReach(const DancerLimits& dancer);

/// Degrees, [0, 180]: the angle between the head's and the tail's facings.
double facingDifferenceDeg(const DancerStance& head, const DancerStance& tail);

/// The facing of a dancer's body (pelvis and torso) in a walk's via, the
/// configuration between its two phases: halfway, the short way round, from
/// his feet-line facing before the walk, `before`, to the one after it,
/// `after` (both unit, xy): the bisector. A dancer mid-step has one foot
/// ahead of the other, so his feet line swings (about 40° on a field 0.6 m
/// by 0.5 m); his pelvis does not, it turns from where he faced to where he
/// will face. Used for the reach from the body (rule 5) and the facing limit
/// in the via, and posed by the animator; rule 2c, rule 6, turn labels and
/// the cost keep the feet-line facing (SPEC §2). When the two are opposite,
/// `before` turned counter-clockwise by 90°; when one is zero, the other.
glm::dvec2 midStepFacing(const glm::dvec2& before, const glm::dvec2& after);

}  // namespace liondance
