// Posing frame i (stage 3): both skeletons on the timeline's drives — torso
// leaning, arms and legs by two-bone IK — the lion's head in the head
// dancer's hands, the tail dancer bent forward to the head dancer's waist,
// and the cloth body over both.

#include "liondance/animator/poser.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "curves.h"
#include "liondance/animator/two_bone_ik.h"
#include "posing.h"

namespace liondance {

namespace {

/// Direction of a torso segment pitched forward by `pitch` from vertical.
glm::dvec3 lean(double yaw, double pitch) { return kUp * std::cos(pitch) + forwardOf(yaw) * std::sin(pitch); }

/// m: the farther of the tail dancer's shoulders from its grip, leaning
/// `pitch` (the spine takes half of it), as posePelvisAndTorso places them.
double shoulderToGrips(const SkeletonDimensions& t, const DancerDrive& d, double yaw,
                       const std::array<glm::dvec3, 2>& grips, double pitch) {
  const glm::dvec3 forward = forwardOf(yaw), right = rightOf(yaw) * t.shoulder_half_width;
  const glm::dvec3 spine = kUp * std::cos(0.5 * pitch) + forward * std::sin(0.5 * pitch);
  const glm::dvec3 chest = kUp * std::cos(pitch) + forward * std::sin(pitch);
  const glm::dvec3 mid = d.pelvis + spine * t.spine_length + chest * (t.chest_length + t.shoulder_rise);
  return std::max(glm::length(mid - right - grips[0]), glm::length(mid + right - grips[1]));
}

double naturalTailLean(const BodyDimensions& body, const DancerDrive& d) {
  return (body.tail_lean_deg + body.tail_crouch_lean_deg * d.crouch) * kDegree;
}

/// The lean, between the natural one and the most, that brings the shoulders
/// closest to the grips (golden-section search).
double closestPitch(const Rig& rig, const DancerDrive& d, double yaw,
                    const std::array<glm::dvec3, 2>& grips) {
  const SkeletonDimensions& t = rig.tail;
  // 30 rounds narrow 75° down to 4e-7 rad; each round evaluates once.
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = naturalTailLean(rig.body, d), b = rig.body.tail_max_lean_deg * kDegree;
  double c = b - g * (b - a), e = a + g * (b - a);
  double fc = shoulderToGrips(t, d, yaw, grips, c), fe = shoulderToGrips(t, d, yaw, grips, e);
  for (int i = 0; i < 30; ++i) {
    if (fc < fe) {
      b = e;
      e = c;
      fe = fc;
      c = b - g * (b - a);
      fc = shoulderToGrips(t, d, yaw, grips, c);
    } else {
      a = c;
      c = e;
      fc = fe;
      e = a + g * (b - a);
      fe = shoulderToGrips(t, d, yaw, grips, e);
    }
  }
  return 0.5 * (a + b);
}

/// The tail dancer's forward lean: the least, from the natural one, that puts
/// both hands within comfortable reach of the head dancer's waist.
double tailLean(const Rig& rig, const DancerDrive& d, double yaw, const std::array<glm::dvec3, 2>& grips) {
  const SkeletonDimensions& t = rig.tail;
  const double reach = rig.body.comfortable_reach * (t.upper_arm_length + t.forearm_length);
  double lo = naturalTailLean(rig.body, d);
  if (shoulderToGrips(t, d, yaw, grips, lo) <= reach) return lo;
  double hi = closestPitch(rig, d, yaw, grips);
  if (shoulderToGrips(t, d, yaw, grips, hi) > reach) return hi;
  // Bisection: the least lean between the natural one and the closest that reaches.
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (shoulderToGrips(t, d, yaw, grips, mid) > reach ? lo : hi) = mid;
  }
  return hi;
}

/// The tail dancer's upper body faces the head dancer's waist.
double tailTorsoYaw(const DancerDrive& tail, const std::array<glm::dvec3, 2>& grips) {
  glm::dvec3 toward = 0.5 * (grips[0] + grips[1]) - tail.pelvis;
  toward.z = 0;
  return glm::length(toward) > 1e-6 ? std::atan2(-toward.x, toward.y) : tail.yaw;
}

void posePelvisAndTorso(DancerPose& pose, const DancerDrive& d, double torso_yaw, double pitch,
                        double head_pitch, const SkeletonDimensions& dims) {
  auto& j = pose.joints;
  j[kPelvis] = d.pelvis;
  j[kSpine] = j[kPelvis] + lean(torso_yaw, 0.5 * pitch) * dims.spine_length;
  j[kChest] = j[kSpine] + lean(torso_yaw, pitch) * dims.chest_length;
  j[kNeck] = j[kChest] + lean(torso_yaw, head_pitch * pitch) * dims.neck_length;
  j[kHeadJoint] = j[kNeck] + lean(torso_yaw, head_pitch * pitch) * dims.head_length;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? -1.0 : 1.0;
    j[side == 0 ? kLeftShoulder : kRightShoulder] = j[kChest] + lean(torso_yaw, pitch) * dims.shoulder_rise +
                                                    rightOf(torso_yaw) * (sign * dims.shoulder_half_width);
    j[side == 0 ? kLeftHip : kRightHip] = j[kPelvis] + rightOf(d.yaw) * (sign * dims.hip_half_width);
  }
}

/// Arm `side` reaching for `grip`, the elbow bending down and `outward` sideways.
void poseArm(DancerPose& pose, int side, const glm::dvec3& grip, double torso_yaw, double outward,
             const SkeletonDimensions& dims) {
  const double sign = side == 0 ? -1.0 : 1.0;
  const Joint shoulder = side == 0 ? kLeftShoulder : kRightShoulder;
  const glm::dvec3 bend = rightOf(torso_yaw) * (outward * sign) - kUp;
  const TwoBoneIkResult ik =
      solveTwoBoneIk(pose.joints[shoulder], grip, dims.upper_arm_length, dims.forearm_length, bend);
  pose.joints[side == 0 ? kLeftElbow : kRightElbow] = ik.middle;
  pose.joints[side == 0 ? kLeftHand : kRightHand] = ik.end;
}

void poseLegs(DancerPose& pose, const DancerDrive& d, const SkeletonDimensions& dims,
              const BodyDimensions& body) {
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? -1.0 : 1.0;
    const Joint hip = side == 0 ? kLeftHip : kRightHip;
    // Knees bend forward along the facing, a little outward.
    const glm::dvec3 bend = forwardOf(d.yaw) + rightOf(d.yaw) * (body.knee_outward * sign);
    const FootDrive& foot = d.feet[side];
    const TwoBoneIkResult ik =
        solveTwoBoneIk(pose.joints[hip], foot.ankle, dims.thigh_length, dims.shin_length, bend);
    pose.joints[side == 0 ? kLeftKnee : kRightKnee] = ik.middle;
    pose.joints[side == 0 ? kLeftAnkle : kRightAnkle] = ik.end;
    pose.joints[side == 0 ? kLeftToe : kRightToe] =
        ik.end + forwardOf(foot.yaw) * dims.toe_forward - kUp * dims.toe_drop;
  }
  pose.contact_left = d.feet[0].pole;
  pose.contact_right = d.feet[1].pole;
}

}  // namespace

double tailReachNeeded(const Rig& rig, const Timeline& timeline, int frame) {
  const double t = frame / timeline.fps;
  const Segment& seg = timeline.segmentAtFrame(frame);
  const DancerDrive head = segmentDrive(timeline, seg, 0, t);
  const DancerDrive tail = segmentDrive(timeline, seg, 1, t);
  const HeadWork work = headWork(rig, timeline, seg, t, head);
  DancerPose pose;
  posePelvisAndTorso(pose, head, work.torso_yaw, work.lean, rig.body.head_neck_pitch, rig.head);
  const auto grips = waistGrips(pose, rig.body);
  const double yaw = tailTorsoYaw(tail, grips);
  return shoulderToGrips(rig.tail, tail, yaw, grips, closestPitch(rig, tail, yaw, grips));
}

MotionFrame sampleFrame(const Rig& rig, const Timeline& timeline, int index) {
  const double t = index / timeline.fps;
  const Segment& seg = timeline.segmentAtFrame(index);
  MotionFrame f;
  f.time = t;
  const DancerDrive head = segmentDrive(timeline, seg, 0, t);
  const DancerDrive tail = segmentDrive(timeline, seg, 1, t);

  // Head dancer: nearly upright, holding the lion's head up in front.
  const HeadWork work = headWork(rig, timeline, seg, t, head);
  posePelvisAndTorso(f.head, head, work.torso_yaw, work.lean, rig.body.head_neck_pitch, rig.head);
  f.lion_head = poseLionHead(rig, timeline, seg, t, work, f.head.joints[kChest]);
  const LionExpression expression = expressionAt(timeline, t);
  f.lion_head.jaw = expression.jaw;
  f.lion_head.eyelids = expression.eyelids;
  for (int side = 0; side < 2; ++side)
    poseArm(f.head, side, lionHeadGrip(rig, f.lion_head, side), work.torso_yaw, rig.body.head_elbow_outward,
            rig.head);
  poseLegs(f.head, head, rig.head, rig.body);

  // Tail dancer: bent forward towards the head dancer's waist, as far as
  // the hands need to hold it.
  const auto grips = waistGrips(f.head, rig.body);
  const double tail_torso_yaw = tailTorsoYaw(tail, grips);
  const double tail_lean = tailLean(rig, tail, tail_torso_yaw, grips);
  posePelvisAndTorso(f.tail, tail, tail_torso_yaw, tail_lean, rig.body.tail_neck_pitch, rig.tail);
  for (int side = 0; side < 2; ++side)
    poseArm(f.tail, side, grips[static_cast<std::size_t>(side)], tail_torso_yaw, rig.body.tail_elbow_outward,
            rig.tail);
  poseLegs(f.tail, tail, rig.tail, rig.body);

  f.body = clothPoints(rig, f, tail_torso_yaw, timeline.settings.body_points, timeline.settings.body_sag);
  return f;
}

}  // namespace liondance
