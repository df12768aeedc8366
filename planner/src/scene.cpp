#include "liondance/planner/scene.h"

#include <cmath>

#include "liondance/base/format.h"
#include "liondance/base/json.h"
#include "liondance/planner/geometry.h"
#include "liondance/planner/layout.h"
#include "liondance/planner/rules.h"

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

void readDancer(ObjectReader& r, DancerLimits& d) {
  d = DancerLimits::scaledDefaults(r.positive("leg_length", d.leg_length));
  const auto spacing = r.range("foot_spacing", {d.foot_spacing_min, d.foot_spacing_max}, 0.0);
  d.foot_spacing_min = spacing[0];
  d.foot_spacing_max = spacing[1];
  if (!(d.foot_spacing_max < 2.0 * d.leg_length))
    throw InputError(r.file(), childPointer(r.pointerTo("foot_spacing"), 1),
                     "foot_spacing max (" + fixed(d.foot_spacing_max) +
                         ") must be less than 2 × leg_length (" + fixed(2.0 * d.leg_length) +
                         "): eq. 4.10 has no pelvis height there");
  d.natural_foot_spacing = r.positive("natural_foot_spacing", d.natural_foot_spacing);
  d.max_height_difference = r.number("max_height_difference", d.max_height_difference, 0.0);
  d.arm_length = r.positive("arm_length", d.arm_length);
  d.shoulder_height = r.positive("shoulder_height", d.shoulder_height);
  d.shoulder_width = r.number("shoulder_width", d.shoulder_width, 0.0, 10.0);
  d.tail_max_lean_deg = r.number("tail_max_lean_deg", d.tail_max_lean_deg, 0.0, 180.0);
  d.waist_grip_width = r.number("waist_grip_width", d.waist_grip_width, 0.0, 10.0);
  d.waist_grip_height = r.number("waist_grip_height", d.waist_grip_height, -10.0, 10.0);
  d.waist_grip_behind = r.number("waist_grip_behind", d.waist_grip_behind, -10.0, 10.0);
  d.max_facing_difference_deg = r.number("max_facing_difference_deg", d.max_facing_difference_deg, 0.0, 90.0);
  // Rule 5's coarse bound may not ask for more than the body reaches.
  const double largest = largestReach(d);
  const auto body = r.range("body_distance", {d.body_distance_min, largest}, 0.0);
  if (body[1] > largest + 1e-9) {
    const double torso = largest - (d.arm_length > 0.5 * std::abs(d.shoulder_width - d.waist_grip_width)
                                        ? std::sqrt(d.arm_length * d.arm_length -
                                                    0.25 * std::pow(d.shoulder_width - d.waist_grip_width, 2))
                                        : 0.0);
    const double arm_needed = std::hypot(body[1] - torso, 0.5 * (d.shoulder_width - d.waist_grip_width));
    throw InputError(
        r.file(), childPointer(r.pointerTo("body_distance"), 1),
        "body_distance max (" + fixed(body[1]) +
            ") is more than the tail dancer's largest reach, pelvis to pelvis in the best case (" +
            fixed(largest) + " with arm_length " + fixed(d.arm_length) + "); dancer.arm_length " +
            fixed(arm_needed) + " would allow it");
  }
  d.body_distance_min = body[0];
  d.body_distance_max = body[1];
  d.natural_body_distance = r.positive("natural_body_distance", d.natural_body_distance);
  r.finish();
}

void readMoves(ObjectReader& r, MoveLimits& m) {
  m.step_reach = r.positive("step_reach", m.step_reach);
  m.jumps = r.boolean("jumps", m.jumps);
  m.jump_reach = r.positive("jump_reach", m.jump_reach);
  if (m.jumps && !(m.jump_reach > m.step_reach))
    r.fail("jump_reach",
           "must be greater than step_reach (" + fixed(m.step_reach) + ") (got " + fixed(m.jump_reach) + ")");
  m.turn_threshold_deg = r.number("turn_threshold_deg", m.turn_threshold_deg, 0.0, 180.0);
  m.jump_policy = r.string("jump_policy", "scored", {"scored", "when_needed"}) == "when_needed"
                      ? JumpPolicy::kWhenNeeded
                      : JumpPolicy::kScored;
  r.finish();
}

void readPlanner(ObjectReader& r, PlannerSettings& p) {
  p.weights = r.numbers<4>("weights", p.weights);
  for (std::size_t i = 0; i < 4; ++i)
    if (p.weights[i] < 0.0)
      throw InputError(r.file(), childPointer(r.pointerTo("weights"), i), "must be >= 0");
  p.scales = r.numbers<4>("scales", p.scales);
  for (std::size_t i = 0; i < 4; ++i)
    if (p.scales[i] < 0.0)
      throw InputError(r.file(), childPointer(r.pointerTo("scales"), i), "must be >= 0 (0: automatic)");
  p.max_expansions = static_cast<std::uint64_t>(
      r.integer("max_expansions", static_cast<std::int64_t>(p.max_expansions), 1, INT64_MAX));
  p.potential = r.string("potential", "distance", {"distance", "hops"}) == "hops"
                    ? PotentialMetric::kHops
                    : PotentialMetric::kDistance;
  p.search = r.name("search", p.search, kSearchKindNames);
  p.epsilon = r.number("epsilon", p.epsilon, 1.0, 100.0);
  p.epsilon_step = r.positive("epsilon_step", p.epsilon_step);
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

Scene loadScene(const std::string& path) { return parseScene(readJsonFile(path), path); }

std::string SceneOverride::text() const { return pointer + "=" + value.dump(); }

SceneOverride parseSceneOverride(const std::string& text, const std::string& option) {
  const std::size_t equals = text.find('=');
  if (text.empty() || text[0] != '/' || equals == std::string::npos)
    throw InputError::option(option,
                             "must be /json/pointer=value (e.g. /moves/jumps=false), not \"" + text + "\"");
  SceneOverride o;
  o.pointer = text.substr(0, equals);
  const std::string value = text.substr(equals + 1);
  try {
    o.value = nlohmann::json::parse(value);
  } catch (const nlohmann::json::parse_error&) {
    o.value = value;  // a bare string: --set /name=demo
  } catch (const nlohmann::json::out_of_range&) {
    throw InputError::option(
        option, "\"" + text + "\": the number " + value + " is too large for a double (beyond +-1.8e308)");
  }
  try {
    (void)nlohmann::json::json_pointer(o.pointer);
  } catch (const nlohmann::json::exception& e) {
    throw InputError::option(option, "\"" + text + "\": not a JSON pointer (" + std::string(e.what()) + ")");
  }
  return o;
}

void applySceneOverrides(nlohmann::json& document, const std::vector<SceneOverride>& overrides,
                         const std::string& option) {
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
          throw InputError::option(option,
                                   o.text() + ": " + walked + " indexes an array with \"" + token + "\"");
        const std::size_t index = token == "-" ? at->size() : std::stoul(token);
        if (index > at->size())
          throw InputError::option(option, o.text() + ": " + walked + " is past the end of an array of " +
                                               std::to_string(at->size()));
        if (index == at->size()) at->push_back(nullptr);
        at = &(*at)[index];
      } else {
        throw InputError::option(option, o.text() + ": " + walked.substr(0, walked.rfind('/')) + " is " +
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
  const DancerLimits& d = scene.dancer;
  j["dancer"] = {{"leg_length", d.leg_length},
                 {"foot_spacing", {d.foot_spacing_min, d.foot_spacing_max}},
                 {"natural_foot_spacing", d.natural_foot_spacing},
                 {"max_height_difference", d.max_height_difference},
                 {"body_distance", {d.body_distance_min, d.body_distance_max}},
                 {"natural_body_distance", d.natural_body_distance},
                 {"arm_length", d.arm_length},
                 {"shoulder_height", d.shoulder_height},
                 {"shoulder_width", d.shoulder_width},
                 {"tail_max_lean_deg", d.tail_max_lean_deg},
                 {"waist_grip_width", d.waist_grip_width},
                 {"waist_grip_height", d.waist_grip_height},
                 {"waist_grip_behind", d.waist_grip_behind},
                 {"max_facing_difference_deg", d.max_facing_difference_deg}};
  const MoveLimits& m = scene.moves;
  j["moves"] = {{"step_reach", m.step_reach},
                {"jump_reach", m.jump_reach},
                {"jumps", m.jumps},
                {"turn_threshold_deg", m.turn_threshold_deg},
                {"jump_policy", m.jump_policy == JumpPolicy::kWhenNeeded ? "when_needed" : "scored"}};
  const PlannerSettings& p = scene.planner;
  j["planner"] = {{"weights", p.weights},
                  {"scales", p.scales},
                  {"max_expansions", p.max_expansions},
                  {"potential", p.potential == PotentialMetric::kHops ? "hops" : "distance"},
                  {"search", nameOf(kSearchKindNames, p.search)},
                  {"epsilon", p.epsilon},
                  {"epsilon_step", p.epsilon_step}};
  j["start"] = scene.start;
  j["goal"] = scene.goal;
  j["animation"] = scene.animation;
  j["render"] = scene.render;
  return j;
}

}  // namespace liondance
