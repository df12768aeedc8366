// Prints, for each scene file given, how the coupled pair holds together in
// its plan: the tail dancer's arm (shoulder to palm), the largest head–tail
// facing difference over the plan's configurations (and every walk's via,
// with the bodies' mid-step facings),
// and the farthest a tail hand is from its grip over every frame. The table
// of issue 12 in the README is this program's output. Not a test.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include <glm/geometric.hpp>

#include "liondance/animator/animator.h"
#include "liondance/planner/geometry.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "rig.h"
#include "skeleton.h"

using namespace liondance;

int main(int argc, char** argv) {
  std::printf(
      "| scene | status | moves | tail arm (m) | largest facing difference (°) | farthest hand from grip (m) "
      "|\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (int i = 1; i < argc; ++i) {
    Scene scene;
    try {
      scene = loadScene(argv[i]);
    } catch (const std::exception& e) {
      std::printf("| %s | invalid: %s | | | | |\n", argv[i], e.what());
      continue;
    }
    const Plan plan = planScene(scene);
    if (plan.status != SearchStatus::kFound) {
      std::printf("| %s | %s | | | | |\n", scene.name.c_str(), nameOf(kSearchStatusNames, plan.status));
      continue;
    }
    double facing = 0.0;
    auto measure = [&](const glm::dvec2& head, const glm::dvec2& tail) {
      facing = std::max(facing, std::abs(signedAngle(head, tail)) * 180.0 / M_PI);
    };
    for (const Configuration& q : plan.configurations)
      measure(headStance(scene, q).facing, tailStance(scene, q).facing);
    // In a walk's via the bodies face midStepFacing (the extensions' facing there).
    for (std::size_t k = 0; k < plan.moves.size(); ++k)
      if (plan.moves[k].type == MoveType::kWalk) {
        const Configuration &a = plan.configurations[k], &b = plan.configurations[k + 1];
        measure(midStepFacing(headStance(scene, a).facing, headStance(scene, b).facing),
                midStepFacing(tailStance(scene, a).facing, tailStance(scene, b).facing));
      }
    const AnimationSettings settings = parseAnimationSettings(scene);
    const Rig rig = buildRig(scene, plan, settings);
    const Motion motion = animate(scene, plan, settings);
    double hands = 0.0, arm_lo = 1e9, arm_hi = 0.0;
    std::size_t worst_frame = 0;
    for (std::size_t k = 0; k < motion.frames.size(); ++k) {
      const MotionFrame& f = motion.frames[k];
      const auto grips = waistGrips(f.head, scene.dancer);
      const double off = std::max(glm::length(f.tail.joints[kLeftHand] - grips[0]),
                                  glm::length(f.tail.joints[kRightHand] - grips[1]));
      if (off > hands) {
        hands = off;
        worst_frame = k;
      }
      for (auto [s, e, h] : {std::array<Joint, 3>{kLeftShoulder, kLeftElbow, kLeftHand},
                             std::array<Joint, 3>{kRightShoulder, kRightElbow, kRightHand}}) {
        const double arm = glm::length(f.tail.joints[e] - f.tail.joints[s]) +
                           glm::length(f.tail.joints[h] - f.tail.joints[e]);
        arm_lo = std::min(arm_lo, arm);
        arm_hi = std::max(arm_hi, arm);
      }
    }
    (void)rig;
    std::printf("| %s | found | %zu | %.3f–%.3f | %.0f | %.3f (frame %zu of %zu) |\n", scene.name.c_str(),
                plan.moves.size(), arm_lo, arm_hi, facing, hands, worst_frame, motion.frames.size());
  }
}
