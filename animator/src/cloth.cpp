// The cloth body: control points evenly along a line from the back of the
// lion's head over the head dancer's shoulders, the tail dancer's head, upper
// back and hips to the tail, sagging within each span.

#include "cloth.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "curves.h"

namespace liondance {

std::vector<glm::dvec3> clothPoints(const Rig& rig, const MotionFrame& f, double tail_torso_yaw, int n,
                                    double sag) {
  const ClothDimensions& c = rig.cloth;
  const auto& h = f.head.joints;
  const auto& t = f.tail.joints;
  // The lion head's facing, level: the cloth leaves the head dancer's shoulders behind him.
  glm::dvec3 ahead = f.lion_head.rotation * glm::dvec3(0.0, 1.0, 0.0);
  ahead.z = 0.0;
  ahead = glm::length(ahead) > 1e-9 ? glm::normalize(ahead) : glm::dvec3(0.0, 1.0, 0.0);
  // Out of the tail dancer's back (he bends forward): square to his spine, up and back.
  const glm::dvec3 spine = t[kChest] - t[kPelvis];
  glm::dvec3 tail_back = glm::cross(rightOf(tail_torso_yaw), spine);
  tail_back = glm::length(tail_back) > 1e-9 ? glm::normalize(tail_back) : kUp;
  // Over the head dancer's back: behind his chest, but at most half-way back to
  // the tail dancer's head (the less the tail dancer leans, the closer it
  // comes). From there to over the tail dancer's head, wherever his lean puts
  // it, the cloth climbs or drops no more steeply than c.max_slope: the
  // lower anchor is raised, else a head higher than the head dancer's back
  // pokes through the cloth in front of it, or the cloth dropping to a head
  // tucked low behind cuts the head dancer's shoulders.
  glm::dvec3 over_tail_head = t[kHeadJoint] + kUp * c.above_tail_head;
  const double gap = std::max(0.0, glm::dot(h[kChest] - t[kHeadJoint], ahead));
  glm::dvec3 over_head_back =
      h[kChest] + kUp * c.above_head_chest - ahead * std::min(c.behind_head_chest, 0.5 * gap);
  const glm::dvec3 run = over_head_back - over_tail_head;
  const double most_apart = c.max_slope * std::hypot(run.x, run.y);
  over_head_back.z = std::max(over_head_back.z, over_tail_head.z - most_apart);
  over_tail_head.z = std::max(over_tail_head.z, over_head_back.z - most_apart);
  const glm::dvec3 anchors[] = {
      f.lion_head.position + f.lion_head.rotation * glm::dvec3(0.0, -c.head_back_behind, c.head_back_above),
      over_head_back,
      over_tail_head,
      t[kChest] + tail_back * c.above_tail_chest,
      t[kPelvis] + tail_back * c.above_tail_pelvis,
      t[kPelvis] - forwardOf(tail_torso_yaw) * c.tail_behind + kUp * c.tail_above,
  };
  constexpr int kAnchors = 6;
  double lengths[kAnchors] = {0};
  for (int i = 1; i < kAnchors; ++i) lengths[i] = lengths[i - 1] + glm::length(anchors[i] - anchors[i - 1]);
  std::vector<glm::dvec3> points;
  points.reserve(static_cast<std::size_t>(n));
  int span = 1;
  for (int i = 0; i < n; ++i) {
    const double at = lengths[kAnchors - 1] * i / (n - 1);
    while (span < kAnchors - 1 && at > lengths[span]) ++span;
    const double span_length = lengths[span] - lengths[span - 1];
    const double s = span_length > 1e-12 ? clamp01((at - lengths[span - 1]) / span_length) : 0.0;
    glm::dvec3 p = anchors[span - 1] + (anchors[span] - anchors[span - 1]) * s;
    p.z -= sag * span_length * std::sin(kPi * s);
    points.push_back(p);
  }
  return points;
}

}  // namespace liondance
