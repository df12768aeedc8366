#pragma once
// The lion's head: how the head dancer works it, where it is held and where
// the hands grip it (lion_head.cpp; the poser's part for the head).

#include <glm/gtc/quaternion.hpp>

#include "liondance/animator/motion.h"
#include "rig.h"
#include "timeline.h"

namespace liondance {

/// How the head dancer works the lion's head at one time.
struct HeadWork {
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  ///< the lion's head, its own frame to world
  double torso_yaw = 0.0;                   ///< rad, the head dancer's upper body
  double lean = 0.0;                        ///< rad forward of vertical, the head dancer's torso
};

/// The lion's head looks where the head dancer's hips will face head_lead s
/// later, nods after a landing and sways; the upper body turns part-way to it.
HeadWork headWork(const Rig& rig, const Timeline& timeline, const Segment& seg, double t,
                  const DancerDrive& head);

/// The lion's head at time `t`, held in front of and above the head dancer's `chest`.
LionHeadPose poseLionHead(const Rig& rig, const Timeline& timeline, const Segment& seg, double t,
                          const HeadWork& work, const glm::dvec3& chest);

/// Where the head dancer's hand on side 0 (left) or 1 (right) holds `lion_head`.
glm::dvec3 lionHeadGrip(const Rig& rig, const LionHeadPose& lion_head, int side);

}  // namespace liondance
