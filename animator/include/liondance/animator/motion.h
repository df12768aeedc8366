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
constexpr FormatVersion kMotionFormat{1, 2};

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

struct MotionFrame {
  double time = 0.0;  ///< seconds from the first frame
  DancerPose head;
  DancerPose tail;
  LionHeadPose lion_head;
  /// Control points of the cloth body, from the back of the lion's head over
  /// the tail dancer's back to the tail.
  std::vector<glm::dvec3> body;
};

struct MotionEvent {
  int frame = 0;     ///< first frame of the event
  int move = 0;      ///< index into the plan's moves (-1 for holds)
  std::string type;  ///< "walk", "jump", "turn", "hold"
  int phase = 0;     ///< walk phase 1 or 2; 0 otherwise
};

struct Motion {
  std::string scene;
  std::string program;                 ///< "liondance 0.2.0"; "" in a 1.0 file (written: this program)
  std::vector<std::string> overrides;  ///< the scene's --set overrides
  double fps = 30.0;
  std::vector<MotionEvent> events;
  std::vector<MotionFrame> frames;
};

}  // namespace liondance
