#pragma once
// A top view of a scene and its plan as SVG, like the thesis's Fig. 4.2:
// poles drawn to scale by plate radius and shaded by the head feet's
// potential (the lower of the two: white at the goal, deeper green farther
// away, grey without potential), and every configuration's footholds, numbered in order.

#include <string>

#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"

namespace liondance {

std::string drawTopView(const Scene& scene, const Plan& plan);

}  // namespace liondance
