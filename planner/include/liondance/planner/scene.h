#pragma once
// The scene: poles, the dancers' limits, the moves allowed, start and goal
// (SPEC §1–4). Loaded once from a JSON file (see scenes/scene.schema.json and
// the README), validated once, then read-only.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "liondance/base/settings_table.h"
#include "liondance/planner/configuration.h"
#include "liondance/planner/routine.h"
#include "liondance/planner/search_kind.h"

namespace liondance {

/// One plum-blossom pole. Metres, world space, z up.
struct Pole {
  double x = 0.0;        ///< base centre x
  double y = 0.0;        ///< base centre y
  double height = 1.2;   ///< top plate at z = height; > 0
  double radius = 0.15;  ///< top plate radius; > 0
};

/// The two dancers' body limits and proportions (SPEC §2–3). Both dancers
/// share them; the animator builds both skeletons from the proportions, so
/// the reach the planner checks (rule 5) is the reach the animation has.
/// Lengths are metres; the proportions' defaults are for R = 0.95 m and
/// scale with leg_length when a scene is parsed (scaledDefaults).
struct DancerLimits {
  double leg_length = 0.95;            ///< R of eq. 4.10: pelvis to foot standing naturally
  double foot_spacing_min = 0.3;       ///< d_l, rule 3
  double foot_spacing_max = 1.0;       ///< d_u, rule 3; must be < 2R
  double natural_foot_spacing = 0.5;   ///< s_nat of f1
  double max_height_difference = 0.6;  ///< h, rule 4
  double body_distance_min = 0.6;      ///< r_l, rule 5 (pelvis to pelvis)
  /// r_u, rule 5's coarse bound: at most largestReach(*this), which is its
  /// default when a scene is parsed (1.2282 m, rounded down, for these defaults).
  double body_distance_max = 1.2282;
  double natural_body_distance = 1.0;  ///< b_nat of f1

  // Proportions (rule 5: the tail dancer's hands on the head dancer's waist).
  double arm_length = 0.67;       ///< shoulder to palm, the arm straight
  double shoulder_height = 0.48;  ///< pelvis to the line between the shoulders, along the torso
  double shoulder_width = 0.36;   ///< between the two shoulders
  /// Degrees forward of vertical: the most the tail dancer bends (hinging at
  /// the hips, back straight) to reach the grips; in [0, 180].
  double tail_max_lean_deg = 90.0;
  double waist_grip_width = 0.24;    ///< between the two grips on the head dancer's waist (his hip joints)
  double waist_grip_height = 0.10;   ///< the grips above the head dancer's pelvis
  double waist_grip_behind = 0.072;  ///< the grips behind the head dancer's pelvis, along his facing
  /// Degrees, (0, 90]: the most the head's and the tail's facings may differ
  /// (beyond the chapter: rule 2c alone allows up to 90°).
  double max_facing_difference_deg = 45.0;

  /// These limits' proportion defaults for `leg_length` (the reference ones
  /// times leg_length / 0.95) and body_distance_max their largestReach().
  static DancerLimits scaledDefaults(double leg_length);
};

enum class PotentialMetric { kDistance, kHops };

/// When jumps are offered to the search (SPEC §4: "a jump is taken when no
/// walk can cross a gap, or when it scores better than the walks").
enum class JumpPolicy {
  kScored,      ///< jumps compete with walks on cost (the chapter's search, default)
  kWhenNeeded,  ///< jumps only from configurations that have no legal walk
};

/// Which moves exist and how far a foot reaches (SPEC §4).
struct MoveLimits {
  double step_reach = 0.9;           ///< horizontal distance of a step neighbour
  double jump_reach = 2.0;           ///< horizontal distance of a jump neighbour; > step_reach
  bool jumps = true;                 ///< whether jumps are planned (and jump links spread potentials)
  double turn_threshold_deg = 45.0;  ///< head facing change above which a move is a turn
  JumpPolicy jump_policy = JumpPolicy::kScored;
};

/// Search settings (SPEC §5–6).
struct PlannerSettings {
  std::array<double, 4> weights{1.0, 1.0, 1.0, 4.0};  ///< a_1..a_4 of eq. 4.9
  /// scale_1..scale_4 of eq. 4.9; 0 means automatic (see CostModel).
  std::array<double, 4> scales{0.0, 0.0, 0.0, 0.0};
  std::uint64_t max_expansions = 2'000'000;  ///< gave up after this many expansions
  PotentialMetric potential = PotentialMetric::kDistance;
  SearchKind search = SearchKind::kBestFirst;
  /// fewest_moves only: the first inflation of the heuristic (anytime, in the
  /// manner of ARA*); 1 is plain A*. Each solution found with ε has at most
  /// ε × the fewest moves.
  double epsilon = 1.0;
  /// fewest_moves only: how much ε falls after each solution, down to 1.
  double epsilon_step = 0.5;
};

struct Scene {
  std::string name = "scene";
  std::string file;  ///< path it was loaded from ("" when built in code)
  /// The --set overrides applied to the file, in order ("/moves/jumps=false");
  /// plans and motions record them.
  std::vector<std::string> overrides;
  std::vector<Pole> poles;
  DancerLimits dancer;
  MoveLimits moves;
  PlannerSettings planner;
  Configuration start{};
  /// The goal of a scene without a routine. With a routine `goal` is optional
  /// in the file; when absent here it is the start (the routine's travels
  /// say where the lion goes).
  Configuration goal{};
  /// The performance (README "The routine"); absent: one travel start → goal.
  std::optional<Routine> routine;
  /// Sections owned by later stages, kept raw (always JSON objects) and
  /// parsed by those stages with the same error conventions.
  nlohmann::json animation = nlohmann::json::object();
  nlohmann::json render = nlohmann::json::object();
};

constexpr std::size_t kMaxPoles = 100'000;

/// Reads a configuration [HL, HR, TL, TR] at `pointer`: four integer pole
/// indices below `pole_count`. Throws InputError naming the element.
Configuration configurationFromJson(const nlohmann::json& value, const std::string& file,
                                    const std::string& pointer, std::size_t pole_count);

/// Parses and validates a scene document. Throws InputError naming `file`.
Scene parseScene(const nlohmann::json& document, const std::string& file);
/// Reads, parses and validates a scene file. Throws InputError.
Scene loadScene(const std::string& path);

/// The fields of the scene's section `section` ("dancer", "moves",
/// "planner"; none for another) as the docs show them: `liondance scene
/// --settings` and the README's table. One table per section drives these,
/// parseScene and sceneToJson.
std::vector<SettingDoc> sceneSettingsDocs(const std::string& section);

/// One command-line override of a scene field: `--set /json/pointer=value`.
struct SceneOverride {
  std::string pointer;   ///< RFC 6901, into the scene document as written
  nlohmann::json value;  ///< the text after "=" parsed as JSON, or else the bare string
  /// "pointer=value" with the value as compact JSON: what plans record.
  std::string text() const;
};
/// Parses "POINTER=VALUE"; InputError naming the setting `setting` (the
/// command line maps "overrides" to --set) when it is not one.
SceneOverride parseSceneOverride(const std::string& text, const std::string& setting = "overrides");
/// The document as `liondance scene --resolved` writes it, for a document as
/// written (null when it cannot be resolved): where overrides find the
/// defaults of what a file leaves out.
using SceneResolver = std::function<nlohmann::json(const nlohmann::json& document)>;
/// Sets each override's field in `document`. Where the path passes through
/// a field the document leaves out (or null), that field is filled with its
/// default first: an array with its resolved value (so `/planner/weights/3`
/// works on a scene that writes no weights), an object as an empty one (its
/// fields stay defaulted, so defaults that follow other fields still do);
/// `resolved` (called at most once an override, and only then) gives the
/// defaults, none without it. Nothing else changes (generators stay
/// generators). InputError naming `setting` and the override when its path
/// cannot exist (through a number or a string, past an array's end).
void applySceneOverrides(nlohmann::json& document, const std::vector<SceneOverride>& overrides,
                         const std::string& setting = "overrides", const SceneResolver& resolved = nullptr);
/// Parses `document` with `overrides` applied, checked exactly like the file;
/// the scene records the overrides. The defaults that overrides fill in come
/// from `resolved` (default: the planner's sections, sceneToJson; the command
/// line adds the animation and render sections).
Scene parseScene(nlohmann::json document, const std::string& file,
                 const std::vector<SceneOverride>& overrides, const SceneResolver& resolved = nullptr);
/// The resolver of `file`'s documents by the planner's own sections
/// (sceneToJson of the parsed document); null where it does not parse.
SceneResolver plannerSceneResolver(const std::string& file);
/// The scene with generators expanded and every default filled in; parsing
/// it again gives the same scene.
nlohmann::json sceneToJson(const Scene& scene);

}  // namespace liondance
