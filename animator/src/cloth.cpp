// The cloth body: control points evenly along a line from the back of the
// lion's head over the head dancer's shoulders, the tail dancer's head, upper
// back and hips to the tail, sagging within each span.

#include "cloth.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "curves.h"
#include "liondance/base/closest_points.h"
#include "skeleton.h"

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

namespace {

struct Capsule {
  glm::dvec3 a, b;
  double radius;
};

}  // namespace

bool clothClear(const LionSkin& skin, const MotionFrame& f, double k, double margin) {
  std::vector<Capsule> bodies;
  for (const DancerPose* d : {&f.head, &f.tail}) {
    const auto& j = d->joints;
    bodies.push_back({j[kPelvis], j[kSpine], 0.11 * k});
    bodies.push_back({j[kSpine], j[kChest], 0.11 * k});
    bodies.push_back({j[kChest], j[kNeck], 0.08 * k});
    bodies.push_back({j[kLeftShoulder], j[kRightShoulder], 0.06 * k});
    bodies.push_back({j[kLeftHip], j[kRightHip], 0.09 * k});
  }
  bodies.push_back({f.tail.joints[kNeck], f.tail.joints[kHeadJoint], 0.10 * k});
  const glm::dvec3 torso[] = {f.tail.joints[kPelvis], f.tail.joints[kSpine], f.tail.joints[kChest],
                              f.head.joints[kChest]};
  bool covered[4] = {false, false, false, false};
  const std::vector<PosedMesh> posed = poseLionSkin(skin, lionJointTransforms(skin, f));
  for (std::size_t m = 0; m < skin.meshes.size(); ++m) {
    const LionMaterial material = skin.meshes[m].material;
    if (material != LionMaterial::kCloth && material != LionMaterial::kFringe) continue;
    const std::vector<std::uint32_t>& idx = skin.meshes[m].indices;
    const std::vector<glm::vec3>& pos = posed[m].positions;
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
      const glm::dvec3 a(pos[idx[t]]), b(pos[idx[t + 1]]), c(pos[idx[t + 2]]);
      const glm::dvec3 centre = (a + b + c) / 3.0;
      const double reach =
          std::max({glm::length(a - centre), glm::length(b - centre), glm::length(c - centre)});
      for (const Capsule& body : bodies) {
        // A lower bound first: most triangles are far from most capsules.
        if (pointSegmentDistance(centre, body.a, body.b) - reach - body.radius >= margin) continue;
        if (segmentTriangleDistance(body.a, body.b, a, b, c) - body.radius < margin) return false;
      }
      if (material == LionMaterial::kCloth)
        for (int j = 0; j < 4; ++j) covered[j] = covered[j] || upwardRayHits(torso[j], a, b, c);
    }
  }
  return covered[0] && covered[1] && covered[2] && covered[3];
}

}  // namespace liondance
