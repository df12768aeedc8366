#pragma once
// The dancers' skeleton: fixed proportions in the dancer's own frame
// (x right, y forward along the facing, z up), metres, scaled with the leg
// length R of the scene (values below are for R = kReferenceLegLength, 0.95 m).

#include <array>

#include <glm/vec3.hpp>

#include "body_dimensions.h"
#include "liondance/animator/motion.h"
#include "liondance/planner/scene.h"

namespace liondance {

struct SkeletonDimensions {
  double hip_half_width = 0.12;       ///< m, pelvis to each hip joint, sideways
  double spine_length = 0.2;          ///< m, pelvis to spine
  double chest_length = 0.22;         ///< m, spine to chest
  double neck_length = 0.16;          ///< m, chest to neck
  double head_length = 0.14;          ///< m, neck to head
  double shoulder_half_width = 0.18;  ///< m, chest to each shoulder, sideways
  double shoulder_rise = 0.06;        ///< m, chest to each shoulder, up
  double upper_arm_length = 0.31;     ///< m, shoulder to elbow
  double forearm_length = 0.36;       ///< m, elbow to hand (palm centre)
  double toe_forward = 0.13;          ///< m, ankle to toe, forward
  double toe_drop = 0.05;             ///< m, ankle to toe, down
  double thigh_length = 0.475;        ///< m, hip to knee
  double shin_length = 0.475;         ///< m, knee to ankle
};

/// Proportions for the scene's dancers: the arms (upper arm and forearm in
/// the defaults' ratio) together `arm_length`, spine, chest and shoulder rise
/// together `shoulder_height` (in the defaults' ratios), the shoulders
/// `shoulder_width` apart; every other length but the legs the default
/// scaled by R / kReferenceLegLength; thigh and shin as given.
SkeletonDimensions skeletonFor(const DancerLimits& dancer, double thigh_length, double shin_length);

/// Where the tail dancer's hands hold the head dancer's waist: the scene's
/// grips (planner's waistGrips: DancerLimits::waist_grip_width, _height,
/// _behind) about the head dancer's pelvis, across his hips. [left, right].
std::array<glm::dvec3, 2> waistGrips(const DancerPose& head_dancer, const DancerLimits& dancer);

}  // namespace liondance
