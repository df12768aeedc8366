#pragma once
// Small curve and angle helpers shared by the animator's stages (private to
// the library). Radians; yaw 0 faces +y, counter-clockwise positive seen
// from above.

#include <algorithm>
#include <cmath>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace liondance {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
inline const glm::dvec3 kUp{0.0, 0.0, 1.0};

inline double clamp01(double s) { return std::clamp(s, 0.0, 1.0); }
/// 3s² − 2s³: C1, zero slope at both ends.
inline double smoothstep(double s) {
  s = clamp01(s);
  return s * s * (3.0 - 2.0 * s);
}
/// Cubic Hermite curve from p0 (velocity v0) to p1 (velocity v1) over `duration` seconds, at fraction s.
inline glm::dvec3 hermite(const glm::dvec3& p0, const glm::dvec3& v0, const glm::dvec3& p1,
                          const glm::dvec3& v1, double duration, double s) {
  s = clamp01(s);
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * duration * v0 + (-2 * s3 + 3 * s2) * p1 +
         (s3 - s2) * duration * v1;
}
/// Wraps an angle to (−π, π].
inline double wrapAngle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}
inline double lerpAngle(double a, double b, double s) { return a + wrapAngle(b - a) * s; }

/// Yaw of a facing.
inline double yawOf(const glm::dvec2& facing) { return std::atan2(-facing.x, facing.y); }
inline glm::dvec3 forwardOf(double yaw) { return {-std::sin(yaw), std::cos(yaw), 0.0}; }
inline glm::dvec3 rightOf(double yaw) { return {std::cos(yaw), std::sin(yaw), 0.0}; }
inline double horizontalDistance(const glm::dvec3& a, const glm::dvec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace liondance
