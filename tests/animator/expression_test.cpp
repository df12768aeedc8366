// The lion's expression (expression.h: expressionAt): jaw and eyelids in range,
// blinks, a jaw that gapes in flight and snaps shut on the landing, and opens
// into a turn; a pure function of the timeline and the time.

#include <gtest/gtest.h>

#include "expression.h"
#include "liondance/animator/animator.h"
#include "liondance/planner/search.h"
#include "rig.h"
#include "test_scenes.h"
#include "timeline.h"

namespace liondance {
namespace {

struct AnimatorExpressionDefault : ::testing::Test {
  Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/travel.json");
  Plan plan = planScene(scene);
  AnimationSettings settings = parseAnimationSettings(scene);
  Rig rig = buildRig(scene, plan, settings);
  Timeline timeline = buildTimeline(rig, scene, plan, settings);
  Motion motion = animate(scene, plan, settings);

  /// The head dancer's landing time of a jump segment.
  double landing(const Segment& seg) const {
    return seg.start + seg.jump[0].delay + settings.jump_crouch_duration + settings.jump_push_duration +
           seg.flight;
  }
};

TEST_F(AnimatorExpressionDefault, ChannelsStayInRangeAndAreTheSampledOnes) {
  for (std::size_t i = 0; i < motion.frames.size(); ++i) {
    const LionHeadPose& h = motion.frames[i].lion_head;
    ASSERT_GE(h.jaw, 0.0) << i;
    ASSERT_LE(h.jaw, 1.0) << i;
    ASSERT_GE(h.eyelids, 0.0) << i;
    ASSERT_LE(h.eyelids, 1.0) << i;
    const LionExpression e = expressionAt(timeline, motion.frames[i].time);
    EXPECT_EQ(e.jaw, h.jaw) << i;
    EXPECT_EQ(e.eyelids, h.eyelids) << i;
  }
}

TEST_F(AnimatorExpressionDefault, BlinksAboutEveryBlinkInterval) {
  int blinks = 0;
  bool shut = false;
  for (double t = 0.0; t <= timeline.duration(); t += 0.005) {
    const double lids = expressionAt(timeline, t).eyelids;
    if (!shut && lids > 0.9) ++blinks;
    shut = lids > 0.9 ? true : lids < 0.1 ? false : shut;
  }
  // 10.2 s at one blink per 3.2 s (±35 %), less those a turn holds open, plus one per landing.
  EXPECT_GE(blinks, 2);
  EXPECT_LE(blinks, 6);
}

TEST_F(AnimatorExpressionDefault, TheJawGapesInFlightAndSnapsShutOnTheLanding) {
  int jumps = 0;
  for (const Segment& seg : timeline.segments) {
    if (seg.kind != SegmentKind::kJump || !seg.jump[0].jumps) continue;
    ++jumps;
    const double land = landing(seg);
    EXPECT_GT(expressionAt(timeline, land - 0.3 * seg.flight).jaw, 0.8) << "mid-flight";
    EXPECT_LT(expressionAt(timeline, land + 0.06).jaw, 0.05) << "60 ms after the landing";
    EXPECT_GT(expressionAt(timeline, land + 0.03).eyelids, 0.5) << "the eyes squeeze on the impact";
  }
  EXPECT_GE(jumps, 1);
}

TEST_F(AnimatorExpressionDefault, TheJawOpensIntoATurnAndTheEyesStayOpen) {
  int turns = 0;
  for (const Segment& seg : timeline.segments) {
    if (!seg.turn || seg.kind == SegmentKind::kJump || seg.duration < 0.4) continue;
    ++turns;
    const LionExpression e = expressionAt(timeline, seg.start + 0.15);
    EXPECT_GT(e.jaw, 0.9);
    EXPECT_LT(e.eyelids, 0.05);
  }
  EXPECT_GE(turns, 1);
}

}  // namespace
}  // namespace liondance
