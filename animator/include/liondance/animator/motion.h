#pragma once
// Timed poses of both dancers and the lion: the animator's output and the
// renderer's input. File format "liondance-motion/1" (see the README).
// World space, metres, z up, seconds.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "liondance/base/format_version.h"
#include "liondance/planner/configuration.h"

namespace liondance {

/// The motion file format this program writes, and the newest it reads:
/// "liondance-motion/1" (format_version.h has the versioning rule).
constexpr FormatVersion kMotionFormat10{1, 0};
/// 1.1 adds "program" (what wrote it) and "overrides" (the scene's --set list).
constexpr FormatVersion kMotionFormat11{1, 1};
/// 1.2 adds the lion head's "jaw" and "eyelids" channels.
constexpr FormatVersion kMotionFormat12{1, 2};
/// 1.3 adds a routine's beat ("tempo_bpm", each event's "beat"), the events
/// of gestures and the green, and the green's channels. A motion without a
/// routine is still written as 1.2, byte for byte as before.
constexpr FormatVersion kMotionFormat13{1, 3};
constexpr FormatVersion kMotionFormat = kMotionFormat13;

/// Joints of one dancer, in the order of the file's "joints" list.
enum Joint : int {
  kPelvis,
  kSpine,
  kChest,
  kNeck,
  kHeadJoint,
  kLeftShoulder,
  kLeftElbow,
  kLeftHand,
  kRightShoulder,
  kRightElbow,
  kRightHand,
  kLeftHip,
  kLeftKnee,
  kLeftAnkle,
  kLeftToe,
  kRightHip,
  kRightKnee,
  kRightAnkle,
  kRightToe,
  kJointCount
};

/// Names as written in the file: "pelvis", "spine", ... "r_toe".
extern const std::array<const char*, kJointCount> kJointNames;

/// Bones as (parent, child) joint pairs: the skeleton's tree, rooted at the pelvis.
struct Bone {
  Joint parent;
  Joint child;
};
extern const std::array<Bone, kJointCount - 1> kBones;

struct DancerPose {
  std::array<glm::dvec3, kJointCount> joints{};
  PoleIndex contact_left = kNoPole;   ///< pole under the left foot, kNoPole in the air
  PoleIndex contact_right = kNoPole;  ///< pole under the right foot, kNoPole in the air
};

/// The lion's face: what LionHeadPose carries besides where the head is.
struct LionExpression {
  double jaw = 0.0;      ///< 0 shut .. 1 wide open
  double eyelids = 0.0;  ///< 0 open .. 1 shut
};

struct LionHeadPose {
  glm::dvec3 position{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  ///< written as [x, y, z, w]
  double jaw = 0.0;      ///< 0 shut .. 1 wide open (the hinged jaw); format 1.2, at rest (0) before
  double eyelids = 0.0;  ///< 0 open .. 1 shut; format 1.2, at rest (0) before
};

/// The green (採青) at one frame (1.3; only a routine with a green step has
/// it): a bunch of leaves with a red envelope, hung from a rod until the bite.
struct GreenPose {
  glm::dvec3 position{0.0};                 ///< centre of the bunch
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  ///< written as [x, y, z, w]
  double scale = 1.0;                       ///< 1 whole, shrinking while chewed; 0 eaten (not drawn)
  bool on_rod = true;                       ///< hanging from the rod (false once bitten off)
};

/// One leaf of the spat-out spray (1.3): flies, tumbles and stays on the floor.
struct LeafPose {
  glm::dvec3 position{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  ///< written as [x, y, z, w]
};

/// Where the green's rod stands (1.3): from `base` (on the floor beside the
/// pole) up to `tip`, from which the bunch hangs by a cord to its `hang` point.
struct GreenRod {
  PoleIndex pole = kNoPole;  ///< the pole the green hangs above
  glm::dvec3 base{0.0};
  glm::dvec3 tip{0.0};
  glm::dvec3 hang{0.0};  ///< where the bunch hangs before the bite: h m above the pole's plate
};

struct MotionFrame {
  double time = 0.0;  ///< seconds from the first frame
  DancerPose head;
  DancerPose tail;
  LionHeadPose lion_head;
  /// Control points of the cloth body, from the back of the lion's head over
  /// the tail dancer's back to the tail.
  std::vector<glm::dvec3> body;
  /// 1.3: the green while it exists (absent before the routine has one, and once eaten).
  std::optional<GreenPose> green;
  /// 1.3: the spat-out leaves, once spat (empty before).
  std::vector<LeafPose> leaves;
};

struct MotionEvent {
  int frame = 0;     ///< first frame of the event
  int move = 0;      ///< index into the plan's moves (-1 for holds)
  std::string type;  ///< "walk", "jump", "turn", "hold"; 1.3: "gesture", "green", "bite", "spit", ...
  int phase = 0;     ///< walk phase 1 or 2; 0 otherwise
  /// 1.3, a routine's motion only: the beat the event falls on (0 is the
  /// first beat, at time 0); -1 when the motion has no beat.
  int beat = -1;
  std::string name;  ///< 1.3: the gesture's name ("bow") for "gesture" events; "" otherwise
};

struct Motion {
  std::string scene;
  std::string program;                 ///< "liondance 0.2.0"; "" in a 1.0 file (written: this program)
  std::vector<std::string> overrides;  ///< the scene's --set overrides
  double fps = 30.0;
  /// 1.3: the routine's tempo, beats per minute; 0 for a motion without a routine.
  double tempo_bpm = 0.0;
  std::vector<MotionEvent> events;
  /// 1.3: the green's rod, for a routine with a green step.
  std::optional<GreenRod> green_rod;
  std::vector<MotionFrame> frames;
};

}  // namespace liondance
