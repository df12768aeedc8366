#pragma once
// The animator (SPEC §7–8): from a plan's configurations to timed poses of
// both dancers, the lion's head and its cloth body. Metres, seconds, radians
// unless a field says degrees; world space, z up.

#include <vector>

#include <nlohmann/json.hpp>

#include "liondance/animator/motion.h"
#include "liondance/base/settings_table.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"

namespace liondance {

/// The scene file's "animation" section, every field defaulted. Durations are
/// the shortest a phase takes; longer moves are slowed down so that no joint
/// moves faster than a dancer can (see the README).
struct AnimationSettings {
  double fps = 30.0;  ///< frames per second of the output, [1, 240]

  // Holds
  double hold_start = 0.5;  ///< s standing still on the start configuration
  double hold_end = 0.5;    ///< s standing still on the goal configuration

  // Walks (SPEC §4: two phases per walk)
  double walk_phase_duration = 0.6;  ///< s, shortest duration of one walk phase
  double walk_foot_speed = 1.6;      ///< m/s, average speed of a swinging foot; longer steps take longer
  double swing_clearance = 0.12;     ///< m between the sole and the highest pole top under a swinging foot
  double pelvis_bob = 0.03;          ///< m the pelvis dips mid-phase while a foot swings

  // Jumps
  double jump_crouch_duration = 0.35;    ///< s crouching before take-off
  double jump_push_duration = 0.12;      ///< s extending the legs into the take-off
  double jump_landing_duration = 0.25;   ///< s absorbing the landing down into a crouch
  double jump_recovery_duration = 0.35;  ///< s standing up from the landing crouch
  double jump_crouch_depth = 0.18;       ///< m the pelvis sinks in the crouches
  double jump_min_rise = 0.15;        ///< m, least rise of the pelvis apex above the higher take-off/landing
  double jump_rise_per_metre = 0.25;  ///< m of extra rise per metre jumped (0.25: a 45° launch)
  double gravity = 9.81;              ///< m/s², the flight is ballistic under it
  double tail_delay = 0.06;           ///< s the tail dancer leaves and lands after the head dancer
  double foot_tuck = 0.15;            ///< m the feet draw up towards the pelvis in flight

  // Turns (moves the plan labels "turn")
  double turn_duration = 1.6;  ///< s, shortest duration of a walk labelled turn (a jump turns in the air)
  double head_lead = 0.35;     ///< s the lion's head looks ahead of the hips: it leads into turns

  // Bodies
  /// m hip to knee; 0: automatic, half of what reaches every planted foot of
  /// the plan (at least R). thigh + shin must be ≥ R when both are given.
  double thigh_length = 0.0;
  double shin_length = 0.0;    ///< m knee to ankle; 0: automatic (see thigh_length)
  double ankle_height = 0.07;  ///< m the ankle of a planted foot sits above the pole-top centre

  // The lion and its head
  double lion_head_bob = 0.04;         ///< m the lion's head rises and dips with each step
  double lion_head_nod_deg = 18.0;     ///< degrees the lion's head nods down on a landing
  double lion_head_sway_deg = 4.0;     ///< degrees of the head dancer's slow working sway (roll and yaw)
  double lion_head_sway_period = 1.4;  ///< s of one sway
  double blink_interval = 3.2;         ///< s between the lion's blinks, on average (±35 %)
  double blink_duration = 0.2;         ///< s one blink takes
  int body_points = 9;                 ///< control points of the cloth body, ≥ 5
  double body_sag = 0.08;              ///< m the cloth sags between the dancers' backs, per metre of span
};

/// Reads and checks the scene's "animation" section (Scene::animation) with
/// the scene file's error conventions: unknown keys and out-of-range values
/// throw InputError naming Scene::file and the JSON pointer ("/animation/fps").
AnimationSettings parseAnimationSettings(const Scene& scene);

/// Every field with its value (resolved), for `liondance scene --resolved`;
/// parsing the result again gives the same settings.
nlohmann::json animationSettingsToJson(const AnimationSettings& settings);

/// The section's fields as the docs show them (name, unit, range, default,
/// meaning): `liondance scene --settings` and animator/README.md's table.
std::vector<SettingDoc> animationSettingsDocs();

/// Animates a found plan (Plan::status kFound, at least one configuration).
/// Deterministic: the same inputs give the same motion, bit for bit.
/// Throws InputError when the plan has no path or does not fit the scene.
Motion animate(const Scene& scene, const Plan& plan, const AnimationSettings& settings);

}  // namespace liondance
