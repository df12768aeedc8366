#pragma once
// Stage 3 of the animator: sampling frame i. The timeline's drives (pelvis,
// facing, feet) at t = i / fps become both skeletons (torso, two-bone IK arms
// and legs), the lion's head held by the head dancer (lion_head.h), its
// expression (expression.h), and the cloth body hung over both backs
// (cloth.h). Metres, seconds, radians; world space, z up.

#include "liondance/animator/motion.h"
#include "rig.h"
#include "timeline.h"

namespace liondance {

/// Frame `frame` (0 ≤ frame < timeline.frame_count) of the motion, posed
/// with `rig` (fitted to the timeline's plan: fitRig). animate() is this for
/// every frame.
MotionFrame sampleFrame(const Rig& rig, const Timeline& timeline, int frame);

/// m: how far the tail dancer's farther shoulder is from its grip on the head
/// dancer's waist at frame `frame`, leaning as close as it can (at most
/// BodyDimensions::tail_max_lean_deg): what its arms must reach. fitRig
/// lengthens the tail arms to the largest of these.
double tailReachNeeded(const Rig& rig, const Timeline& timeline, int frame);

}  // namespace liondance
