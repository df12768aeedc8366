#pragma once
// Stage 3 of the animator: sampling frame i. The timeline's drives (pelvis,
// facing, feet) at t = i / fps become both skeletons (torso, two-bone IK arms
// and legs), the lion's head held by the head dancer, and the cloth body
// hung over both backs. Metres, seconds, radians; world space, z up.

#include <vector>

#include <glm/vec3.hpp>

#include "liondance/animator/motion.h"
#include "liondance/animator/rig.h"
#include "liondance/animator/timeline.h"

namespace liondance {

/// Frame `frame` (0 ≤ frame < timeline.frame_count) of the motion, posed
/// with `rig` (fitted to the timeline's plan: fitRig). animate() is this for
/// every frame.
MotionFrame sampleFrame(const Rig& rig, const Timeline& timeline, int frame);

/// The lion's expression at time `t` (s): the jaw breathes half-open, gathers
/// shut in a jump's crouch, gapes in flight and snaps shut on the landing,
/// snaps open into a turn; the eyelids blink every
/// AnimationSettings::blink_interval s (±35 %, a seeded pattern), squeeze
/// shut on a landing and stay open through a turn. A function of the
/// timeline and `t` only.
LionExpression expressionAt(const Timeline& timeline, double t);

/// m: how far the tail dancer's farther shoulder is from its grip on the head
/// dancer's waist at frame `frame`, leaning as close as it can (at most
/// BodyDimensions::tail_max_lean_deg): what its arms must reach. fitRig
/// lengthens the tail arms to the largest of these.
double tailReachNeeded(const Rig& rig, const Timeline& timeline, int frame);

/// The cloth body's `points` control points (≥ 2), evenly along a line from
/// the back of the lion's head over both dancers' backs to the tail, sagging
/// `sag` m per metre of span within each span between the anchors.
/// `tail_torso_yaw` (rad) is the tail dancer's upper body's facing.
std::vector<glm::dvec3> clothPoints(const Rig& rig, const MotionFrame& frame, double tail_torso_yaw,
                                    int points, double sag);

}  // namespace liondance
