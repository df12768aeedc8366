#pragma once
// glTF 2.0 binary (.glb) export of a motion: one node per joint of both
// dancers, per bone, the lion's head and each cloth body control point, with
// simple meshes, and one animation whose channels reproduce the motion file.

#include <string>

#include "liondance/animator/motion.h"
#include "liondance/planner/scene.h"

namespace liondance {

/// Writes `motion` (with the scene's poles as static meshes) to `path` through
/// a temporary file. Throws std::runtime_error when it cannot write.
void exportGlb(const std::string& path, const Scene& scene, const Motion& motion);

}  // namespace liondance
