#include "liondance/planner/routine.h"

#include <cmath>

#include "liondance/planner/geometry.h"
#include "liondance/planner/scene.h"

namespace liondance {

const std::array<EnumName<StepKind>, 4> kStepKindNames{{
    {StepKind::kTravel, "travel"},
    {StepKind::kGesture, "gesture"},
    {StepKind::kGreen, "green"},
    {StepKind::kHold, "hold"},
}};

const std::array<EnumName<Gesture>, 7> kGestureNames{{
    {Gesture::kBow, "bow"},
    {Gesture::kShake, "shake"},
    {Gesture::kLook, "look"},
    {Gesture::kLick, "lick"},
    {Gesture::kSleep, "sleep"},
    {Gesture::kWake, "wake"},
    {Gesture::kRise, "rise"},
}};

const std::array<EnumName<Side>, 2> kSideNames{{{Side::kLeft, "left"}, {Side::kRight, "right"}}};

bool headReachesGreen(const Scene& scene, PoleIndex head_left, PoleIndex head_right, PoleIndex pole,
                      double height) {
  const DancerStance head = stanceOf(scene, head_left, head_right);
  const Pole& p = scene.poles[static_cast<std::size_t>(pole)];
  const double mouth_x = head.mid.x + kGreenMouthAhead * head.facing.x;
  const double mouth_y = head.mid.y + kGreenMouthAhead * head.facing.y;
  if (std::hypot(p.x - mouth_x, p.y - mouth_y) > kGreenReach) return false;
  const double above = p.height + height - head.mid.z;
  return above >= 0.0 && above <= kGreenReachAbove;
}

std::vector<std::array<PoleIndex, 2>> greenApproaches(const Scene& scene, PoleIndex pole, double height) {
  const DancerLimits& d = scene.dancer;
  const Pole& g = scene.poles[static_cast<std::size_t>(pole)];
  // A foot of a reaching head stands within this of the green's pole.
  const double near = kGreenReach + kGreenMouthAhead + 0.5 * d.foot_spacing_max + 1e-9;
  std::vector<PoleIndex> around;
  for (std::size_t i = 0; i < scene.poles.size(); ++i)
    if (std::hypot(scene.poles[i].x - g.x, scene.poles[i].y - g.y) <= near)
      around.push_back(static_cast<PoleIndex>(i));
  std::vector<std::array<PoleIndex, 2>> out;
  for (PoleIndex l : around)
    for (PoleIndex r : around) {
      if (l == r) continue;
      const Pole& a = scene.poles[static_cast<std::size_t>(l)];
      const Pole& b = scene.poles[static_cast<std::size_t>(r)];
      const double spacing = std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                                       (a.height - b.height) * (a.height - b.height));
      if (spacing < d.foot_spacing_min || spacing > d.foot_spacing_max ||
          std::abs(a.height - b.height) > d.max_height_difference)
        continue;
      if (headReachesGreen(scene, l, r, pole, height)) out.push_back({l, r});
    }
  return out;
}

}  // namespace liondance
