#pragma once
// Two-bone inverse kinematics (hip–knee–ankle, shoulder–elbow–hand).

#include <glm/vec3.hpp>

namespace liondance {

struct TwoBoneIkResult {
  glm::dvec3 middle;  ///< knee or elbow
  glm::dvec3 end;     ///< ankle or hand: the target when reached, else the closest reachable point
  bool reached = false;
};

/// Places the middle joint of a chain root–middle–end with bone lengths
/// `upper` (root to middle) and `lower` (middle to end, both > 0) so that the
/// end reaches `target`, bending towards `bend` (a direction, world space; its
/// part along root→target is ignored). A target out of reach (too far, or
/// closer than |upper − lower|) is clamped along root→target; the result is
/// always finite and keeps both bone lengths.
TwoBoneIkResult solveTwoBoneIk(const glm::dvec3& root, const glm::dvec3& target, double upper, double lower,
                               const glm::dvec3& bend);

}  // namespace liondance
