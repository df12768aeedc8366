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
  scene.goal = configurationFromJson(root.required("goal"), file, "/goal", scene.poles.size());
  root.finish();

  const ConfigurationChecker checker(scene);
  if (!checker.isLegal(scene.start))
    root.fail("start", "the start configuration is illegal: " + checker.explain(scene.start));
  if (!checker.isLegal(scene.goal))
    root.fail("goal", "the goal configuration is illegal: " + checker.explain(scene.goal));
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
                         const std::string& setting) {
  for (const SceneOverride& o : overrides) {
    // Walk the pointer: objects are created where missing; arrays take an
    // index inside them or "-"/their size to append; anything else cannot hold a field.
    nlohmann::json* at = &document;
    std::string walked;
    const nlohmann::json::json_pointer pointer(o.pointer);
    std::vector<std::string> tokens;
    for (nlohmann::json::json_pointer p = pointer; !p.empty(); p.pop_back())
      tokens.insert(tokens.begin(), p.back());
    for (const std::string& token : tokens) {
      walked += "/" + token;
      if (at->is_null()) *at = nlohmann::json::object();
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

Scene parseScene(nlohmann::json document, const std::string& file,
                 const std::vector<SceneOverride>& overrides) {
  applySceneOverrides(document, overrides);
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
  j["animation"] = scene.animation;
  j["render"] = scene.render;
  return j;
}

}  // namespace liondance
