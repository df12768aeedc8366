#pragma once
// The opening both searches share (search.cpp, fewest_moves.cpp): a Plan from
// start to a goal (a configuration or a GoalRegion) that records how long the search ran, and the answers
// known before any search: an illegal start or goal, or a goal already reached.

#include <chrono>
#include <optional>

#include "liondance/planner/plan.h"
#include "rules.h"

namespace liondance {

class SearchRun {
 public:
  SearchRun(const Configuration& start, const Configuration& goal)
      : SearchRun(start, GoalRegion::exactly(goal)) {}
  /// A run to a goal region: the plan's goal is the region's configuration
  /// (kNoPole for the feet it leaves free).
  SearchRun(const Configuration& start, const GoalRegion& goal)
      : began_(std::chrono::steady_clock::now()), goal_(goal) {
    plan_.start = start;
    plan_.goal = goal.configuration;
  }

  Plan& plan() { return plan_; }

  /// The plan with `status` and the seconds since the run began.
  Plan finish(SearchStatus status) {
    plan_.status = status;
    plan_.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began_).count();
    return plan_;
  }

  /// kInvalidStart, kInvalidGoal, or kFound with the start as the whole path
  /// when it is the goal; nothing when there is a search to run.
  std::optional<SearchStatus> settledBeforeSearch(const ConfigurationChecker& checker) {
    if (!checker.isLegal(plan_.start)) return SearchStatus::kInvalidStart;
    if (!goal_.head_only && !checker.isLegal(plan_.goal)) return SearchStatus::kInvalidGoal;
    if (goal_.head_only && !checker.dancerFeetLegal(plan_.goal[kHeadLeft], plan_.goal[kHeadRight]))
      return SearchStatus::kInvalidGoal;
    if (goal_.contains(plan_.start)) {
      plan_.configurations.push_back(plan_.start);
      return SearchStatus::kFound;
    }
    return std::nullopt;
  }

 private:
  std::chrono::steady_clock::time_point began_;
  GoalRegion goal_;
  Plan plan_;
};

}  // namespace liondance
