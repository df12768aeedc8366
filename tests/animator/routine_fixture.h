#pragma once
// A routine on the lane scene of test_scenes.h, built in code (the planner's
// routine is another stage's): a greeting of three bows, a travel (a walk and
// a jump), every gesture, the green ahead of the lane's end (two walks of
// approach), a hold, the turning walk and a last bow.

#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"
#include "test_scenes.h"

namespace liondance::test {

inline RoutineStep gestureStep(Gesture g, int beats, int times = 1, Side side = Side::kLeft) {
  RoutineStep s;
  s.kind = StepKind::kGesture;
  s.gesture = g;
  s.beats = beats;
  s.times = times;
  s.side = side;
  return s;
}

/// The lane with a routine at `tempo_bpm`; the green hangs `green_height` m
/// above the lane's extra pole 2·rows (just ahead of the last row).
inline Scene routineScene(double tempo_bpm = 120.0, double green_height = 2.4) {
  Scene s = laneScene();
  s.name = "test_routine";
  Routine r;
  r.tempo_bpm = tempo_bpm;
  auto add = [&](RoutineStep step) {
    step.pointer = "/routine/steps/" + std::to_string(r.steps.size());
    r.steps.push_back(step);
  };
  add(gestureStep(Gesture::kBow, 6, 3));  // 0
  RoutineStep travel;
  travel.kind = StepKind::kTravel;
  travel.travel = GoalRegion::exactly(rows(5, 3));
  add(travel);                                           // 1: a walk and a jump
  add(gestureStep(Gesture::kLook, 4, 1, Side::kLeft));   // 2
  add(gestureStep(Gesture::kLook, 4, 1, Side::kRight));  // 3
  add(gestureStep(Gesture::kShake, 4));                  // 4
  add(gestureStep(Gesture::kLick, 4));                   // 5
  add(gestureStep(Gesture::kSleep, 6));                  // 6
  add(gestureStep(Gesture::kWake, 4));                   // 7
  add(gestureStep(Gesture::kRise, 4));                   // 8
  RoutineStep green;
  green.kind = StepKind::kGreen;
  green.green_pole = 16;
  green.green_height = green_height;
  add(green);  // 9: two walks of approach
  RoutineStep hold;
  hold.kind = StepKind::kHold;
  hold.hold_beats = 2;
  add(hold);  // 10
  RoutineStep turn;
  turn.kind = StepKind::kTravel;
  add(turn);                              // 11: the turning walk
  add(gestureStep(Gesture::kBow, 2, 1));  // 12
  s.routine = r;
  return s;
}

/// lanePlan's five moves, owned by the routine's steps as the planner would.
inline Plan routinePlan(const Scene& s) {
  Plan p = lanePlan(s);
  auto step = [&](int index, StepKind kind, int configuration, int first_move, int move_count) {
    PlanStep ps;
    ps.step = index;
    ps.kind = kind;
    ps.configuration = configuration;
    ps.first_move = first_move;
    ps.move_count = move_count;
    p.steps.push_back(ps);
  };
  step(0, StepKind::kGesture, 0, 0, 0);
  step(1, StepKind::kTravel, 0, 0, 2);
  for (int i = 2; i <= 8; ++i) step(i, StepKind::kGesture, 2, 2, 0);
  step(9, StepKind::kGreen, 2, 2, 2);
  step(10, StepKind::kHold, 4, 4, 0);
  step(11, StepKind::kTravel, 4, 4, 1);
  step(12, StepKind::kGesture, 5, 5, 0);
  return p;
}

}  // namespace liondance::test
