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

const std::array<EnumName<Rejection>, kRejectionCount> kRejectionNames{{
    {Rejection::kDistinctPoles, "distinct_poles"},
    {Rejection::kFootSpacing, "foot_spacing"},
    {Rejection::kLevelFeet, "level_feet"},
    {Rejection::kTailBehindHead, "tail_behind_head"},
    {Rejection::kFacingDifference, "facing_difference"},
    {Rejection::kReach, "reach"},
    {Rejection::kBackwards, "backwards"},
    {Rejection::kNoPotential, "no_potential"},
}};

const char* toString(SearchStatus status) { return nameOf(kSearchStatusNames, status); }

const char* toString(WalkOrder order) {
  return order == WalkOrder::kNone ? "" : nameOf(kWalkOrderNames, order);
}

namespace {

nlohmann::json toJson(const Configuration& q) { return nlohmann::json::array({q[0], q[1], q[2], q[3]}); }

constexpr const char* kFootNames[4] = {"HL", "HR", "TL", "TR"};

nlohmann::json regionToJson(const GoalRegion& goal) {
  if (goal.configuration[kHeadLeft] == kNoPole) return nullptr;  // nothing was searched
  if (goal.head_only)
    return {
        {"head_on", nlohmann::json::array({goal.configuration[kHeadLeft], goal.configuration[kHeadRight]})}};
  return {{"to", toJson(goal.configuration)}};
}

nlohmann::json failureToJson(const PlanFailure& f) {
  nlohmann::json j = nlohmann::json::object();
  j["step"] = f.step < 0 ? nlohmann::json(nullptr) : nlohmann::json(f.step);
  j["pointer"] = f.pointer;
  j["goal"] = regionToJson(f.goal);
  j["from"] = toJson(f.from);
  nlohmann::json unlinked = nlohmann::json::array();
  for (Foot foot : f.unlinked) unlinked.push_back(kFootNames[foot]);
  j["unlinked"] = std::move(unlinked);
  j["closest"] = toJson(f.closest);
  j["progress"] = f.progress;
  j["reachable"] = f.reachable;
  j["legal"] = f.legal;
  nlohmann::json rejected = nlohmann::json::object();
  for (const auto& entry : kRejectionNames)
    rejected[entry.name] = f.rejected[static_cast<std::size_t>(entry.value)];
  j["rejected"] = std::move(rejected);
  if (!f.note.empty()) j["note"] = f.note;
  return j;
}

// Plan format 1.3's "failure", checked against the scene.
PlanFailure failureFromJson(const nlohmann::json& value, const std::string& file, const Scene& scene) {
  ObjectReader r(value, file, "/failure");
  PlanFailure f;
  const std::size_t n = scene.poles.size();
  const std::int64_t steps = scene.routine ? static_cast<std::int64_t>(scene.routine->steps.size()) : 0;
  const nlohmann::json& step = r.required("step");
  if (step.is_null()) {
    if (scene.routine) r.fail("step", "must name the routine step that failed (the scene has a routine)");
  } else {
    if (!scene.routine) r.fail("step", "must be null: the scene has no routine");
    f.step = static_cast<int>(r.integer("step", 0, 0, steps - 1));
  }
  f.pointer = r.string("pointer", "");
  if (const nlohmann::json& goal = r.required("goal"); goal.is_null()) {
    f.goal = GoalRegion::headOn(kNoPole, kNoPole);
  } else {
    ObjectReader g(goal, file, "/failure/goal");
    if (g.has("head_on")) {
      const nlohmann::json& pair = *g.raw("head_on");
      if (!pair.is_array() || pair.size() != 2) g.fail("head_on", "must be two pole indices [HL, HR]");
      const Configuration q = configurationFromJson(nlohmann::json::array({pair[0], pair[1], 0, 0}), file,
                                                    "/failure/goal/head_on", n);
      f.goal = GoalRegion::headOn(q[kHeadLeft], q[kHeadRight]);
    } else {
      f.goal = GoalRegion::exactly(configurationFromJson(g.required("to"), file, "/failure/goal/to", n));
    }
    g.finish();
  }
  f.from = configurationFromJson(r.required("from"), file, "/failure/from", n);
  for (const std::string& foot : r.strings("unlinked", {}, "a foot (\"HL\", \"HR\", \"TL\" or \"TR\")")) {
    std::size_t k = 0;
    while (k < 4 && foot != kFootNames[k]) ++k;
    if (k == 4) r.fail("unlinked", "names a foot that is not HL, HR, TL or TR (\"" + foot + "\")");
    f.unlinked.push_back(static_cast<Foot>(k));
  }
  f.closest = configurationFromJson(r.required("closest"), file, "/failure/closest", n);
  f.progress = r.number("progress", 0.0, 0.0, 1.0);
  f.reachable = static_cast<std::uint64_t>(r.integer("reachable", 0, 0, INT64_MAX));
  f.legal = static_cast<std::uint64_t>(r.integer("legal", 0, 0, INT64_MAX));
  {
    ObjectReader c(r.required("rejected"), file, "/failure/rejected");
    for (const auto& entry : kRejectionNames)
      f.rejected[static_cast<std::size_t>(entry.value)] =
          static_cast<std::uint64_t>(c.integer(entry.name, 0, 0, INT64_MAX));
    c.finish();
  }
  f.note = r.string("note", "");
  r.finish();
  return f;
}

// A plan's steps against the scene's routine: in order, each beginning
// where the one before ended, travels (and greens) owning consecutive moves
// and ending in their goal, gestures and holds owning none.
void checkSteps(const Plan& plan, const ObjectReader& root, const Scene& scene) {
  if (!scene.routine) {
    if (!plan.steps.empty()) root.fail("steps", "the scene has no routine, so a plan of it has no steps");
    return;
  }
  const std::vector<RoutineStep>& routine = scene.routine->steps;
  if (plan.status == SearchStatus::kFound && plan.steps.size() != routine.size())
    root.fail("steps", "has " + std::to_string(plan.steps.size()) + " steps; the scene's routine has " +
                           std::to_string(routine.size()));
  if (plan.steps.size() > routine.size())
    root.fail("steps", "has more steps than the scene's routine (" + std::to_string(routine.size()) + ")");
  std::size_t configuration = 0, move = 0;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& p = plan.steps[k];
    const RoutineStep& r = routine[k];
    const std::string pointer = childPointer("/steps", k);
    auto fail = [&](const std::string& why) { throw InputError(root.file(), pointer, why); };
    if (p.step != static_cast<int>(k))
      fail("step " + std::to_string(p.step) + " is out of order (expected " + std::to_string(k) + ")");
    if (p.kind != r.kind)
      fail(std::string("is a ") + nameOf(kStepKindNames, p.kind) + " step; the routine's step " +
           std::to_string(k) + " is a " + nameOf(kStepKindNames, r.kind));
    if (static_cast<std::size_t>(p.configuration) != configuration ||
        static_cast<std::size_t>(p.first_move) != move)
      fail("does not begin where the step before it ended (configuration " + std::to_string(configuration) +
           ", move " + std::to_string(move) + ")");
    const bool travels = r.kind == StepKind::kTravel || r.kind == StepKind::kGreen;
    if (!travels && p.move_count != 0) fail("a gesture or a hold owns no moves");
    if (move + static_cast<std::size_t>(p.move_count) > plan.moves.size())
      fail("owns moves past the plan's last");
    move += static_cast<std::size_t>(p.move_count);
    configuration = move;
    if (travels) {
      if (configuration >= plan.configurations.size()) fail("owns moves past the plan's last configuration");
      const Configuration& end = plan.configurations[configuration];
      if (r.kind == StepKind::kTravel && !r.travel.contains(end))
        fail("the travel does not end in its goal (" + r.pointer + ")");
      if (r.kind == StepKind::kGreen &&
          !headReachesGreen(scene, end[kHeadLeft], end[kHeadRight], r.green_pole, r.green_height))
        fail("the green's approach does not end where the head reaches it (" + r.pointer + ")");
    }
  }
  if (move != plan.moves.size())
    root.fail("steps",
              "own " + std::to_string(move) + " moves; the plan has " + std::to_string(plan.moves.size()));
}

}  // namespace

nlohmann::json planToJson(const Plan& plan, bool with_timing) {
  nlohmann::json j = nlohmann::json::object();
  // A plan without a routine is written as 1.2, byte for byte as before the
  // routine: why it found no path is printed and drawn, not written here.
  const bool routine = !plan.steps.empty() || (plan.failure && plan.failure->step >= 0);
  j["format"] = formatString("plan", routine ? kPlanFormat : kPlanFormat12);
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
  if (routine) {
    nlohmann::json steps = nlohmann::json::array();
    for (const PlanStep& p : plan.steps)
      steps.push_back({{"step", p.step},
                       {"kind", nameOf(kStepKindNames, p.kind)},
                       {"configuration", p.configuration},
                       {"first_move", p.first_move},
                       {"move_count", p.move_count}});
    j["steps"] = std::move(steps);
  }
  if (plan.failure && routine) j["failure"] = failureToJson(*plan.failure);
  j["stats"] = {{"expanded", plan.stats.expanded},
                {"generated", plan.stats.generated},
                {"seconds", with_timing ? nlohmann::json(plan.stats.seconds) : nlohmann::json(nullptr)}};
  return j;
}

Plan planFromJson(const nlohmann::json& document, const std::string& file, const Scene& scene) {
  ObjectReader root(document, file, "");
  const FormatVersion version =
      parseFormat(root.string("format", ""), "plan",
                  {kPlanFormat10, kPlanFormat11, kPlanFormat12, kPlanFormat}, file, "/format");
  if (scene.routine && version < kPlanFormat)
    root.fail("format", "the scene has a routine: its plan is " + formatString("plan", kPlanFormat) +
                            " with the routine's steps");
  Plan plan;
  plan.scene = root.string("scene", scene.name);
  if (kPlanFormat11 <= version) {  // 1.1: what wrote it, and with which overrides
    plan.program = root.string("program", "");
    plan.overrides = root.strings("overrides", {}, "a string (\"/pointer=value\")");
  }
  if (kPlanFormat12 <= version) {  // 1.2: which search made it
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
  if (kPlanFormat <= version) {  // 1.3: a routine's steps, why a travel failed
    if (const nlohmann::json* steps = root.raw("steps")) {
      if (!steps->is_array()) root.fail("steps", "must be an array of planned steps");
      for (std::size_t k = 0; k < steps->size(); ++k) {
        ObjectReader o((*steps)[k], file, childPointer("/steps", k));
        PlanStep p;
        p.step = static_cast<int>(o.integer("step", 0, 0, INT32_MAX));
        p.kind = o.requiredName("kind", kStepKindNames);
        p.configuration = static_cast<int>(o.integer("configuration", 0, 0, INT32_MAX));
        p.first_move = static_cast<int>(o.integer("first_move", 0, 0, INT32_MAX));
        p.move_count = static_cast<int>(o.integer("move_count", 0, 0, INT32_MAX));
        o.finish();
        plan.steps.push_back(p);
      }
    }
    if (const nlohmann::json* failure = root.raw("failure")) {
      if (plan.status != SearchStatus::kNoPath)
        root.fail("failure", "only a no_path plan says why it failed");
      plan.failure = failureFromJson(*failure, file, scene);
    }
  }
  checkSteps(plan, root, scene);
  if (plan.status == SearchStatus::kFound) {
    if (plan.configurations.empty() || plan.configurations.front() != plan.start ||
        (!scene.routine && plan.configurations.back() != plan.goal))
      root.fail("configurations", scene.routine ? "a found plan must run from the start"
                                                : "a found plan must run from the start to the goal");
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
