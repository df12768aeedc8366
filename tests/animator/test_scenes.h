#pragma once
// Small scenes and plans built in code, so the animator's tests do not
// depend on the planner's choices.

#include <cmath>

#include "liondance/planner/geometry.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"

namespace liondance::test {

/// Two rows of poles along +y, 0.5 m apart (left row x = −0.25, right x = +0.25),
/// tops stepping between 1.2 and 1.5 m; pole 2i is left, 2i + 1 right in row i.
/// Two extra poles at the end (indices 2 * rows ...) let the head turn right.
inline Scene laneScene(int rows = 8) {
  Scene s;
  s.name = "test_lane";
  for (int i = 0; i < rows; ++i) {
    const double h = 1.2 + 0.1 * (i % 4);
    s.poles.push_back({-0.25, 0.5 * i, h, 0.15});
    s.poles.push_back({0.25, 0.5 * i, h + 0.05, 0.15});
  }
  const double y = 0.5 * rows;
  s.poles.push_back({-0.05, y + 0.05, 1.3, 0.15});  // turned left foot
  s.poles.push_back({0.4, y - 0.2, 1.3, 0.15});     // turned right foot
  return s;
}

inline PoleIndex leftPole(int row) { return 2 * row; }
inline PoleIndex rightPole(int row) { return 2 * row + 1; }
inline Configuration rows(int head, int tail) {
  return {leftPole(head), rightPole(head), leftPole(tail), rightPole(tail)};
}

inline double facingChangeDeg(const Scene& s, const Configuration& a, const Configuration& b) {
  return signedAngle(headStance(s, a).facing, headStance(s, b).facing) * 180.0 / 3.14159265358979323846;
}

/// A walk of one row (HL+TR first), a jump of two rows, walks of one row
/// (HR+TL first, then HL+TR), and a turning walk onto the extra poles.
inline Plan lanePlan(const Scene& s, int rows_in_scene = 8) {
  Plan p;
  p.scene = s.name;
  p.status = SearchStatus::kFound;
  p.configurations.push_back(rows(2, 0));
  auto walk = [&](Configuration via, Configuration to, WalkOrder order) {
    Move m;
    m.type = MoveType::kWalk;
    m.order = order;
    m.via = via;
    m.facing_change_deg = facingChangeDeg(s, p.configurations.back(), to);
    m.turn = std::abs(m.facing_change_deg) > 25.0;
    p.moves.push_back(m);
    p.configurations.push_back(to);
  };
  walk({leftPole(3), rightPole(2), leftPole(0), rightPole(1)}, rows(3, 1),
       WalkOrder::kHeadLeftTailRightFirst);
  Move jump;
  jump.type = MoveType::kJump;
  p.moves.push_back(jump);
  p.configurations.push_back(rows(5, 3));
  walk({leftPole(5), rightPole(6), leftPole(4), rightPole(3)}, rows(6, 4),
       WalkOrder::kHeadRightTailLeftFirst);
  walk({leftPole(7), rightPole(6), leftPole(4), rightPole(5)}, rows(7, 5),
       WalkOrder::kHeadLeftTailRightFirst);
  // The head steps onto the two extra poles: its facing turns right.
  const PoleIndex turned_left = 2 * rows_in_scene, turned_right = 2 * rows_in_scene + 1;
  walk({turned_left, rightPole(7), leftPole(5), rightPole(6)},
       {turned_left, turned_right, leftPole(6), rightPole(6)}, WalkOrder::kHeadLeftTailRightFirst);
  p.start = p.configurations.front();
  p.goal = p.configurations.back();
  return p;
}

}  // namespace liondance::test
