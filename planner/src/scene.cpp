#include "liondance/planner/scene.h"

#include <cmath>

#include "layout.h"
#include "liondance/base/format.h"
#include "liondance/base/json.h"
#include "liondance/base/settings_table.h"
#include "liondance/planner/geometry.h"
#include "rules.h"

namespace liondance {
namespace {

std::string stem(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

/// Millimetres in messages: "0.900".
std::string fixed(double v) { return formatFixed(v, 3); }

constexpr std::array<EnumName<JumpPolicy>, 2> kJumpPolicyNames{
    {{JumpPolicy::kScored, "scored"}, {JumpPolicy::kWhenNeeded, "when_needed"}}};
constexpr std::array<EnumName<PotentialMetric>, 2> kPotentialMetricNames{
    {{PotentialMetric::kDistance, "distance"}, {PotentialMetric::kHops, "hops"}}};

using D = DancerLimits;
const SettingsTable<DancerLimits> kDancerTable{
    "dancer",
    Wording::kWithValue,
    {
        number<&D::leg_length>("leg_length", "m", above(0.0),
                               "R of eq. 4.10, pelvis to foot standing naturally"),
        interval<&D::foot_spacing_min, &D::foot_spacing_max>(
            "foot_spacing", "m", atLeast(0.0),
            "[d_l, d_u] of rule 3 (3-D distance of one dancer's feet); d_u must be `< 2R`"),
        number<&D::natural_foot_spacing>("natural_foot_spacing", "m", above(0.0), "s_nat of f1"),
        number<&D::max_height_difference>("max_height_difference", "m", atLeast(0.0), "h of rule 4"),
        number<&D::arm_length>("arm_length", "m", above(0.0),
                               "shoulder to palm, both dancers; the animator never lengthens it")
            .withDefault("{} × R / 0.95"),
        number<&D::shoulder_height>("shoulder_height", "m", above(0.0),
                                    "pelvis to the line between the shoulders, along the torso")
            .withDefault("{} × R / 0.95"),
        number<&D::shoulder_width>("shoulder_width", "m", inRange(0.0, 10.0), "between the shoulders")
            .withDefault("{} × R / 0.95"),
        number<&D::tail_max_lean_deg>("tail_max_lean_deg", "degrees", inRange(0.0, 180.0),
                                      "the most the tail dancer bends forward (from vertical, back straight, "
                                      "hinging at the hips) to reach"),
        number<&D::waist_grip_width>(
            "waist_grip_width", "m", inRange(0.0, 10.0),
            "between the tail dancer's two grips on the head dancer's waist (his hip joints)")
            .withDefault("{} × R / 0.95"),
        number<&D::waist_grip_height>("waist_grip_height", "m", inRange(-10.0, 10.0),
                                      "the grips above the head dancer's pelvis")
            .withDefault("{} × R / 0.95"),
        number<&D::waist_grip_behind>("waist_grip_behind", "m", inRange(-10.0, 10.0),
                                      "the grips behind the head dancer's pelvis, along his facing")
            .withDefault("{} × R / 0.95"),
        number<&D::max_facing_difference_deg>(
            "max_facing_difference_deg", "degrees", inRange(0.0, 90.0),
            "the most the head's and the tail's facings may differ (beyond the chapter)"),
        interval<&D::body_distance_min, &D::body_distance_max>(
            "body_distance", "m", atLeast(0.0),
            "[r_l, r_u] of rule 5, pelvis to pelvis: a coarse bound. r_u may exceed the tail dancer's "
            "largest reach in the best case (below; 1.2282929 m for the default proportions) by at most "
            "0.0001 m, so that the reach written to four decimals (1.2283) passes: more is exit 2, printing "
            "the max as written, the reach to 7 decimals and the `dancer.arm_length` that would allow it, "
            "rounded up to 0.0001 m so that, written as printed, it does")
            .withDefault("{}: r_u is the largest reach of the proportions"),
        number<&D::natural_body_distance>("natural_body_distance", "m", above(0.0), "b_nat of f1"),
    }};

using M = MoveLimits;
const SettingsTable<MoveLimits> kMovesTable{
    "moves",
    Wording::kWithValue,
    {
        number<&M::step_reach>("step_reach", "m", above(0.0), "horizontal distance of a step neighbour"),
        boolean<&M::jumps>("jumps", "", "plan jumps (and spread potentials over jump links)"),
        number<&M::jump_reach>(
            "jump_reach", "m", above(0.0),
            "horizontal distance of a jump neighbour; must exceed `step_reach` when jumps are on"),
        number<&M::turn_threshold_deg>("turn_threshold_deg", "degrees", inRange(0.0, 180.0),
                                       "a move whose head facing changes by more is labelled a turn"),
        choice<&M::jump_policy, kJumpPolicyNames>(
            "jump_policy",
            "`scored`: jumps compete with walks on cost (SPEC §4, §6 as written); `when_needed`: jumps are "
            "offered only from configurations that have no legal walk (the chapter's first case, \"when no "
            "walk can cross a gap\")"),
    }};

using P = PlannerSettings;
const SettingsTable<PlannerSettings> kPlannerTable{
    "planner",
    Wording::kWithValue,
    {
        numbers<&P::weights>("weights", "", atLeast(0.0), "a_1..a_4 of eq. 4.9"),
        numbers<&P::scales>("scales", "", atLeast(0.0),
                            "scale_1..scale_4 of eq. 4.9; 0 picks the automatic scale below", "0: automatic"),
        integer<&P::max_expansions>("max_expansions", "", atLeast(1),
                                    "the search gives up (status `gave_up`) after this many expansions"),
        choice<&P::potential, kPotentialMetricNames>("potential",
                                                     "`distance`: Dijkstra over the links weighted by "
                                                     "pole-top distance; `hops`: classic NF1 hop counts"),
        choice<&P::search, kSearchKindNames>(
            "search",
            "`best_first`: the chapter's best-first search ordered by eq. 4.9 (SPEC §6); `fewest_moves`: A* "
            "that finds a plan with the fewest moves ([Which search](#which-search))"),
        number<&P::epsilon>("epsilon", "", inRange(1.0, 100.0),
                            "`fewest_moves` only: the first inflation ε of the anytime search; each solution "
                            "has at most ε × the fewest moves; 1 is plain A*"),
        number<&P::epsilon_step>(
            "epsilon_step", "", above(0.0),
            "`fewest_moves` only: after each solution ε falls to the bound proven less this, down to 1"),
    }};

/// Reads one field of `table` by key (the fields whose value others' defaults follow).
template <typename S>
void readSetting(const SettingsTable<S>& table, const char* key, ObjectReader& r, S& s) {
  for (const Setting<S>& f : table.fields)
    if (std::string(f.key) == key) f.read(f, r, s, table.wording);
}

void readDancer(ObjectReader& r, DancerLimits& d) {
  // The proportions' defaults follow leg_length, and body_distance's the
  // proportions as read.
  readSetting(kDancerTable, "leg_length", r, d);
  d = DancerLimits::scaledDefaults(d.leg_length);
  readSettings(kDancerTable, r, d);
  const double largest = largestReach(d);
  if (!r.has("body_distance")) d.body_distance_max = largest;

  if (!(d.foot_spacing_max < 2.0 * d.leg_length))
    throw InputError(r.file(), childPointer(r.pointerTo("foot_spacing"), 1),
                     "foot_spacing max (" + fixed(d.foot_spacing_max) +
                         ") must be less than 2 × leg_length (" + fixed(2.0 * d.leg_length) +
                         "): eq. 4.10 has no pelvis height there");
  // Rule 5's coarse bound may not ask for more than the body reaches. A max
  // within kReachTolerance of the largest reach passes, so the reach written
  // to four decimals, rounded either way (the README's 1.2283 m), is accepted.
  constexpr double kReachTolerance = 1e-4;  // m
  if (d.body_distance_max > largest + kReachTolerance) {
    const double across = 0.5 * std::abs(d.shoulder_width - d.waist_grip_width);
    const double torso =
        largest - (d.arm_length > across ? std::sqrt(d.arm_length * d.arm_length - across * across) : 0.0);
    // Rounded up to the 0.1 mm printed, so that the advice followed passes.
    const double arm_needed = std::ceil(std::hypot(d.body_distance_max - torso, across) * 1e4) / 1e4;
    throw InputError(
        r.file(), childPointer(r.pointerTo("body_distance"), 1),
        "body_distance max (" + formatSignificant(d.body_distance_max, 10) +
            ") is more than the tail dancer's largest reach, pelvis to pelvis in the best case (" +
            formatFixed(largest, 7) + " with arm_length " + formatSignificant(d.arm_length, 10) +
            ", 0.0001 allowed over it); dancer.arm_length " + formatFixed(arm_needed, 4) + " would allow it");
  }
  r.finish();
}

void readMoves(ObjectReader& r, MoveLimits& m) {
  readSettings(kMovesTable, r, m);
  if (m.jumps && !(m.jump_reach > m.step_reach))
    r.fail("jump_reach",
           "must be greater than step_reach (" + fixed(m.step_reach) + ") (got " + fixed(m.jump_reach) + ")");
  r.finish();
}

void readPlanner(ObjectReader& r, PlannerSettings& p) {
  readSettings(kPlannerTable, r, p);
  r.finish();
}

const nlohmann::json& sectionObject(ObjectReader& root, const std::string& key) {
  static const nlohmann::json empty = nlohmann::json::object();
  const nlohmann::json* v = root.raw(key);
  if (!v) return empty;
  if (!v->is_object()) root.fail(key, "must be a JSON object");
  return *v;
}

// Whole beats a gesture lasts when its step does not say (README "The routine").
int defaultBeats(Gesture g, int times) {
  switch (g) {
    case Gesture::kBow:
      return 2 * times;
    case Gesture::kSleep:
      return 4;
    case Gesture::kRise:
      return 4;
    default:
      return 2;
  }
}

constexpr std::int64_t kMaxBeats = 64;       // one step
constexpr std::int64_t kMaxHoldBeats = 256;  // one hold
constexpr std::int64_t kMaxBows = 9;

std::string poleCount(std::size_t n) {
  return "the scene has " + std::to_string(n) + " poles (0.." + std::to_string(n - 1) + ")";
}

PoleIndex poleAt(const nlohmann::json& v, const std::string& file, const std::string& pointer,
                 std::size_t n) {
  const double d = finiteNumberAt(v, file, pointer);
  if (std::floor(d) != d)
    throw InputError(file, pointer, "must be an integer pole index (got " + v.dump() + ")");
  if (d < 0 || d >= static_cast<double>(n))
    throw InputError(file, pointer, "pole " + v.dump() + " does not exist: " + poleCount(n));
  return static_cast<PoleIndex>(d);
}

GoalRegion readTravel(const nlohmann::json& v, const std::string& file, const std::string& pointer,
                      const Scene& scene, const ConfigurationChecker& checker) {
  ObjectReader r(v, file, pointer);
  const bool to = r.has("to"), head_on = r.has("head_on");
  if (to == head_on) throw InputError(file, pointer, "must give exactly one of \"to\" or \"head_on\"");
  GoalRegion goal;
  if (to) {
    goal =
        GoalRegion::exactly(configurationFromJson(*r.raw("to"), file, r.pointerTo("to"), scene.poles.size()));
    if (!checker.isLegal(goal.configuration))
      r.fail("to", "the configuration is illegal: " + checker.explain(goal.configuration));
  } else {
    const nlohmann::json& pair = *r.raw("head_on");
    if (!pair.is_array() || pair.size() != 2)
      r.fail("head_on", "must be two pole indices [a, b]: HL on pole a, HR on pole b");
    const std::string at = r.pointerTo("head_on");
    const PoleIndex a = poleAt(pair[0], file, childPointer(at, 0), scene.poles.size());
    const PoleIndex b = poleAt(pair[1], file, childPointer(at, 1), scene.poles.size());
    if (const auto breach = dancerFeetBreach(scene, a, b)) {
      const DancerStance s = stanceOf(scene, a, b);
      const DancerLimits& d = scene.dancer;
      std::string why;
      if (*breach == Rejection::kDistinctPoles)
        why = "rule 1 (distinct poles): HL and HR both on pole " + std::to_string(a);
      else if (*breach == Rejection::kFootSpacing)
        why = "rule 3 (foot spacing): the head dancer's feet would be " + fixed(s.spacing) +
              " m apart, outside foot_spacing [" + fixed(d.foot_spacing_min) + ", " +
              fixed(d.foot_spacing_max) + "]";
      else
        why = "rule 4 (level feet): the head dancer's feet would differ in height by " +
              fixed(std::abs(s.left.z - s.right.z)) + " m, more than max_height_difference " +
              fixed(d.max_height_difference);
      r.fail("head_on", "the head dancer cannot stand on poles " + std::to_string(a) + " and " +
                            std::to_string(b) + ": " + why);
    }
    goal = GoalRegion::headOn(a, b);
  }
  r.finish();
  return goal;
}

RoutineStep readStep(const nlohmann::json& v, const std::string& file, const std::string& pointer,
                     const Scene& scene, const ConfigurationChecker& checker) {
  ObjectReader r(v, file, pointer);
  RoutineStep step;
  step.pointer = pointer;
  std::vector<StepKind> kinds;
  for (const auto& entry : kStepKindNames)
    if (r.has(entry.name)) kinds.push_back(entry.value);
  if (kinds.size() != 1)
    throw InputError(file, pointer,
                     std::string(kinds.empty() ? "is not a step" : "is more than one step") +
                         ": a step is an object with exactly one of " + listNames(kStepKindNames));
  step.kind = kinds[0];
  switch (step.kind) {
    case StepKind::kTravel:
      step.travel = readTravel(*r.raw("travel"), file, r.pointerTo("travel"), scene, checker);
      break;
    case StepKind::kGesture: {
      const nlohmann::json& name = *r.raw("gesture");
      if (!name.is_string() || !tryParseName(kGestureNames, name.get<std::string>(), step.gesture))
        r.fail("gesture", "unknown gesture " + name.dump() + "; expected one of " + listNames(kGestureNames));
      if (step.gesture == Gesture::kBow) step.times = static_cast<int>(r.integer("times", 1, 1, kMaxBows));
      if (step.gesture == Gesture::kLook) step.side = r.name("side", Side::kLeft, kSideNames);
      step.beats = static_cast<int>(r.integer("beats", defaultBeats(step.gesture, step.times), 1, kMaxBeats));
      if (step.beats < step.times)
        r.fail("beats", std::to_string(step.times) + " bows need at least " + std::to_string(step.times) +
                            " beats (got " + std::to_string(step.beats) + ")");
      break;
    }
    case StepKind::kGreen: {
      ObjectReader g(*r.raw("green"), file, r.pointerTo("green"));
      step.green_pole = poleAt(g.required("pole"), file, g.pointerTo("pole"), scene.poles.size());
      step.green_height = g.number("height", step.green_height, kGreenHeightMin, kGreenHeightMax);
      g.finish();
      break;
    }
    case StepKind::kHold: {
      ObjectReader h(*r.raw("hold"), file, r.pointerTo("hold"));
      step.hold_beats = static_cast<int>(h.integer("beats", step.hold_beats, 1, kMaxHoldBeats));
      h.finish();
      break;
    }
  }
  r.finish();
  return step;
}

Routine readRoutine(const nlohmann::json& v, const std::string& file, const Scene& scene,
                    const ConfigurationChecker& checker) {
  ObjectReader r(v, file, "/routine");
  Routine routine;
  routine.tempo_bpm = r.number("tempo_bpm", routine.tempo_bpm, 40.0, 240.0);
  const nlohmann::json& steps = r.required("steps");
  if (!steps.is_array() || steps.empty()) r.fail("steps", "must be a non-empty array of steps");
  std::string green;  // the pointer of the routine's green step, once read
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string pointer = childPointer("/routine/steps", i);
    routine.steps.push_back(readStep(steps[i], file, pointer, scene, checker));
    if (routine.steps.back().kind != StepKind::kGreen) continue;
    // The green (採青) is the performance's one climax: the motion carries one
    // rod and one bunch, so a second would be played with nothing to eat.
    if (!green.empty())
      throw InputError(file, pointer + "/green", "a routine has one green; " + green + " is its green");
    green = pointer;
  }
  r.finish();
  return routine;
}

nlohmann::json stepToJson(const RoutineStep& step) {
  switch (step.kind) {
    case StepKind::kTravel:
      if (step.travel.head_only)
        return {{"travel",
                 {{"head_on", nlohmann::json::array({step.travel.configuration[kHeadLeft],
                                                     step.travel.configuration[kHeadRight]})}}}};
      return {{"travel", {{"to", step.travel.configuration}}}};
    case StepKind::kGesture: {
      nlohmann::json j = {{"gesture", nameOf(kGestureNames, step.gesture)}, {"beats", step.beats}};
      if (step.gesture == Gesture::kBow) j["times"] = step.times;
      if (step.gesture == Gesture::kLook) j["side"] = nameOf(kSideNames, step.side);
      return j;
    }
    case StepKind::kGreen:
      return {{"green", {{"pole", step.green_pole}, {"height", step.green_height}}}};
    case StepKind::kHold:
      return {{"hold", {{"beats", step.hold_beats}}}};
  }
  return nullptr;
}

}  // namespace

DancerLimits DancerLimits::scaledDefaults(double leg_length) {
  DancerLimits d;
  const double k = leg_length / d.leg_length;
  d.leg_length = leg_length;
  for (double* v : {&d.arm_length, &d.shoulder_height, &d.shoulder_width, &d.waist_grip_width,
                    &d.waist_grip_height, &d.waist_grip_behind})
    *v *= k;
  d.body_distance_max = largestReach(d);
  return d;
}

Configuration configurationFromJson(const nlohmann::json& v, const std::string& file,
                                    const std::string& pointer, std::size_t pole_count) {
  if (!v.is_array() || v.size() != 4)
    throw InputError(file, pointer, "must be an array of 4 pole indices [HL, HR, TL, TR]");
  Configuration q{};
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string p = childPointer(pointer, i);
    const double d = finiteNumberAt(v[i], file, p);
    if (std::floor(d) != d)
      throw InputError(file, p, "must be an integer pole index (got " + v[i].dump() + ")");
    if (d < 0 || d >= static_cast<double>(pole_count))
      throw InputError(file, p,
                       "pole index " + v[i].dump() + " is out of range: the scene has " +
                           std::to_string(pole_count) + " poles (0.." + std::to_string(pole_count - 1) + ")");
    q[i] = static_cast<PoleIndex>(d);
  }
  return q;
}

Scene parseScene(const nlohmann::json& document, const std::string& file) {
  ObjectReader root(document, file, "");
  Scene scene;
  scene.file = file;
  root.string("$schema", "");
  root.string("description", "");
  scene.name = root.string("name", file.empty() ? std::string("scene") : stem(file));

  const nlohmann::json& poles = root.required("poles");
  if (!poles.is_array()) root.fail("poles", "must be an array of poles or pole generators");
  if (poles.size() > kMaxPoles) root.fail("poles", "has more than " + std::to_string(kMaxPoles) + " entries");
  for (std::size_t i = 0; i < poles.size(); ++i)
    expandPoleEntry(poles[i], file, childPointer("/poles", i), scene.poles);
  if (scene.poles.size() < 4)
    root.fail("poles", "must give at least 4 poles (got " + std::to_string(scene.poles.size()) + ")");

  {
    // Always read, so that the proportions' defaults follow leg_length and
    // body_distance's follows the proportions.
    static const nlohmann::json empty = nlohmann::json::object();
    const nlohmann::json* v = root.raw("dancer");
    ObjectReader r(v ? *v : empty, file, "/dancer");
    readDancer(r, scene.dancer);
  }
  if (const nlohmann::json* v = root.raw("moves")) {
    ObjectReader r(*v, file, "/moves");
    readMoves(r, scene.moves);
  }
  if (const nlohmann::json* v = root.raw("planner")) {
    ObjectReader r(*v, file, "/planner");
    readPlanner(r, scene.planner);
  }
  scene.animation = sectionObject(root, "animation");
  scene.render = sectionObject(root, "render");
  scene.start = configurationFromJson(root.required("start"), file, "/start", scene.poles.size());
  // With a routine the goal is optional: its travels say where the lion goes.
  const nlohmann::json* routine = root.raw("routine");
  scene.goal = routine && !root.has("goal")
                   ? scene.start
                   : configurationFromJson(root.required("goal"), file, "/goal", scene.poles.size());
  root.finish();

  const ConfigurationChecker checker(scene);
  if (!checker.isLegal(scene.start))
    root.fail("start", "the start configuration is illegal: " + checker.explain(scene.start));
  if (!checker.isLegal(scene.goal))
    root.fail("goal", "the goal configuration is illegal: " + checker.explain(scene.goal));
  if (routine) scene.routine = readRoutine(*routine, file, scene, checker);
  return scene;
}

std::vector<SettingDoc> sceneSettingsDocs(const std::string& section) {
  if (section == "dancer")
    return describeSettings(kDancerTable, DancerLimits::scaledDefaults(DancerLimits{}.leg_length));
  if (section == "moves") return describeSettings(kMovesTable);
  if (section == "planner") return describeSettings(kPlannerTable);
  return {};
}

Scene loadScene(const std::string& path) { return parseScene(readJsonFile(path), path); }

std::string SceneOverride::text() const { return pointer + "=" + value.dump(); }

SceneOverride parseSceneOverride(const std::string& text, const std::string& setting) {
  const std::size_t equals = text.find('=');
  if (text.empty() || text[0] != '/' || equals == std::string::npos)
    throw InputError::setting(setting,
                              "must be /json/pointer=value (e.g. /moves/jumps=false), not \"" + text + "\"");
  SceneOverride o;
  o.pointer = text.substr(0, equals);
  const std::string value = text.substr(equals + 1);
  try {
    o.value = nlohmann::json::parse(value);
  } catch (const nlohmann::json::parse_error&) {
    o.value = value;  // a bare string: --set /name=demo
  } catch (const nlohmann::json::out_of_range&) {
    throw InputError::setting(
        setting, "\"" + text + "\": the number " + value + " is too large for a double (beyond +-1.8e308)");
  }
  try {
    (void)nlohmann::json::json_pointer(o.pointer);
  } catch (const nlohmann::json::exception& e) {
    throw InputError::setting(setting,
                              "\"" + text + "\": not a JSON pointer (" + std::string(e.what()) + ")");
  }
  return o;
}

void applySceneOverrides(nlohmann::json& document, const std::vector<SceneOverride>& overrides,
                         const std::string& setting, const SceneResolver& resolved) {
  for (const SceneOverride& o : overrides) {
    // Walk the pointer: a field left out (or null) on the way is filled with
    // its default first; arrays take an index inside them or "-"/their size
    // to append; anything else cannot hold a field.
    nlohmann::json* at = &document;
    std::string walked;
    const nlohmann::json::json_pointer pointer(o.pointer);
    std::vector<std::string> tokens;
    for (nlohmann::json::json_pointer p = pointer; !p.empty(); p.pop_back())
      tokens.insert(tokens.begin(), p.back());
    // The defaults: the document as it is before this override, resolved,
    // and only where the path passes through a field the document leaves out.
    nlohmann::json defaults;
    if (resolved) {
      const nlohmann::json* look = &document;
      for (std::size_t i = 0; i + 1 < tokens.size() && look; ++i) {
        const nlohmann::json* next = nullptr;
        if (look->is_object() && look->contains(tokens[i])) next = &look->at(tokens[i]);
        if (look->is_array() && tokens[i].find_first_not_of("0123456789") == std::string::npos &&
            !tokens[i].empty() && tokens[i].size() <= 9 && std::stoul(tokens[i]) < look->size())
          next = &look->at(std::stoul(tokens[i]));
        if (!next) {
          defaults = resolved(document);
          break;
        }
        if (next->is_null()) {  // resolved as if left out
          nlohmann::json copy = document;
          nlohmann::json::json_pointer at_null;
          for (std::size_t k = 0; k <= i; ++k) at_null /= tokens[k];
          if (look->is_object()) copy.at(at_null.parent_pointer()).erase(tokens[i]);
          defaults = resolved(copy);
          break;
        }
        look = next;
      }
    }
    nlohmann::json::json_pointer where;  // the path walked so far
    for (const std::string& token : tokens) {
      walked += "/" + token;
      if (at->is_null()) {
        // An object starts empty (its fields stay defaulted); an array gets
        // its resolved value; a number or string too, which then cannot
        // hold the next field.
        const bool fill = defaults.is_object() && !where.empty() && defaults.contains(where) &&
                          !defaults.at(where).is_object() && !defaults.at(where).is_null();
        *at = fill ? defaults.at(where) : nlohmann::json::object();
      }
      where /= token;
      if (at->is_object()) {
        at = &(*at)[token];
      } else if (at->is_array()) {
        const bool digits = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos &&
                            (token.size() == 1 || token[0] != '0') && token.size() <= 9;
        if (token != "-" && !digits)
          throw InputError::setting(setting,
                                    o.text() + ": " + walked + " indexes an array with \"" + token + "\"");
        const std::size_t index = token == "-" ? at->size() : std::stoul(token);
        if (index > at->size())
          throw InputError::setting(setting, o.text() + ": " + walked + " is past the end of an array of " +
                                                 std::to_string(at->size()));
        if (index == at->size()) at->push_back(nullptr);
        at = &(*at)[index];
      } else {
        throw InputError::setting(setting, o.text() + ": " + walked.substr(0, walked.rfind('/')) + " is " +
                                               std::string(at->type_name()) + ", not an object or array");
      }
    }
    *at = o.value;
  }
}

SceneResolver plannerSceneResolver(const std::string& file) {
  return [file](const nlohmann::json& document) -> nlohmann::json {
    try {
      return sceneToJson(parseScene(document, file));
    } catch (const InputError&) {
      return nullptr;  // the parse of the overridden document names the error
    }
  };
}

Scene parseScene(nlohmann::json document, const std::string& file,
                 const std::vector<SceneOverride>& overrides, const SceneResolver& resolved) {
  applySceneOverrides(document, overrides, "overrides", resolved ? resolved : plannerSceneResolver(file));
  Scene scene = parseScene(document, file);
  for (const SceneOverride& o : overrides) scene.overrides.push_back(o.text());
  return scene;
}

nlohmann::json sceneToJson(const Scene& scene) {
  nlohmann::json j = nlohmann::json::object();
  j["name"] = scene.name;
  nlohmann::json poles = nlohmann::json::array();
  for (const Pole& p : scene.poles)
    poles.push_back({{"x", p.x}, {"y", p.y}, {"height", p.height}, {"radius", p.radius}});
  j["poles"] = std::move(poles);
  settingsToJson(kDancerTable, scene.dancer, j["dancer"]);
  settingsToJson(kMovesTable, scene.moves, j["moves"]);
  settingsToJson(kPlannerTable, scene.planner, j["planner"]);
  j["start"] = scene.start;
  j["goal"] = scene.goal;
  if (scene.routine) {
    nlohmann::json steps = nlohmann::json::array();
    for (const RoutineStep& step : scene.routine->steps) steps.push_back(stepToJson(step));
    j["routine"] = {{"tempo_bpm", scene.routine->tempo_bpm}, {"steps", std::move(steps)}};
  }
  j["animation"] = scene.animation;
  j["render"] = scene.render;
  return j;
}

}  // namespace liondance
