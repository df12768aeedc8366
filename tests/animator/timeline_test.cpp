// Stage 2, the timeline: the plan as timed segments, and what each segment
// says about the dancers' pelvises and feet.

#include "timeline.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "liondance/animator/animator.h"
#include "liondance/base/input_error.h"
#include "liondance/planner/geometry.h"
#include "rig.h"
#include "test_scenes.h"

namespace liondance {
namespace {

using namespace liondance::test;

struct AnimatorTimelineLane : ::testing::Test {
  Scene scene = laneScene();
  Plan plan = lanePlan(scene);
  AnimationSettings settings;
  Rig rig = unfittedRig(scene, settings);
  Timeline timeline = buildTimeline(rig, scene, plan, settings);

  std::vector<const Segment*> segmentsOf(int move) const {
    std::vector<const Segment*> out;
    for (const Segment& s : timeline.segments)
      if (s.move == move) out.push_back(&s);
    return out;
  }
};

// --- validity ------------------------------------------------------------------

TEST(AnimatorTimelineValidity, RejectsPolesNotInTheScene) {
  const Scene scene = laneScene();
  Plan plan = lanePlan(scene);
  plan.moves[0].via[1] = 999;
  try {
    buildTimeline(unfittedRig(scene, {}), scene, plan, AnimationSettings{});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "/moves/0/via/1");
  }
}

TEST(AnimatorTimelineValidity, RejectsMissingMoves) {
  const Scene scene = laneScene();
  Plan plan = lanePlan(scene);
  plan.moves.pop_back();
  EXPECT_THROW(buildTimeline(unfittedRig(scene, {}), scene, plan, AnimationSettings{}), InputError);
}

// --- edge cases ------------------------------------------------------------------

TEST(AnimatorTimeline, SingleConfigurationIsTwoHolds) {
  const Scene scene = laneScene();
  Plan plan;
  plan.status = SearchStatus::kFound;
  plan.configurations = {rows(2, 0)};
  AnimationSettings s;
  s.hold_start = 0.5;
  s.hold_end = 1.0;
  const Timeline t = buildTimeline(unfittedRig(scene, s), scene, plan, s);
  ASSERT_EQ(t.segments.size(), 2u);
  EXPECT_EQ(t.segments[0].kind, SegmentKind::kHold);
  EXPECT_EQ(t.segments[1].kind, SegmentKind::kHold);
  EXPECT_EQ(t.segments[0].frame_count, 15);
  EXPECT_EQ(t.segments[1].frame_count, 30);
  EXPECT_EQ(t.frame_count, 46);
  EXPECT_DOUBLE_EQ(t.duration(), 1.5);
}

TEST(AnimatorTimeline, WalkPhaseWithoutASteppingFootTakesNoFrames) {
  // A walk whose via is its start: phase 1 moves no foot.
  const Scene scene = laneScene();
  Plan plan;
  plan.status = SearchStatus::kFound;
  plan.configurations = {rows(2, 0), {leftPole(3), rightPole(2), leftPole(0), rightPole(1)}};
  Move m;
  m.type = MoveType::kWalk;
  m.order = WalkOrder::kHeadLeftTailRightFirst;
  m.via = plan.configurations[0];
  plan.moves = {m};
  const AnimationSettings s;
  const Timeline t = buildTimeline(unfittedRig(scene, s), scene, plan, s);
  ASSERT_EQ(t.segments.size(), 4u);
  EXPECT_EQ(t.segments[1].phase, 1);
  EXPECT_EQ(t.segments[1].frame_count, 0);
  EXPECT_GT(t.segments[2].frame_count, 0);
  // A frame at the empty phase's start belongs to the phase that plays.
  EXPECT_EQ(&t.segmentAtFrame(t.segments[1].first_frame), &t.segments[2]);
}

// --- features --------------------------------------------------------------------

TEST_F(AnimatorTimelineLane, SegmentsFollowThePlan) {
  // hold, 2 per walk, 1 per jump, hold.
  std::size_t walks = 0, jumps = 0;
  for (const Move& m : plan.moves) (m.type == MoveType::kWalk ? walks : jumps) += 1;
  ASSERT_EQ(timeline.segments.size(), 2 + 2 * walks + jumps);
  EXPECT_EQ(timeline.segments.front().kind, SegmentKind::kHold);
  EXPECT_EQ(timeline.segments.back().kind, SegmentKind::kHold);
  EXPECT_EQ(timeline.segments.front().move, -1);
  EXPECT_EQ(timeline.segments.back().move, -1);
  for (std::size_t k = 0; k < plan.moves.size(); ++k) {
    const auto segs = segmentsOf(static_cast<int>(k));
    if (plan.moves[k].type == MoveType::kWalk) {
      ASSERT_EQ(segs.size(), 2u) << k;
      EXPECT_EQ(segs[0]->kind, SegmentKind::kWalkPhase);
      EXPECT_EQ(segs[0]->phase, 1);
      EXPECT_EQ(segs[1]->phase, 2);
      EXPECT_EQ(segs[0]->from, plan.configurations[k]);
      EXPECT_EQ(segs[0]->to, plan.moves[k].via);
      EXPECT_EQ(segs[1]->from, plan.moves[k].via);
      EXPECT_EQ(segs[1]->to, plan.configurations[k + 1]);
    } else {
      ASSERT_EQ(segs.size(), 1u) << k;
      EXPECT_EQ(segs[0]->kind, SegmentKind::kJump);
      EXPECT_EQ(segs[0]->phase, 0);
    }
    for (const Segment* s : segs) EXPECT_EQ(s->turn, plan.moves[k].turn) << k;
  }
}

TEST_F(AnimatorTimelineLane, SegmentsTileTheMotionInWholeFrames) {
  int next = 0;
  double seconds = 0.0;
  for (const Segment& s : timeline.segments) {
    EXPECT_EQ(s.first_frame, next);
    EXPECT_DOUBLE_EQ(s.start, s.first_frame / timeline.fps);
    EXPECT_DOUBLE_EQ(s.duration, s.frame_count / timeline.fps);
    next += s.frame_count;
    seconds += s.duration;
  }
  EXPECT_EQ(timeline.frame_count, next + 1);
  EXPECT_NEAR(seconds, (timeline.frame_count - 1) / settings.fps, 0.5 / settings.fps);
  EXPECT_EQ(&timeline.segmentAtFrame(timeline.frame_count - 1), &timeline.segments.back());
  EXPECT_EQ(animate(scene, plan, settings).frames.size(), static_cast<std::size_t>(timeline.frame_count));
}

TEST_F(AnimatorTimelineLane, DurationsFollowTheSettings) {
  EXPECT_EQ(timeline.segments.front().frame_count, 15);  // 0.5 s at 30 fps
  EXPECT_EQ(timeline.segments.back().frame_count, 15);
  for (const Segment& s : timeline.segments) {
    if (s.kind == SegmentKind::kWalkPhase) {
      EXPECT_GE(s.duration, settings.walk_phase_duration - 1e-6) << s.move;
    }
    if (s.kind == SegmentKind::kJump) {
      const double total = settings.jump_crouch_duration + settings.jump_push_duration + s.flight +
                           settings.jump_landing_duration + settings.jump_recovery_duration;
      EXPECT_GE(s.duration, total + s.jump[1].delay - 1e-6);
      EXPECT_LT(s.duration, total + s.jump[1].delay + 1.0 / settings.fps);
    }
  }
  // Move 4 is a turn: its two phases last at least turn_duration together.
  const auto turn = segmentsOf(4);
  ASSERT_TRUE(plan.moves[4].turn);
  EXPECT_GE(turn[0]->duration + turn[1]->duration, settings.turn_duration - 1e-6);
}

TEST_F(AnimatorTimelineLane, TailDelayIsKeptWhereTheHandsHoldAndShrunkWhereNot) {
  // A short delay keeps the lion within reach: used as it is.
  AnimationSettings small = settings;
  small.tail_delay = 0.01;
  const Timeline t_small = buildTimeline(unfittedRig(scene, small), scene, plan, small);
  const Rig rig_small = buildRig(scene, plan, small);
  for (const Segment& s : t_small.segments)
    if (s.kind == SegmentKind::kJump) {
      EXPECT_EQ(s.jump[1].delay, 0.01);
    }
  // A long one would leave the tail dancer behind: the tail dancer flies with
  // the head dancer, and the hands stay on the waist throughout.
  AnimationSettings large = settings;
  large.tail_delay = 0.5;
  const Timeline t_large = buildTimeline(unfittedRig(scene, large), scene, plan, large);
  for (const Segment& s : t_large.segments)
    if (s.kind == SegmentKind::kJump) {
      EXPECT_EQ(s.jump[1].delay, 0.0);
    }
  EXPECT_LE(buildRig(scene, plan, large).tail_reach_needed, scene.dancer.arm_length + 0.02);
  EXPECT_LE(rig_small.tail_reach_needed, scene.dancer.arm_length + 0.02);
}

TEST_F(AnimatorTimelineLane, JumpFlightIsBallisticAndTheTailFollows) {
  const Segment& jump = *segmentsOf(1).front();
  ASSERT_TRUE(jump.jump[0].jumps && jump.jump[1].jumps);
  EXPECT_EQ(jump.jump[0].delay, 0.0);
  // With the full tail_delay the tail dancer's hands stay on the head
  // dancer's waist throughout this jump, so he keeps it (a larger delay that
  // would not is dropped: the test above). It read 0.5 x tail_delay while the
  // check sampled the jump before its rests were set (pelvises at the origin).
  EXPECT_EQ(jump.jump[1].delay, settings.tail_delay);
  EXPECT_GT(jump.flight, 0.0);
  for (const DancerJump& j : jump.jump) {
    // Take-off velocity carries the pelvis to the landing in the flight time.
    const glm::dvec3 end = j.takeoff + j.v_takeoff * jump.flight -
                           glm::dvec3(0, 0, 0.5 * settings.gravity * jump.flight * jump.flight);
    EXPECT_LT(glm::length(end - j.landing), 1e-9);
    EXPECT_NEAR(j.v_landing.z, j.v_takeoff.z - settings.gravity * jump.flight, 1e-9);
  }
  // In the air mid-flight: no foot bears on a pole.
  const double mid = jump.start + settings.jump_crouch_duration + settings.jump_push_duration +
                     settings.tail_delay + 0.5 * jump.flight;
  for (int dancer = 0; dancer < 2; ++dancer)
    for (const FootDrive& f : segmentDrive(timeline, jump, dancer, mid).feet) EXPECT_EQ(f.pole, kNoPole);
}

TEST_F(AnimatorTimelineLane, EveryConfigurationFallsOnAFrameAtRest) {
  // At each segment's first frame both dancers stand on its `from`
  // configuration exactly as eq. 4.10 puts them.
  for (const Segment& s : timeline.segments) {
    if (s.frame_count == 0) continue;
    for (int dancer = 0; dancer < 2; ++dancer) {
      const DancerDrive d = driveAtFrame(timeline, dancer, s.first_frame);
      const DancerStance stance = stanceOf(scene, s.from[dancer * 2], s.from[dancer * 2 + 1]);
      EXPECT_EQ(d.pelvis, stance.pelvis) << s.first_frame;
      EXPECT_EQ(d.crouch, 0.0);
      for (int side = 0; side < 2; ++side) {
        const PoleIndex pole = s.from[dancer * 2 + side];
        EXPECT_EQ(d.feet[side].pole, pole);
        const Pole& p = scene.poles[static_cast<std::size_t>(pole)];
        EXPECT_EQ(d.feet[side].ankle, glm::dvec3(p.x, p.y, p.height + settings.ankle_height));
      }
    }
  }
}

TEST_F(AnimatorTimelineLane, SwingApexClearsEveryPoleTopUnderThePath) {
  for (const Segment& s : timeline.segments) {
    if (s.kind != SegmentKind::kWalkPhase) continue;
    for (int foot = 0; foot < 4; ++foot) {
      if (s.from[foot] == s.to[foot]) continue;
      const double top = std::max(scene.poles[static_cast<std::size_t>(s.from[foot])].height,
                                  scene.poles[static_cast<std::size_t>(s.to[foot])].height);
      EXPECT_GE(s.swing_apex[foot] - settings.ankle_height, top + settings.swing_clearance - 1e-12)
          << "move " << s.move << " phase " << s.phase << " foot " << foot;
    }
  }
}

TEST_F(AnimatorTimelineLane, FpsSetsTheFrameCount) {
  AnimationSettings s = settings;
  s.fps = 60;
  const Timeline fast = buildTimeline(rig, scene, plan, s);
  EXPECT_EQ(fast.segments.size(), timeline.segments.size());
  EXPECT_NEAR(fast.duration(), timeline.duration(),
              2.0 / 30.0 * static_cast<double>(timeline.segments.size()));
  EXPECT_GE(fast.frame_count, 2 * timeline.frame_count - 2 * static_cast<int>(timeline.segments.size()));
}

}  // namespace
}  // namespace liondance
