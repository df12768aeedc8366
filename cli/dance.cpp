#include "dance.h"

#include <chrono>

#include "liondance/animator/animator.h"
#include "liondance/planner/search.h"

namespace liondance::cli {

Dance planAndAnimate(const Scene& scene, const DanceRequest& request) {
  std::optional<AnimationSettings> settings;
  if (request.motion && !request.planned) settings = parseAnimationSettings(scene);
  if (request.checked) request.checked();
  Dance dance;
  if (request.plan) {
    dance.plan = request.plan();
  } else {
    const auto start = std::chrono::steady_clock::now();
    dance.plan = planScene(scene);
    dance.plan_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  if (request.planned) request.planned(dance.plan, dance.plan_ms);
  if (!request.motion || dance.plan.status != SearchStatus::kFound) return dance;
  if (!settings) settings = parseAnimationSettings(scene);
  dance.motion = animate(scene, dance.plan, *settings);
  return dance;
}

}  // namespace liondance::cli
