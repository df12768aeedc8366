#include <string>

#include "liondance/animator/animator.h"
#include "liondance/base/format.h"
#include "liondance/base/json.h"
#include "liondance/base/settings_table.h"

namespace liondance {

namespace {

using A = AnimationSettings;

const SettingsTable<AnimationSettings> kAnimationTable{
    "animation",
    Wording::kWithValue,
    {
        number<&A::fps>("fps", "frames/s", inRange(1.0, 240.0), "frames per second of the output"),
        number<&A::hold_start>("hold_start", "s", inRange(0.0, 600.0),
                               "standing still on the start configuration"),
        number<&A::hold_end>("hold_end", "s", inRange(0.0, 600.0),
                             "standing still on the goal configuration"),
        number<&A::walk_phase_duration>("walk_phase_duration", "s", inRange(0.05, 60.0),
                                        "the shortest duration of one walk phase"),
        number<&A::walk_foot_speed>("walk_foot_speed", "m/s", inRange(0.1, 4.0),
                                    "average speed of a swinging foot: a longer step gets a longer phase, "
                                    "`max(walk_phase_duration, step / (0.76 · walk_foot_speed))`"),
        number<&A::swing_clearance>("swing_clearance", "m", inRange(0.0, 1.0),
                                    "between the sole and the highest pole top under a swinging foot"),
        number<&A::pelvis_bob>("pelvis_bob", "m", inRange(0.0, 0.2),
                               "the pelvis dips mid-phase while a foot swings"),
        number<&A::jump_crouch_duration>("jump_crouch_duration", "s", inRange(0.05, 10.0),
                                         "crouching before take-off"),
        number<&A::jump_push_duration>("jump_push_duration", "s", inRange(0.05, 2.0),
                                       "extending the legs into the take-off"),
        number<&A::jump_landing_duration>("jump_landing_duration", "s", inRange(0.05, 10.0),
                                          "absorbing the landing down into a crouch"),
        number<&A::jump_recovery_duration>("jump_recovery_duration", "s", inRange(0.05, 10.0),
                                           "standing up from the landing crouch"),
        number<&A::jump_crouch_depth>("jump_crouch_depth", "m", inRange(0.0, 0.4),
                                      "the pelvis sinks in both crouches"),
        number<&A::jump_min_rise>(
            "jump_min_rise", "m", inRange(0.02, 2.0),
            "the least rise of the pelvis apex above the higher of take-off and landing"),
        number<&A::jump_rise_per_metre>(
            "jump_rise_per_metre", "m/m", inRange(0.0, 2.0),
            "rise per metre jumped (0.25 is a 45° launch, the slowest flight for a distance)"),
        number<&A::gravity>("gravity", "m/s²", inRange(0.1, 100.0), "the flight is ballistic under it"),
        number<&A::tail_delay>("tail_delay", "s", inRange(0.0, 0.5),
                               "the tail dancer leaves (and lands) after the head dancer"),
        number<&A::foot_tuck>("foot_tuck", "m", inRange(0.0, 0.4),
                              "the feet draw up towards the pelvis in flight"),
        number<&A::turn_duration>("turn_duration", "s", inRange(0.0, 60.0),
                                  "the shortest duration of a walk the plan labels `turn`"),
        number<&A::head_lead>(
            "head_lead", "s", inRange(0.0, 5.0),
            "the lion's head looks ahead in time of the head dancer's hips: it leads into every turn"),
        number<&A::thigh_length>("thigh_length", "m", inRange(0.0, 10.0),
                                 "hip to knee; 0 is automatic (below)"),
        number<&A::shin_length>("shin_length", "m", inRange(0.0, 10.0),
                                "knee to ankle; 0 is automatic. When both are given, `thigh_length + "
                                "shin_length ≥ leg_length` (R)"),
        number<&A::ankle_height>("ankle_height", "m", inRange(0.0, 0.3),
                                 "the ankle of a planted foot sits above the pole-top centre"),
        number<&A::lion_head_bob>("lion_head_bob", "m", inRange(0.0, 0.3),
                                  "the lion's head rises and dips with each of the head dancer's steps"),
        number<&A::lion_head_nod_deg>("lion_head_nod_deg", "degrees", inRange(0.0, 60.0),
                                      "the lion's head nods down after a landing"),
        number<&A::lion_head_sway_deg>(
            "lion_head_sway_deg", "degrees", inRange(0.0, 30.0),
            "the head dancer's slow working sway of the lion's head (roll, and half as much yaw)"),
        number<&A::lion_head_sway_period>("lion_head_sway_period", "s", inRange(0.1, 1e6), "one sway"),
        number<&A::blink_interval>("blink_interval", "s", inRange(0.5, 600.0),
                                   "between the lion's blinks, on average (±35 %, a seeded pattern)"),
        number<&A::blink_duration>("blink_duration", "s", inRange(0.05, 1.0), "one blink takes"),
        number<&A::body_sag>("body_sag", "m/m", inRange(0.0, 1.0),
                             "the cloth sags between its anchors, per metre of span"),
        integer<&A::body_points>("body_points", "", inRange(5, 64), "control points of the cloth body"),
    }};

std::string metres(double v) { return formatSignificant(v, 4) + " m"; }

}  // namespace

std::vector<SettingDoc> animationSettingsDocs() { return describeSettings(kAnimationTable); }

AnimationSettings parseAnimationSettings(const Scene& scene) {
  ObjectReader reader(scene.animation, scene.file, "/animation");
  AnimationSettings s;
  readSettings(kAnimationTable, reader, s);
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
  settingsToJson(kAnimationTable, settings, j);
  return j;
}

}  // namespace liondance
