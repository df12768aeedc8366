// Posing frame i (stage 3): both skeletons on the timeline's drives — torso
// leaning, arms and legs by two-bone IK — the lion's head in the head
// dancer's hands, the tail dancer bent forward to the head dancer's waist,
// and the cloth body over both.

#include "poser.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "cloth.h"
#include "curves.h"
#include "expression.h"
#include "lion_head.h"
#include "liondance/planner/geometry.h"
#include "two_bone_ik.h"

namespace liondance {

namespace {

/// Direction of a torso segment pitched forward by `pitch` from vertical.
glm::dvec3 lean(double yaw, double pitch) { return kUp * std::cos(pitch) + forwardOf(yaw) * std::sin(pitch); }

/// m: the farther of the tail dancer's shoulders from its grip, the upper
/// body facing `forward` and leaning `pitch`, back straight, as
/// posePelvisAndTorso places them (the planner's tailShoulders).
double shoulderToGrips(const Rig& rig, const DancerDrive& d, const glm::dvec2& forward,
                       const std::array<glm::dvec3, 2>& grips, double pitch) {
  const auto shoulders = tailShoulders(rig.dancer, d.pelvis, forward, pitch);
  return std::max(glm::length(shoulders[0] - grips[0]), glm::length(shoulders[1] - grips[1]));
}

double naturalTailLean(const BodyDimensions& body, const DancerDrive& d) {
  return (body.tail_lean_deg + body.tail_crouch_lean_deg * d.crouch) * kDegree;
}

/// The tail dancer's forward lean: the least change from the natural one
/// that puts both hands within comfortable reach of the head dancer's waist,
/// or, when no lean up to tail_max_lean_deg does, the one that comes closest
/// (planner's closestReach: the reach rule 5 checks).
double tailLean(const Rig& rig, const DancerDrive& d, const glm::dvec2& forward,
                const std::array<glm::dvec3, 2>& grips) {
  const double reach = rig.body.comfortable_reach * (rig.tail.upper_arm_length + rig.tail.forearm_length);
  double from = std::min(naturalTailLean(rig.body, d), rig.dancer.tail_max_lean_deg * kDegree);
  if (shoulderToGrips(rig, d, forward, grips, from) <= reach) return from;
  double to = closestReach(rig.dancer, d.pelvis, forward, grips).lean;
  if (shoulderToGrips(rig, d, forward, grips, to) > reach) return to;
  // Bisection: the lean nearest the natural one, towards the closest, that reaches.
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (from + to);
    (shoulderToGrips(rig, d, forward, grips, mid) > reach ? from : to) = mid;
  }
  return to;
}

/// The tail dancer's upper body faces the head dancer's waist (planner's towardGrips).
glm::dvec2 tailTorsoForward(const DancerDrive& tail, const std::array<glm::dvec3, 2>& grips) {
  const glm::dvec3 f = forwardOf(tail.yaw);
  return towardGrips(tail.pelvis, grips, glm::dvec2(f.x, f.y));
}

/// `spine_pitch` is the fraction of `pitch` the spine takes: the head dancer's
/// back curves (0.5), the tail dancer's is straight (1), hinging at the hips.
void posePelvisAndTorso(DancerPose& pose, const DancerDrive& d, double torso_yaw, double pitch,
                        double spine_pitch, double head_pitch, const SkeletonDimensions& dims) {
  auto& j = pose.joints;
  j[kPelvis] = d.pelvis;
  j[kSpine] = j[kPelvis] + lean(torso_yaw, spine_pitch * pitch) * dims.spine_length;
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
  posePelvisAndTorso(pose, head, work.torso_yaw, work.lean, 0.5, rig.body.head_neck_pitch, rig.head);
  const auto grips = waistGrips(pose, rig.dancer);
  return closestReach(rig.dancer, tail.pelvis, tailTorsoForward(tail, grips), grips).distance;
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
  posePelvisAndTorso(f.head, head, work.torso_yaw, work.lean, 0.5, rig.body.head_neck_pitch, rig.head);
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
  const auto grips = waistGrips(f.head, rig.dancer);
  const glm::dvec2 tail_forward = tailTorsoForward(tail, grips);
  const double tail_torso_yaw = yawOf(tail_forward);
  const double tail_lean = tailLean(rig, tail, tail_forward, grips);
  posePelvisAndTorso(f.tail, tail, tail_torso_yaw, tail_lean, 1.0, rig.body.tail_neck_pitch, rig.tail);
  for (int side = 0; side < 2; ++side)
    poseArm(f.tail, side, grips[static_cast<std::size_t>(side)], tail_torso_yaw, rig.body.tail_elbow_outward,
            rig.tail);
  poseLegs(f.tail, tail, rig.tail, rig.body);

  f.body = clothPoints(rig, f, tail_torso_yaw, timeline.settings.body_points, timeline.settings.body_sag);
  return f;
}

}  // namespace liondance
