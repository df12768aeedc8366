#pragma once
// A scene's "routine" (README "The routine"): a performance as an ordered
// list of steps played on a drum beat — travels planned by the scene's search
// from where the previous step ended, gestures in place, the green (採青),
// holds. A scene without a routine is one travel from `start` to `goal`.

#include <array>
#include <string>
#include <vector>

#include "liondance/base/enum_names.h"
#include "liondance/planner/configuration.h"

namespace liondance {

struct Scene;

/// Where a travel ends: one whole configuration, or a goal region — any legal
/// configuration whose head dancer stands with HL on `configuration[kHeadLeft]`
/// and HR on `configuration[kHeadRight]` (the tail lands wherever the search
/// finds; its two entries are kNoPole).
struct GoalRegion {
  Configuration configuration{kNoPole, kNoPole, kNoPole, kNoPole};
  bool head_only = false;

  GoalRegion() = default;
  // Not an aggregate: a braced list of four poles stays a Configuration.
  GoalRegion(const Configuration& q, bool head_only_) : configuration(q), head_only(head_only_) {}

  static GoalRegion exactly(const Configuration& q) { return {q, false}; }
  static GoalRegion headOn(PoleIndex head_left, PoleIndex head_right) {
    return {{head_left, head_right, kNoPole, kNoPole}, true};
  }
  bool contains(const Configuration& q) const {
    if (head_only)
      return q[kHeadLeft] == configuration[kHeadLeft] && q[kHeadRight] == configuration[kHeadRight];
    return q == configuration;
  }
  /// The feet the region fixes: all four, or HL and HR.
  std::size_t fixedFeet() const { return head_only ? 2 : 4; }
};

enum class StepKind { kTravel, kGesture, kGreen, kHold };
/// "travel", "gesture", "green", "hold".
extern const std::array<EnumName<StepKind>, 4> kStepKindNames;

enum class Gesture { kBow, kShake, kLook, kLick, kSleep, kWake, kRise };
/// "bow", "shake", "look", "lick", "sleep", "wake", "rise".
extern const std::array<EnumName<Gesture>, 7> kGestureNames;

enum class Side { kLeft, kRight };
/// "left", "right".
extern const std::array<EnumName<Side>, 2> kSideNames;

/// One step of a routine, as read from `/routine/steps/N`.
struct RoutineStep {
  StepKind kind = StepKind::kHold;
  std::string pointer;  ///< "/routine/steps/3": every message about the step names it

  // kTravel
  GoalRegion travel;  ///< "to" (exact) or "head_on" (a region)

  // kGesture
  Gesture gesture = Gesture::kBow;
  int beats = 4;            ///< whole beats the gesture lasts (all of its times together)
  int times = 1;            ///< bow: how many bows ("times": 3 for a greeting)
  Side side = Side::kLeft;  ///< look: which way

  // kGreen: the bunch hangs `green_height` m above pole `green_pole`'s plate
  PoleIndex green_pole = kNoPole;
  double green_height = 1.6;

  // kHold
  int hold_beats = 4;
};

/// Where the head dancer reaches a green (README "The routine", the green):
/// standing with HL on `head_left` and HR on `head_right`, the lion's mouth
/// is kGreenMouthAhead m ahead of the midpoint of his feet along his facing
/// (ground plane); he reaches a green hanging `height` m above pole
/// `pole`'s plate when the pole's axis is within kGreenReach m of the mouth
/// (ground plane) and the bunch hangs at most kGreenReachAbove m above his
/// feet's mean height (the rise: the tail dancer lifts him) and not below
/// them.
constexpr double kGreenMouthAhead = 0.3;  ///< m
constexpr double kGreenReach = 0.5;       ///< m
constexpr double kGreenReachAbove = 2.6;  ///< m
constexpr double kGreenHeightMin = 0.5;   ///< m above the plate: a `green`'s height range
constexpr double kGreenHeightMax = 2.5;   ///< m
bool headReachesGreen(const Scene& scene, PoleIndex head_left, PoleIndex head_right, PoleIndex pole,
                      double height);
/// Every head pair (HL, HR), in index order, whose two feet keep the
/// dancer's own rules (1, 3, 4) and that reaches the green: the approaches a
/// green step's travel searches.
std::vector<std::array<PoleIndex, 2>> greenApproaches(const Scene& scene, PoleIndex pole, double height);

struct Routine {
  double tempo_bpm = 120.0;  ///< [40, 240]
  std::vector<RoutineStep> steps;
  /// Seconds per beat.
  double beat() const { return 60.0 / tempo_bpm; }
};

}  // namespace liondance
