// Sampling the timeline: where each dancer's pelvis, facing and feet are at
// any time of a hold, a walk phase or a jump.

#include "segment_drive.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "curves.h"
#include "liondance/base/enum_names.h"

namespace liondance {

namespace {

/// The dancer's yaw at h of a segment's turn. Each dancer turns from his
/// rest facing to his next, but the tail turns the way the head turns: their
/// facings differ by at most max_facing_difference_deg (≤ 90°) at both ends,
/// so the tail's turn is the head's within ±180°; turned independently the
/// short way, in a turn near 180° they could swing round opposite ways.
double turnYaw(const Segment& seg, int dancer, double h) {
  const double head_turn = wrapAngle(seg.rest_to[0].yaw - seg.rest_from[0].yaw);
  double turn = wrapAngle(seg.rest_to[dancer].yaw - seg.rest_from[dancer].yaw);
  if (dancer != 0) turn = head_turn + wrapAngle(turn - head_turn);
  return seg.rest_from[dancer].yaw + turn * h;
}

DancerDrive walkDrive(const Timeline& timeline, const Segment& seg, int dancer, double s) {
  DancerDrive d;
  const Rest& r0 = seg.rest_from[dancer];
  const Rest& r1 = seg.rest_to[dancer];
  const double h = smoothstep(s);
  d.pelvis = r0.pelvis + (r1.pelvis - r0.pelvis) * h;
  d.yaw = turnYaw(seg, dancer, h);
  bool swings = false;
  for (int side = 0; side < 2; ++side) {
    const int foot = footOf(dancer, side);
    if (seg.from[foot] == seg.to[foot]) {
      d.feet[side] = {ankleOn(timeline, seg.from[foot]), seg.foot_yaw_from[foot], seg.from[foot]};
      continue;
    }
    swings = true;
    if (s <= kLiftAt)
      d.feet[side] = {ankleOn(timeline, seg.from[foot]), seg.foot_yaw_from[foot], seg.from[foot]};
    else if (s >= kLandAt)
      d.feet[side] = {ankleOn(timeline, seg.to[foot]), seg.foot_yaw_to[foot], seg.to[foot]};
    else
      d.feet[side] = swingFoot(timeline, seg, foot, (s - kLiftAt) / (kLandAt - kLiftAt));
  }
  // The pelvis dips while a foot swings: zero, with zero slope, at both ends.
  if (swings) d.pelvis.z -= timeline.settings.pelvis_bob * std::pow(std::sin(kPi * s), 2);
  return d;
}

}  // namespace

DancerDrive restDrive(const Timeline& timeline, int dancer, const Configuration& q, const Rest& rest,
                      const double* foot_yaw) {
  DancerDrive d;
  d.pelvis = rest.pelvis;
  d.yaw = rest.yaw;
  for (int side = 0; side < 2; ++side) {
    const PoleIndex pole = q[footOf(dancer, side)];
    d.feet[side] = {ankleOn(timeline, pole), foot_yaw[footOf(dancer, side)], pole};
  }
  return d;
}

double swingLift(double u) { return std::sin(kPi * clamp01(u)); }

FootDrive swingFoot(const Timeline& timeline, const Segment& seg, int foot, double u) {
  const glm::dvec3 a = ankleOn(timeline, seg.from[foot]);
  const glm::dvec3 b = ankleOn(timeline, seg.to[foot]);
  const double h = smoothstep(u);
  glm::dvec3 p = a + (b - a) * h;
  p.z += (seg.swing_apex[foot] - p.z) * swingLift(u);
  return {p, lerpAngle(seg.foot_yaw_from[foot], seg.foot_yaw_to[foot], h), kNoPole};
}

double jumpTotal(const AnimationSettings& a, const Segment& seg, int dancer) {
  return seg.crouch_duration + a.jump_push_duration + seg.flight + a.jump_landing_duration +
         seg.recovery_duration[dancer];
}

double envelope(double u, double in, double out) {
  return smoothstep(u / in) * (1.0 - smoothstep((u - (1.0 - out)) / out));
}

double riseLevel(const Segment& seg, double tau) {
  const double u = seg.duration > 0 ? clamp01(tau / seg.duration) : 1.0;
  switch (seg.act) {
    case Act::kRise:
      return envelope(u, 0.35, 0.3);
    case Act::kGreenRise:
      return smoothstep(u);
    case Act::kPull:
      return 1.0 - smoothstep(u);
    default:
      return 0.0;
  }
}

DancerDrive gestureDrive(const Timeline& timeline, const Segment& seg, int dancer, double tau) {
  DancerDrive d = restDrive(timeline, dancer, seg.from, seg.rest_from[dancer], seg.foot_yaw_from);
  const AnimationSettings& a = timeline.settings;
  const double u = seg.duration > 0 ? clamp01(tau / seg.duration) : 1.0;
  const double beat = timeline.beat > 0 ? timeline.beat : 0.5;
  double crouch = 0.0;
  // How much of the crouch the pelvis sinks (the rest is the torso's slump).
  double sink = 1.0;
  switch (seg.act) {
    case Act::kBow:
      // Each bow a dip and back up: both dancers crouch with the lion's head.
      crouch = 0.8 * std::pow(std::sin(kPi * seg.times * u), 2);
      break;
    case Act::kSleep: {
      // Slumps (and stays slumped when a wake follows), breathing slowly: one breath in two beats.
      const double e = seg.times == 1 ? smoothstep(u / 0.25) : envelope(u, 0.25, 0.25);
      const double breath = 0.5 - 0.5 * std::cos(2 * kPi * tau / (2 * beat));
      crouch = e * (0.35 + 0.1 * breath);
      // Before a wake the dancers straighten their legs under the sleeping
      // lion over its last quarter, slumped still, the head down: the wake
      // begins with both standing at rest (eq. 4.10), like every step.
      if (seg.times == 1) sink = 1.0 - smoothstep((u - 0.75) / 0.25);
      break;
    }
    case Act::kWake:
      // From sleep: the slump straightens as the head lifts, the legs already straight.
      if (seg.times == 1) crouch = 0.35 * (1.0 - smoothstep(u / 0.3));
      sink = 0.0;
      break;
    case Act::kRise:
    case Act::kGreenRise:
    case Act::kPull: {
      const double e = riseLevel(seg, tau);
      if (dancer == 0) {
        const double lift = seg.rise * e;
        d.pelvis.z += lift;
        // Knees straight, the tail dancer lifts him off the poles.
        const double feet_up = lift - seg.slack[0];
        if (feet_up > 1e-9)
          for (FootDrive& f : d.feet) {
            f.ankle.z += feet_up;
            f.pole = kNoPole;
          }
      } else {
        // The tail dancer dips under him, then pushes up to straight knees.
        const double dip = std::sin(kPi * e);
        d.pelvis.z += seg.tail_push * e - 0.5 * a.jump_crouch_depth * dip;
        d.crouch = 0.5 * dip;
      }
      return d;
    }
    default:
      break;
  }
  d.pelvis.z -= a.jump_crouch_depth * crouch * sink;
  d.crouch = crouch;
  return d;
}

DancerDrive jumpDrive(const Timeline& timeline, const Segment& seg, int dancer, double tau) {
  const DancerJump& j = seg.jump[dancer];
  if (!j.jumps) return restDrive(timeline, dancer, seg.from, seg.rest_from[dancer], seg.foot_yaw_from);
  const AnimationSettings& a = timeline.settings;
  const Rest& r0 = seg.rest_from[dancer];
  const Rest& r1 = seg.rest_to[dancer];
  double t = tau - j.delay;
  DancerDrive d = restDrive(timeline, dancer, seg.from, r0, seg.foot_yaw_from);
  const glm::dvec3 zero(0.0);
  if (t <= 0) return d;
  if (t < seg.crouch_duration) {
    const double s = smoothstep(t / seg.crouch_duration);
    d.pelvis = r0.pelvis + (j.crouch0 - r0.pelvis) * s;
    d.crouch = s;
    return d;
  }
  t -= seg.crouch_duration;
  if (t < a.jump_push_duration) {
    const double s = t / a.jump_push_duration;
    d.pelvis = hermite(j.crouch0, zero, j.takeoff, j.v_takeoff, a.jump_push_duration, s);
    d.crouch = 1.0 - smoothstep(s);
    return d;
  }
  t -= a.jump_push_duration;
  if (t < seg.flight) {
    // Ballistic: the pelvis follows a parabola under gravity alone.
    const double s = t / seg.flight;
    const double h = smoothstep(s);
    d.pelvis = j.takeoff + j.v_takeoff * t - glm::dvec3(0, 0, 0.5 * a.gravity * t * t);
    d.yaw = turnYaw(seg, dancer, h);
    for (int side = 0; side < 2; ++side) {
      const int foot = footOf(dancer, side);
      glm::dvec3 offset = j.offset0[side] + (j.offset1[side] - j.offset0[side]) * h;
      offset.z += a.foot_tuck * std::sin(kPi * s);
      d.feet[side] = {d.pelvis + offset, lerpAngle(seg.foot_yaw_from[foot], seg.foot_yaw_to[foot], h),
                      kNoPole};
    }
    return d;
  }
  t -= seg.flight;
  d = restDrive(timeline, dancer, seg.to, r1, seg.foot_yaw_to);
  if (t < a.jump_landing_duration) {
    const double s = t / a.jump_landing_duration;
    d.pelvis = hermite(j.landing, j.v_landing, j.crouch1, zero, a.jump_landing_duration, s);
    d.crouch = smoothstep(s);
    return d;
  }
  t -= a.jump_landing_duration;
  if (t < seg.recovery_duration[dancer]) {
    const double s = smoothstep(t / seg.recovery_duration[dancer]);
    d.pelvis = j.crouch1 + (r1.pelvis - j.crouch1) * s;
    d.crouch = 1.0 - s;
  }
  return d;
}

DancerDrive segmentDrive(const Timeline& timeline, const Segment& seg, int dancer, double t) {
  const double tau = std::clamp(t - seg.start, 0.0, seg.duration);
  switch (seg.kind) {
    case SegmentKind::kHold:
      return restDrive(timeline, dancer, seg.from, seg.rest_from[dancer], seg.foot_yaw_from);
    case SegmentKind::kWalkPhase:
      return walkDrive(timeline, seg, dancer, seg.duration > 0 ? tau / seg.duration : 1.0);
    case SegmentKind::kJump:
      return jumpDrive(timeline, seg, dancer, tau);
    case SegmentKind::kGesture:
      return gestureDrive(timeline, seg, dancer, tau);
  }
  return {};
}

const Segment& Timeline::segmentAtFrame(int frame) const {
  const Segment* found = &segments.front();
  for (auto it = std::upper_bound(segments.begin(), segments.end(), frame,
                                  [](int f, const Segment&s) { return f < s.first_frame; });
       it != segments.begin();) {
    --it;
    if (it->frame_count > 0 || it == segments.begin()) {
      found = &*it;
      break;
    }
  }
  return *found;
}

const Segment& Timeline::segmentAtTime(double t) const {
  const int frame = static_cast<int>(std::floor(std::clamp(t, 0.0, duration()) * fps + 1e-9));
  return segmentAtFrame(std::min(frame, frame_count - 1));
}

const std::array<EnumName<SegmentKind>, 4> kSegmentEventNames{{{SegmentKind::kHold, "hold"},
                                                               {SegmentKind::kWalkPhase, "walk"},
                                                               {SegmentKind::kJump, "jump"},
                                                               {SegmentKind::kGesture, "gesture"}}};

const char* eventType(const Segment& seg) { return nameOf(kSegmentEventNames, seg.kind); }

}  // namespace liondance
