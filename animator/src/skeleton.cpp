#include "skeleton.h"

#include <cmath>

#include "liondance/planner/geometry.h"

namespace liondance {

SkeletonDimensions skeletonFor(const DancerLimits& dancer, double thigh_length, double shin_length) {
  // The upper body keeps a person's proportions to the leg (the defaults are
  // for R = kReferenceLegLength), but for the lengths the planner's reach
  // uses (rule 5), which are the scene's.
  const double k = dancer.leg_length / kReferenceLegLength;
  SkeletonDimensions d;
  for (double* v : {&d.hip_half_width, &d.neck_length, &d.head_length, &d.toe_forward, &d.toe_drop}) *v *= k;
  const double arm = d.upper_arm_length + d.forearm_length;
  d.upper_arm_length *= dancer.arm_length / arm;
  d.forearm_length *= dancer.arm_length / arm;
  const double torso = d.spine_length + d.chest_length + d.shoulder_rise;
  for (double* v : {&d.spine_length, &d.chest_length, &d.shoulder_rise}) *v *= dancer.shoulder_height / torso;
  d.shoulder_half_width = 0.5 * dancer.shoulder_width;
  d.thigh_length = thigh_length;
  d.shin_length = shin_length;
  return d;
}

std::array<glm::dvec3, 2> waistGrips(const DancerPose& head_dancer, const DancerLimits& dancer) {
  const auto& j = head_dancer.joints;
  return waistGrips(dancer, j[kPelvis], facingOf(j[kLeftHip], j[kRightHip]));
}

}  // namespace liondance
