// The routine, planner side (issue 22): parsing and its errors, goal regions
// in the searches, a routine planned step by step into one plan, the green's
// approach, plan format 1.3 and why a travel fails.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "best_first_search.h"
#include "cost_model.h"
#include "independent_checker.h"
#include "liondance/base/json.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "liondance/planner/svg.h"
#include "moves.h"
#include "pole_graph.h"
#include "potential_field.h"
#include "rules.h"
#include "test_scenes.h"

namespace liondance {
namespace {

// A lane of 12 rows 0.5 m apart (pole 2k left, 2k + 1 right, row k at y =
// 0.5 k), the head on row 2 and the tail on row 0, facing +y.
nlohmann::json lane(int rows = 12) {
  nlohmann::json poles = nlohmann::json::array();
  for (const Pole& p : test::lanePairs(rows)) poles.push_back({{"x", p.x}, {"y", p.y}, {"height", p.height}});
  return {{"name", "lane"}, {"poles", poles}, {"start", {4, 5, 0, 1}}};
}

nlohmann::json withSteps(nlohmann::json steps) {
  nlohmann::json j = lane();
  j["routine"] = {{"tempo_bpm", 100}, {"steps", std::move(steps)}};
  return j;
}

// The routine every planning test uses: greet, travel to a head pair, look,
// hold, travel to a whole configuration, take the green at the lane's end.
nlohmann::json performance() {
  return withSteps(nlohmann::json::parse(R"([
    {"gesture": "bow", "times": 3},
    {"travel": {"head_on": [10, 11]}},
    {"gesture": "look", "side": "right", "beats": 3},
    {"hold": {"beats": 2}},
    {"travel": {"to": [16, 17, 12, 13]}},
    {"green": {"pole": 22, "height": 1.6}}
  ])"));
}

std::string errorOf(const nlohmann::json& j) {
  try {
    parseScene(j, "r.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The independent checker wants a plan from start to goal: a routine's
// plan ends where its last travel does.
std::string recheck(const Scene& scene, const Plan& plan) {
  nlohmann::json j = planToJson(plan, false);
  j["goal"] = j["configurations"].back();
  return independent::Checker(sceneToJson(scene)).plan(j);
}

TEST(RoutineScene, ParsesEveryStepWithItsDefaults) {
  const Scene scene = parseScene(performance(), "r.json");
  ASSERT_TRUE(scene.routine);
  const Routine& r = *scene.routine;
  EXPECT_EQ(r.tempo_bpm, 100.0);
  ASSERT_EQ(r.steps.size(), 6u);
  EXPECT_EQ(r.steps[0].kind, StepKind::kGesture);
  EXPECT_EQ(r.steps[0].gesture, Gesture::kBow);
  EXPECT_EQ(r.steps[0].times, 3);
  EXPECT_EQ(r.steps[0].beats, 6);  // two beats a bow
  EXPECT_EQ(r.steps[0].pointer, "/routine/steps/0");
  EXPECT_EQ(r.steps[1].kind, StepKind::kTravel);
  EXPECT_TRUE(r.steps[1].travel.head_only);
  EXPECT_EQ(r.steps[1].travel.configuration[kHeadLeft], 10);
  EXPECT_EQ(r.steps[1].travel.configuration[kHeadRight], 11);
  EXPECT_EQ(r.steps[2].side, Side::kRight);
  EXPECT_EQ(r.steps[2].beats, 3);
  EXPECT_EQ(r.steps[3].kind, StepKind::kHold);
  EXPECT_EQ(r.steps[3].hold_beats, 2);
  EXPECT_FALSE(r.steps[4].travel.head_only);
  EXPECT_EQ(r.steps[4].travel.configuration, (Configuration{16, 17, 12, 13}));
  EXPECT_EQ(r.steps[5].kind, StepKind::kGreen);
  EXPECT_EQ(r.steps[5].green_pole, 22);
  EXPECT_EQ(r.steps[5].green_height, 1.6);
  // Without a goal, the goal is the start.
  EXPECT_EQ(scene.goal, scene.start);
  // Defaults: tempo 120, beats per gesture.
  nlohmann::json j =
      withSteps({{{"gesture", "sleep"}}, {{"gesture", "shake"}}, {{"hold", nlohmann::json::object()}}});
  j["routine"].erase("tempo_bpm");
  const Scene d = parseScene(j, "r.json");
  EXPECT_EQ(d.routine->tempo_bpm, 120.0);
  EXPECT_EQ(d.routine->steps[0].beats, 4);
  EXPECT_EQ(d.routine->steps[1].beats, 2);
  EXPECT_EQ(d.routine->steps[2].hold_beats, 4);
}

TEST(RoutineScene, ResolvedRoutineParsesToTheSameScene) {
  const Scene scene = parseScene(performance(), "r.json");
  const nlohmann::json resolved = sceneToJson(scene);
  ASSERT_TRUE(resolved.contains("routine"));
  EXPECT_EQ(sceneToJson(parseScene(resolved, "r.json")), resolved);
  // A scene without a routine writes none.
  nlohmann::json plain = lane();
  plain["goal"] = {6, 7, 2, 3};
  EXPECT_FALSE(sceneToJson(parseScene(plain, "r.json")).contains("routine"));
}

struct BadStep {
  const char* what;
  nlohmann::json steps;
  std::string expected;  // the whole message
};

TEST(RoutineScene, EveryBadStepNamesItsPointer) {
  const std::vector<BadStep> cases = {
      {"unknown gesture", nlohmann::json::parse(R"([{"hold": {}}, {"gesture": "dance"}])"),
       "r.json: /routine/steps/1/gesture: unknown gesture \"dance\"; expected one of \"bow\", \"shake\", "
       "\"look\", \"lick\", \"sleep\", \"wake\", \"rise\""},
      {"green on a missing pole", nlohmann::json::parse(R"([{"green": {"pole": 40}}])"),
       "r.json: /routine/steps/0/green/pole: pole 40 does not exist: the scene has 24 poles (0..23)"},
      {"green too high", nlohmann::json::parse(R"([{"green": {"pole": 3, "height": 9}}])"),
       "r.json: /routine/steps/0/green/height: must be in [0.5, 2.5] (got 9)"},
      {"illegal to", nlohmann::json::parse(R"([{"travel": {"to": [5, 4, 0, 1]}}])"),
       "r.json: /routine/steps/0/travel/to: the configuration is illegal: rule 2 (tail behind head): (b) the "
       "tail dancer is not behind the head dancer (eq. 4.1)"},
      {"to out of range", nlohmann::json::parse(R"([{"travel": {"to": [4, 5, 0, 99]}}])"),
       "r.json: /routine/steps/0/travel/to/3: pole index 99 is out of range: the scene has 24 poles (0..23)"},
      {"head pair too wide", nlohmann::json::parse(R"([{"travel": {"head_on": [4, 15]}}])"),
       "r.json: /routine/steps/0/travel/head_on: the head dancer cannot stand on poles 4 and 15: rule 3 "
       "(foot "
       "spacing): the head dancer's feet would be 2.571 m apart, outside foot_spacing [0.300, 1.000]"},
      {"head pair on one pole", nlohmann::json::parse(R"([{"travel": {"head_on": [4, 4]}}])"),
       "r.json: /routine/steps/0/travel/head_on: the head dancer cannot stand on poles 4 and 4: rule 1 "
       "(distinct poles): HL and HR both on pole 4"},
      {"head pair missing pole", nlohmann::json::parse(R"([{"travel": {"head_on": [4, 30]}}])"),
       "r.json: /routine/steps/0/travel/head_on/1: pole 30 does not exist: the scene has 24 poles (0..23)"},
      {"both to and head_on",
       nlohmann::json::parse(R"([{"travel": {"to": [4, 5, 0, 1], "head_on": [4, 5]}}])"),
       "r.json: /routine/steps/0/travel: must give exactly one of \"to\" or \"head_on\""},
      {"two kinds", nlohmann::json::parse(R"([{"hold": {}, "gesture": "bow"}])"),
       "r.json: /routine/steps/0: is more than one step: a step is an object with exactly one of \"travel\", "
       "\"gesture\", \"green\", \"hold\""},
      {"no kind", nlohmann::json::parse(R"([{"beats": 3}])"),
       "r.json: /routine/steps/0: is not a step: a step is an object with exactly one of \"travel\", "
       "\"gesture\", \"green\", \"hold\""},
      {"fractional beats", nlohmann::json::parse(R"([{"gesture": "lick", "beats": 1.5}])"), ""},
      {"zero beats", nlohmann::json::parse(R"([{"hold": {"beats": 0}}])"), ""},
      {"too few beats for the bows", nlohmann::json::parse(R"([{"gesture": "bow", "times": 3, "beats": 2}])"),
       "r.json: /routine/steps/0/beats: 3 bows need at least 3 beats (got 2)"},
      {"side on a bow", nlohmann::json::parse(R"([{"gesture": "bow", "side": "left"}])"), ""},
      {"bad side", nlohmann::json::parse(R"([{"gesture": "look", "side": "up"}])"),
       "r.json: /routine/steps/0/side: must be one of \"left\", \"right\" (got \"up\")"},
      {"empty steps", nlohmann::json::array(), "r.json: /routine/steps: must be a non-empty array of steps"},
  };
  for (const BadStep& c : cases) {
    const std::string error = errorOf(withSteps(c.steps));
    if (c.expected.empty()) {
      // The reader's own wording; the pointer is what matters.
      EXPECT_NE(error.find("r.json: /routine/steps/0/"), std::string::npos) << c.what << ": " << error;
    } else {
      EXPECT_EQ(error, c.expected) << c.what;
    }
  }
  nlohmann::json j = performance();
  j["routine"]["tempo_bpm"] = 300;
  EXPECT_EQ(errorOf(j), "r.json: /routine/tempo_bpm: must be in [40, 240] (got 300)");
  j = performance();
  j["routine"]["tempo"] = 100;
  EXPECT_NE(errorOf(j).find("r.json: /routine/tempo: unknown key"), std::string::npos);
  // Without a routine the goal is still required.
  EXPECT_NE(errorOf(lane()).find("r.json: missing required key \"goal\""), std::string::npos)
      << errorOf(lane());
}

TEST(GoalRegion, BestFirstEndsWithTheHeadOnThePairAndTheTailFree) {
  Scene scene = test::sceneWith(test::lanePairs(12), {4, 5, 0, 1}, {4, 5, 0, 1});
  const PoleGraph graph(scene);
  const ConfigurationChecker checker(scene);
  const MoveGenerator moves(scene, graph, checker);
  const GoalRegion goal = GoalRegion::headOn(14, 15);
  const CostModel cost(scene, PotentialField::goalFields(scene, graph, goal, scene.planner.potential),
                       scene.start, goal);
  // The tail's feet do not count: Potential is the head's.
  const Configuration q{10, 11, 6, 7};
  EXPECT_DOUBLE_EQ(cost.potential(q), cost.field(kHeadLeft).at(10) + cost.field(kHeadRight).at(11));
  EXPECT_EQ(cost.field(kTailLeft).at(0), 0.0);
  const Plan plan = bestFirstSearch(checker, moves, cost, scene.start, goal, {});
  ASSERT_EQ(plan.status, SearchStatus::kFound);
  const Configuration& end = plan.configurations.back();
  EXPECT_EQ(end[kHeadLeft], 14);
  EXPECT_EQ(end[kHeadRight], 15);
  EXPECT_TRUE(checker.isLegal(end));
  for (std::size_t k = 0; k < plan.moves.size(); ++k)
    EXPECT_TRUE(moves.isLegalMove(plan.configurations[k], plan.moves[k], plan.configurations[k + 1])) << k;
  // No configuration before the last has the head on the pair.
  for (std::size_t k = 0; k + 1 < plan.configurations.size(); ++k)
    EXPECT_FALSE(goal.contains(plan.configurations[k]));
  nlohmann::json j = planToJson(plan, false);
  j["goal"] = j["configurations"].back();
  EXPECT_EQ(independent::Checker(sceneToJson(scene)).plan(j), "");
}

TEST(RoutinePlan, ConcatenatesTravelsStepByStep) {
  const Scene scene = parseScene(performance(), "r.json");
  const Plan plan = planScene(scene);
  ASSERT_EQ(plan.status, SearchStatus::kFound);
  EXPECT_FALSE(plan.failure);
  ASSERT_EQ(plan.steps.size(), 6u);
  EXPECT_EQ(plan.configurations.front(), scene.start);
  EXPECT_EQ(plan.configurations.size(), plan.moves.size() + 1);
  int move = 0;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& s = plan.steps[k];
    EXPECT_EQ(s.step, static_cast<int>(k));
    EXPECT_EQ(s.kind, scene.routine->steps[k].kind);
    // Each step begins where the one before ended.
    EXPECT_EQ(s.first_move, move) << k;
    EXPECT_EQ(s.configuration, move) << k;
    move += s.move_count;
  }
  EXPECT_EQ(move, static_cast<int>(plan.moves.size()));
  // Gestures and holds own no moves; each travel moves and ends in its goal.
  EXPECT_EQ(plan.steps[0].move_count, 0);
  EXPECT_EQ(plan.steps[2].move_count, 0);
  EXPECT_EQ(plan.steps[3].move_count, 0);
  EXPECT_GT(plan.steps[1].move_count, 0);
  EXPECT_GT(plan.steps[4].move_count, 0);
  const Configuration& after1 =
      plan.configurations[static_cast<std::size_t>(plan.steps[1].configuration + plan.steps[1].move_count)];
  EXPECT_EQ(after1[kHeadLeft], 10);
  EXPECT_EQ(after1[kHeadRight], 11);
  EXPECT_EQ(
      plan.configurations[static_cast<std::size_t>(plan.steps[4].configuration + plan.steps[4].move_count)],
      (Configuration{16, 17, 12, 13}));
  // The green: the head ends where it reaches the bunch over pole 22.
  const Configuration& fed = plan.configurations.back();
  EXPECT_TRUE(headReachesGreen(scene, fed[kHeadLeft], fed[kHeadRight], 22, 1.6));
  // Of the one-move approaches without turning, the mouth nearest the pole:
  // the head on row 10, facing up the lane (not sideways on row 11's pair).
  EXPECT_EQ(fed[kHeadLeft], 20);
  EXPECT_EQ(fed[kHeadRight], 21);
  EXPECT_GT(plan.steps[5].move_count, 0);
  EXPECT_EQ(recheck(scene, plan), "");
  // A travel from where the previous ended equals the routine's leg.
  EXPECT_EQ(planToJson(planScene(scene), false), planToJson(plan, false));  // deterministic
}

TEST(RoutinePlan, FewestMovesPlansTheRoutineToo) {
  Scene scene = parseScene(performance(), "r.json");
  scene.planner.search = SearchKind::kFewestMoves;
  const Plan plan = planScene(scene);
  ASSERT_EQ(plan.status, SearchStatus::kFound);
  EXPECT_EQ(plan.search.kind, SearchKind::kFewestMoves);
  EXPECT_EQ(recheck(scene, plan), "");
  EXPECT_EQ(plan.steps.size(), 6u);
}

// The README's worked example ("The routine"): its ```json block with a routine.
TEST(RoutinePlan, TheReadmeExamplePlansAsTheReadmeSays) {
  std::ifstream in(LIONDANCE_README);
  std::stringstream text;
  text << in.rdbuf();
  const std::string page = text.str();
  const std::size_t section = page.find("## The routine");
  ASSERT_NE(section, std::string::npos);
  const std::size_t at = page.find("```json\n", section) + 8;
  const Scene scene =
      parseScene(nlohmann::json::parse(page.substr(at, page.find("```", at) - at)), "README.md");
  ASSERT_TRUE(scene.routine);
  const Plan plan = planScene(scene);
  ASSERT_EQ(plan.status, SearchStatus::kFound);
  EXPECT_EQ(plan.moves.size(), 3u);
  for (const Move& m : plan.moves) EXPECT_EQ(m.type, MoveType::kJump);
  EXPECT_EQ(plan.configurations.back()[kHeadLeft], 10);
  EXPECT_EQ(plan.configurations.back()[kHeadRight], 22);
  EXPECT_EQ(plan.steps.size(), scene.routine->steps.size());
  EXPECT_EQ(recheck(scene, plan), "");
}

TEST(GreenReach, TheMouthReachesPolesAheadWithinReachOnly) {
  const Scene scene = parseScene(performance(), "r.json");
  // Head on row 10 (y 5.0, mouth at 5.3): pole 22 (row 11, y 5.5) is 0.36 m from the mouth.
  EXPECT_TRUE(headReachesGreen(scene, 20, 21, 22, 1.6));
  EXPECT_FALSE(headReachesGreen(scene, 18, 19, 22, 1.6));  // row 9: 0.76 m
  EXPECT_FALSE(headReachesGreen(scene, 20, 21, 22, 2.7));  // the bunch too high above the feet
  const auto approaches = greenApproaches(scene, 22, 1.6);
  ASSERT_FALSE(approaches.empty());
  for (const auto& a : approaches) {
    EXPECT_TRUE(headReachesGreen(scene, a[0], a[1], 22, 1.6));
    EXPECT_TRUE(ConfigurationChecker(scene).dancerFeetLegal(a[0], a[1]));
  }
  // A green above a pole no head stance reaches: no_path naming the step.
  nlohmann::json j = performance();
  j["routine"]["steps"][5]["green"]["height"] = 2.5;
  j["poles"][22]["height"] = 1.5;
  // A lone pole far off the lane.
  j["poles"].push_back({{"x", 9.0}, {"y", 9.0}, {"height", 1.5}});
  j["routine"]["steps"][5]["green"]["pole"] = 24;
  const Scene far = parseScene(j, "r.json");
  const Plan plan = planScene(far);
  EXPECT_EQ(plan.status, SearchStatus::kNoPath);
  ASSERT_TRUE(plan.failure);
  EXPECT_EQ(plan.failure->step, 5);
  EXPECT_EQ(plan.failure->pointer, "/routine/steps/5");
  EXPECT_NE(plan.failure->note.find("pole 24"), std::string::npos) << plan.failure->note;
  EXPECT_EQ(plan.steps.size(), 5u);  // it stops at the failed step
  const nlohmann::json file = planToJson(plan, false);
  EXPECT_TRUE(file["failure"]["goal"].is_null());  // nothing was searched
  EXPECT_EQ(planToJson(planFromJson(file, "p.json", far), false), file);
}

// A lane whose rows from 6 on stand 0.8 m higher, more than
// max_height_difference (0.6), walks only: the head cannot put one foot up
// while the other stays down.
nlohmann::json step() {
  nlohmann::json j = lane();
  for (std::size_t i = 12; i < j["poles"].size(); ++i) j["poles"][i]["height"] = 2.3;
  j["moves"] = {{"jumps", false}};
  return j;
}

TEST(WhyATravelFails, TheClosestConfigurationAndWhichRulesBlockIt) {
  nlohmann::json j = step();
  j["routine"] = {{"steps", nlohmann::json::parse(R"([{"hold": {}}, {"travel": {"head_on": [20, 21]}}])")}};
  const Scene scene = parseScene(j, "r.json");
  const Plan plan = planScene(scene);
  ASSERT_EQ(plan.status, SearchStatus::kNoPath);
  ASSERT_TRUE(plan.failure);
  const PlanFailure& f = *plan.failure;
  EXPECT_EQ(f.step, 1);
  EXPECT_EQ(f.pointer, "/routine/steps/1");
  EXPECT_EQ(f.from, scene.start);
  // The head got to the last low row (5: poles 10, 11), not beyond.
  EXPECT_EQ(f.closest[kHeadLeft], 10);
  EXPECT_EQ(f.closest[kHeadRight], 11);
  EXPECT_GT(f.progress, 0.0);
  EXPECT_LT(f.progress, 1.0);
  EXPECT_GT(f.reachable, 1u);
  EXPECT_TRUE(f.unlinked.empty());
  // Stepping up is what the level-feet rule forbids.
  EXPECT_GT(f.rejected[static_cast<std::size_t>(Rejection::kLevelFeet)], 0u);
  EXPECT_EQ(f.rejected[static_cast<std::size_t>(Rejection::kNoPotential)], 0u);
  EXPECT_EQ(plan.steps.size(), 1u);  // the hold before it
  // A plain scene: the pointer is /goal, the step null in the file.
  nlohmann::json plain = step();
  plain["goal"] = {20, 21, 16, 17};
  const Plan p = planScene(parseScene(plain, "r.json"));
  ASSERT_TRUE(p.failure);
  EXPECT_EQ(p.failure->step, -1);
  EXPECT_EQ(p.failure->pointer, "/goal");
  EXPECT_GT(p.failure->rejected[static_cast<std::size_t>(Rejection::kLevelFeet)], 0u);
  // Its plan file stays 1.2, byte for byte as before the routine: the
  // reason is printed (cmd_plan) and drawn (the SVG), not written.
  EXPECT_EQ(planToJson(p, false)["format"], "liondance-plan/1.2");
  EXPECT_FALSE(planToJson(p, false).contains("failure"));
}

TEST(WhyATravelFails, TheTopViewRingsTheClosestConfiguration) {
  nlohmann::json j = step();
  j["routine"] = {{"steps", nlohmann::json::parse(R"([{"travel": {"head_on": [20, 21]}}])")}};
  const Scene scene = parseScene(j, "r.json");
  const std::string svg = drawTopView(scene, planScene(scene));
  const std::size_t group = svg.find("<g id=\"closest\">");
  ASSERT_NE(group, std::string::npos);
  const std::string rings = svg.substr(group, svg.find("</g>", group) - group);
  std::size_t n = 0;
  for (std::size_t at = rings.find("<circle"); at != std::string::npos; at = rings.find("<circle", at + 1))
    ++n;
  EXPECT_EQ(n, 4u);
  EXPECT_NE(rings.find("closest: HL on pole 10"), std::string::npos);
  // A found plan has none.
  const Scene found = parseScene(performance(), "r.json");
  EXPECT_EQ(drawTopView(found, planScene(found)).find("closest"), std::string::npos);
}

TEST(WhyATravelFails, TheCensusCountsEveryCandidateMoveOnce) {
  Scene scene = test::sceneWith(test::lanePairs(6), {4, 5, 0, 1}, {4, 5, 0, 1});
  scene.moves.jumps = false;
  const PoleGraph graph(scene);
  const ConfigurationChecker checker(scene);
  const MoveGenerator moves(scene, graph, checker);
  const MoveCensus c = moves.census(scene.start, [](const Configuration&) { return true; });
  std::uint64_t candidates = 1;
  for (std::size_t f = 0; f < 4; ++f) candidates *= 1 + graph.stepNeighbours(scene.start[f]).size();
  std::uint64_t counted = c.legal;
  for (std::uint64_t n : c.rejected) counted += n;
  EXPECT_EQ(counted, 2 * (candidates - 1));  // both orders, less the move that moves nothing
  std::vector<Successor> successors;
  moves.successors(scene.start, successors);
  EXPECT_EQ(c.legal, successors.size());
  // Jumps too: the same count for the jump candidates, the legal ones those generated.
  scene.moves.jumps = true;
  const PoleGraph jump_graph(scene);
  const MoveGenerator jumping(scene, jump_graph, checker);
  const MoveCensus cj = jumping.census(scene.start, [](const Configuration&) { return true; });
  successors.clear();
  jumping.successors(scene.start, successors);
  EXPECT_EQ(cj.legal, successors.size());
}

TEST(WhyATravelFails, AGoalNotLinkedSaysWhichFeet) {
  const Plan plan = planScene(loadScene(test::scenePath("unreachable.json")));
  ASSERT_TRUE(plan.failure);
  EXPECT_EQ(plan.failure->unlinked.size(), 4u);
  EXPECT_EQ(plan.failure->closest, plan.start);
  EXPECT_EQ(plan.failure->progress, 0.0);
  EXPECT_GT(plan.failure->rejected[static_cast<std::size_t>(Rejection::kNoPotential)], 0u);
}

TEST(PlanFormat13, RoundTripsStepsAndFailure) {
  const Scene scene = parseScene(performance(), "r.json");
  const nlohmann::json j = planToJson(planScene(scene), false);
  EXPECT_EQ(j["format"], "liondance-plan/1.3");
  ASSERT_EQ(j["steps"].size(), 6u);
  EXPECT_EQ(j["steps"][1]["kind"], "travel");
  EXPECT_FALSE(j.contains("failure"));
  EXPECT_EQ(planToJson(planFromJson(j, "p.json", scene), false), j);

  nlohmann::json failing = step();
  failing["routine"] = {{"steps", nlohmann::json::parse(R"([{"travel": {"head_on": [20, 21]}}])")}};
  const Scene stuck = parseScene(failing, "r.json");
  const nlohmann::json f = planToJson(planScene(stuck), false);
  EXPECT_EQ(f["failure"]["step"], 0);
  EXPECT_EQ(f["failure"]["goal"], nlohmann::json({{"head_on", {20, 21}}}));
  EXPECT_EQ(f["steps"], nlohmann::json::array());
  EXPECT_EQ(planToJson(planFromJson(f, "p.json", stuck), false), f);
}

std::string planError(const nlohmann::json& j, const Scene& scene) {
  try {
    planFromJson(j, "p.json", scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlanFormat13, ChecksTheStepsAgainstTheRoutine) {
  const Scene scene = parseScene(performance(), "r.json");
  const nlohmann::json good = planToJson(planScene(scene), false);
  nlohmann::json j = good;
  j["steps"][2]["configuration"] = 0;
  EXPECT_NE(planError(j, scene).find("p.json: /steps/2: does not begin where the step before it ended"),
            std::string::npos)
      << planError(j, scene);
  j = good;
  j["steps"][0]["kind"] = "hold";
  EXPECT_NE(planError(j, scene).find("p.json: /steps/0: is a hold step"), std::string::npos);
  j = good;
  j["steps"].erase(5);
  EXPECT_NE(planError(j, scene).find("p.json: /steps: has 5 steps"), std::string::npos);
  j = good;
  j["steps"][3]["move_count"] = 1;
  EXPECT_NE(planError(j, scene).find("/steps/3: a gesture or a hold owns no moves"), std::string::npos);
  j = good;
  j["format"] = "liondance-plan/1.2";
  j.erase("steps");
  EXPECT_NE(planError(j, scene).find("p.json: /format: the scene has a routine"), std::string::npos);
  // A plan with steps for a scene without a routine.
  nlohmann::json plain = lane();
  plain["goal"] = plain["start"];
  const Scene none = parseScene(plain, "r.json");
  nlohmann::json k = planToJson(planScene(none), false);
  EXPECT_EQ(k["format"], "liondance-plan/1.2");  // no routine, no failure: still 1.2
  k["format"] = "liondance-plan/1.3";
  k["steps"] = nlohmann::json::array(
      {{{"step", 0}, {"kind", "hold"}, {"configuration", 0}, {"first_move", 0}, {"move_count", 0}}});
  EXPECT_NE(planError(k, none).find("p.json: /steps: the scene has no routine"), std::string::npos);
  // A failure on a found plan.
  j = good;
  j["failure"] = nlohmann::json::object();
  EXPECT_NE(planError(j, scene).find("p.json: /failure: only a no_path plan"), std::string::npos);
}

}  // namespace
}  // namespace liondance
