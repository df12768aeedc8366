#pragma once
// The opening both searches share (search.cpp, fewest_moves.cpp): a Plan from
// start to goal that records how long the search ran, and the answers known
// before any search: an illegal start or goal, or a goal already reached.

#include <chrono>
#include <optional>

#include "liondance/planner/plan.h"
#include "rules.h"

namespace liondance {

class SearchRun {
 public:
  SearchRun(const Configuration& start, const Configuration& goal)
      : began_(std::chrono::steady_clock::now()) {
    plan_.start = start;
    plan_.goal = goal;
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
    if (!checker.isLegal(plan_.goal)) return SearchStatus::kInvalidGoal;
    if (plan_.start == plan_.goal) {
      plan_.configurations.push_back(plan_.start);
      return SearchStatus::kFound;
    }
    return std::nullopt;
  }

 private:
  std::chrono::steady_clock::time_point began_;
  Plan plan_;
};

}  // namespace liondance
