#include "liondance/animator/skeleton.h"

namespace liondance {

SkeletonDimensions skeletonFor(double leg_length, double thigh_length, double shin_length) {
  // The upper body keeps a person's proportions to the leg: the defaults are
  // for R = kReferenceLegLength.
  const double k = leg_length / kReferenceLegLength;
  SkeletonDimensions d;
  for (double* v : {&d.hip_half_width, &d.spine_length, &d.chest_length, &d.neck_length, &d.head_length,
                    &d.shoulder_half_width, &d.shoulder_rise, &d.upper_arm_length, &d.forearm_length,
                    &d.toe_forward, &d.toe_drop})
    *v *= k;
  d.thigh_length = thigh_length;
  d.shin_length = shin_length;
  return d;
}

std::array<glm::dvec3, 2> waistGrips(const DancerPose& head_dancer, const BodyDimensions& body) {
  const auto& j = head_dancer.joints;
  const glm::dvec3 up = body.waist_grip_rise * (j[kSpine] - j[kPelvis]);
  // Towards the back of the waist, where the tail dancer reaches from, by a
  // fraction of the hip-to-hip distance: the facing is the hips'
  // right-to-left turned by −90°.
  const glm::dvec3 across = j[kLeftHip] - j[kRightHip];
  const glm::dvec3 back = body.waist_grip_behind * glm::dvec3(-across.y, across.x, 0.0);
  return {j[kLeftHip] + up + back, j[kRightHip] + up + back};
}

}  // namespace liondance
