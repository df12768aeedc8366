#include "liondance/planner/scene.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "liondance/base/json.h"
#include "liondance/planner/geometry.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/search.h"
#include "test_scenes.h"

namespace liondance {
namespace {

// A valid minimal scene; each bad-input case edits one thing in it.
const char* kMinimal = R"({
  "name": "t",
  "poles": [{"x": -0.25, "y": 1.0, "height": 1.5}, {"x": 0.25, "y": 1.0, "height": 1.5},
            {"x": -0.25, "y": 0.0, "height": 1.5}, {"x": 0.25, "y": 0.0, "height": 1.5}],
  "start": [0, 1, 2, 3],
  "goal": [0, 1, 2, 3]
})";

std::string errorOf(const std::string& text) {
  try {
    parseScene(parseJsonText(text, "bad.json"), "bad.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json minimal() { return nlohmann::json::parse(kMinimal); }

struct BadInput {
  const char* what;
  std::string text;
  std::string expected;  // the whole message
};

class SceneBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(SceneBadInput, NamesFileFieldAndReason) { EXPECT_EQ(errorOf(GetParam().text), GetParam().expected); }

std::vector<BadInput> badInputs() {
  std::vector<BadInput> cases;
  auto edit = [](auto change) {
    nlohmann::json j = minimal();
    change(j);
    return j.dump();
  };
  cases.push_back({"malformed", "{\"poles\": [",
                   "bad.json: malformed JSON at line 1, column 12: "
                   "[json.exception.parse_error.101] parse error at line 1, column 12: "
                   "syntax error while parsing value - unexpected end of input; "
                   "expected '[', '{', or a literal"});
  cases.push_back({"unknown key", edit([](auto& j) { j["dancr"] = nlohmann::json::object(); }),
                   "bad.json: /dancr: unknown key \"dancr\"; did you mean \"dancer\"?"});
  cases.push_back({"unknown nested key", edit([](auto& j) {
                     j["dancer"] = {{"leg_lenght", 1.0}};
                   }),
                   "bad.json: /dancer/leg_lenght: unknown key \"leg_lenght\"; did you mean \"leg_length\"?"});
  cases.push_back({"wrong type", edit([](auto& j) {
                     j["dancer"] = {{"leg_length", "tall"}};
                   }),
                   "bad.json: /dancer/leg_length: must be a number (got \"tall\")"});
  cases.push_back({"infinite",
                   R"({"poles": [{"x": 1e999, "y": 0, "height": 1}], "start": [0,0,0,0], "goal": [0,0,0,0]})",
                   "bad.json: /poles/0/x: the number 1e999 at line 1, column 18 is too large for a double "
                   "(beyond +-1.8e308)"});
  cases.push_back({"zero height", edit([](auto& j) { j["poles"][2]["height"] = 0; }),
                   "bad.json: /poles/2/height: must be > 0 (got 0)"});
  cases.push_back({"negative height", edit([](auto& j) { j["poles"][1]["height"] = -1.5; }),
                   "bad.json: /poles/1/height: must be > 0 (got -1.5)"});
  cases.push_back({"missing height", edit([](auto& j) { j["poles"][0].erase("height"); }),
                   "bad.json: /poles/0: missing required key \"height\""});
  cases.push_back({"index out of range", edit([](auto& j) { j["goal"][3] = 4; }),
                   "bad.json: /goal/3: pole index 4 is out of range: the scene has 4 poles (0..3)"});
  cases.push_back({"fractional index", edit([](auto& j) { j["start"][0] = 0.5; }),
                   "bad.json: /start/0: must be an integer pole index (got 0.5)"});
  cases.push_back({"min above max", edit([](auto& j) {
                     j["dancer"] = {{"body_distance", {1.6, 0.6}}};
                   }),
                   "bad.json: /dancer/body_distance: min must not exceed max (got [1.6, 0.6])"});
  cases.push_back(
      {"body distance beyond the reach", edit([](auto& j) {
         j["dancer"] = {{"body_distance", {0.6, 1.6}}};
       }),
       "bad.json: /dancer/body_distance/1: body_distance max (1.6) is more than the tail dancer's largest "
       "reach, pelvis to pelvis in the best case (1.2282929 with arm_length 0.67, 0.0001 allowed over it); "
       "dancer.arm_length 1.0408 would allow it"});
  cases.push_back({"facing limit beyond rule 2c", edit([](auto& j) {
                     j["dancer"] = {{"max_facing_difference_deg", 95}};
                   }),
                   "bad.json: /dancer/max_facing_difference_deg: must be in [0, 90] (got 95)"});
  cases.push_back(
      {"spacing beyond 2R", edit([](auto& j) {
         j["dancer"] = {{"leg_length", 0.5}};
       }),
       "bad.json: /dancer/foot_spacing/1: foot_spacing max (1.000) must be less than 2 × leg_length "
       "(1.000): eq. 4.10 has no pelvis height there"});
  cases.push_back({"jump reach below step", edit([](auto& j) {
                     j["moves"] = {{"jump_reach", 0.5}};
                   }),
                   "bad.json: /moves/jump_reach: must be greater than step_reach (0.900) (got 0.500)"});
  cases.push_back(
      {"bad enum", edit([](auto& j) {
         j["planner"] = {{"potential", "manhattan"}};
       }),
       "bad.json: /planner/potential: must be one of \"distance\", \"hops\" (got \"manhattan\")"});
  cases.push_back({"negative weight", edit([](auto& j) {
                     j["planner"] = {{"weights", {1, -1, 1, 4}}};
                   }),
                   "bad.json: /planner/weights/1: must be >= 0"});
  cases.push_back(
      {"start illegal: rule 1", edit([](auto& j) {
         j["start"] = {0, 0, 2, 3};
       }),
       "bad.json: /start: the start configuration is illegal: rule 1 (distinct poles): HL and HR both "
       "stand on pole 0"});
  cases.push_back(
      {"start illegal: rule 2", edit([](auto& j) {
         j["start"] = {2, 3, 0, 1};
       }),
       "bad.json: /start: the start configuration is illegal: rule 2 (tail behind head): (b) the tail "
       "dancer is not behind the head dancer (eq. 4.1)"});
  cases.push_back({"start illegal: rule 3 tail", edit([](auto& j) { j["poles"][3]["x"] = 1.0; }),
                   "bad.json: /start: the start configuration is illegal: rule 3 (foot spacing): the tail "
                   "dancer's feet are 1.250 m apart, outside foot_spacing [0.300, 1.000]"});
  cases.push_back(
      {"start illegal: rule 4 head", edit([](auto& j) { j["poles"][1]["height"] = 2.2; }),
       "bad.json: /start: the start configuration is illegal: rule 4 (level feet): the head dancer's "
       "feet differ in height by 0.700 m, more than max_height_difference 0.600"});
  cases.push_back(
      {"start illegal: rule 5", edit([](auto& j) {
         j["dancer"] = {{"body_distance", {0.6, 0.9}}};
       }),
       "bad.json: /start: the start configuration is illegal: rule 5 (coupling): the dancers' pelves "
       "are 1.000 m apart, outside body_distance [0.600, 0.900]"});
  cases.push_back(
      {"too many poles",
       R"({"poles": [{"generator": "grid", "rows": 400, "columns": 400}], "start": [0,1,2,3], "goal": [0,1,2,3]})",
       "bad.json: /poles/0: would make more than 100000 poles"});
  cases.push_back({"too few poles",
                   R"({"poles": [{"x": 0, "y": 0, "height": 1}], "start": [0,0,0,0], "goal": [0,0,0,0]})",
                   "bad.json: /poles: must give at least 4 poles (got 1)"});
  cases.push_back(
      {"empty poles", R"({"poles": []})", "bad.json: /poles: must give at least 4 poles (got 0)"});
  cases.push_back({"unknown generator",
                   R"({"poles": [{"generator": "spiral"}], "start": [0,1,2,3], "goal": [0,1,2,3]})",
                   "bad.json: /poles/0/generator: must be one of \"grid\", \"line\", \"arc\", \"random\", "
                   "\"competition21\" (got \"spiral\")"});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(All, SceneBadInput, ::testing::ValuesIn(badInputs()), [](const auto& param_info) {
  std::string name;
  for (char c : std::string(param_info.param.what)) name += std::isalnum(c) ? c : '_';
  return name;
});

// The README's example scene files, as it prints them: its ```json blocks
// that have poles (read from README.md, so the test follows the page).
std::vector<nlohmann::json> readmeScenes() {
  std::ifstream in(LIONDANCE_README);
  std::stringstream text;
  text << in.rdbuf();
  const std::string page = text.str();
  const std::string open = "```json\n";
  std::vector<nlohmann::json> scenes;
  for (std::size_t at = page.find(open); at != std::string::npos; at = page.find(open, at)) {
    at += open.size();
    const std::size_t end = page.find("```", at);
    const auto block = nlohmann::json::parse(page.substr(at, end - at), nullptr, false);
    if (block.is_object() && block.contains("poles")) scenes.push_back(block);
    at = end;
  }
  return scenes;
}

TEST(Scene, TheReadmeExamplesLoad) {
  const auto scenes = readmeScenes();
  ASSERT_FALSE(scenes.empty()) << LIONDANCE_README;
  for (const auto& scene : scenes) EXPECT_EQ(errorOf(scene.dump()), "") << scene.dump();
}

// A body_distance max beyond the reach is refused with the arm_length that
// would allow it; that arm_length, written as printed, is then accepted.
TEST(Scene, TheReachAdviceFollowedPasses) {
  for (nlohmann::json scene : readmeScenes())
    for (double max : {1.2284, 1.3, 1.6, 2.0}) {
      scene["dancer"]["body_distance"] = {0.6, max};
      scene["dancer"].erase("arm_length");
      const std::string error = errorOf(scene.dump());
      const std::string advice = "dancer.arm_length ";
      const std::size_t at = error.find(advice);
      ASSERT_NE(at, std::string::npos) << error;
      const std::string arm =
          error.substr(at + advice.size(), error.find(' ', at + advice.size()) - at - advice.size());
      scene["dancer"]["arm_length"] = nlohmann::json::parse(arm);
      EXPECT_EQ(errorOf(scene.dump()), "") << "max " << max << ", arm_length " << arm;
    }
}

TEST(Scene, IllegalGoalIsReported) {
  nlohmann::json j = minimal();
  j["goal"] = {1, 0, 2, 3};
  EXPECT_EQ(
      errorOf(j.dump()),
      "bad.json: /goal: the goal configuration is illegal: rule 2 (tail behind head): (b) the tail dancer is "
      "not behind the head dancer (eq. 4.1)");
}

TEST(Scene, MissingStartIsReported) {
  nlohmann::json j = minimal();
  j.erase("start");
  EXPECT_EQ(errorOf(j.dump()), "bad.json: missing required key \"start\"");
}

TEST(Scene, UnreadableFile) {
  try {
    loadScene("/nonexistent/scene.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/scene.json: cannot open the file for reading: No such file or directory");
  }
}

TEST(Scene, DefaultsAreDocumentedValues) {
  const Scene s = parseScene(minimal(), "m.json");
  EXPECT_EQ(s.dancer.leg_length, 0.95);
  EXPECT_EQ(s.dancer.foot_spacing_min, 0.3);
  EXPECT_EQ(s.dancer.foot_spacing_max, 1.0);
  EXPECT_EQ(s.moves.step_reach, 0.9);
  EXPECT_EQ(s.moves.jump_reach, 2.0);
  EXPECT_TRUE(s.moves.jumps);
  EXPECT_EQ(s.moves.turn_threshold_deg, 45.0);
  EXPECT_EQ(s.planner.weights, (std::array<double, 4>{1, 1, 1, 4}));
  EXPECT_EQ(s.planner.max_expansions, 2000000u);
  EXPECT_EQ(s.poles[0].radius, 0.15);
  EXPECT_EQ(s.dancer.arm_length, 0.67);
  EXPECT_EQ(s.dancer.shoulder_height, 0.48);
  EXPECT_EQ(s.dancer.tail_max_lean_deg, 90.0);
  EXPECT_EQ(s.dancer.max_facing_difference_deg, 45.0);
  EXPECT_EQ(s.dancer.body_distance_min, 0.6);
  EXPECT_DOUBLE_EQ(s.dancer.body_distance_max, largestReach(s.dancer));
}

TEST(Scene, ProportionsScaleWithLegLengthAndTheCoarseBoundWithThem) {
  nlohmann::json j = minimal();
  j["dancer"] = {{"leg_length", 1.9}, {"foot_spacing", {0.3, 1.0}}};
  const Scene tall = parseScene(j, "m.json");
  EXPECT_DOUBLE_EQ(tall.dancer.arm_length, 1.34);
  EXPECT_DOUBLE_EQ(tall.dancer.shoulder_height, 0.96);
  EXPECT_DOUBLE_EQ(tall.dancer.waist_grip_behind, 0.144);
  EXPECT_DOUBLE_EQ(tall.dancer.body_distance_max, 2 * largestReach(DancerLimits{}));
  // A longer arm raises the default bound; body_distance at it is accepted.
  j["dancer"] = {{"arm_length", 1.041}, {"body_distance", {0.6, 1.6}}};
  EXPECT_EQ(parseScene(j, "m.json").dancer.body_distance_max, 1.6);
}

TEST(Scene, NameDefaultsToFileStem) {
  nlohmann::json j = minimal();
  j.erase("name");
  EXPECT_EQ(parseScene(j, "dir/my_scene.json").name, "my_scene");
}

TEST(Scene, ResolvedSceneParsesToTheSameScene) {
  for (const char* name : {"default.json", "grid.json", "curve.json", "lane.json"}) {
    const Scene a = loadScene(test::scenePath(name));
    const nlohmann::json resolved = sceneToJson(a);
    const Scene b = parseScene(resolved, "resolved.json");
    EXPECT_EQ(sceneToJson(b), resolved) << name;
    ASSERT_EQ(a.poles.size(), b.poles.size());
  }
}

std::string overrideError(const std::vector<std::string>& sets) {
  nlohmann::json doc = readJsonFile(test::scenePath("default.json"));
  std::vector<SceneOverride> overrides;
  try {
    for (const std::string& t : sets) overrides.push_back(parseSceneOverride(t));
    parseScene(doc, "default.json", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneOverrideValidity, BadOverridesNameTheOptionOrTheField) {
  EXPECT_NE(overrideError({"moves/jumps=false"}).find("overrides: must be /json/pointer=value"),
            std::string::npos);
  EXPECT_NE(overrideError({"/moves/jumps"}).find("overrides: must be /json/pointer=value"),
            std::string::npos);
  EXPECT_NE(
      overrideError({"/name/x=1"}).find("overrides: /name/x=1: /name is string, not an object or array"),
      std::string::npos)
      << overrideError({"/name/x=1"});
  EXPECT_NE(overrideError({"/start/9=1"}).find("past the end of an array of 4"), std::string::npos);
  EXPECT_NE(overrideError({"/start/x=1"}).find("indexes an array with \"x\""), std::string::npos);
  // Checked exactly like the file: a typo is an unknown key, a bad value a range error.
  EXPECT_EQ(overrideError({"/dancer/leg_lenght=1"}),
            "default.json: /dancer/leg_lenght: unknown key \"leg_lenght\"; did you mean \"leg_length\"?");
  EXPECT_NE(overrideError({"/dancer/leg_length=-1"}).find("default.json: /dancer/leg_length: "),
            std::string::npos);
  EXPECT_NE(overrideError({"/moves/jumps=yes"}).find("default.json: /moves/jumps: must be"),
            std::string::npos);
}

TEST(SceneOverride, SetsFieldsInOrderAndRecordsThem) {
  nlohmann::json doc = readJsonFile(test::scenePath("default.json"));
  const Scene scene = parseScene(
      doc, "default.json",
      {parseSceneOverride("/moves/turn_threshold_deg=10"), parseSceneOverride("/moves/turn_threshold_deg=30"),
       parseSceneOverride("/planner/weights=[1, 1, 1, 4]"), parseSceneOverride("/planner/weights/3=8"),
       parseSceneOverride("/name=demo"), parseSceneOverride("/render/width=320")});
  EXPECT_EQ(scene.moves.turn_threshold_deg, 30.0);
  EXPECT_EQ(scene.planner.weights[3], 8.0);
  EXPECT_EQ(scene.name, "demo");  // a bare string
  EXPECT_EQ(scene.render["width"], 320);
  EXPECT_EQ(scene.overrides.size(), 6u);
  EXPECT_EQ(scene.overrides[4], "/name=\"demo\"");
}

Scene withOverrides(const std::string& name, const std::vector<std::string>& sets) {
  std::vector<SceneOverride> overrides;
  for (const std::string& t : sets) overrides.push_back(parseSceneOverride(t));
  return parseScene(readJsonFile(test::scenePath(name)), name, overrides);
}

TEST(SceneOverride, AnArrayTheFileLeavesOutIsFilledWithItsDefaultFirst) {
  // default.json writes no planner section: the weights are [1, 1, 1, 4].
  ASSERT_FALSE(readJsonFile(test::scenePath("default.json")).contains("planner"));
  const Scene one = withOverrides("default.json", {"/planner/weights/3=8"});
  const Scene all = withOverrides("default.json", {"/planner/weights=[1, 1, 1, 8]"});
  EXPECT_EQ(one.planner.weights, (std::array<double, 4>{1, 1, 1, 8}));
  EXPECT_EQ(sceneToJson(one), sceneToJson(all));
  EXPECT_EQ(one.overrides, std::vector<std::string>{"/planner/weights/3=8"});  // recorded as given
  nlohmann::json a = planToJson(planScene(one), false), b = planToJson(planScene(all), false);
  a.erase("overrides");
  b.erase("overrides");
  EXPECT_EQ(a, b);
  // Later overrides see the earlier ones: the second index refines the first's fill.
  EXPECT_EQ(withOverrides("default.json", {"/planner/weights/0=2", "/planner/weights/3=8"}).planner.weights,
            (std::array<double, 4>{2, 1, 1, 8}));
  // A null in the file is left out too.
  nlohmann::json doc = readJsonFile(test::scenePath("default.json"));
  doc["planner"] = {{"weights", nullptr}};
  EXPECT_EQ(parseScene(doc, "default.json", {parseSceneOverride("/planner/weights/1=3")}).planner.weights,
            (std::array<double, 4>{1, 3, 1, 4}));
}

TEST(SceneOverride, WhatTheFileWritesStaysAsWritten) {
  // A generator is not expanded: its fields are overridden in place.
  const Scene grid = withOverrides("grid.json", {"/poles/0/rows=9"});
  EXPECT_EQ(grid.poles.size(), 9u * 8u);
  // An object the file leaves out starts empty, so the dancer's proportions
  // still follow an overridden leg length.
  const Scene longer = withOverrides("default.json", {"/dancer/leg_length=1.1"});
  nlohmann::json doc = readJsonFile(test::scenePath("default.json"));
  doc["dancer"] = {{"leg_length", 1.1}};
  EXPECT_EQ(sceneToJson(longer), sceneToJson(parseScene(doc, "default.json")));
  // A one-value base list (the old workaround) still works and still counts.
  EXPECT_NE(
      overrideError({"/planner/weights=[1]", "/planner/weights/3=8"}).find("past the end of an array of 1"),
      std::string::npos);
}

TEST(SceneOverride, ImpossiblePathsAreStillErrors) {
  EXPECT_NE(
      overrideError({"/planner/weights/9=1"}).find("/planner/weights/9 is past the end of an array of 4"),
      std::string::npos)
      << overrideError({"/planner/weights/9=1"});
  EXPECT_NE(overrideError({"/planner/weights/x=1"}).find("indexes an array with \"x\""), std::string::npos);
  EXPECT_NE(overrideError({"/planner/max_expansions/0=1"})
                .find("/planner/max_expansions is number, not an object or array"),
            std::string::npos)
      << overrideError({"/planner/max_expansions/0=1"});
  // A section nobody knows gets no defaults: checked like the file.
  EXPECT_NE(overrideError({"/plannr/weights/3=8"}).find("unknown key \"plannr\""), std::string::npos)
      << overrideError({"/plannr/weights/3=8"});
}

}  // namespace
}  // namespace liondance
