#pragma once
// Plan, then animate: the glue that render, animate and batch share. It
// lives in cli/ because it joins two stages (the planner's search and the
// animator), and the animator sees only the planner's contract, not its
// search.

#include <functional>
#include <optional>

#include "liondance/animator/motion.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"

namespace liondance::cli {

struct DanceRequest {
  /// The plan to animate (animate --plan); empty: search the scene.
  std::function<Plan()> plan;
  /// Animate the plan when it was found; false: the plan alone.
  bool motion = true;
  /// After the animation settings are read and before the plan (animate
  /// loads the export's meshes here, so a bad asset fails before a search).
  std::function<void()> checked;
  /// After the plan and before the motion, with the search's milliseconds
  /// (batch records and writes the plan). With it the animation settings are
  /// read after it, so that the plan is kept when they are wrong.
  std::function<void(const Plan&, double plan_ms)> planned;
};

struct Dance {
  Plan plan;
  double plan_ms = 0.0;          ///< the search's wall time (0 for a given plan)
  std::optional<Motion> motion;  ///< when asked for and the plan was found
};

/// Reads the scene's animation settings (first, so that a typo in the
/// section fails before a long search, unless `planned` is given), makes or
/// takes the plan, and animates it when it was found. InputError for a bad
/// section or plan file.
Dance planAndAnimate(const Scene& scene, const DanceRequest& request = {});

}  // namespace liondance::cli
