#pragma once
// Sampling one segment of the timeline (private to the library): the parts
// the timeline's builder also uses, to check a swing or a flight against the
// poles before the segment is placed in time.

#include "timeline.h"

namespace liondance {

/// Foot index (Foot order) of dancer 0 (head) or 1 (tail), side 0 (left) or 1 (right).
inline int footOf(int dancer, int side) { return dancer * 2 + side; }

/// Where the ankle of a foot planted on `pole` sits.
inline const glm::dvec3& ankleOn(const Timeline& timeline, PoleIndex pole) {
  return timeline.planted_ankles[static_cast<std::size_t>(pole)];
}

/// The dancer standing at rest on `q`, feet turned as `foot_yaw` (per foot).
DancerDrive restDrive(const Timeline& timeline, int dancer, const Configuration& q, const Rest& rest,
                      const double* foot_yaw);

/// The arc's shape: up fast, over, down onto the pole (0 at both ends, 1 mid-way).
double swingLift(double u);

/// Foot `foot` of a walk phase at fraction `u` of its swing (lift to landing).
FootDrive swingFoot(const Timeline& timeline, const Segment& seg, int foot, double u);

/// A dancer in a jump segment at `tau` s from the segment's start.
DancerDrive jumpDrive(const Timeline& timeline, const Segment& seg, int dancer, double tau);

/// s from the start of a dancer's crouch to the end of its recovery.
double jumpTotal(const AnimationSettings& settings, const Segment& seg, int dancer = 0);

/// A dancer in a gesture segment at `tau` s from the segment's start: a
/// bow's crouches, sleep's slump and breathing, a rise's lift (the head
/// dancer's pelvis up, his feet leaving the poles once his knees are
/// straight; the tail dancer dipping, then pushing up to straight knees).
DancerDrive gestureDrive(const Timeline& timeline, const Segment& seg, int dancer, double tau);

/// 0..1: how far a rise, the green's rise or its pull is up at `tau` s of `seg`.
double riseLevel(const Segment& seg, double tau);

/// 0..1: a bump that eases in over the first `in` and out over the last `out` of u.
double envelope(double u, double in, double out);

}  // namespace liondance
