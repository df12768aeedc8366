#pragma once
// Stage 2 of the animator: the plan turned into timed segments — a hold on
// the start, every move (two walk phases, or one jump), a hold on the goal —
// each of which says where every foot, pelvis and facing is at any time (the
// "drive" the poser builds the skeletons on). Every segment lasts a whole
// number of frames. Metres, seconds, radians; world space, z up.

#include <algorithm>
#include <cmath>
#include <optional>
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

enum class SegmentKind { kHold, kWalkPhase, kJump, kGesture };

/// What a gesture segment plays in place: a routine's gestures and the acts
/// of the green (its rise to the bunch, the pull down, the chewing, the spit).
enum class Act { kNone, kBow, kShake, kLook, kLick, kSleep, kWake, kRise, kGreenRise, kPull, kChew, kSpit };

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
  /// s of the crouch before the push (AnimationSettings::jump_crouch_duration;
  /// a routine stretches it so that the take-off falls on a beat).
  double crouch_duration = 0.0;
  /// s each dancer [head, tail] stands up after the landing
  /// (jump_recovery_duration; a routine stretches it to the next beat).
  double recovery_duration[2] = {0, 0};

  // gesture (kGesture)
  Act act = Act::kNone;
  int times = 1;             ///< bows in a bow; 1 when a wake follows a sleep (the eyes start shut)
  double side = 1.0;         ///< look: +1 to the lion's left, -1 to its right
  double rise = 0.0;         ///< m the head dancer's pelvis rises at the top of a rise
  double slack[2] = {0, 0};  ///< m a dancer's pelvis can rise with both feet planted (knees straight)
  double tail_push = 0.0;    ///< m the tail dancer's pelvis rises at the top of a rise

  // routine (Timeline::beat > 0)
  int beat = -1;  ///< the beat the segment starts on
  int step = -1;  ///< the routine step it belongs to (-1: the holds at the start and the end)
};

/// The green (採青) of a routine's first green step, and the times of its life.
struct TimelineGreen {
  GreenRod rod;
  double rise_start = 0.0;  ///< s: the lion rises to the bunch
  double bite = 0.0;        ///< s: the jaw shuts on it; it leaves the rod
  double chew_start = 0.0;  ///< s: it starts to shrink
  double chew_end = 0.0;    ///< s: eaten (gone)
  double spit = 0.0;        ///< s: the leaves leave the mouth
  int rise_segment = -1;    ///< index of the green's rise segment
};

/// A routine's event (Timeline::events), on its beat.
struct TimelineEvent {
  int beat = 0;
  double time = 0.0;  ///< s, the exact beat time (beat × 60 / tempo)
  int move = -1;
  const char* type = "hold";
  int phase = 0;
  const char* name = "";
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
  /// The scene's poles (the spat leaves come down on them or on the floor).
  std::vector<Pole> poles;
  /// A routine's beat: s per beat (60 / tempo_bpm); 0 without a routine.
  double beat = 0.0;
  double tempo_bpm = 0.0;
  /// A routine's events in time order, each on its beat (empty without a routine).
  std::vector<TimelineEvent> events;
  /// The green of the routine's first green step, if it has one.
  std::optional<TimelineGreen> green;

  double duration() const { return (frame_count - 1) / fps; }
  /// The segment that frame `frame` lies in (the last one for the final frame).
  const Segment& segmentAtFrame(int frame) const;
  /// The segment that time `t` (s, clamped to the motion) lies in.
  const Segment& segmentAtTime(double t) const;
};

/// Where time `t` falls in a gesture segment, as the head's and the face's
/// curves read it: `tau` s into it (clamped to it), `u` its share (0..1),
/// `beat` s per beat (the routine's, else 0.5 s) and `beats` its length in them.
struct GestureClock {
  double tau, u, beat, beats;
};
inline GestureClock gestureClock(const Timeline& timeline, const Segment& seg, double t) {
  const double tau = std::clamp(t - seg.start, 0.0, seg.duration);
  const double beat = timeline.beat > 0 ? timeline.beat : 0.5;
  return {tau, tau / seg.duration, beat, seg.duration / beat};
}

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

/// The frame nearest to time `t` (s).
inline int nearestFrame(const Timeline& timeline, double t) {
  return static_cast<int>(std::lround(t * timeline.fps));
}

/// The "type" a segment's motion event names: "hold", "walk" or "jump".
const char* eventType(const Segment& seg);

}  // namespace liondance
