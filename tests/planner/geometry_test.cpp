// SPEC §2's derived quantities (geometry.h) and rule 5's body geometry,
// against values worked by hand and a brute-force search over the lean.
#include "liondance/planner/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_scenes.h"

namespace liondance {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Geometry, PelvisHeightIsEquation410) {
  EXPECT_NEAR(pelvisHeight(0.95, 0.5), std::sqrt(0.95 * 0.95 - 0.25 * 0.25), 1e-15);
  EXPECT_DOUBLE_EQ(pelvisHeight(1.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(pelvisHeight(1.0, 2.0), 0.0);  // feet 2R apart: the legs lie flat
  EXPECT_DOUBLE_EQ(pelvisHeight(1.0, 3.0), 0.0);  // clamped, not NaN
}

TEST(Geometry, FacingIsRightToLeftTurnedMinus90) {
  // SPEC §2: the left foot at −x and the right at +x faces +y.
  const glm::dvec2 f = facingOf({-0.3, 0.0, 1.0}, {0.3, 0.0, 1.7});
  EXPECT_NEAR(f.x, 0.0, 1e-15);
  EXPECT_NEAR(f.y, 1.0, 1e-15);
  const glm::dvec2 g = facingOf({0.0, 0.0, 0.0}, {1.0, 1.0, 0.0});  // a = (−1, −1): (a_y, −a_x) = (−1, 1)
  EXPECT_NEAR(g.x, -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(g.y, std::sqrt(0.5), 1e-15);
  const glm::dvec2 none = facingOf({2.0, 3.0, 1.0}, {2.0, 3.0, 1.5});
  EXPECT_EQ(none.x, 0.0);
  EXPECT_EQ(none.y, 0.0);
}

TEST(Geometry, SignedAngleIsCounterClockwiseInMinusPiToPi) {
  EXPECT_NEAR(signedAngle({1, 0}, {0, 1}), kPi / 2, 1e-15);
  EXPECT_NEAR(signedAngle({1, 0}, {0, -1}), -kPi / 2, 1e-15);
  EXPECT_NEAR(signedAngle({0, 1}, {-1, 1}), kPi / 4, 1e-15);
  EXPECT_DOUBLE_EQ(signedAngle({1, 0}, {-1, 0}), kPi);
  EXPECT_DOUBLE_EQ(signedAngle({1, 0}, {-1, -0.0}), kPi);  // −π is reported as π
  EXPECT_DOUBLE_EQ(signedAngle({0, 2}, {0, 5}), 0.0);
}

TEST(Geometry, StanceOfTwoPolesFollowsSpec2) {
  const Scene s =
      test::sceneWith({{-0.3, 1.0, 1.2, 0.15}, {0.3, 1.0, 1.6, 0.15}, {0, 0, 1, 0.15}, {1, 0, 1, 0.15}});
  const DancerStance st = stanceOf(s, 0, 1);
  const double spacing = std::sqrt(0.6 * 0.6 + 0.4 * 0.4);  // 3-D, the height difference counts
  EXPECT_NEAR(st.spacing, spacing, 1e-15);
  EXPECT_NEAR(st.mid.x, 0.0, 1e-15);
  EXPECT_NEAR(st.mid.y, 1.0, 1e-15);
  EXPECT_NEAR(st.mid.z, 1.4, 1e-15);
  EXPECT_NEAR(st.facing.y, 1.0, 1e-15);
  EXPECT_NEAR(st.pelvis.z, 1.4 + std::sqrt(0.95 * 0.95 - spacing * spacing / 4), 1e-14);
  EXPECT_EQ(st.pelvis.x, st.mid.x);
  const Configuration q{0, 1, 2, 3};
  EXPECT_EQ(headStance(s, q).spacing, st.spacing);
  EXPECT_NEAR(tailStance(s, q).facing.y, 1.0, 1e-15);  // left foot at x = 0, right at x = 1: faces +y
}

TEST(Geometry, WaistGripsSitBehindAndAboveThePelvisAcrossTheHips) {
  DancerLimits d;
  const auto g = waistGrips(d, {1.0, 2.0, 3.0}, {0.0, 1.0});
  EXPECT_NEAR(g[0].x, 1.0 - d.waist_grip_width / 2, 1e-15);  // left of a dancer facing +y is −x
  EXPECT_NEAR(g[1].x, 1.0 + d.waist_grip_width / 2, 1e-15);
  for (const auto& p : g) {
    EXPECT_NEAR(p.y, 2.0 - d.waist_grip_behind, 1e-15);
    EXPECT_NEAR(p.z, 3.0 + d.waist_grip_height, 1e-15);
  }
}

TEST(Geometry, TailShouldersLeanForwardAlongTheTorso) {
  DancerLimits d;
  const auto upright = tailShoulders(d, {0, 0, 1}, {1, 0}, 0.0);  // facing +x: left is +y
  EXPECT_NEAR(upright[0].y, d.shoulder_width / 2, 1e-15);
  EXPECT_NEAR(upright[1].y, -d.shoulder_width / 2, 1e-15);
  EXPECT_NEAR(upright[0].z, 1.0 + d.shoulder_height, 1e-15);
  EXPECT_NEAR(upright[0].x, 0.0, 1e-15);
  const auto flat = tailShoulders(d, {0, 0, 1}, {1, 0}, kPi / 2);
  EXPECT_NEAR(flat[0].x, d.shoulder_height, 1e-15);
  EXPECT_NEAR(flat[0].z, 1.0, 1e-15);
  const auto half = tailShoulders(d, {0, 0, 0}, {0, 1}, kPi / 6);
  EXPECT_NEAR(half[1].y, d.shoulder_height * 0.5, 1e-15);
  EXPECT_NEAR(half[1].z, d.shoulder_height * std::cos(kPi / 6), 1e-15);
}

TEST(Geometry, TowardGripsFacesTheirMidpointOrFallsBack) {
  const std::array<glm::dvec3, 2> grips{glm::dvec3(2, 1, 5), glm::dvec3(2, 3, 5)};
  const glm::dvec2 t = towardGrips({0, 2, 0}, grips, {0, 1});
  EXPECT_NEAR(t.x, 1.0, 1e-15);
  EXPECT_NEAR(t.y, 0.0, 1e-15);
  const glm::dvec2 above = towardGrips({2, 2, 0}, grips, {0, -1});
  EXPECT_EQ(above.y, -1.0);
}

/// The larger of the two shoulder-to-grip distances at lean `lean`.
double fartherShoulder(const DancerLimits& d, const glm::dvec3& pelvis, const glm::dvec2& forward,
                       const std::array<glm::dvec3, 2>& grips, double lean) {
  const auto s = tailShoulders(d, pelvis, forward, lean);
  return std::max(std::sqrt(std::pow(s[0].x - grips[0].x, 2) + std::pow(s[0].y - grips[0].y, 2) +
                            std::pow(s[0].z - grips[0].z, 2)),
                  std::sqrt(std::pow(s[1].x - grips[1].x, 2) + std::pow(s[1].y - grips[1].y, 2) +
                            std::pow(s[1].z - grips[1].z, 2)));
}

TEST(Geometry, ClosestReachIsTheBruteForceMinimumOverTheLean) {
  DancerLimits d;
  const glm::dvec3 tail_pelvis(0.0, 0.0, 1.9);
  struct Case {
    glm::dvec3 head_pelvis;
    glm::dvec2 head_facing;
    double min_lean;
  };
  const Case cases[] = {{{0.0, 1.0, 1.9}, {0, 1}, 0.0}, {{0.2, 0.9, 2.3}, {0.6, 0.8}, 0.0},
                        {{0.0, 0.7, 1.2}, {0, 1}, 0.3}, {{-0.4, 1.1, 1.9}, {-0.6, 0.8}, 0.0},
                        {{0.0, 0.3, 2.6}, {0, 1}, 0.0}, {{0.5, 0.5, 1.9}, {1, 0}, 0.5}};
  for (const Case& c : cases) {
    const auto grips = waistGrips(d, c.head_pelvis, c.head_facing);
    const glm::dvec2 forward = towardGrips(tail_pelvis, grips, {0, 1});
    const TailReach r = closestReach(d, tail_pelvis, forward, grips, c.min_lean);
    const double hi = d.tail_max_lean_deg * kPi / 180.0;
    double best = 1e9;
    for (int i = 0; i <= 20000; ++i)
      best = std::min(best, fartherShoulder(d, tail_pelvis, forward, grips,
                                            c.min_lean + (hi - c.min_lean) * i / 20000.0));
    EXPECT_GE(r.lean, c.min_lean - 1e-12);
    EXPECT_LE(r.lean, hi + 1e-12);
    EXPECT_NEAR(r.distance, fartherShoulder(d, tail_pelvis, forward, grips, r.lean), 1e-9);
    EXPECT_LE(r.distance, best + 1e-9);
    EXPECT_GE(r.distance, best - 1e-4);  // the grid's step, at a kink
  }
}

TEST(Geometry, LargestReachIsTheBestLeanPlusTheArm) {
  DancerLimits d;
  EXPECT_NEAR(largestReach(d), 1.2283, 5e-5);  // the documented default
  auto brute = [](const DancerLimits& l) {
    double torso = 0.0;
    const double hi = l.tail_max_lean_deg * kPi / 180.0;
    for (int i = 0; i <= 100000; ++i) {
      const double t = hi * i / 100000.0;
      torso = std::max(torso, std::hypot(l.shoulder_height * std::sin(t) + l.waist_grip_behind,
                                         l.shoulder_height * std::cos(t) - l.waist_grip_height));
    }
    const double across = 0.5 * std::abs(l.shoulder_width - l.waist_grip_width);
    return torso + std::sqrt(l.arm_length * l.arm_length - across * across);
  };
  EXPECT_NEAR(largestReach(d), brute(d), 1e-9);
  d.tail_max_lean_deg = 40.0;
  d.arm_length = 0.5;
  EXPECT_NEAR(largestReach(d), brute(d), 1e-9);
}

TEST(Geometry, FacingDifferenceIsTheAngleBetweenFacings) {
  DancerStance a, b;
  a.facing = {0, 1};
  b.facing = {1, 0};
  EXPECT_NEAR(facingDifferenceDeg(a, b), 90.0, 1e-12);
  b.facing = {0, -1};
  EXPECT_NEAR(facingDifferenceDeg(a, b), 180.0, 1e-12);
  b.facing = {std::sqrt(0.5), std::sqrt(0.5)};
  EXPECT_NEAR(facingDifferenceDeg(a, b), 45.0, 1e-12);
  EXPECT_NEAR(facingDifferenceDeg(b, b), 0.0, 1e-6);
}

TEST(Geometry, MidStepFacingIsHalfwayTheShortWay) {
  auto near = [](glm::dvec2 a, glm::dvec2 b) {
    return std::abs(a.x - b.x) < 1e-12 && std::abs(a.y - b.y) < 1e-12;
  };
  const glm::dvec2 north(0, 1), east(1, 0), west(-1, 0), south(0, -1);
  EXPECT_TRUE(near(midStepFacing(north, north), north));
  EXPECT_TRUE(near(midStepFacing(north, east), glm::dvec2(std::sqrt(0.5), std::sqrt(0.5))));
  EXPECT_TRUE(near(midStepFacing(east, north), glm::dvec2(std::sqrt(0.5), std::sqrt(0.5))));
  // Opposite: the earlier facing turned counter-clockwise by 90°.
  EXPECT_TRUE(near(midStepFacing(north, south), west));
  // Across ±180°, the short way.
  const glm::dvec2 a(std::cos(2.9), std::sin(2.9)), b(std::cos(-2.9), std::sin(-2.9));
  EXPECT_TRUE(near(midStepFacing(a, b), west));
  EXPECT_TRUE(near(midStepFacing(glm::dvec2(0.0), east), east));
}

}  // namespace
}  // namespace liondance
