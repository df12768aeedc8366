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
  /// m, world: where a gesture moves the lion's head from where it is held
  /// (a bow dips it, a rise lifts it); poseLionHead adds it.
  glm::dvec3 offset{0.0};
};

/// A gesture's part in the lion's head at one time: turns (rad) on top of
/// where it looks, and how far it moves along the lion's level facing and up.
struct GestureHead {
  double yaw = 0.0;
  double pitch = 0.0;  ///< nose up positive
  double roll = 0.0;
  double forward = 0.0;  ///< m
  double up = 0.0;       ///< m
};

/// The gesture of segment `seg` (kGesture) at time `t`; zero for other segments.
GestureHead gestureHead(const Timeline& timeline, const Segment& seg, double t);

/// Where the lion's mouth (the bite) is, in the lion head's frame (x right, y forward, z up), m.
inline const glm::dvec3 kLionMouth{0.0, 0.26, -0.1};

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
