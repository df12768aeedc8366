#include "moves.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "test_scenes.h"

namespace liondance {
namespace {

struct Generated {
  Scene scene;
  std::vector<Successor> out;
  explicit Generated(Scene s, const Configuration& from) : scene(std::move(s)) {
    const PoleGraph graph(scene);
    const ConfigurationChecker checker(scene);
    MoveGenerator(scene, graph, checker).successors(from, out);
  }
  const Successor* find(const Configuration& q) const {
    for (const Successor& s : out)
      if (s.to == q) return &s;
    return nullptr;
  }
};

Scene lane(int rows) {
  Scene s = test::sceneWith(test::lanePairs(rows), {4, 5, 0, 1}, {4, 5, 0, 1});
  return s;
}

TEST(Moves, BothDancersDiagonalAtOnceWalkWithTheirBodiesFacingAhead) {
  // Between the phases of a one-row walk of both dancers, the head's feet
  // line turns 40° one way and the tail's 40° the other: 80° apart, beyond
  // max_facing_difference_deg (45°), and the grips turn away from the tail's
  // hands. Their bodies do not turn: each faces midway between its facings
  // before and after the walk, straight ahead, so the walk is legal.
  Scene s = lane(5);
  s.moves.jumps = false;
  const Generated g(s, {4, 5, 0, 1});
  const Successor* both = g.find({6, 7, 2, 3});
  ASSERT_NE(both, nullptr);
  EXPECT_EQ(both->move.order, WalkOrder::kHeadLeftTailRightFirst);
  EXPECT_EQ(both->move.via, (Configuration{6, 5, 0, 3}));
  const ConfigurationChecker checker(g.scene);
  EXPECT_EQ(checker.check(both->move.via), Rule::kTailBehindHead);  // the feet lines' facings
  EXPECT_EQ(checker.checkVia({4, 5, 0, 1}, both->move.via, {6, 7, 2, 3}), Rule::kNone);
  EXPECT_TRUE(checker.viaShapeLegal(both->move.via));
  Scene strict = s;
  strict.dancer.arm_length = 0.3;  // the reach from the body, with the bodies' facings
  const ConfigurationChecker short_arms(strict);
  EXPECT_EQ(short_arms.checkVia({4, 5, 0, 1}, both->move.via, {6, 7, 2, 3}), Rule::kCoupling);
}

TEST(Moves, WalkOneRowForwardInBothOrders) {
  Scene s = lane(5);
  s.moves.jumps = false;
  s.dancer.max_facing_difference_deg = 90.0;  // the chapter's rule 2c alone
  const Generated g(s, {4, 5, 0, 1});
  const Successor* forward = g.find({6, 7, 2, 3});
  ASSERT_NE(forward, nullptr);
  EXPECT_EQ(forward->move.type, MoveType::kWalk);
  // HL+TR first is generated first, so it labels the shared destination.
  EXPECT_EQ(forward->move.order, WalkOrder::kHeadLeftTailRightFirst);
  EXPECT_EQ(forward->move.via, (Configuration{6, 5, 0, 3}));
  EXPECT_FALSE(forward->move.turn);
  EXPECT_DOUBLE_EQ(forward->move.facing_change_deg, 0.0);
  const bool both = std::any_of(g.out.begin(), g.out.end(), [](const Successor& x) {
    return x.move.order == WalkOrder::kHeadRightTailLeftFirst && x.to == Configuration{6, 7, 2, 3};
  });
  EXPECT_TRUE(both);
}

TEST(Moves, EverySuccessorIsLegalForwardAndChangesAFoot) {
  Scene s = lane(6);
  const Generated g(s, {4, 5, 0, 1});
  const PoleGraph graph(g.scene);
  const ConfigurationChecker checker(g.scene);
  const MoveGenerator generator(g.scene, graph, checker);
  ASSERT_FALSE(g.out.empty());
  for (const Successor& x : g.out) {
    EXPECT_TRUE(checker.isLegal(x.to));
    EXPECT_NE(x.to, (Configuration{4, 5, 0, 1}));
    EXPECT_TRUE(walksForward(g.scene, {4, 5, 0, 1}, x.to));
    if (x.move.type == MoveType::kWalk) {
      EXPECT_EQ(checker.checkVia({4, 5, 0, 1}, x.move.via, x.to), Rule::kNone);
    }
    EXPECT_TRUE(generator.isLegalMove({4, 5, 0, 1}, x.move, x.to));
  }
}

TEST(Moves, IllegalViaRejectsTheWalk) {
  // Every generated walk passes a legal configuration between its phases.
  Scene s = lane(5);
  s.moves.jumps = false;
  const Generated g(s, {4, 5, 0, 1});
  for (const Successor& x : g.out)
    EXPECT_EQ(ConfigurationChecker(g.scene).checkVia({4, 5, 0, 1}, x.move.via, x.to), Rule::kNone);
  // The tail's right foot onto pole 5 in phase 1, while the head's right foot still stands there:
  const PoleGraph graph(g.scene);
  const ConfigurationChecker checker(g.scene);
  const MoveGenerator generator(g.scene, graph, checker);
  Move m;
  m.type = MoveType::kWalk;
  m.order = WalkOrder::kHeadLeftTailRightFirst;
  m.via = {6, 5, 0, 5};
  EXPECT_FALSE(generator.isLegalMove({4, 5, 0, 1}, m, {6, 7, 0, 5}));
}

TEST(Moves, JumpsCrossWhatStepsCannot) {
  // Rows 1.2 m apart: beyond step_reach 0.9, within jump_reach 2.0.
  Scene s = test::sceneWith(test::lanePairs(4, 1.5, 1.0), {2, 3, 0, 1}, {2, 3, 0, 1});
  const Generated g(s, {2, 3, 0, 1});
  const Successor* hop = g.find({4, 5, 2, 3});
  ASSERT_NE(hop, nullptr);
  EXPECT_EQ(hop->move.type, MoveType::kJump);
  for (const Successor& x : g.out) EXPECT_EQ(x.move.type, MoveType::kJump);
  s.moves.jumps = false;
  EXPECT_TRUE(Generated(s, {2, 3, 0, 1}).out.empty());
}

TEST(Moves, WhenNeededOffersJumpsOnlyWithoutWalks) {
  Scene s = lane(6);
  s.moves.jump_policy = JumpPolicy::kWhenNeeded;
  const Generated walkable(s, {4, 5, 0, 1});
  ASSERT_FALSE(walkable.out.empty());
  for (const Successor& x : walkable.out) EXPECT_EQ(x.move.type, MoveType::kWalk);
  s.moves.jump_policy = JumpPolicy::kScored;
  const Generated scored(s, {4, 5, 0, 1});
  EXPECT_TRUE(std::any_of(scored.out.begin(), scored.out.end(),
                          [](const Successor& x) { return x.move.type == MoveType::kJump; }));
}

TEST(Moves, TurnLabelFollowsTheThreshold) {
  // The head's left foot steps forward-right: the head turns 45° clockwise.
  Scene s = test::sceneWith(test::squareOfFour());
  s.poles.push_back({-0.15, 1.4, 1.5, 0.15});  // 4
  const PoleGraph graph(s);
  const ConfigurationChecker checker(s);
  const MoveGenerator generator(s, graph, checker);
  Move m;
  s.moves.turn_threshold_deg = 44.9;
  generator.labelTurn({0, 1, 2, 3}, {4, 1, 2, 3}, m);
  EXPECT_NEAR(m.facing_change_deg, -45.0, 1e-9);
  EXPECT_TRUE(m.turn);
  s.moves.turn_threshold_deg = 45.1;
  generator.labelTurn({0, 1, 2, 3}, {4, 1, 2, 3}, m);
  EXPECT_FALSE(m.turn);
}

}  // namespace
}  // namespace liondance
