#pragma once
// The cloth body: its control points over both dancers' backs (cloth.cpp).

#include <vector>

#include <glm/vec3.hpp>

#include "liondance/animator/motion.h"
#include "rig.h"

namespace liondance {

/// The cloth body's `points` control points (≥ 2), evenly along a line from
/// the back of the lion's head over both dancers' backs to the tail, sagging
/// `sag` m per metre of span within each span between the anchors.
/// `tail_torso_yaw` (rad) is the tail dancer's upper body's facing.
std::vector<glm::dvec3> clothPoints(const Rig& rig, const MotionFrame& frame, double tail_torso_yaw,
                                    int points, double sag);

}  // namespace liondance
