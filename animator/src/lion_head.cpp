// The lion's head: where the head dancer holds it, where it looks, how it
// bobs with the steps, nods after a landing and sways.

#include "lion_head.h"

#include <cmath>

#include "curves.h"

namespace liondance {

namespace {

/// 0..1: how far the lion's head is nodded down after a landing.
double nod(const AnimationSettings& a, const Segment& seg, double t) {
  if (seg.kind != SegmentKind::kJump || !seg.jump[0].jumps) return 0.0;
  const double land =
      seg.start + seg.jump[0].delay + a.jump_crouch_duration + a.jump_push_duration + seg.flight;
  const double s = (t - land) / (a.jump_landing_duration + a.jump_recovery_duration);
  return s > 0 && s < 1 ? std::pow(std::sin(kPi * s), 2) : 0.0;
}

/// m the lion's head rises (then dips) with each step of the head dancer.
double bob(const AnimationSettings& a, const Segment& seg, double t) {
  if (seg.kind != SegmentKind::kWalkPhase || seg.duration <= 0) return 0.0;
  if (seg.from[kHeadLeft] == seg.to[kHeadLeft] && seg.from[kHeadRight] == seg.to[kHeadRight]) return 0.0;
  const double s = (t - seg.start) / seg.duration;
  return a.lion_head_bob * std::sin(2 * kPi * clamp01(s)) * std::sin(kPi * clamp01(s));
}

}  // namespace

HeadWork headWork(const Rig& rig, const Timeline& timeline, const Segment& seg, double t,
                  const DancerDrive& head) {
  const AnimationSettings& a = timeline.settings;
  const BodyDimensions& body = rig.body;
  // The lion's head looks where the lion is going: the head dancer's hips'
  // facing a little ahead in time, so it leads into every turn.
  const double look_yaw = driveAt(timeline, 0, t + a.head_lead).yaw;
  const double sway_phase = 2 * kPi * t / a.lion_head_sway_period;
  const double sway = a.lion_head_sway_deg * kDegree;
  // The slow working sway: roll, and half as much yaw at half the rate.
  const double lion_yaw = look_yaw + 0.5 * sway * std::sin(0.5 * sway_phase);
  const double pitch = -nod(a, seg, t) * a.lion_head_nod_deg * kDegree;
  const double roll = sway * std::sin(sway_phase);
  HeadWork w;
  w.rotation = glm::angleAxis(lion_yaw, kUp) * glm::angleAxis(pitch, glm::dvec3(1, 0, 0)) *
               glm::angleAxis(roll, glm::dvec3(0, 1, 0));
  // The upper body turns part-way to where the lion looks.
  w.torso_yaw = head.yaw + body.head_torso_turn * wrapAngle(lion_yaw - head.yaw);
  w.lean = (body.head_lean_deg + body.head_crouch_lean_deg * head.crouch) * kDegree;
  return w;
}

LionHeadPose poseLionHead(const Rig& rig, const Timeline& timeline, const Segment& seg, double t,
                          const HeadWork& work, const glm::dvec3& chest) {
  const LionHeadDimensions& lion = rig.lion_head;
  LionHeadPose pose;
  pose.rotation = work.rotation;
  pose.position = chest + forwardOf(work.torso_yaw) * lion.ahead_of_chest +
                  kUp * (lion.above_chest + bob(timeline.settings, seg, t));
  return pose;
}

glm::dvec3 lionHeadGrip(const Rig& rig, const LionHeadPose& lion_head, int side) {
  const LionHeadDimensions& lion = rig.lion_head;
  const double sign = side == 0 ? -1.0 : 1.0;
  return lion_head.position +
         lion_head.rotation * glm::dvec3(sign * lion.grip_half_width, -lion.grip_behind, -lion.grip_below);
}

}  // namespace liondance
