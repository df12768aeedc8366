#pragma once
// Stage 2 of the animator: the plan turned into timed segments — a hold on
// the start, every move (two walk phases, or one jump), a hold on the goal —
// each of which says where every foot, pelvis and facing is at any time (the
// "drive" the poser builds the skeletons on). Every segment lasts a whole
// number of frames. Metres, seconds, radians; world space, z up.

#include <vector>

#include <glm/vec3.hpp>

#include "liondance/animator/animator.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"
#include "rig.h"

namespace liondance {

// Fractions of a walk phase at which a swinging foot lifts and lands: the
// pelvis starts shifting before the foot leaves and settles after it lands.
constexpr double kLiftAt = 0.12;
constexpr double kLandAt = 0.88;

/// Where one foot is and which pole bears it (kNoPole in the air).
struct FootDrive {
  glm::dvec3 ankle{0.0};
  double yaw = 0.0;  ///< rad, the toe's direction (0 faces +y, counter-clockwise)
  PoleIndex pole = kNoPole;
};

/// What the timeline says about one dancer at one time; the skeleton is posed from it.
struct DancerDrive {
  glm::dvec3 pelvis{0.0};
  double yaw = 0.0;     ///< rad, the hips' facing
  double crouch = 0.0;  ///< 0 standing, 1 deepest crouch: the torso leans with it
  FootDrive feet[2];    ///< left, right
};

/// A dancer standing at rest on a configuration: the pelvis of eq. 4.10.
struct Rest {
  glm::dvec3 pelvis{0.0};
  double yaw = 0.0;  ///< rad, the facing of the feet
};

/// One dancer's jump, in the dancer's own time from the start of its crouch.
struct DancerJump {
  bool jumps = false;  ///< whether this dancer moves a foot in the jump
  double delay = 0.0;  ///< s after the segment's start that the crouch begins
  glm::dvec3 crouch0{0.0}, takeoff{0.0}, landing{0.0}, crouch1{0.0};  ///< pelvis positions
  glm::dvec3 v_takeoff{0.0}, v_landing{0.0};                          ///< m/s, the pelvis's
  glm::dvec3 offset0[2]{}, offset1[2]{};  ///< ankle minus pelvis at take-off and landing [left, right]
};

enum class SegmentKind { kHold, kWalkPhase, kJump };

struct Segment {
  SegmentKind kind = SegmentKind::kHold;
  int move = -1;      ///< index into the plan's moves, -1 for holds
  int phase = 0;      ///< walk phase 1 or 2; 0 otherwise
  bool turn = false;  ///< the plan labels the move a turn
  int first_frame = 0;
  int frame_count = 0;    ///< 0 for a walk phase in which no foot changes pole
  double start = 0.0;     ///< s, first_frame / fps
  double duration = 0.0;  ///< s, frame_count / fps
  Configuration from{}, to{};
  Rest rest_from[2], rest_to[2];           ///< per dancer [head, tail]
  double foot_yaw_from[4] = {0, 0, 0, 0};  ///< rad, each foot's toe at the start (Foot order)
  double foot_yaw_to[4] = {0, 0, 0, 0};    ///< rad, each foot's toe at the end
  // walk phase: the swing of each foot that changes pole
  double swing_apex[4] = {0, 0, 0, 0};  ///< m, ankle z at the top of the arc
  // jump
  double flight = 0.0;  ///< s, shared by both dancers
  DancerJump jump[2];   ///< [head, tail]
};

struct Timeline {
  double fps = 30.0;
  std::vector<Segment> segments;  ///< in time order; they tile [0, duration()]
  int frame_count = 1;            ///< frames of the motion: every segment's, plus the final one
  /// The settings the timeline was built with; sampling a segment uses them.
  AnimationSettings settings;
  /// Per pole of the scene: where the ankle of a foot planted on it sits
  /// (the pole-top centre raised by settings.ankle_height).
  std::vector<glm::dvec3> planted_ankles;

  double duration() const { return (frame_count - 1) / fps; }
  /// The segment that frame `frame` lies in (the last one for the final frame).
  const Segment& segmentAtFrame(int frame) const;
  /// The segment that time `t` (s, clamped to the motion) lies in.
  const Segment& segmentAtTime(double t) const;
};

/// Builds the timeline. Of `rig` it uses only what does not depend on the
/// plan (hips and feet), so the rig's legs and tail arms may be fitted after.
/// Throws InputError when the plan has no path or does not fit the scene.
Timeline buildTimeline(const Rig& rig, const Scene& scene, const Plan& plan,
                       const AnimationSettings& settings);

/// Where dancer 0 (head) or 1 (tail) is at time `t` (s) within segment `seg`.
DancerDrive segmentDrive(const Timeline& timeline, const Segment& seg, int dancer, double t);
/// The same in whichever segment `t` lies.
inline DancerDrive driveAt(const Timeline& timeline, int dancer, double t) {
  return segmentDrive(timeline, timeline.segmentAtTime(t), dancer, t);
}
/// The same at frame `frame`, t = frame / fps.
inline DancerDrive driveAtFrame(const Timeline& timeline, int dancer, int frame) {
  return segmentDrive(timeline, timeline.segmentAtFrame(frame), dancer, frame / timeline.fps);
}

/// The "type" a segment's motion event names: "hold", "walk" or "jump".
const char* eventType(const Segment& seg);

}  // namespace liondance
