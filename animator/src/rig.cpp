// Resolving the bodies (stage 1): proportions for the scene's leg length,
// then the legs fitted to every frame of the plan's timeline.

#include "rig.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "curves.h"
#include "poser.h"
#include "timeline.h"

namespace liondance {

namespace {

/// m: the longest hip-to-ankle distance of any planted foot over all frames,
/// which the legs must reach.
double plantedReach(const Rig& rig, const Timeline& timeline) {
  double longest = 0.0;
  for (int i = 0; i < timeline.frame_count; ++i) {
    const Segment& seg = timeline.segmentAtFrame(i);
    for (int dancer = 0; dancer < 2; ++dancer) {
      const DancerDrive d = segmentDrive(timeline, seg, dancer, i / timeline.fps);
      for (int side = 0; side < 2; ++side) {
        if (d.feet[side].pole == kNoPole) continue;
        const glm::dvec3 hip =
            d.pelvis + rightOf(d.yaw) * ((side == 0 ? -1.0 : 1.0) * rig.head.hip_half_width);
        longest = std::max(longest, glm::length(d.feet[side].ankle - hip));
      }
    }
  }
  return longest;
}

}  // namespace

Rig unfittedRig(const Scene& scene, const AnimationSettings& settings) {
  Rig rig;
  rig.leg_length = scene.dancer.leg_length;
  rig.scale = scene.dancer.leg_length / kReferenceLegLength;
  rig.dancer = scene.dancer;
  rig.head = skeletonFor(scene.dancer, settings.thigh_length, settings.shin_length);
  rig.tail = rig.head;
  rig.lion_head = LionHeadDimensions{}.scaled(rig.scale);
  rig.cloth = ClothDimensions{}.scaled(rig.scale);
  return rig;
}

void fitRig(Rig& rig, const Timeline& timeline, const AnimationSettings& settings) {
  // Legs left automatic (0) are made long enough to reach every planted foot
  // of this plan: the pelvis of eq. 4.10 is farther than R from the lower
  // foot of a dancer whose feet stand at different heights.
  const double leg = rig.leg_length;
  rig.planted_reach = plantedReach(rig, timeline);
  const double chain = std::max(leg, rig.planted_reach + 1e-3);
  double thigh = settings.thigh_length, shin = settings.shin_length;
  if (thigh <= 0 && shin <= 0) {
    thigh = shin = 0.5 * chain;
  } else if (thigh <= 0) {
    thigh = std::max(chain - shin, 0.1 * leg);
  } else if (shin <= 0) {
    shin = std::max(chain - thigh, 0.1 * leg);
  }
  rig.head = skeletonFor(rig.dancer, thigh, shin);
  rig.tail = rig.head;

  // The tail dancer's arms keep the scene's arm_length: the plan's
  // configurations hold the reach (rule 5) and the poser keeps it between
  // them. How close it comes is measured.
  double needed = 0.0;
  for (int i = 0; i < timeline.frame_count; ++i) needed = std::max(needed, tailReachNeeded(rig, timeline, i));
  rig.tail_reach_needed = needed;
}

Rig buildRig(const Scene& scene, const Plan& plan, const AnimationSettings& settings) {
  Rig rig = unfittedRig(scene, settings);
  fitRig(rig, buildTimeline(rig, scene, plan, settings), settings);
  return rig;
}

}  // namespace liondance
