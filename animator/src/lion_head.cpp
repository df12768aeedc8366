// The lion's head: where the head dancer holds it, where it looks, how it
// bobs with the steps, nods after a landing and sways.

#include "lion_head.h"

#include <algorithm>
#include <cmath>

#include "curves.h"
#include "segment_drive.h"

namespace liondance {

namespace {

/// 0..1: how far the lion's head is nodded down after a landing.
double nod(const AnimationSettings& a, const Segment& seg, double t) {
  if (seg.kind != SegmentKind::kJump || !seg.jump[0].jumps) return 0.0;
  const double land = seg.start + seg.jump[0].delay + seg.crouch_duration + a.jump_push_duration + seg.flight;
  const double s = (t - land) / (a.jump_landing_duration + seg.recovery_duration[0]);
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

GestureHead gestureHead(const Timeline& timeline, const Segment& seg, double t) {
  GestureHead g;
  if (seg.kind != SegmentKind::kGesture || seg.duration <= 0) return g;
  const auto [tau, u, beat, beats] = gestureClock(timeline, seg, t);
  switch (seg.act) {
    case Act::kBow: {
      // Dips low, nose down, and comes back up, once per bow.
      const double c = std::pow(std::sin(kPi * seg.times * u), 2);
      g.pitch = -40 * kDegree * c;
      g.up = -0.22 * c;
      g.forward = 0.05 * c;
      break;
    }
    case Act::kShake: {
      // Shakes side to side, one shake a beat, easing in and out.
      const double e = envelope(u, 0.15, 0.15);
      g.yaw = 28 * kDegree * e * std::sin(2 * kPi * beats * u);
      g.roll = 6 * kDegree * e * std::sin(2 * kPi * beats * u);
      break;
    }
    case Act::kLook: {
      const double e = envelope(u, 0.3, 0.3);
      g.yaw = seg.side * 60 * kDegree * e;
      g.pitch = 6 * kDegree * e;
      g.roll = -seg.side * 8 * kDegree * e;
      break;
    }
    case Act::kLick: {
      const double e = envelope(u, 0.2, 0.2);
      g.roll = 16 * kDegree * e;
      g.pitch = (-8 + 4 * std::sin(2 * kPi * beats * u)) * kDegree * e;
      break;
    }
    case Act::kSleep: {
      const double e = seg.times == 1 ? smoothstep(u / 0.25) : envelope(u, 0.25, 0.25);
      const double breath = 0.5 - 0.5 * std::cos(2 * kPi * tau / (2 * beat));
      g.pitch = -30 * kDegree * e;
      g.up = -(0.15 + 0.02 * breath) * e;
      break;
    }
    case Act::kWake: {
      // Lifts the head (from sleep), then shivers awake: fast turns that die away.
      const double asleep = seg.times == 1 ? 1.0 - smoothstep(u / 0.3) : 0.0;
      g.pitch = -30 * kDegree * asleep;
      g.up = -0.15 * asleep;
      const double s = clamp01((u - 0.35) / 0.65);
      const double shiver = s > 0 ? std::sin(kPi * std::min(1.0, s * 4)) * (1.0 - s) : 0.0;
      const double fast = std::sin(2 * kPi * 7.0 * tau);
      g.roll = 14 * kDegree * shiver * fast;
      g.yaw = 6 * kDegree * shiver * std::sin(2 * kPi * 5.0 * tau);
      break;
    }
    case Act::kRise:
    case Act::kGreenRise:
    case Act::kPull: {
      // Held high, the nose up (the green's reach towards the bunch is the poser's).
      const double e = riseLevel(seg, tau);
      g.pitch = 18 * kDegree * e;
      g.up = 0.08 * e;
      break;
    }
    case Act::kChew: {
      const double e = envelope(u, 0.1, 0.1);
      g.pitch = 5 * kDegree * e * std::sin(2 * kPi * 2 * beats * u);
      break;
    }
    case Act::kSpit: {
      // Throws the head up and forward at the spit, then settles.
      const double e = std::sin(kPi * u) * (1.0 - u);
      g.pitch = 25 * kDegree * e;
      g.forward = 0.12 * e;
      break;
    }
    case Act::kNone:
      break;
  }
  return g;
}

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
  double lion_yaw = look_yaw + 0.5 * sway * std::sin(0.5 * sway_phase);
  double pitch = -nod(a, seg, t) * a.lion_head_nod_deg * kDegree;
  double roll = sway * std::sin(sway_phase);
  const GestureHead g = gestureHead(timeline, seg, t);
  if (seg.kind == SegmentKind::kGesture) {
    lion_yaw += g.yaw;
    pitch += g.pitch;
    roll += g.roll;
  }
  HeadWork w;
  w.rotation = glm::angleAxis(lion_yaw, kUp) * glm::angleAxis(pitch, glm::dvec3(1, 0, 0)) *
               glm::angleAxis(roll, glm::dvec3(0, 1, 0));
  // The upper body turns part-way to where the lion looks.
  w.torso_yaw = head.yaw + body.head_torso_turn * wrapAngle(lion_yaw - head.yaw);
  w.lean = (body.head_lean_deg + body.head_crouch_lean_deg * head.crouch) * kDegree;
  if (seg.kind == SegmentKind::kGesture)
    w.offset = (forwardOf(lion_yaw) * g.forward + kUp * g.up) * rig.scale;
  return w;
}

LionHeadPose poseLionHead(const Rig& rig, const Timeline& timeline, const Segment& seg, double t,
                          const HeadWork& work, const glm::dvec3& chest) {
  const LionHeadDimensions& lion = rig.lion_head;
  LionHeadPose pose;
  pose.rotation = work.rotation;
  pose.position = chest + forwardOf(work.torso_yaw) * lion.ahead_of_chest +
                  kUp * (lion.above_chest + bob(timeline.settings, seg, t));
  if (seg.kind == SegmentKind::kGesture) pose.position += work.offset;
  return pose;
}

glm::dvec3 lionHeadGrip(const Rig& rig, const LionHeadPose& lion_head, int side) {
  const LionHeadDimensions& lion = rig.lion_head;
  const double sign = side == 0 ? -1.0 : 1.0;
  return lion_head.position +
         lion_head.rotation * glm::dvec3(sign * lion.grip_half_width, -lion.grip_behind, -lion.grip_below);
}

}  // namespace liondance
