#include "liondance/planner/plan.h"

#include <gtest/gtest.h>

#include "liondance/base/input_error.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "test_scenes.h"

namespace liondance {
namespace {

struct Loaded {
  Scene scene = loadScene(test::scenePath("default.json"));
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
  EXPECT_EQ(j["format"], "liondance-plan/1");
  EXPECT_EQ(j["scene"], "default");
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
            "p.json: /format: version 0.0 of \"liondance-plan/0\" is not one this program reads (it reads 1.0)");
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
