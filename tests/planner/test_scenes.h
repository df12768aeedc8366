#pragma once
// Small scenes built in code for the planner's unit tests.

#include <string>
#include <vector>

#include "liondance/planner/scene.h"

namespace liondance::test {

/// A scene with the given poles, the default limits and the given start/goal.
inline Scene sceneWith(std::vector<Pole> poles, Configuration start = {0, 1, 2, 3},
                       Configuration goal = {0, 1, 2, 3}) {
  Scene s;
  s.name = "test";
  s.poles = std::move(poles);
  s.start = start;
  s.goal = goal;
  return s;
}

/// Four poles at height h: head feet at y = 1, tail feet at y = 0, x = ±0.25.
/// Head spacing 0.5, body distance 1.0, both facing +y: legal with defaults.
inline std::vector<Pole> squareOfFour(double h = 1.5) {
  return {{-0.25, 1.0, h, 0.15}, {0.25, 1.0, h, 0.15}, {-0.25, 0.0, h, 0.15}, {0.25, 0.0, h, 0.15}};
}

/// A lane of `rows` pole pairs, `spacing` apart along +y, x = ±0.3: pole 2k
/// is the left (−x) pole of row k, 2k + 1 the right. (With x = ±0.25 and
/// rows 0.5 apart a diagonal walk phase turns the two dancers exactly 90°
/// apart, which rule 2c forbids.)
inline std::vector<Pole> lanePairs(int rows, double h = 1.5, double spacing = 0.5) {
  std::vector<Pole> poles;
  for (int k = 0; k < rows; ++k) {
    poles.push_back({-0.3, spacing * k, h, 0.15});
    poles.push_back({0.3, spacing * k, h, 0.15});
  }
  return poles;
}

inline std::string scenePath(const std::string& name) {
  return std::string(LIONDANCE_SCENES_DIR) + "/" + name;
}

}  // namespace liondance::test
