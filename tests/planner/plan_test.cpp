#include "liondance/planner/plan.h"

#include <gtest/gtest.h>

#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/base/version.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "test_scenes.h"

namespace liondance {
namespace {

struct Loaded {
  Scene scene = loadScene(test::scenePath("travel.json"));
  Plan plan = planScene(scene);
  nlohmann::json json = planToJson(plan, false);
};

std::string errorOf(const nlohmann::json& j, const Scene& scene) {
  try {
    planFromJson(j, "p.json", scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlanFile, ContractKeys) {
  Loaded l;
  const nlohmann::json& j = l.json;
  EXPECT_EQ(j["format"], "liondance-plan/1.2");
  EXPECT_EQ(j["search"], nlohmann::json({{"kind", "best_first"}}));
  EXPECT_EQ(j["scene"], "travel");
  EXPECT_EQ(j["program"], std::string("liondance ") + kVersion);
  EXPECT_EQ(j["overrides"], nlohmann::json::array());
  EXPECT_EQ(j["status"], "found");
  EXPECT_EQ(j["start"], nlohmann::json({4, 5, 0, 1}));
  EXPECT_EQ(j["configurations"].size(), j["moves"].size() + 1);
  for (const auto& m : j["moves"]) {
    EXPECT_TRUE(m["type"] == "walk" || m["type"] == "jump");
    if (m["type"] == "walk") {
      EXPECT_TRUE(m["order"] == "HL+TR" || m["order"] == "HR+TL");
      EXPECT_EQ(m["via"].size(), 4u);
    }
    EXPECT_TRUE(m["turn"].is_boolean());
    EXPECT_TRUE(m["facing_change_deg"].is_number());
  }
  EXPECT_TRUE(j["stats"]["expanded"].is_number_unsigned());
  EXPECT_TRUE(j["stats"]["seconds"].is_null());
  EXPECT_TRUE(planToJson(l.plan, true)["stats"]["seconds"].is_number());
}

TEST(PlanFile, ReadsVersionOneZeroWithItsOwnKeys) {
  Loaded l;
  nlohmann::json j = l.json;
  j["format"] = "liondance-plan/1";
  j.erase("program");
  j.erase("overrides");
  j.erase("search");
  const Plan old = planFromJson(j, "p.json", l.scene);
  EXPECT_EQ(old.configurations, l.plan.configurations);
  EXPECT_TRUE(old.program.empty());
  j["program"] = "liondance 0.1.0";  // a 1.1 key in a 1.0 file
  EXPECT_NE(errorOf(j, l.scene).find("p.json: /program: unknown key"), std::string::npos)
      << errorOf(j, l.scene);
  j = l.json;
  j["format"] = "liondance-plan/1.4";
  EXPECT_NE(errorOf(j, l.scene).find("version 1.4 is newer than this program reads (1.3)"),
            std::string::npos);
}

TEST(PlanFile, ReadsVersionOneOneWithItsOwnKeys) {
  Loaded l;
  nlohmann::json j = l.json;
  j["format"] = "liondance-plan/1.1";
  j.erase("search");
  const Plan old = planFromJson(j, "p.json", l.scene);
  EXPECT_EQ(old.configurations, l.plan.configurations);
  EXPECT_EQ(old.search.kind, SearchKind::kBestFirst);  // every 1.1 plan was made by best_first
  j["search"] = {{"kind", "best_first"}};              // a 1.2 key in a 1.1 file
  EXPECT_NE(errorOf(j, l.scene).find("p.json: /search: unknown key"), std::string::npos)
      << errorOf(j, l.scene);
  j = l.json;
  j.erase("search");
  EXPECT_EQ(errorOf(j, l.scene), "p.json: missing required key \"search\"");
}

TEST(PlanFile, RecordsWhichSearchMadeIt) {
  Scene scene = loadScene(test::scenePath("travel.json"));
  scene.planner.search = SearchKind::kFewestMoves;
  scene.planner.epsilon = 3.0;
  const Plan plan = planScene(scene);
  const nlohmann::json j = planToJson(plan, false);
  EXPECT_EQ(j["search"]["kind"], "fewest_moves");
  EXPECT_EQ(j["search"]["epsilon"], 1.0);
  ASSERT_FALSE(j["search"]["solutions"].empty());
  EXPECT_EQ(j["search"]["solutions"].back()["moves"], plan.moves.size());
  const Plan back = planFromJson(j, "p.json", scene);
  EXPECT_EQ(planToJson(back, false), j);
  nlohmann::json bad = j;
  bad["search"]["kind"] = "dijkstra";
  EXPECT_EQ(errorOf(bad, scene),
            "p.json: /search/kind: must be one of \"best_first\", \"fewest_moves\" (got \"dijkstra\")");
  bad = j;
  bad["search"]["solutions"][0]["moves"] = -1;
  EXPECT_NE(errorOf(bad, scene).find("p.json: /search/solutions/0/moves"), std::string::npos)
      << errorOf(bad, scene);
}

TEST(PlanFile, RecordsTheOverridesOfItsScene) {
  nlohmann::json doc = readJsonFile(test::scenePath("travel.json"));
  const Scene scene =
      parseScene(doc, "travel.json",
                 {parseSceneOverride("/moves/turn_threshold_deg=30"), parseSceneOverride("/name=demo")});
  const nlohmann::json j = planToJson(planScene(scene), false);
  EXPECT_EQ(j["overrides"], nlohmann::json({"/moves/turn_threshold_deg=30", "/name=\"demo\""}));
  EXPECT_EQ(j["scene"], "demo");
  EXPECT_EQ(planFromJson(j, "p.json", scene).overrides, scene.overrides);
}

TEST(PlanFile, RoundTrips) {
  Loaded l;
  const Plan back = planFromJson(l.json, "p.json", l.scene);
  EXPECT_EQ(planToJson(back, false), l.json);
}

TEST(PlanFile, RejectsWhatDoesNotFitTheScene) {
  Loaded l;
  nlohmann::json j = l.json;
  j["format"] = "liondance-plan/0";
  EXPECT_EQ(errorOf(j, l.scene),
            "p.json: /format: version 0.0 of \"liondance-plan/0\" is not one this program reads (it reads "
            "versions 1.0 to 1.3)");
  j = l.json;
  j["configurations"][1][0] = 99;
  EXPECT_EQ(errorOf(j, l.scene),
            "p.json: /configurations/1/0: pole index 99 is out of range: the scene has 21 poles (0..20)");
  j = l.json;
  j["moves"].erase(0);
  EXPECT_NE(errorOf(j, l.scene).find("p.json: /moves: has"), std::string::npos);
  j = l.json;
  std::swap(j["configurations"][1], j["configurations"][2]);
  EXPECT_NE(errorOf(j, l.scene).find("is not a legal move"), std::string::npos);
  j = l.json;
  j["start"] = {0, 1, 2, 3};
  EXPECT_NE(errorOf(j, l.scene).find("/start"), std::string::npos);
  j = l.json;
  j["extra"] = 1;
  EXPECT_EQ(errorOf(j, l.scene), "p.json: /extra: unknown key \"extra\"");
}

}  // namespace
}  // namespace liondance
