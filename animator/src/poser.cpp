// Posing frame i (stage 3): both skeletons on the timeline's drives — torso
// leaning, arms and legs by two-bone IK — the lion's head in the head
// dancer's hands, the tail dancer bent forward to the head dancer's waist,
// and the cloth body over both.

#include "poser.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>

#include "cloth.h"
#include "curves.h"
#include "expression.h"
#include "lion_head.h"
#include "liondance/base/split_mix64.h"
#include "liondance/planner/geometry.h"
#include "segment_drive.h"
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

/// The head dancer and the lion's head at one time.
struct HeadPart {
  DancerDrive drive;
  HeadWork work;
  DancerPose pose;  ///< torso and legs (the arms are posed with the lion's head)
  LionHeadPose lion_head;
  // In a gesture: the lion's head is `held` moved by `offset` times `fraction`
  // (the most of it that both hands reach); `green` while it reaches for the bunch.
  LionHeadPose held;
  glm::dvec3 offset{0.0};
  double fraction = 1.0;
  bool green = false;
};

/// Whether both of the head dancer's hands reach their grips on `lion_head`.
bool handsReach(const Rig& rig, const DancerPose& pose, const LionHeadPose& lion_head) {
  const double arm = 0.995 * (rig.head.upper_arm_length + rig.head.forearm_length);
  return glm::length(lionHeadGrip(rig, lion_head, 0) - pose.joints[kLeftShoulder]) <= arm &&
         glm::length(lionHeadGrip(rig, lion_head, 1) - pose.joints[kRightShoulder]) <= arm;
}

/// The green's reach: in the first green's rise and pull, the lion's head is
/// carried towards the bunch (its mouth onto the hang point), fully at the bite.
glm::dvec3 greenReach(const Timeline& timeline, const Segment& seg, double t, const LionHeadPose& held) {
  if (!timeline.green || seg.kind != SegmentKind::kGesture) return glm::dvec3(0.0);
  const int index = static_cast<int>(&seg - timeline.segments.data());
  const int rise = timeline.green->rise_segment;
  if (index != rise && index != rise + 1) return glm::dvec3(0.0);
  const double w = riseLevel(seg, t - seg.start);
  return w * (timeline.green->rod.hang - (held.position + held.rotation * kLionMouth));
}

/// The lion's head moved from where it is held by `fraction` of the gesture's offset.
LionHeadPose liftedHead(const HeadPart& h, double fraction) {
  LionHeadPose p = h.held;
  p.position += h.offset * fraction;
  return p;
}

HeadPart poseHeadPart(const Rig& rig, const Timeline& timeline, const Segment& seg, double t) {
  HeadPart h;
  h.drive = segmentDrive(timeline, seg, 0, t);
  h.work = headWork(rig, timeline, seg, t, h.drive);
  posePelvisAndTorso(h.pose, h.drive, h.work.torso_yaw, h.work.lean, 0.5, rig.body.head_neck_pitch, rig.head);
  h.lion_head = poseLionHead(rig, timeline, seg, t, h.work, h.pose.joints[kChest]);
  if (seg.kind == SegmentKind::kGesture) {
    // A gesture moves the head from where it is held (and the green's reach
    // carries it on towards the bunch) as far as the arms reach: the offset is
    // shortened until both hands hold their grips.
    HeadWork still = h.work;
    still.offset = glm::dvec3(0.0);
    h.held = poseLionHead(rig, timeline, seg, t, still, h.pose.joints[kChest]);
    const glm::dvec3 reach = greenReach(timeline, seg, t, h.held);
    h.green = reach != glm::dvec3(0.0);
    h.offset = h.work.offset + reach;
    h.lion_head = liftedHead(h, 1.0);
    if (!handsReach(rig, h.pose, h.lion_head)) {
      double lo = 0.0, hi = 1.0;
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (handsReach(rig, h.pose, liftedHead(h, mid)) ? lo : hi) = mid;
      }
      h.fraction = lo;
      h.lion_head = liftedHead(h, lo);
    }
  }
  return h;
}

glm::dvec3 mouthOf(const LionHeadPose& p) { return p.position + p.rotation * kLionMouth; }

constexpr int kLeafCount = 24;

/// m (for R = 0.95 m) the cloth keeps from the dancers' bodies while the lion
/// reaches for the green: what the tests ask (0.02 m), and a little more for
/// the renderer's single-precision vertices.
constexpr double kClothMargin = 0.025;

/// The spat-out leaves at time `t` (≥ the spit): each flies from the mouth
/// on a deterministic (splitmix64) velocity, tumbling, under gravity, and
/// stays where it comes down, on the floor or on a pole top.
std::vector<LeafPose> leavesAt(const Rig& rig, const Timeline& timeline, double t) {
  const TimelineGreen& g = *timeline.green;
  const LionHeadPose at_spit = poseHeadPart(rig, timeline, timeline.segmentAtTime(g.spit), g.spit).lion_head;
  const glm::dvec3 mouth = mouthOf(at_spit);
  glm::dvec3 ahead = at_spit.rotation * glm::dvec3(0.0, 1.0, 0.0);
  ahead.z = 0.0;
  ahead = glm::length(ahead) > 1e-9 ? glm::normalize(ahead) : glm::dvec3(0.0, 1.0, 0.0);
  const double gravity = timeline.settings.gravity;
  const double tau = t - g.spit;
  SplitMix64 rng{0x6C696F6E5F677265ull};  // "lion_gre"
  std::vector<LeafPose> leaves;
  leaves.reserve(kLeafCount);
  for (int i = 0; i < kLeafCount; ++i) {
    const double spread = rng.uniform(-0.8, 0.8);
    const double speed = rng.uniform(0.8, 2.4);
    const double up = rng.uniform(0.5, 2.5);
    const glm::dvec3 axis =
        glm::normalize(glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.2, 1)));
    const double spin = rng.uniform(6.0, 16.0);
    const double rest_yaw = rng.uniform(-kPi, kPi);
    const double lift = 0.002 + 0.0002 * i;  // m above what it lies on
    const glm::dvec3 v = glm::angleAxis(spread, kUp) * ahead * speed + kUp * up;
    const auto fall = [&](double surface) {  // s until it comes down onto height `surface`
      const double dz = mouth.z - surface;
      return dz <= 0 ? -1.0 : (v.z + std::sqrt(v.z * v.z + 2 * gravity * dz)) / gravity;
    };
    double land = fall(lift);
    double rest_z = lift;
    for (const Pole& p : timeline.poles) {
      const double tp = fall(p.height + lift);
      if (tp <= 0 || tp >= land) continue;
      const glm::dvec3 q = mouth + v * tp;
      if (std::hypot(q.x - p.x, q.y - p.y) < p.radius) {
        land = tp;
        rest_z = p.height + lift;
      }
    }
    LeafPose leaf;
    if (tau < land) {
      leaf.position = mouth + v * tau - glm::dvec3(0, 0, 0.5 * gravity * tau * tau);
      leaf.rotation = glm::angleAxis(spin * tau, axis) * glm::angleAxis(rest_yaw, kUp);
    } else {
      leaf.position = mouth + v * land;
      leaf.position.z = rest_z;
      leaf.rotation = glm::angleAxis(rest_yaw, kUp);
    }
    leaves.push_back(leaf);
  }
  return leaves;
}

/// The green at time `t`: whole on its rod until the bite (swung on its cord
/// towards the mouth over the last of the rise), then in the mouth, shrinking
/// while chewed, gone when eaten.
std::optional<GreenPose> greenAt(const Timeline& timeline, const Segment& seg, double t,
                                 const LionHeadPose& lion_head) {
  if (!timeline.green) return std::nullopt;
  const TimelineGreen& g = *timeline.green;
  GreenPose pose;
  if (t < g.bite) {
    pose.position = g.rod.hang;
    const int index = static_cast<int>(&seg - timeline.segments.data());
    if (index == g.rise_segment && seg.duration > 0) {
      const double catch_up = smoothstep((t - seg.start - 0.6 * seg.duration) / (0.4 * seg.duration));
      pose.position += (mouthOf(lion_head) - g.rod.hang) * catch_up;
    }
    return pose;
  }
  if (t >= g.chew_end) return std::nullopt;
  pose.on_rod = false;
  pose.position = mouthOf(lion_head);
  pose.rotation = lion_head.rotation;
  pose.scale = t < g.chew_start ? 1.0 : 1.0 - smoothstep((t - g.chew_start) / (g.chew_end - g.chew_start));
  if (pose.scale <= 0.0) return std::nullopt;
  return pose;
}

}  // namespace

double tailReachNeeded(const Rig& rig, const Timeline& timeline, int frame) {
  const double t = frame / timeline.fps;
  const Segment& seg = timeline.segmentAtFrame(frame);
  const DancerDrive tail = segmentDrive(timeline, seg, 1, t);
  const HeadPart head = poseHeadPart(rig, timeline, seg, t);
  const auto grips = waistGrips(head.pose, rig.dancer);
  return closestReach(rig.dancer, tail.pelvis, tailTorsoForward(tail, grips), grips).distance;
}

MotionFrame sampleFrame(const Rig& rig, const Timeline& timeline, int index) {
  const double t = index / timeline.fps;
  const Segment& seg = timeline.segmentAtFrame(index);
  MotionFrame f;
  f.time = t;
  const DancerDrive tail = segmentDrive(timeline, seg, 1, t);

  // Head dancer: nearly upright, holding the lion's head up in front.
  const HeadPart part = poseHeadPart(rig, timeline, seg, t);
  const DancerDrive& head = part.drive;
  const HeadWork& work = part.work;
  f.head = part.pose;
  f.lion_head = part.lion_head;
  const LionExpression expression = expressionAt(timeline, t);
  f.lion_head.jaw = expression.jaw;
  f.lion_head.eyelids = expression.eyelids;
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
  if (part.green) {
    // Reaching for the bunch, the lion's head goes only as far as the cloth
    // behind it keeps clear of both dancers' bodies and over their backs (where the bunch hangs
    // beside or behind the head, the cloth's front would sweep across the
    // head dancer's shoulders or fold back onto the tail dancer).
    const LionSkin skin = lionSkin(f, rig.scale);
    const double margin = kClothMargin * rig.scale;
    const auto clear = [&](double fraction) {
      MotionFrame g = f;
      g.lion_head = liftedHead(part, fraction);
      g.lion_head.jaw = f.lion_head.jaw;
      g.lion_head.eyelids = f.lion_head.eyelids;
      g.body = clothPoints(rig, g, tail_torso_yaw, timeline.settings.body_points, timeline.settings.body_sag);
      return clothClear(skin, g, rig.scale, margin);
    };
    if (!clear(part.fraction)) {
      double lo = 0.0, hi = part.fraction;
      for (int i = 0; i < 20; ++i) {
        const double mid = 0.5 * (lo + hi);
        (clear(mid) && handsReach(rig, f.head, liftedHead(part, mid)) ? lo : hi) = mid;
      }
      const LionHeadPose limited = liftedHead(part, lo);
      f.lion_head.position = limited.position;
      f.body = clothPoints(rig, f, tail_torso_yaw, timeline.settings.body_points, timeline.settings.body_sag);
    }
  }
  for (int side = 0; side < 2; ++side)
    poseArm(f.head, side, lionHeadGrip(rig, f.lion_head, side), work.torso_yaw, rig.body.head_elbow_outward,
            rig.head);
  f.green = greenAt(timeline, seg, t, f.lion_head);
  if (timeline.green && t >= timeline.green->spit) f.leaves = leavesAt(rig, timeline, t);
  return f;
}

}  // namespace liondance
