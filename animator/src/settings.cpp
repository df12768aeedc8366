#include <cstdio>
#include <string>

#include "liondance/animator/animator.h"
#include "liondance/base/format.h"
#include "liondance/base/json.h"

namespace liondance {

namespace {

// One table drives parsing, printing and the README, so the three cannot drift.
struct Field {
  const char* key;
  double AnimationSettings::*member;
  double min;  ///< inclusive
  double max;  ///< inclusive
};

constexpr double kBig = 1e6;

const Field kFields[] = {
    {"fps", &AnimationSettings::fps, 1.0, 240.0},
    {"hold_start", &AnimationSettings::hold_start, 0.0, 600.0},
    {"hold_end", &AnimationSettings::hold_end, 0.0, 600.0},
    {"walk_phase_duration", &AnimationSettings::walk_phase_duration, 0.05, 60.0},
    {"walk_foot_speed", &AnimationSettings::walk_foot_speed, 0.1, 4.0},
    {"swing_clearance", &AnimationSettings::swing_clearance, 0.0, 1.0},
    {"pelvis_bob", &AnimationSettings::pelvis_bob, 0.0, 0.2},
    {"jump_crouch_duration", &AnimationSettings::jump_crouch_duration, 0.05, 10.0},
    {"jump_push_duration", &AnimationSettings::jump_push_duration, 0.05, 2.0},
    {"jump_landing_duration", &AnimationSettings::jump_landing_duration, 0.05, 10.0},
    {"jump_recovery_duration", &AnimationSettings::jump_recovery_duration, 0.05, 10.0},
    {"jump_crouch_depth", &AnimationSettings::jump_crouch_depth, 0.0, 0.4},
    {"jump_min_rise", &AnimationSettings::jump_min_rise, 0.02, 2.0},
    {"jump_rise_per_metre", &AnimationSettings::jump_rise_per_metre, 0.0, 2.0},
    {"gravity", &AnimationSettings::gravity, 0.1, 100.0},
    {"tail_delay", &AnimationSettings::tail_delay, 0.0, 0.5},
    {"foot_tuck", &AnimationSettings::foot_tuck, 0.0, 0.4},
    {"turn_duration", &AnimationSettings::turn_duration, 0.0, 60.0},
    {"head_lead", &AnimationSettings::head_lead, 0.0, 5.0},
    {"thigh_length", &AnimationSettings::thigh_length, 0.0, 10.0},
    {"shin_length", &AnimationSettings::shin_length, 0.0, 10.0},
    {"ankle_height", &AnimationSettings::ankle_height, 0.0, 0.3},
    {"lion_head_bob", &AnimationSettings::lion_head_bob, 0.0, 0.3},
    {"lion_head_nod_deg", &AnimationSettings::lion_head_nod_deg, 0.0, 60.0},
    {"lion_head_sway_deg", &AnimationSettings::lion_head_sway_deg, 0.0, 30.0},
    {"lion_head_sway_period", &AnimationSettings::lion_head_sway_period, 0.1, kBig},
    {"blink_interval", &AnimationSettings::blink_interval, 0.5, 600.0},
    {"blink_duration", &AnimationSettings::blink_duration, 0.05, 1.0},
    {"body_sag", &AnimationSettings::body_sag, 0.0, 1.0},
};

std::string metres(double v) { return formatSignificant(v, 4) + " m"; }

}  // namespace

AnimationSettings parseAnimationSettings(const Scene& scene) {
  ObjectReader reader(scene.animation, scene.file, "/animation");
  AnimationSettings s;
  for (const Field& f : kFields) s.*f.member = reader.number(f.key, s.*f.member, f.min, f.max);
  s.body_points = static_cast<int>(reader.integer("body_points", s.body_points, 5, 64));
  reader.finish();

  const double leg = scene.dancer.leg_length;
  // 0 (automatic) is resolved by animate() from the plan; two given lengths
  // must reach at least R. A little below 1 so that R/2 each from a rounded
  // file still passes.
  if (s.thigh_length > 0 && s.shin_length > 0 && s.thigh_length + s.shin_length < leg * (1.0 - 1e-9))
    reader.fail(scene.animation.contains("thigh_length") ? "thigh_length" : "shin_length",
                "thigh_length + shin_length (" + metres(s.thigh_length + s.shin_length) +
                    ") must be at least the dancer's leg_length R (" + metres(leg) +
                    ") so that a planted foot can be reached");
  return s;
}

nlohmann::json animationSettingsToJson(const AnimationSettings& settings) {
  nlohmann::json j = nlohmann::json::object();
  for (const Field& f : kFields) j[f.key] = settings.*f.member;
  j["body_points"] = settings.body_points;
  return j;
}

}  // namespace liondance
