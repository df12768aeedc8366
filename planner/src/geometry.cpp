#include "liondance/planner/geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace liondance {

double pelvisHeight(double leg_length, double spacing) {
  const double half = 0.5 * spacing;
  const double square = leg_length * leg_length - half * half;
  return square > 0.0 ? std::sqrt(square) : 0.0;
}

glm::dvec2 facingOf(const glm::dvec3& left, const glm::dvec3& right) {
  const glm::dvec2 a(left.x - right.x, left.y - right.y);
  const double length = std::sqrt(a.x * a.x + a.y * a.y);
  if (length == 0.0) return glm::dvec2(0.0);
  return glm::dvec2(a.y, -a.x) / length;
}

double signedAngle(const glm::dvec2& from, const glm::dvec2& to) {
  const double cross = from.x * to.y - from.y * to.x;
  const double dot = from.x * to.x + from.y * to.y;
  double angle = std::atan2(cross, dot);
  if (angle <= -M_PI) angle = M_PI;
  return angle;
}

DancerStance stanceOf(const Scene& scene, PoleIndex left, PoleIndex right) {
  DancerStance s;
  s.left = poleTop(scene.poles[static_cast<std::size_t>(left)]);
  s.right = poleTop(scene.poles[static_cast<std::size_t>(right)]);
  s.spacing = glm::length(s.left - s.right);
  s.mid = 0.5 * (s.left + s.right);
  s.facing = facingOf(s.left, s.right);
  s.pelvis = s.mid + glm::dvec3(0.0, 0.0, pelvisHeight(scene.dancer.leg_length, s.spacing));
  return s;
}

std::array<glm::dvec3, 2> waistGrips(const DancerLimits& d, const glm::dvec3& pelvis,
                                     const glm::dvec2& facing) {
  const glm::dvec3 right(facing.y, -facing.x, 0.0);
  const glm::dvec3 centre = pelvis + glm::dvec3(-facing.x * d.waist_grip_behind,
                                                -facing.y * d.waist_grip_behind, d.waist_grip_height);
  const glm::dvec3 half = right * (0.5 * d.waist_grip_width);
  return {centre - half, centre + half};
}

std::array<glm::dvec3, 2> tailShoulders(const DancerLimits& d, const glm::dvec3& pelvis,
                                        const glm::dvec2& forward, double lean) {
  const glm::dvec3 right(forward.y, -forward.x, 0.0);
  const glm::dvec3 mid = pelvis + d.shoulder_height * glm::dvec3(forward.x * std::sin(lean),
                                                                 forward.y * std::sin(lean), std::cos(lean));
  const glm::dvec3 half = right * (0.5 * d.shoulder_width);
  return {mid - half, mid + half};
}

glm::dvec2 towardGrips(const glm::dvec3& pelvis, const std::array<glm::dvec3, 2>& grips,
                       const glm::dvec2& fallback) {
  const glm::dvec2 toward(0.5 * (grips[0].x + grips[1].x) - pelvis.x,
                          0.5 * (grips[0].y + grips[1].y) - pelvis.y);
  const double length = std::sqrt(toward.x * toward.x + toward.y * toward.y);
  return length > 1e-9 ? toward / length : fallback;
}

TailReach closestReach(const DancerLimits& d, const glm::dvec3& pelvis, const glm::dvec2& forward,
                       const std::array<glm::dvec3, 2>& grips, double min_lean) {
  // Shoulder i at lean θ is base_i + h (cos θ up + sin θ forward), so its
  // squared distance to grip i is c_i − 2h (u_i cos θ + v_i sin θ), with
  // D_i = grip_i − base_i, c_i = |D_i|² + h², u_i = D_i.z, v_i = D_i · forward.
  const double h = d.shoulder_height;
  const glm::dvec3 right(forward.y, -forward.x, 0.0);
  double c[2], u[2], v[2];
  for (int i = 0; i < 2; ++i) {
    const glm::dvec3 base = pelvis + right * ((i == 0 ? -0.5 : 0.5) * d.shoulder_width);
    const glm::dvec3 D = grips[static_cast<std::size_t>(i)] - base;
    c[i] = glm::dot(D, D) + h * h;
    u[i] = D.z;
    v[i] = D.x * forward.x + D.y * forward.y;
  }
  const double lo = std::min(min_lean, d.tail_max_lean_deg * M_PI / 180.0);
  const double hi = d.tail_max_lean_deg * M_PI / 180.0;
  auto larger = [&](double t) {
    const double ct = std::cos(t), st = std::sin(t);
    return std::max(c[0] - 2 * h * (u[0] * ct + v[0] * st), c[1] - 2 * h * (u[1] * ct + v[1] * st));
  };
  TailReach best{lo, larger(lo)};
  auto consider = [&](double t) {
    if (!(t >= lo && t <= hi)) return;
    const double f = larger(t);
    if (f < best.distance) best = {t, f};
  };
  consider(hi);
  for (int i = 0; i < 2; ++i) consider(std::atan2(v[i], u[i]));
  // Where the two are equal: A cos θ + B sin θ = C.
  const double A = 2 * h * (u[0] - u[1]), B = 2 * h * (v[0] - v[1]), C = c[0] - c[1];
  const double rho = std::hypot(A, B);
  if (rho > 1e-12 && std::abs(C) <= rho) {
    const double phi = std::atan2(B, A), delta = std::acos(C / rho);
    for (double t : {phi + delta, phi - delta, phi + delta - 2 * M_PI, phi - delta + 2 * M_PI}) consider(t);
  }
  best.distance = std::sqrt(std::max(0.0, best.distance));
  return best;
}

double largestReach(const DancerLimits& d) {
  const double h = d.shoulder_height, b = d.waist_grip_behind, g = d.waist_grip_height;
  const double hi = d.tail_max_lean_deg * M_PI / 180.0;
  // |h u(θ) + c| with c = (b, −g) is largest at the lean nearest c's own
  // angle: that angle clamped into [0, hi], or an end.
  auto torsoAt = [&](double t) { return std::hypot(h * std::sin(t) + b, h * std::cos(t) - g); };
  const double torso = std::max({torsoAt(0.0), torsoAt(hi), torsoAt(std::clamp(std::atan2(b, -g), 0.0, hi))});
  const double across = 0.5 * std::abs(d.shoulder_width - d.waist_grip_width);
  const double arm = d.arm_length > across ? std::sqrt(d.arm_length * d.arm_length - across * across) : 0.0;
  return torso + arm;
}

double facingDifferenceDeg(const DancerStance& head, const DancerStance& tail) {
  const double dot = head.facing.x * tail.facing.x + head.facing.y * tail.facing.y;
  return std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / M_PI;
}

glm::dvec2 midStepFacing(const glm::dvec2& before, const glm::dvec2& after) {
  if (before == glm::dvec2(0.0)) return after;
  if (after == glm::dvec2(0.0)) return before;
  const double half = 0.5 * signedAngle(before, after);
  const double c = std::cos(half), s = std::sin(half);
  return {before.x * c - before.y * s, before.x * s + before.y * c};
}

}  // namespace liondance
