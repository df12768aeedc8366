#include "liondance/planner/search.h"

#include <gtest/gtest.h>

#include "best_first_search.h"
#include "independent_checker.h"
#include "liondance/base/json.h"
#include "liondance/planner/scene.h"
#include "rules.h"
#include "search_parts.h"
#include "test_scenes.h"

namespace liondance {
namespace {

struct SceneExpectation {
  const char* file;
  SearchStatus status;
  int min_walks, min_jumps, min_turns;
};

class ScenePlans : public ::testing::TestWithParam<SceneExpectation> {};

TEST_P(ScenePlans, StatusAndIndependentRecheck) {
  const SceneExpectation& e = GetParam();
  const Scene scene = loadScene(test::scenePath(e.file));
  const Plan plan = planScene(scene);
  ASSERT_EQ(plan.status, e.status) << e.file;
  if (plan.status != SearchStatus::kFound) {
    EXPECT_TRUE(plan.configurations.empty());
    return;
  }
  const independent::Checker checker(sceneToJson(scene));
  EXPECT_EQ(checker.plan(planToJson(plan, false)), "") << e.file;
  int walks = 0, jumps = 0, turns = 0;
  for (const Move& m : plan.moves) {
    (m.type == MoveType::kWalk ? walks : jumps)++;
    turns += m.turn;
  }
  EXPECT_GE(walks, e.min_walks);
  EXPECT_GE(jumps, e.min_jumps);
  EXPECT_GE(turns, e.min_turns);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, ScenePlans,
    ::testing::Values(SceneExpectation{"default.json", SearchStatus::kFound, 5, 2, 2},
                      SceneExpectation{"travel.json", SearchStatus::kFound, 1, 1, 1},
                      SceneExpectation{"routine_competition.json", SearchStatus::kFound, 0, 2, 1},
                      SceneExpectation{"routine_walk.json", SearchStatus::kFound, 10, 0, 2},
                      SceneExpectation{"competition21.json", SearchStatus::kFound, 0, 1, 0},
                      SceneExpectation{"lane.json", SearchStatus::kFound, 5, 0, 0},
                      SceneExpectation{"grid.json", SearchStatus::kFound, 0, 0, 0},
                      SceneExpectation{"gap.json", SearchStatus::kFound, 1, 1, 0},
                      SceneExpectation{"curve.json", SearchStatus::kFound, 5, 0, 1},
                      SceneExpectation{"unreachable.json", SearchStatus::kNoPath, 0, 0, 0}),
    [](const auto& param_info) {
      std::string name = param_info.param.file;
      return name.substr(0, name.find('.'));
    });

TEST(IndependentChecker, AgreesWithTheRulesOnEveryConfigurationOfTheCompetitionArray) {
  // All 21^4 configurations of competition21 (the curve's turned pairs
  // included), under the default limits and under a stricter body: the two
  // readings of rules 1–5 (the facing limit and the reach included) must
  // agree on every one, legal or not.
  for (const char* arm : {"0.67", "0.55"}) {
    nlohmann::json doc = readJsonFile(test::scenePath("competition21.json"));
    doc["dancer"] = {{"arm_length", std::stod(arm)}, {"max_facing_difference_deg", 35}};
    doc["start"] = {4, 5, 0, 1};
    const Scene scene = parseScene(doc, "competition21.json");
    const ConfigurationChecker rules(scene);
    const independent::Checker checker(sceneToJson(scene));
    const int n = static_cast<int>(scene.poles.size());
    int legal = 0, reach = 0, facing = 0;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < n; ++c)
          for (int d = 0; d < n; ++d) {
            const Configuration q{a, b, c, d};
            const std::string why = checker.configuration({a, b, c, d});
            ASSERT_EQ(why.empty(), rules.isLegal(q)) << arm << " " << a << " " << b << " " << c << " " << d
                                                     << ": " << why << " / " << rules.explain(q);
            legal += why.empty();
            reach += why == "rule 5 (reach)";
            facing += why == "rule 2c (facing difference)";
          }
    EXPECT_GT(legal, 0) << arm;
    EXPECT_GT(reach, 0) << arm;  // each new rule rejects some configurations here
    EXPECT_GT(facing, 0) << arm;
  }
}

TEST(Search, GapNeedsTheJump) {
  Scene scene = loadScene(test::scenePath("gap.json"));
  scene.moves.jumps = false;
  EXPECT_EQ(planScene(scene).status, SearchStatus::kNoPath);
}

TEST(Search, GaveUpIsNotNoPath) {
  Scene scene = loadScene(test::scenePath("lane.json"));
  scene.planner.max_expansions = 2;
  const Plan plan = planScene(scene);
  EXPECT_EQ(plan.status, SearchStatus::kGaveUp);
  EXPECT_EQ(plan.stats.expanded, 2u);
  EXPECT_TRUE(plan.configurations.empty());
}

TEST(Search, NoPathExhaustsTheOpenList) {
  // The goal's poles are reachable, but only by walking backwards (rule 6).
  Scene scene = test::sceneWith(test::lanePairs(6), {8, 9, 4, 5}, {4, 5, 0, 1});
  const Plan plan = planScene(scene);
  EXPECT_EQ(plan.status, SearchStatus::kNoPath);
  EXPECT_GT(plan.stats.expanded, 0u);
}

TEST(Search, InvalidStartAndGoal) {
  const Scene scene = test::sceneWith(test::lanePairs(6), {4, 5, 0, 1}, {10, 11, 6, 7});
  const test::SearchParts parts(scene);
  const ConfigurationChecker& checker = parts.checker;
  const MoveGenerator& moves = parts.moves;
  const CostModel cost = parts.costTo(scene.goal);
  EXPECT_EQ(bestFirstSearch(checker, moves, cost, {0, 0, 1, 2}, scene.goal, {}).status,
            SearchStatus::kInvalidStart);
  EXPECT_EQ(bestFirstSearch(checker, moves, cost, scene.start, {1, 0, 2, 3}, {}).status,
            SearchStatus::kInvalidGoal);
  const Plan same = bestFirstSearch(checker, moves, cost, scene.start, scene.start, {});
  EXPECT_EQ(same.status, SearchStatus::kFound);
  EXPECT_EQ(same.configurations.size(), 1u);
  EXPECT_TRUE(same.moves.empty());
}

TEST(Search, FollowsTheCheapestConfigurationFirst) {
  // On a lane without jumps every expansion advances the lion, so the search
  // never expands more configurations than the path has plus dead ends it
  // must leave; the plan's length equals the expansions that led to it.
  Scene scene = loadScene(test::scenePath("lane.json"));
  const Plan plan = planScene(scene);
  ASSERT_EQ(plan.status, SearchStatus::kFound);
  EXPECT_LE(plan.moves.size(), plan.stats.expanded);
  EXPECT_LE(plan.stats.expanded, 3 * plan.moves.size());
}

TEST(Search, IsDeterministic) {
  for (const char* file : {"default.json", "travel.json", "grid.json", "curve.json"}) {
    const Scene scene = loadScene(test::scenePath(file));
    EXPECT_EQ(planToJson(planScene(scene), false).dump(), planToJson(planScene(scene), false).dump()) << file;
  }
}

}  // namespace
}  // namespace liondance
