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

double jumpTotal(const AnimationSettings& a, const Segment& seg) {
  return a.jump_crouch_duration + a.jump_push_duration + seg.flight + a.jump_landing_duration +
         a.jump_recovery_duration;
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
  if (t < a.jump_crouch_duration) {
    const double s = smoothstep(t / a.jump_crouch_duration);
    d.pelvis = r0.pelvis + (j.crouch0 - r0.pelvis) * s;
    d.crouch = s;
    return d;
  }
  t -= a.jump_crouch_duration;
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
  if (t < a.jump_recovery_duration) {
    const double s = smoothstep(t / a.jump_recovery_duration);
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

const std::array<EnumName<SegmentKind>, 3> kSegmentEventNames{
    {{SegmentKind::kHold, "hold"}, {SegmentKind::kWalkPhase, "walk"}, {SegmentKind::kJump, "jump"}}};

const char* eventType(const Segment& seg) { return nameOf(kSegmentEventNames, seg.kind); }

}  // namespace liondance
