// Ericson, Real-Time Collision Detection: closest points (5.1) and the
// Möller-Trumbore ray-triangle test.

#include "liondance/base/closest_points.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace liondance {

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

double segmentSegmentDistance(const glm::dvec3& p1, const glm::dvec3& q1, const glm::dvec3& p2,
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

double segmentTriangleDistance(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& a,
                               const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double dp = glm::dot(p - a, n), dq = glm::dot(q - a, n);
  if (dp * dq < 0) {
    const glm::dvec3 x = p + (q - p) * (dp / (dp - dq));
    if (glm::length(closestOnTriangle(x, a, b, c) - x) < 1e-12) return 0.0;
  }
  return std::min({glm::length(closestOnTriangle(p, a, b, c) - p),
                   glm::length(closestOnTriangle(q, a, b, c) - q), segmentSegmentDistance(p, q, a, b),
                   segmentSegmentDistance(p, q, b, c), segmentSegmentDistance(p, q, c, a)});
}

double pointSegmentDistance(const glm::dvec3& x, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double l = glm::dot(ab, ab);
  const double t = l > 0 ? std::clamp(glm::dot(x - a, ab) / l, 0.0, 1.0) : 0.0;
  return glm::length(x - (a + ab * t));
}

bool upwardRayHits(const glm::dvec3& o, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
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

}  // namespace liondance
