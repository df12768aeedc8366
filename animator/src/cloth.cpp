// The cloth body: control points evenly along a line from the back of the
// lion's head over the head dancer's shoulders, the tail dancer's head, upper
// back and hips to the tail, sagging within each span.

#include "cloth.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "curves.h"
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

glm::dvec3 closestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c) {
  // Ericson, Real-Time Collision Detection, 5.1.5.
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double segmentSegment(const glm::dvec3& p1, const glm::dvec3& q1, const glm::dvec3& p2,
                      const glm::dvec3& q2) {
  // Ericson 5.1.9.
  const glm::dvec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0, t = 0;
  if (a <= 1e-18 && e <= 1e-18) return glm::length(r);
  if (a <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (e <= 1e-18) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = glm::dot(d1, d2), denom = a * e - b * b;
      s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return glm::length((p1 + d1 * s) - (p2 + d2 * t));
}

/// Distance from segment pq to triangle abc (0 when it passes through).
double segmentTriangle(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b,
                       const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double dp = glm::dot(p - a, n), dq = glm::dot(q - a, n);
  if (dp * dq < 0) {
    const glm::dvec3 x = p + (q - p) * (dp / (dp - dq));
    if (glm::length(closestOnTriangle(x, a, b, c) - x) < 1e-12) return 0.0;
  }
  return std::min({glm::length(closestOnTriangle(p, a, b, c) - p),
                   glm::length(closestOnTriangle(q, a, b, c) - q), segmentSegment(p, q, a, b),
                   segmentSegment(p, q, b, c), segmentSegment(p, q, c, a)});
}

double pointSegment(const glm::dvec3& x, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double l = glm::dot(ab, ab);
  const double t = l > 0 ? std::clamp(glm::dot(x - a, ab) / l, 0.0, 1.0) : 0.0;
  return glm::length(x - (a + ab * t));
}

/// Does the ray from `o` straight up hit triangle abc (Möller-Trumbore)?
bool upHits(const glm::dvec3& o, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 dir(0, 0, 1), e1 = b - a, e2 = c - a, h = glm::cross(dir, e2);
  const double det = glm::dot(e1, h);
  if (std::abs(det) < 1e-14) return false;
  const glm::dvec3 s = o - a;
  const double u = glm::dot(s, h) / det;
  if (u < 0 || u > 1) return false;
  const glm::dvec3 qv = glm::cross(s, e1);
  const double v = glm::dot(dir, qv) / det;
  if (v < 0 || u + v > 1) return false;
  return glm::dot(e2, qv) / det > 0;
}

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
        if (pointSegment(centre, body.a, body.b) - reach - body.radius >= margin) continue;
        if (segmentTriangle(body.a, body.b, a, b, c) - body.radius < margin) return false;
      }
      if (material == LionMaterial::kCloth)
        for (int j = 0; j < 4; ++j) covered[j] = covered[j] || upHits(torso[j], a, b, c);
    }
  }
  return covered[0] && covered[1] && covered[2] && covered[3];
}

}  // namespace liondance
