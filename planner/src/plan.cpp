#include "liondance/planner/plan.h"

#include "liondance/base/enum_names.h"
#include "liondance/base/format_version.h"
#include "liondance/base/json.h"
#include "liondance/base/version.h"
#include "liondance/planner/scene.h"
#include "moves.h"

namespace liondance {

const std::array<EnumName<SearchStatus>, 5> kSearchStatusNames{
    {{SearchStatus::kFound, "found"},
     {SearchStatus::kNoPath, "no_path"},
     {SearchStatus::kGaveUp, "gave_up"},
     {SearchStatus::kInvalidStart, "invalid_start"},
     {SearchStatus::kInvalidGoal, "invalid_goal"}}};
const std::array<EnumName<MoveType>, 2> kMoveTypeNames{
    {{MoveType::kWalk, "walk"}, {MoveType::kJump, "jump"}}};
const std::array<EnumName<WalkOrder>, 2> kWalkOrderNames{
    {{WalkOrder::kHeadLeftTailRightFirst, "HL+TR"}, {WalkOrder::kHeadRightTailLeftFirst, "HR+TL"}}};

const char* toString(SearchStatus status) { return nameOf(kSearchStatusNames, status); }

const char* toString(WalkOrder order) {
  return order == WalkOrder::kNone ? "" : nameOf(kWalkOrderNames, order);
}

namespace {

nlohmann::json toJson(const Configuration& q) { return nlohmann::json::array({q[0], q[1], q[2], q[3]}); }

}  // namespace

nlohmann::json planToJson(const Plan& plan, bool with_timing) {
  nlohmann::json j = nlohmann::json::object();
  j["format"] = formatString("plan", kPlanFormat);
  j["scene"] = plan.scene;
  j["program"] = plan.program.empty() ? std::string("liondance ") + kVersion : plan.program;
  j["overrides"] = plan.overrides;
  j["status"] = toString(plan.status);
  j["start"] = toJson(plan.start);
  j["goal"] = toJson(plan.goal);
  nlohmann::json configurations = nlohmann::json::array();
  for (const Configuration& q : plan.configurations) configurations.push_back(toJson(q));
  j["configurations"] = std::move(configurations);
  nlohmann::json moves = nlohmann::json::array();
  for (const Move& m : plan.moves) {
    nlohmann::json move = nlohmann::json::object();
    move["type"] = nameOf(kMoveTypeNames, m.type);
    if (m.type == MoveType::kWalk) {
      move["order"] = toString(m.order);
      move["via"] = toJson(m.via);
    }
    move["turn"] = m.turn;
    move["facing_change_deg"] = m.facing_change_deg;
    moves.push_back(std::move(move));
  }
  j["moves"] = std::move(moves);
  nlohmann::json search = {{"kind", nameOf(kSearchKindNames, plan.search.kind)}};
  if (plan.search.kind == SearchKind::kFewestMoves) {
    search["epsilon"] = plan.search.epsilon;
    nlohmann::json solutions = nlohmann::json::array();
    for (const AnytimeSolution& s : plan.search.solutions)
      solutions.push_back({{"epsilon", s.epsilon}, {"moves", s.moves}, {"expanded", s.expanded}});
    search["solutions"] = std::move(solutions);
  }
  j["search"] = std::move(search);
  j["stats"] = {{"expanded", plan.stats.expanded},
                {"generated", plan.stats.generated},
                {"seconds", with_timing ? nlohmann::json(plan.stats.seconds) : nlohmann::json(nullptr)}};
  return j;
}

Plan planFromJson(const nlohmann::json& document, const std::string& file, const Scene& scene) {
  ObjectReader root(document, file, "");
  const FormatVersion version = parseFormat(root.string("format", ""), "plan",
                                            {kPlanFormat10, kPlanFormat11, kPlanFormat}, file, "/format");
  Plan plan;
  plan.scene = root.string("scene", scene.name);
  if (kPlanFormat11 <= version) {  // 1.1: what wrote it, and with which overrides
    plan.program = root.string("program", "");
    plan.overrides = root.strings("overrides", {}, "a string (\"/pointer=value\")");
  }
  if (kPlanFormat <= version) {  // 1.2: which search made it
    ObjectReader s(root.required("search"), file, "/search");
    plan.search.kind = s.requiredName("kind", kSearchKindNames);
    if (plan.search.kind == SearchKind::kFewestMoves) {
      plan.search.epsilon = s.number("epsilon", 1.0, 1.0);
      if (const nlohmann::json* solutions = s.raw("solutions")) {
        if (!solutions->is_array()) s.fail("solutions", "must be an array of solutions");
        for (std::size_t k = 0; k < solutions->size(); ++k) {
          ObjectReader o((*solutions)[k], file, childPointer("/search/solutions", k));
          AnytimeSolution a;
          a.epsilon = o.number("epsilon", 1.0, 1.0);
          a.moves = static_cast<std::uint64_t>(o.integer("moves", 0, 0, INT64_MAX));
          a.expanded = static_cast<std::uint64_t>(o.integer("expanded", 0, 0, INT64_MAX));
          o.finish();
          plan.search.solutions.push_back(a);
        }
      }
    }
    s.finish();
  }
  plan.status = root.requiredName("status", kSearchStatusNames);
  plan.start = configurationFromJson(root.required("start"), file, "/start", scene.poles.size());
  plan.goal = configurationFromJson(root.required("goal"), file, "/goal", scene.poles.size());
  if (plan.start != scene.start) root.fail("start", "does not match the scene's start");
  if (plan.goal != scene.goal) root.fail("goal", "does not match the scene's goal");

  const nlohmann::json& configurations = root.required("configurations");
  if (!configurations.is_array()) root.fail("configurations", "must be an array of configurations");
  for (std::size_t k = 0; k < configurations.size(); ++k)
    plan.configurations.push_back(configurationFromJson(
        configurations[k], file, childPointer("/configurations", k), scene.poles.size()));

  const nlohmann::json& moves = root.required("moves");
  if (!moves.is_array()) root.fail("moves", "must be an array of moves");
  const std::size_t expected = plan.configurations.empty() ? 0 : plan.configurations.size() - 1;
  if (moves.size() != expected)
    root.fail("moves", "has " + std::to_string(moves.size()) + " moves for " +
                           std::to_string(plan.configurations.size()) + " configurations (expected " +
                           std::to_string(expected) + ")");
  const PoleGraph graph(scene);
  const ConfigurationChecker checker(scene);
  const MoveGenerator generator(scene, graph, checker);
  for (std::size_t k = 0; k < moves.size(); ++k) {
    const std::string pointer = childPointer("/moves", k);
    ObjectReader m(moves[k], file, pointer);
    Move move;
    move.type = m.requiredName("type", kMoveTypeNames);
    if (move.type == MoveType::kWalk) {
      move.order = m.requiredName("order", kWalkOrderNames);
      move.via =
          configurationFromJson(m.required("via"), file, childPointer(pointer, "via"), scene.poles.size());
    }
    m.boolean("turn", false);
    m.number("facing_change_deg", 0.0, -180.0, 180.0);
    m.finish();
    if (!generator.isLegalMove(plan.configurations[k], move, plan.configurations[k + 1]))
      throw InputError(file, pointer,
                       "is not a legal move between configurations " + std::to_string(k) + " and " +
                           std::to_string(k + 1) + " of this scene");
    generator.labelTurn(plan.configurations[k], plan.configurations[k + 1], move);
    plan.moves.push_back(move);
  }
  if (plan.status == SearchStatus::kFound) {
    if (plan.configurations.empty() || plan.configurations.front() != plan.start ||
        plan.configurations.back() != plan.goal)
      root.fail("configurations", "a found plan must run from the start to the goal");
  }
  if (const nlohmann::json* stats = root.raw("stats")) {
    ObjectReader s(*stats, file, "/stats");
    plan.stats.expanded = static_cast<std::uint64_t>(s.integer("expanded", 0, 0, INT64_MAX));
    plan.stats.generated = static_cast<std::uint64_t>(s.integer("generated", 0, 0, INT64_MAX));
    if (const nlohmann::json* seconds = s.raw("seconds"); seconds && !seconds->is_null())
      plan.stats.seconds = finiteNumberAt(*seconds, file, "/stats/seconds");
    s.finish();
  }
  root.finish();
  return plan;
}

Plan loadPlan(const std::string& path, const Scene& scene) {
  return planFromJson(readJsonFile(path), path, scene);
}

}  // namespace liondance
