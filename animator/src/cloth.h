#pragma once
// The cloth body: its control points over both dancers' backs (cloth.cpp).

#include <vector>

#include <glm/vec3.hpp>

#include "liondance/animator/lion_skin.h"
#include "liondance/animator/motion.h"
#include "rig.h"

namespace liondance {

/// The cloth body's `points` control points (≥ 2), evenly along a line from
/// the back of the lion's head over both dancers' backs to the tail, sagging
/// `sag` m per metre of span within each span between the anchors.
/// `tail_torso_yaw` (rad) is the tail dancer's upper body's facing.
std::vector<glm::dvec3> clothPoints(const Rig& rig, const MotionFrame& frame, double tail_torso_yaw,
                                    int points, double sag);

/// Whether the cloth and its fringe, posed on `frame` as a renderer draws
/// them (`skin`: lionSkin for the frame), keep `margin` m from the dancers'
/// bodies (each torso: pelvis-spine-chest 0.11 m, chest-neck 0.08 m; the
/// shoulders, 0.06 m round the line between them; the hips, 0.09 m; the tail
/// dancer's head, 0.10 m round neck-head; for R = 0.95 m, scaled by `k`) and
/// cover both backs (cloth straight above the tail dancer's pelvis, spine and
/// chest and the head dancer's chest).
bool clothClear(const LionSkin& skin, const MotionFrame& frame, double k, double margin);

}  // namespace liondance
