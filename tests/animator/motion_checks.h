#pragma once
// Believability of a motion, as numbers (the test list). Each check
// returns the worst value it found, so a failing test prints how far off it is.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>

#include "liondance/animator/animator.h"
#include "liondance/planner/geometry.h"
#include "liondance/planner/plan.h"
#include "skeleton.h"

namespace liondance::test {

inline const DancerPose& dancerOf(const MotionFrame& f, int d) { return d == 0 ? f.head : f.tail; }
inline PoleIndex contactOf(const DancerPose& p, int side) {
  return side == 0 ? p.contact_left : p.contact_right;
}
inline Joint ankleOf(int side) { return side == 0 ? kLeftAnkle : kRightAnkle; }
inline Joint toeOf(int side) { return side == 0 ? kLeftToe : kRightToe; }

/// m: the most a foot (ankle or toe) moves between two frames while it stays planted on one pole.
inline double plantedFootDrift(const Motion& m) {
  double worst = 0.0;
  for (std::size_t i = 1; i < m.frames.size(); ++i)
    for (int d = 0; d < 2; ++d)
      for (int side = 0; side < 2; ++side) {
        const DancerPose& a = dancerOf(m.frames[i - 1], d);
        const DancerPose& b = dancerOf(m.frames[i], d);
        if (contactOf(a, side) == kNoPole || contactOf(a, side) != contactOf(b, side)) continue;
        for (Joint j : {ankleOf(side), toeOf(side)})
          worst = std::max(worst, glm::length(b.joints[j] - a.joints[j]));
      }
  return worst;
}

/// m: the farthest a foot lands (and every first frame on a pole) from its pole-top
/// centre, raised by the ankle height.
inline double landingError(const Scene& scene, const Motion& m, double ankle_height) {
  double worst = 0.0;
  for (std::size_t i = 0; i < m.frames.size(); ++i)
    for (int d = 0; d < 2; ++d)
      for (int side = 0; side < 2; ++side) {
        const PoleIndex pole = contactOf(dancerOf(m.frames[i], d), side);
        if (pole == kNoPole) continue;
        if (i > 0 && contactOf(dancerOf(m.frames[i - 1], d), side) == pole) continue;
        const glm::dvec3 top =
            poleTop(scene.poles[static_cast<std::size_t>(pole)]) + glm::dvec3(0, 0, ankle_height);
        worst = std::max(worst, glm::length(dancerOf(m.frames[i], d).joints[ankleOf(side)] - top));
      }
  return worst;
}

/// m: the largest change of any bone's length over all frames.
inline double boneLengthChange(const Motion& m) {
  double worst = 0.0;
  for (int d = 0; d < 2; ++d)
    for (const Bone& b : kBones) {
      double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
      for (const MotionFrame& f : m.frames) {
        const double l = glm::length(dancerOf(f, d).joints[b.child] - dancerOf(f, d).joints[b.parent]);
        lo = std::min(lo, l);
        hi = std::max(hi, l);
      }
      worst = std::max(worst, hi - lo);
    }
  return worst;
}

/// m/s: the fastest any joint of either dancer moves between two frames.
inline double fastestJoint(const Motion& m) {
  double worst = 0.0;
  for (std::size_t i = 1; i < m.frames.size(); ++i) {
    const double dt = m.frames[i].time - m.frames[i - 1].time;
    for (int d = 0; d < 2; ++d)
      for (int j = 0; j < kJointCount; ++j)
        worst = std::max(
            worst,
            glm::length(dancerOf(m.frames[i], d).joints[j] - dancerOf(m.frames[i - 1], d).joints[j]) / dt);
  }
  return worst;
}

/// Where the scene puts the tail dancer's hands on the head dancer's waist
/// (README, rule 5), from the head dancer's pose: about the pelvis, across
/// the hips (left to right hip turned by −90° faces forward), half the grip
/// width to each side, the grip height up, the grip distance behind. Written
/// here from the definition, not with the animator's or planner's code.
inline std::array<glm::dvec3, 2> sceneGrips(const DancerLimits& d, const DancerPose& head) {
  const glm::dvec3 pelvis = head.joints[kPelvis];
  const glm::dvec3 across = head.joints[kLeftHip] - head.joints[kRightHip];
  const glm::dvec3 forward = glm::normalize(glm::dvec3(across.y, -across.x, 0.0));
  const glm::dvec3 right(forward.y, -forward.x, 0.0);
  const glm::dvec3 centre = pelvis - forward * d.waist_grip_behind + glm::dvec3(0, 0, d.waist_grip_height);
  return {centre - right * (0.5 * d.waist_grip_width), centre + right * (0.5 * d.waist_grip_width)};
}

/// m: the farthest a tail dancer's hand is from its grip on the head dancer's waist.
inline double handsFromWaist(const Scene& scene, const Motion& m) {
  double worst = 0.0;
  for (const MotionFrame& f : m.frames) {
    const auto grips = sceneGrips(scene.dancer, f.head);
    worst = std::max(worst, glm::length(f.tail.joints[kLeftHand] - grips[0]));
    worst = std::max(worst, glm::length(f.tail.joints[kRightHand] - grips[1]));
  }
  return worst;
}

/// m: the farthest any arm of either dancer (shoulder to elbow plus elbow to
/// palm) is from the scene's arm_length, over every frame.
inline double armLengthError(const Scene& scene, const Motion& m) {
  double worst = 0.0;
  for (const MotionFrame& f : m.frames)
    for (int d = 0; d < 2; ++d)
      for (const auto& arm : {std::array<Joint, 3>{kLeftShoulder, kLeftElbow, kLeftHand},
                              std::array<Joint, 3>{kRightShoulder, kRightElbow, kRightHand}}) {
        const auto& j = dancerOf(f, d).joints;
        const double length = glm::length(j[arm[1]] - j[arm[0]]) + glm::length(j[arm[2]] - j[arm[1]]);
        worst = std::max(worst, std::abs(length - scene.dancer.arm_length));
      }
  return worst;
}

/// Degrees: the largest angle between the head dancer's and the tail
/// dancer's hips (left to right hip turned by −90°) over every frame.
inline double framesFacingDifferenceDeg(const Motion& m) {
  double worst = 0.0;
  for (const MotionFrame& f : m.frames) {
    const glm::dvec3 a = f.head.joints[kLeftHip] - f.head.joints[kRightHip];
    const glm::dvec3 b = f.tail.joints[kLeftHip] - f.tail.joints[kRightHip];
    const double c = (a.x * b.x + a.y * b.y) / (std::hypot(a.x, a.y) * std::hypot(b.x, b.y));
    worst = std::max(worst, std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / 3.14159265358979323846);
  }
  return worst;
}

/// Degrees: the largest angle between the head's and the tail's facings over
/// the plan's configurations, each facing its feet's left-to-right turned by
/// −90° (SPEC §2), and every walk's configuration between phases, where each
/// dancer's body faces midway (the short way) between his facings before and
/// after the walk (the README's mid-step facing, computed here as their sum).
inline double largestFacingDifferenceDeg(const Scene& scene, const Plan& plan) {
  auto facing = [&](const Configuration& q, int dancer) {
    const Pole& a = scene.poles[static_cast<std::size_t>(q[2 * dancer])];
    const Pole& b = scene.poles[static_cast<std::size_t>(q[2 * dancer + 1])];
    return glm::normalize(glm::dvec2(a.y - b.y, -(a.x - b.x)));
  };
  auto midway = [](const glm::dvec2& u, const glm::dvec2& v) {
    const glm::dvec2 sum = u + v;
    return glm::length(sum) < 1e-12 ? glm::dvec2(-u.y, u.x) : glm::normalize(sum);
  };
  double worst = 0.0;
  auto measure = [&](const glm::dvec2& head, const glm::dvec2& tail) {
    const double c = glm::dot(head, tail);
    worst = std::max(worst, std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / 3.14159265358979323846);
  };
  for (const Configuration& q : plan.configurations) measure(facing(q, 0), facing(q, 1));
  for (std::size_t k = 0; k < plan.moves.size(); ++k)
    if (plan.moves[k].type == MoveType::kWalk) {
      const Configuration &a = plan.configurations[k], &b = plan.configurations[k + 1];
      measure(midway(facing(a, 0), facing(b, 0)), midway(facing(a, 1), facing(b, 1)));
    }
  return worst;
}

/// m: the deepest any foot point (ankle, toe) is below the top of a pole it is over
/// (which is also how deep it is inside that pole), or below the ground.
inline double footBelowPoleTop(const Scene& scene, const Motion& m) {
  double worst = 0.0;
  for (const MotionFrame& f : m.frames)
    for (int d = 0; d < 2; ++d)
      for (int side = 0; side < 2; ++side)
        for (Joint j : {ankleOf(side), toeOf(side)}) {
          const glm::dvec3& p = dancerOf(f, d).joints[j];
          worst = std::max(worst, -p.z);
          for (const Pole& pole : scene.poles)
            if (std::hypot(p.x - pole.x, p.y - pole.y) < pole.radius)
              worst = std::max(worst, pole.height - p.z);
        }
  return worst;
}

/// m: at every frame where an event starts (and the last), the farthest a dancer
/// with both feet planted has its pelvis from eq. 4.10 over its feet.
inline double restPelvisError(const Scene& scene, const Motion& m) {
  double worst = 0.0;
  auto check = [&](const MotionFrame& f) {
    for (int d = 0; d < 2; ++d) {
      const DancerPose& p = dancerOf(f, d);
      if (p.contact_left == kNoPole || p.contact_right == kNoPole) continue;
      const DancerStance s = stanceOf(scene, p.contact_left, p.contact_right);
      worst = std::max(worst, glm::length(p.joints[kPelvis] - s.pelvis));
    }
  };
  // Where a step or a walk phase begins the dancers stand at rest; a
  // routine's events inside an action (a take-off, a landing, the bite, the
  // chew, the spit) come mid-move.
  for (const MotionEvent& e : m.events)
    if (e.type == "walk" || e.type == "jump" || e.type == "turn" || e.type == "hold" || e.type == "gesture")
      check(m.frames.at(static_cast<std::size_t>(e.frame)));
  check(m.frames.back());
  return worst;
}

inline bool allFinite(const Motion& m) {
  auto ok = [](const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  for (const MotionFrame& f : m.frames) {
    if (!std::isfinite(f.time)) return false;
    for (int d = 0; d < 2; ++d)
      for (const glm::dvec3& j : dancerOf(f, d).joints)
        if (!ok(j)) return false;
    if (!ok(f.lion_head.position)) return false;
    const glm::dquat& q = f.lion_head.rotation;
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w))
      return false;
    for (const glm::dvec3& b : f.body)
      if (!ok(b)) return false;
  }
  return true;
}

}  // namespace liondance::test
