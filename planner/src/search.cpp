#include "liondance/planner/search.h"

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "best_first_search.h"
#include "cost_model.h"
#include "failure.h"
#include "fewest_moves.h"
#include "liondance/base/format.h"
#include "liondance/planner/geometry.h"
#include "moves.h"
#include "pole_graph.h"
#include "potential_field.h"
#include "rules.h"

namespace liondance {
namespace {

// The scene's graph, rules and moves, built once, and one travel at a time
// planned on them by the scene's search.
class Travels {
 public:
  explicit Travels(const Scene& scene)
      : scene_(scene), graph_(scene), checker_(scene), moves_(scene, graph_, checker_) {}

  /// A plan from `from` to `goal` by the scene's search; a no_path plan
  /// carries its failure (step and pointer left for the caller).
  Plan travel(const Configuration& from, const GoalRegion& goal) const {
    Plan plan = search(from, goal, costFor(from, goal));
    if (plan.status == SearchStatus::kNoPath) plan.failure = explain(from, goal);
    return plan;
  }

  /// The green's approach: of the travels to each reaching head pair
  /// (greenApproaches), the one with the fewest moves, then the least turning
  /// (the sum of |facing change| over its moves), then the mouth nearest the
  /// green's pole (the lion most squarely at it), then the first in pole
  /// order; no_path when none is reached, its failure measured towards the
  /// approach whose head poles have the least potential from `from`.
  Plan green(const Configuration& from, const RoutineStep& step) const {
    const auto approaches = greenApproaches(scene_, step.green_pole, step.green_height);
    for (const auto& a : approaches)
      if (from[kHeadLeft] == a[0] && from[kHeadRight] == a[1])
        return travel(from, GoalRegion::headOn(a[0], a[1]));
    Plan best;
    ApproachRank best_rank;
    bool found = false, gave_up = false;
    SearchStats stats;
    double nearest = std::numeric_limits<double>::infinity();
    GoalRegion measured = approaches.empty() ? GoalRegion::headOn(kNoPole, kNoPole)
                                             : GoalRegion::headOn(approaches[0][0], approaches[0][1]);
    for (const auto& a : approaches) {
      const GoalRegion goal = GoalRegion::headOn(a[0], a[1]);
      const CostModel cost = costFor(from, goal);
      Plan plan = search(from, goal, cost);
      stats.expanded += plan.stats.expanded;
      stats.generated += plan.stats.generated;
      if (plan.status == SearchStatus::kFound) {
        const ApproachRank rank = rankApproach(plan, step);
        if (!found || rank < best_rank) {
          best = std::move(plan);
          best_rank = rank;
        }
        found = true;
        continue;
      }
      gave_up = gave_up || plan.status == SearchStatus::kGaveUp;
      // The head's fields the search ran on: the head poles' potential from `from`.
      const double p =
          cost.field(kHeadLeft).at(from[kHeadLeft]) + cost.field(kHeadRight).at(from[kHeadRight]);
      if (p < nearest) {
        nearest = p;
        measured = goal;
      }
    }
    if (found) {
      best.stats = stats;
      return best;
    }
    Plan failed;
    failed.start = from;
    failed.stats = stats;
    failed.status = gave_up ? SearchStatus::kGaveUp : SearchStatus::kNoPath;
    if (failed.status == SearchStatus::kNoPath) {
      if (approaches.empty()) {
        PlanFailure f;
        f.goal = measured;
        f.from = f.closest = from;
        f.note = "no pair of poles puts the lion's mouth within " + formatFixed(kGreenReach, 1) +
                 " m of pole " + std::to_string(step.green_pole) + " with the green at most " +
                 formatFixed(kGreenReachAbove, 1) + " m above the head dancer's feet";
        failed.failure = f;
      } else {
        failed.failure = explain(from, measured);
        failed.failure->note = "none of the " + std::to_string(approaches.size()) +
                               " head stances that reach the green on pole " +
                               std::to_string(step.green_pole) + " can be reached";
      }
    }
    return failed;
  }

 private:
  // How a found approach ranks: lower is better, compared in order.
  struct ApproachRank {
    std::size_t moves = 0;
    double turning = 0.0;
    double mouth = 0.0;
    bool operator<(const ApproachRank& o) const {
      if (moves != o.moves) return moves < o.moves;
      if (turning != o.turning) return turning < o.turning;
      return mouth < o.mouth;
    }
  };

  ApproachRank rankApproach(const Plan& plan, const RoutineStep& step) const {
    ApproachRank r;
    r.moves = plan.moves.size();
    for (const Move& m : plan.moves) r.turning += std::abs(m.facing_change_deg);
    const Configuration& end = plan.configurations.back();
    const DancerStance head = stanceOf(scene_, end[kHeadLeft], end[kHeadRight]);
    const Pole& g = scene_.poles[static_cast<std::size_t>(step.green_pole)];
    r.mouth = std::hypot(g.x - (head.mid.x + kGreenMouthAhead * head.facing.x),
                         g.y - (head.mid.y + kGreenMouthAhead * head.facing.y));
    return r;
  }

  CostModel costFor(const Configuration& from, const GoalRegion& goal) const {
    return CostModel(scene_, PotentialField::goalFields(scene_, graph_, goal, scene_.planner.potential), from,
                     goal);
  }

  PlanFailure explain(const Configuration& from, const GoalRegion& goal) const {
    return explainNoPath(moves_, costFor(from, goal), from, goal, scene_.planner.max_expansions);
  }

  Plan search(const Configuration& from, const GoalRegion& goal, const CostModel& cost) const {
    if (scene_.planner.search == SearchKind::kFewestMoves) {
      const MoveDistance distance(graph_, goal);
      return fewestMovesSearch(checker_, moves_, cost, distance, from, goal, scene_.planner.max_expansions,
                               {scene_.planner.epsilon, scene_.planner.epsilon_step});
    }
    SearchLimits limits;
    limits.max_expansions = scene_.planner.max_expansions;
    return bestFirstSearch(checker_, moves_, cost, from, goal, limits);
  }

  const Scene& scene_;
  const PoleGraph graph_;
  const ConfigurationChecker checker_;
  const MoveGenerator moves_;
};

Plan planRoutine(const Scene& scene, const Travels& travels) {
  Plan plan;
  plan.start = scene.start;
  plan.goal = scene.goal;
  plan.search.kind = scene.planner.search;
  plan.status = SearchStatus::kFound;
  plan.configurations.push_back(scene.start);
  const std::vector<RoutineStep>& steps = scene.routine->steps;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const RoutineStep& step = steps[i];
    PlanStep planned;
    planned.step = static_cast<int>(i);
    planned.kind = step.kind;
    planned.configuration = static_cast<int>(plan.configurations.size() - 1);
    planned.first_move = static_cast<int>(plan.moves.size());
    if (step.kind == StepKind::kTravel || step.kind == StepKind::kGreen) {
      const Configuration from = plan.configurations.back();
      Plan leg =
          step.kind == StepKind::kTravel ? travels.travel(from, step.travel) : travels.green(from, step);
      plan.stats.expanded += leg.stats.expanded;
      plan.stats.generated += leg.stats.generated;
      plan.search.epsilon = std::max(plan.search.epsilon, leg.search.epsilon);
      if (leg.status != SearchStatus::kFound) {
        plan.status = leg.status;
        if (leg.failure) {
          plan.failure = std::move(leg.failure);
          plan.failure->step = planned.step;
          plan.failure->pointer = step.pointer;
        }
        break;
      }
      for (std::size_t k = 1; k < leg.configurations.size(); ++k)
        plan.configurations.push_back(leg.configurations[k]);
      for (const Move& m : leg.moves) plan.moves.push_back(m);
      planned.move_count = static_cast<int>(leg.moves.size());
    }
    plan.steps.push_back(planned);
  }
  return plan;
}

}  // namespace

Plan planScene(const Scene& scene) {
  const auto began = std::chrono::steady_clock::now();
  const Travels travels(scene);
  Plan plan = scene.routine ? planRoutine(scene, travels)
                            : travels.travel(scene.start, GoalRegion::exactly(scene.goal));
  if (plan.failure && !scene.routine) plan.failure->pointer = "/goal";
  plan.scene = scene.name;
  plan.overrides = scene.overrides;
  plan.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return plan;
}

}  // namespace liondance
