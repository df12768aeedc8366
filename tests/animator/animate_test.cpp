// The animator on a hand-built lane: every believability number, then each
// feature of the issue on the move that shows it.

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "liondance/animator/animator.h"
#include "liondance/animator/motion_io.h"
#include "liondance/base/input_error.h"
#include "motion_checks.h"
#include "test_scenes.h"

namespace liondance {
namespace {

using namespace liondance::test;

struct Lane : ::testing::Test {
  Scene scene = laneScene();
  Plan plan = lanePlan(scene);
  AnimationSettings settings = parseAnimationSettings(scene);
  Motion motion = animate(scene, plan, settings);

  const MotionEvent& event(int move, const char* type, int phase) const {
    for (const MotionEvent& e : motion.events)
      if (e.move == move && e.type == type && e.phase == phase) return e;
    ADD_FAILURE() << "no event " << type << " " << phase << " for move " << move;
    return motion.events.front();
  }
  /// Frames [first, last) of move `move`.
  std::pair<int, int> framesOf(int move) const {
    int first = -1, last = static_cast<int>(motion.frames.size()) - 1;
    for (const MotionEvent& e : motion.events) {
      if (e.move == move && first < 0) first = e.frame;
      if (first >= 0 && e.move != move) {
        last = e.frame;
        break;
      }
    }
    return {first, last};
  }
};

// --- validity ------------------------------------------------------------------

TEST(AnimateValidity, RejectsAPlanWithoutPath) {
  const Scene scene = laneScene();
  Plan plan;
  plan.status = SearchStatus::kNoPath;
  EXPECT_THROW(animate(scene, plan, AnimationSettings{}), InputError);
}

TEST(AnimateValidity, RejectsPolesNotInTheScene) {
  const Scene scene = laneScene();
  Plan plan = lanePlan(scene);
  plan.configurations[1][2] = 999;
  try {
    animate(scene, plan, AnimationSettings{});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "/configurations/1/2");
  }
}

TEST(AnimateValidity, SingleConfigurationIsJustTheHolds) {
  const Scene scene = laneScene();
  Plan plan;
  plan.status = SearchStatus::kFound;
  plan.configurations = {rows(2, 0)};
  AnimationSettings s;
  s.hold_start = 0.5;
  s.hold_end = 0.5;
  const Motion m = animate(scene, plan, s);
  EXPECT_EQ(m.frames.size(), 31u);
  EXPECT_LT(plantedFootDrift(m), 1e-4);
}

// --- believability ---------------------------------------------------------------

TEST_F(Lane, PlantedFeetStayStill) { EXPECT_LT(plantedFootDrift(motion), 1e-4); }
TEST_F(Lane, LandingsOnPoleTopCentres) {
  EXPECT_LT(landingError(scene, motion, settings.ankle_height), 0.01);
}
TEST_F(Lane, BonesKeepTheirLength) { EXPECT_LT(boneLengthChange(motion), 1e-3); }
TEST_F(Lane, NoJointFasterThan8MetresPerSecond) { EXPECT_LE(fastestJoint(motion), 8.0); }
TEST_F(Lane, TailHandsOnHeadWaist) { EXPECT_LE(handsFromWaist(scene, motion), 0.05); }
TEST_F(Lane, FeetNeverInsideAPole) { EXPECT_LE(footBelowPoleTop(scene, motion), 1e-9); }
TEST_F(Lane, RestPelvisIsEquation410) { EXPECT_LT(restPelvisError(scene, motion), 1e-3); }
TEST_F(Lane, AllFinite) { EXPECT_TRUE(allFinite(motion)); }

TEST_F(Lane, SameInputSameMotion) {
  const Motion again = animate(scene, plan, settings);
  EXPECT_EQ(motionToText(again), motionToText(motion));
}

// --- timing and events -----------------------------------------------------------

TEST_F(Lane, EventsFollowThePlan) {
  // hold, walk 1 2, jump, walk 1 2, walk 1 2, turn + walk 1 2, hold.
  ASSERT_EQ(motion.events.size(), 12u);
  EXPECT_EQ(motion.events.front().type, "hold");
  EXPECT_EQ(motion.events.front().frame, 0);
  EXPECT_EQ(event(0, "walk", 1).frame, 15);  // 0.5 s hold at 30 fps
  EXPECT_LT(event(0, "walk", 1).frame, event(0, "walk", 2).frame);
  EXPECT_LT(event(0, "walk", 2).frame, event(1, "jump", 0).frame);
  EXPECT_EQ(event(4, "turn", 0).frame, event(4, "walk", 1).frame);
  EXPECT_EQ(motion.events.back().type, "hold");
  EXPECT_EQ(static_cast<int>(motion.frames.size()) - 1 - motion.events.back().frame, 15);
  for (std::size_t i = 0; i < motion.frames.size(); ++i)
    EXPECT_DOUBLE_EQ(motion.frames[i].time, static_cast<double>(i) / 30.0);
}

TEST_F(Lane, FpsSetsTheFrameRate) {
  AnimationSettings s = settings;
  s.fps = 60;
  const Motion m = animate(scene, plan, s);
  EXPECT_NEAR(m.frames.back().time, motion.frames.back().time, 1.0 / 30.0);
  EXPECT_GT(m.frames.size(), 2 * motion.frames.size() - 10);
}

// --- walks -----------------------------------------------------------------------

TEST_F(Lane, WalkPhasesMoveThePlannedFeetInOrder) {
  // Move 0 is HL+TR first, move 2 HR+TL first.
  for (int move : {0, 2}) {
    const bool hl_first = move == 0;
    const int p1 = event(move, "walk", 1).frame, p2 = event(move, "walk", 2).frame;
    const int end = framesOf(move).second;
    bool aired[2][4] = {};
    for (int i = p1; i < end; ++i) {
      const MotionFrame& f = motion.frames[static_cast<std::size_t>(i)];
      const PoleIndex c[4] = {f.head.contact_left, f.head.contact_right, f.tail.contact_left,
                              f.tail.contact_right};
      for (int foot = 0; foot < 4; ++foot)
        if (c[foot] == kNoPole) aired[i < p2 ? 0 : 1][foot] = true;
    }
    EXPECT_EQ(aired[0][kHeadLeft], hl_first) << move;
    EXPECT_EQ(aired[0][kTailRight], hl_first) << move;
    EXPECT_EQ(aired[0][kHeadRight], !hl_first) << move;
    EXPECT_EQ(aired[0][kTailLeft], !hl_first) << move;
    EXPECT_EQ(aired[1][kHeadRight], hl_first) << move;
    EXPECT_EQ(aired[1][kHeadLeft], !hl_first) << move;
  }
}

TEST_F(Lane, SwingClearsTheHigherPoleTop) {
  // Move 0, phase 1: the head's left foot goes from row 2 to row 3.
  const int p1 = event(0, "walk", 1).frame, p2 = event(0, "walk", 2).frame;
  double highest = 0.0;
  for (int i = p1; i <= p2; ++i)
    highest = std::max(highest, motion.frames[static_cast<std::size_t>(i)].head.joints[kLeftAnkle].z);
  const double top = std::max(scene.poles[leftPole(2)].height, scene.poles[leftPole(3)].height);
  // The sampled frames may miss the very apex by a little.
  EXPECT_GT(highest - settings.ankle_height, top + settings.swing_clearance - 0.01);
}

TEST_F(Lane, KneesBendForward) {
  for (const MotionFrame& f : motion.frames)
    for (const DancerPose* p : {&f.head, &f.tail})
      for (int side = 0; side < 2; ++side) {
        const auto& j = p->joints;
        const glm::dvec3 hip = j[side == 0 ? kLeftHip : kRightHip],
                         knee = j[side == 0 ? kLeftKnee : kRightKnee];
        const glm::dvec3 ankle = j[side == 0 ? kLeftAnkle : kRightAnkle];
        // The facing of the hips: from the right hip to the left, turned by −90°.
        const glm::dvec3 a = j[kLeftHip] - j[kRightHip];
        const glm::dvec3 facing = glm::normalize(glm::dvec3(a.y, -a.x, 0.0));
        EXPECT_GT(glm::dot(knee - 0.5 * (hip + ankle), facing), 0.0);
      }
}

// --- jumps -----------------------------------------------------------------------

TEST_F(Lane, JumpFeetLeaveAndLandTogetherTailAfterHead) {
  const auto [first, last] = framesOf(1);
  int leave[4] = {-1, -1, -1, -1}, land[4] = {-1, -1, -1, -1};
  for (int i = first; i < last; ++i) {
    const MotionFrame& f = motion.frames[static_cast<std::size_t>(i)];
    const MotionFrame& n = motion.frames[static_cast<std::size_t>(i + 1)];
    const PoleIndex a[4] = {f.head.contact_left, f.head.contact_right, f.tail.contact_left,
                            f.tail.contact_right};
    const PoleIndex b[4] = {n.head.contact_left, n.head.contact_right, n.tail.contact_left,
                            n.tail.contact_right};
    for (int foot = 0; foot < 4; ++foot) {
      if (a[foot] != kNoPole && b[foot] == kNoPole) leave[foot] = i + 1;
      if (a[foot] == kNoPole && b[foot] != kNoPole) land[foot] = i + 1;
    }
  }
  for (int foot = 0; foot < 4; ++foot) {
    EXPECT_GT(leave[foot], 0) << foot;
    EXPECT_GT(land[foot], leave[foot]) << foot;
  }
  EXPECT_EQ(leave[kHeadLeft], leave[kHeadRight]);
  EXPECT_EQ(land[kHeadLeft], land[kHeadRight]);
  EXPECT_EQ(leave[kTailLeft], leave[kTailRight]);
  EXPECT_EQ(land[kTailLeft], land[kTailRight]);
  // The tail leaves and lands after the head, or with him: this 1 m jump
  // halves tail_delay (0.03 s, under a frame at 30 fps) so that the tail
  // dancer's hands stay on the head dancer's waist at take-off.
  EXPECT_GE(leave[kTailLeft], leave[kHeadLeft]);
  EXPECT_GE(land[kTailLeft], land[kHeadLeft]);
}

TEST_F(Lane, JumpFlightIsBallistic) {
  AnimationSettings s = settings;
  s.fps = 240;
  const Motion m = animate(scene, plan, s);
  // While both head feet are in the air, the pelvis falls with constant
  // acceleration g and moves horizontally at constant speed.
  int airborne = 0;
  for (std::size_t i = 1; i + 1 < m.frames.size(); ++i) {
    const auto in_air = [&](std::size_t k) {
      return m.frames[k].head.contact_left == kNoPole && m.frames[k].head.contact_right == kNoPole;
    };
    if (!in_air(i - 1) || !in_air(i) || !in_air(i + 1)) continue;
    ++airborne;
    const glm::dvec3 acc = (m.frames[i + 1].head.joints[kPelvis] - 2.0 * m.frames[i].head.joints[kPelvis] +
                            m.frames[i - 1].head.joints[kPelvis]) *
                           (s.fps * s.fps);
    EXPECT_NEAR(acc.z, -s.gravity, 1e-3);
    EXPECT_NEAR(acc.x, 0.0, 1e-3);
    EXPECT_NEAR(acc.y, 0.0, 1e-3);
  }
  EXPECT_GT(airborne, 20);
}

TEST_F(Lane, PelvisMotionIsC1) {
  // At 240 fps a jump in velocity of even 0.5 m/s shows as a change between
  // two frames far above what a bounded acceleration gives (60 m/s² ≈ 6 g).
  AnimationSettings s = settings;
  s.fps = 240;
  const Motion m = animate(scene, plan, s);
  double worst = 0.0;
  for (std::size_t i = 1; i + 1 < m.frames.size(); ++i)
    for (DancerPose MotionFrame::*d : {&MotionFrame::head, &MotionFrame::tail}) {
      const glm::dvec3 dv = (m.frames[i + 1].*d).joints[kPelvis] - 2.0 * (m.frames[i].*d).joints[kPelvis] +
                            (m.frames[i - 1].*d).joints[kPelvis];
      worst = std::max(worst, glm::length(dv) * s.fps * s.fps);
    }
  EXPECT_LT(worst, 60.0);
}

TEST_F(Lane, CrouchBeforeTakeOffAndAfterLanding) {
  const auto [first, last] = framesOf(1);
  const double rest0 = motion.frames[static_cast<std::size_t>(first)].head.joints[kPelvis].z;
  const double rest1 = motion.frames[static_cast<std::size_t>(last)].head.joints[kPelvis].z;
  double low_before = rest0, low_after = rest1;
  bool flown = false;
  for (int i = first; i < last; ++i) {
    const MotionFrame& f = motion.frames[static_cast<std::size_t>(i)];
    if (f.head.contact_left == kNoPole)
      flown = true;
    else if (!flown)
      low_before = std::min(low_before, f.head.joints[kPelvis].z);
    else
      low_after = std::min(low_after, f.head.joints[kPelvis].z);
  }
  EXPECT_LT(low_before, rest0 - 0.8 * settings.jump_crouch_depth);
  EXPECT_LT(low_after, rest1 - 0.8 * settings.jump_crouch_depth);
}

TEST_F(Lane, LionHeadNodsOnLanding) {
  const auto [first, last] = framesOf(1);
  double most = 0.0;
  for (int i = first; i < last; ++i) {
    const glm::dquat& q = motion.frames[static_cast<std::size_t>(i)].lion_head.rotation;
    const glm::dvec3 forward = q * glm::dvec3(0, 1, 0);
    most = std::max(most, -std::asin(std::clamp(forward.z, -1.0, 1.0)));
  }
  EXPECT_GT(most, 0.7 * settings.lion_head_nod_deg * 3.14159265358979 / 180.0);
}

// --- turns -----------------------------------------------------------------------

TEST_F(Lane, TurnLionHeadLeadsHipsFollow) {
  const auto [first, last] = framesOf(4);
  EXPECT_GE((last - first) / settings.fps, settings.turn_duration - 1e-9);
  const auto yaw = [](const glm::dvec3& forward) { return std::atan2(-forward.x, forward.y); };
  const auto hips = [&](const MotionFrame& f) {
    const glm::dvec3 a = f.head.joints[kLeftHip] - f.head.joints[kRightHip];
    return yaw({a.y, -a.x, 0.0});
  };
  const double from = hips(motion.frames[static_cast<std::size_t>(first)]);
  const double to = hips(motion.frames[static_cast<std::size_t>(last)]);
  ASSERT_GT(std::abs(to - from), 25.0 * 3.14159 / 180.0);
  // Where the hips are half-way round, the lion's head has turned further.
  for (int i = first; i < last; ++i) {
    const MotionFrame& f = motion.frames[static_cast<std::size_t>(i)];
    const double h = (hips(f) - from) / (to - from);
    if (h < 0.5) continue;
    const double head = (yaw(f.lion_head.rotation * glm::dvec3(0, 1, 0)) - from) / (to - from);
    EXPECT_GT(head, h + 0.1);
    break;
  }
}

// --- upper bodies and the lion ----------------------------------------------------

TEST_F(Lane, HeadDancerHoldsTheLionHeadUp) {
  for (const MotionFrame& f : motion.frames) {
    EXPECT_GT(f.lion_head.position.z, f.head.joints[kChest].z + 0.2);
    EXPECT_GT(f.head.joints[kLeftHand].z, f.head.joints[kLeftShoulder].z);
    EXPECT_GT(f.head.joints[kRightHand].z, f.head.joints[kRightShoulder].z);
  }
}

TEST_F(Lane, TailDancerBendsForward) {
  for (const MotionFrame& f : motion.frames) {
    const glm::dvec3 back = f.tail.joints[kChest] - f.tail.joints[kPelvis];
    const double from_vertical = std::acos(back.z / glm::length(back));
    EXPECT_GT(from_vertical, 25.0 * 3.14159 / 180.0);
  }
}

TEST_F(Lane, BodyRunsFromLionHeadOverTheTailDancerToTheTail) {
  for (const MotionFrame& f : motion.frames) {
    ASSERT_EQ(f.body.size(), static_cast<std::size_t>(settings.body_points));
    EXPECT_LT(glm::length(f.body.front() - f.lion_head.position), 0.5);
    // Over the tail dancer's back, and ending behind them.
    EXPECT_GT(f.body[f.body.size() - 2].z, f.tail.joints[kPelvis].z);
    glm::dvec3 forward = f.head.joints[kPelvis] - f.tail.joints[kPelvis];
    forward.z = 0;
    EXPECT_LT(glm::dot(f.body.back() - f.tail.joints[kPelvis], forward), 0.0);
  }
}

}  // namespace
}  // namespace liondance

namespace liondance {
namespace {

using namespace liondance::test;

// A taller pole between a foot's two poles: the arc must rise over it.
Scene tallPoleBetween() {
  Scene s;
  s.name = "tall_pole_between";
  s.poles = {{-0.25, 0.0, 1.2, 0.15}, {0.25, 0.0, 1.2, 0.15},   {-0.25, 0.45, 1.7, 0.15},
             {-0.25, 0.9, 1.2, 0.15}, {-0.25, -1.0, 1.2, 0.15}, {0.25, -1.0, 1.2, 0.15},
             {0.25, 0.45, 1.8, 0.15}, {0.25, 0.9, 1.2, 0.15}};
  return s;
}

TEST(AnimateObstacles, SwingRisesOverATallerPoleInBetween) {
  const Scene scene = tallPoleBetween();
  Plan plan;
  plan.status = SearchStatus::kFound;
  plan.configurations = {{0, 1, 4, 5}, {3, 1, 4, 5}};
  Move walk;
  walk.order = WalkOrder::kHeadLeftTailRightFirst;
  walk.via = {3, 1, 4, 5};
  plan.moves = {walk};
  const AnimationSettings settings;
  const Motion m = animate(scene, plan, settings);
  EXPECT_LE(footBelowPoleTop(scene, m), 1e-9);
  EXPECT_LT(plantedFootDrift(m), 1e-4);
  double over = 0.0;  // the sole's height while the ankle is over the tall pole
  for (const MotionFrame& f : m.frames)
    if (std::hypot(f.head.joints[kLeftAnkle].x + 0.25, f.head.joints[kLeftAnkle].y - 0.45) < 0.05)
      over = std::max(over, f.head.joints[kLeftAnkle].z - settings.ankle_height);
  EXPECT_GT(over, 1.7 + 0.5 * settings.swing_clearance);
}

TEST(AnimateObstacles, JumpRisesOverTallerPolesInBetween) {
  const Scene scene = tallPoleBetween();
  Plan plan;
  plan.status = SearchStatus::kFound;
  plan.configurations = {{0, 1, 4, 5}, {3, 7, 4, 5}};
  Move jump;
  jump.type = MoveType::kJump;
  plan.moves = {jump};
  const Motion m = animate(scene, plan, AnimationSettings{});
  EXPECT_LE(footBelowPoleTop(scene, m), 1e-9);
  EXPECT_LT(plantedFootDrift(m), 1e-4);
  EXPECT_LE(fastestJoint(m), 8.0);
  // The tail dancer does not move a foot, so it does not jump.
  for (const MotionFrame& f : m.frames) EXPECT_EQ(f.tail.contact_left, 4);
}

}  // namespace
}  // namespace liondance

namespace liondance {
namespace {

using namespace liondance::test;

// Jumps as long as a scene's default jump_reach (2 m) and longer: durations
// grow with the distance so that no joint outruns 8 m/s.
class LongJump : public ::testing::TestWithParam<int> {};

TEST_P(LongJump, NoJointFasterThan8MetresPerSecond) {
  const Scene scene = laneScene(16);
  const int rows_jumped = GetParam();
  Plan plan;
  plan.status = SearchStatus::kFound;
  plan.configurations = {rows(2, 0), rows(2 + rows_jumped, rows_jumped)};
  Move jump;
  jump.type = MoveType::kJump;
  plan.moves = {jump};
  const Motion m = animate(scene, plan, AnimationSettings{});
  EXPECT_LE(fastestJoint(m), 8.0);
  EXPECT_LE(handsFromWaist(scene, m), 0.05);
  EXPECT_LE(footBelowPoleTop(scene, m), 1e-9);
  EXPECT_LT(landingError(scene, m, AnimationSettings{}.ankle_height), 0.01);
}

// 0.5 m per row: 1, 2 and 2.5 m.
INSTANTIATE_TEST_SUITE_P(Rows, LongJump, ::testing::Values(2, 4, 5));

}  // namespace
}  // namespace liondance

namespace liondance {
namespace {

using namespace liondance::test;

TEST(AnimateLion, HeadBobsWithTheSteps) {
  const Scene scene = laneScene();
  const Plan plan = lanePlan(scene);
  AnimationSettings still;
  still.lion_head_bob = 0.0;
  const Motion a = animate(scene, plan, AnimationSettings{});
  const Motion b = animate(scene, plan, still);
  double most = 0.0;
  for (std::size_t i = 0; i < a.frames.size(); ++i)
    most = std::max(most, a.frames[i].lion_head.position.z - b.frames[i].lion_head.position.z);
  EXPECT_GT(most, 0.5 * AnimationSettings{}.lion_head_bob);
}

TEST(AnimateLion, ClothSags) {
  const Scene scene = laneScene();
  const Plan plan = lanePlan(scene);
  AnimationSettings taut;
  taut.body_sag = 0.0;
  const Motion a = animate(scene, plan, AnimationSettings{});
  const Motion b = animate(scene, plan, taut);
  const std::size_t n = a.frames.front().body.size();
  // The ends are anchored; points between hang lower than the taut line.
  EXPECT_NEAR(a.frames.front().body.front().z, b.frames.front().body.front().z, 1e-12);
  EXPECT_NEAR(a.frames.front().body.back().z, b.frames.front().body.back().z, 1e-12);
  double lower = 0.0;
  for (std::size_t k = 1; k + 1 < n; ++k) lower += b.frames.front().body[k].z - a.frames.front().body[k].z;
  EXPECT_GT(lower / static_cast<double>(n - 2), 0.01);
}

}  // namespace
}  // namespace liondance

namespace liondance {
namespace {

using namespace liondance::test;

TEST(AnimateValidity, ZeroHoldsStartAndEndAtRest) {
  const Scene scene = laneScene();
  const Plan plan = lanePlan(scene);
  AnimationSettings s;
  s.hold_start = 0.0;
  s.hold_end = 0.0;
  const Motion m = animate(scene, plan, s);
  EXPECT_EQ(m.events.front().frame, 0);
  EXPECT_EQ(m.events.back().frame, static_cast<int>(m.frames.size()) - 1);
  EXPECT_LT(restPelvisError(scene, m), 1e-3);
  EXPECT_EQ(m.frames.back().head.contact_left, plan.configurations.back()[kHeadLeft]);
  EXPECT_EQ(m.frames.back().tail.contact_right, plan.configurations.back()[kTailRight]);

  Plan single;
  single.status = SearchStatus::kFound;
  single.configurations = {rows(2, 0)};
  EXPECT_EQ(animate(scene, single, s).frames.size(), 1u);
}

}  // namespace
}  // namespace liondance
