#pragma once
// Stage 1 of the animator: the scene, the plan and the settings resolved into
// the bodies that will dance it — every length of both skeletons (the arms
// and torso the scene's `dancer` proportions, which the planner's rule 5
// checked the plan against; the legs made long enough for every planted foot
// of the plan), and the postures, the lion's head and the cloth scaled to the
// scene's leg length R.
// Metres.

#include "body_dimensions.h"
#include "liondance/animator/animator.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"
#include "skeleton.h"

namespace liondance {

struct Timeline;

struct Rig {
  double leg_length = kReferenceLegLength;  ///< m, R of the scene (eq. 4.10)
  /// R / kReferenceLegLength: every length of the skeletons (but the legs),
  /// the lion's head and the cloth is the reference one scaled by it.
  double scale = 1.0;
  /// The scene's dancers: limits and the proportions both skeletons are built
  /// from (arm_length, shoulder_height, shoulder_width), the waist grips and
  /// the tail dancer's largest lean.
  DancerLimits dancer;
  /// The head dancer: thigh and shin as given in the settings, or automatic.
  SkeletonDimensions head;
  /// The tail dancer: the same body (its arms are never lengthened).
  SkeletonDimensions tail;
  /// m, the longest hip-to-ankle distance of a planted foot over every frame
  /// of the plan (what automatic legs reach); 0 before fitting.
  double planted_reach = 0.0;
  /// m, the farthest the tail dancer's shoulder is from its grip on the head
  /// dancer's waist at its closest lean, over every frame (a measure: at most
  /// arm_length wherever the hands hold the grips); 0 before fitting.
  double tail_reach_needed = 0.0;
  BodyDimensions body;           ///< postures (no lengths)
  LionHeadDimensions lion_head;  ///< scaled
  ClothDimensions cloth;         ///< scaled
};

/// The rig before the plan is known: proportions for R, thigh and shin as
/// given in the settings (0 when automatic), tail arms as the head dancer's.
/// Enough to build the timeline (which needs only hips and feet).
Rig unfittedRig(const Scene& scene, const AnimationSettings& settings);

/// Fits `rig` to the plan that `timeline` was built from: automatic legs
/// (thigh and shin equal, together the longer of R and planted_reach + 1 mm;
/// one of them automatic: the rest of that, at least 0.1 R), and measures
/// tail_reach_needed.
void fitRig(Rig& rig, const Timeline& timeline, const AnimationSettings& settings);

/// The whole stage: unfittedRig, the plan's timeline, fitRig.
/// Throws InputError when the plan has no path or does not fit the scene.
Rig buildRig(const Scene& scene, const Plan& plan, const AnimationSettings& settings);

}  // namespace liondance
