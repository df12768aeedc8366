// From a plan to timed poses (SPEC §7–8). The motion is built in two passes:
// first a timeline of segments (holds, walk phases, jumps), each of which can
// say where every foot, pelvis and facing is at any time; then every frame is
// sampled from it and the skeletons, the lion's head and the cloth body are
// posed on top (two-bone IK for legs and arms).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "liondance/animator/animator.h"
#include "liondance/animator/skeleton.h"
#include "liondance/animator/two_bone_ik.h"
#include "liondance/planner/geometry.h"
#include "liondance/base/input_error.h"

namespace liondance {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
const glm::dvec3 kUp{0.0, 0.0, 1.0};

// --- small curve helpers -----------------------------------------------------

double clamp01(double s) { return std::clamp(s, 0.0, 1.0); }
/// 3s² − 2s³: C1, zero slope at both ends.
double smoothstep(double s) {
  s = clamp01(s);
  return s * s * (3.0 - 2.0 * s);
}
/// Cubic Hermite curve from p0 (velocity v0) to p1 (velocity v1) over `duration` seconds, at fraction s.
glm::dvec3 hermite(const glm::dvec3& p0, const glm::dvec3& v0, const glm::dvec3& p1, const glm::dvec3& v1,
                   double duration, double s) {
  s = clamp01(s);
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * duration * v0 + (-2 * s3 + 3 * s2) * p1 +
         (s3 - s2) * duration * v1;
}
/// Wraps an angle to (−π, π].
double wrapAngle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}
double lerpAngle(double a, double b, double s) { return a + wrapAngle(b - a) * s; }

/// Yaw of a facing: 0 faces +y, counter-clockwise positive seen from above.
double yawOf(const glm::dvec2& facing) { return std::atan2(-facing.x, facing.y); }
glm::dvec3 forwardOf(double yaw) { return {-std::sin(yaw), std::cos(yaw), 0.0}; }
glm::dvec3 rightOf(double yaw) { return {std::cos(yaw), std::sin(yaw), 0.0}; }
double horizontalDistance(const glm::dvec3& a, const glm::dvec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// --- the timeline ------------------------------------------------------------

/// Where one foot is and which pole bears it (kNoPole in the air).
struct FootDrive {
  glm::dvec3 ankle{0.0};
  double yaw = 0.0;  ///< the toe's direction
  PoleIndex pole = kNoPole;
};

/// What the timeline says about one dancer at one time; the skeleton is posed from it.
struct DancerDrive {
  glm::dvec3 pelvis{0.0};
  double yaw = 0.0;     ///< the hips' facing
  double crouch = 0.0;  ///< 0 standing, 1 deepest crouch: the torso leans with it
  FootDrive feet[2];    ///< left, right
};

struct Rest {
  glm::dvec3 pelvis;
  double yaw;
};

/// One dancer's jump, in the dancer's own time from the start of its crouch.
struct DancerJump {
  bool jumps = false;
  double delay = 0.0;  ///< s after the segment's start that the crouch begins
  glm::dvec3 crouch0, takeoff, landing, crouch1;
  glm::dvec3 v_takeoff, v_landing;
  glm::dvec3 offset0[2], offset1[2];  ///< ankle minus pelvis at take-off and landing
};

enum class SegmentKind { kHold, kWalkPhase, kJump };

struct Segment {
  SegmentKind kind = SegmentKind::kHold;
  int move = -1;
  int phase = 0;
  bool turn = false;
  int first_frame = 0;
  int frame_count = 0;
  double start = 0.0;     ///< s
  double duration = 0.0;  ///< s, frame_count / fps
  Configuration from{}, to{};
  Rest rest_from[2], rest_to[2];  ///< per dancer
  double foot_yaw_from[4], foot_yaw_to[4];
  // walk phase: the swing of each foot that changes pole
  double swing_apex[4] = {0, 0, 0, 0};  ///< ankle z at the top of the arc
  // jump
  double flight = 0.0;  ///< s, shared by both dancers
  DancerJump jump[2];
};

// Fractions of a walk phase at which a swinging foot lifts and lands: the
// pelvis starts shifting before the foot leaves and settles after it lands.
constexpr double kLiftAt = 0.12;
constexpr double kLandAt = 0.88;

class Timeline {
 public:
  Timeline(const Scene& scene, const Plan& plan, const AnimationSettings& settings)
      : scene_(scene), settings_(settings), fps_(settings.fps) {
    build(plan);
  }

  const std::vector<Segment>& segments() const { return segments_; }
  int frameCount() const { return frame_count_; }
  double duration() const { return (frame_count_ - 1) / fps_; }

  /// The segment that frame `frame` lies in (the last one for the final frame).
  const Segment& segmentAtFrame(int frame) const {
    const Segment* found = &segments_.front();
    for (auto it = std::upper_bound(segments_.begin(), segments_.end(), frame,
                                    [](int f, const Segment&s) { return f < s.first_frame; });
         it != segments_.begin();) {
      --it;
      if (it->frame_count > 0 || it == segments_.begin()) {
        found = &*it;
        break;
      }
    }
    return *found;
  }

  const Segment& segmentAtTime(double t) const {
    const int frame = static_cast<int>(std::floor(std::clamp(t, 0.0, duration()) * fps_ + 1e-9));
    return segmentAtFrame(std::min(frame, frame_count_ - 1));
  }

  DancerDrive drive(const Segment& seg, int dancer, double t) const {
    const double tau = std::clamp(t - seg.start, 0.0, seg.duration);
    switch (seg.kind) {
      case SegmentKind::kHold:
        return restDrive(dancer, seg.from, seg.rest_from[dancer], seg.foot_yaw_from);
      case SegmentKind::kWalkPhase:
        return walkDrive(seg, dancer, seg.duration > 0 ? tau / seg.duration : 1.0);
      case SegmentKind::kJump:
        return jumpDrive(seg, dancer, tau);
    }
    return {};
  }

  DancerDrive driveAt(int dancer, double t) const { return drive(segmentAtTime(t), dancer, t); }

  /// m: the longest hip-to-ankle distance of any planted foot over all frames,
  /// which the legs must reach.
  double plantedReach() const {
    double longest = 0.0;
    for (int i = 0; i < frame_count_; ++i) {
      const Segment& seg = segmentAtFrame(i);
      for (int dancer = 0; dancer < 2; ++dancer) {
        const DancerDrive d = drive(seg, dancer, i / fps_);
        for (int side = 0; side < 2; ++side) {
          if (d.feet[side].pole == kNoPole) continue;
          const glm::dvec3 hip =
              d.pelvis + rightOf(d.yaw) * ((side == 0 ? -1.0 : 1.0) * dims_.hip_half_width);
          longest = std::max(longest, glm::length(d.feet[side].ankle - hip));
        }
      }
    }
    return longest;
  }

  glm::dvec3 ankleOn(PoleIndex pole) const {
    const Pole& p = scene_.poles[static_cast<std::size_t>(pole)];
    return {p.x, p.y, p.height + settings_.ankle_height};
  }

 private:
  static int footOf(int dancer, int side) { return dancer * 2 + side; }

  Rest restOf(const Configuration& q, int dancer) const {
    const DancerStance s = stanceOf(scene_, q[footOf(dancer, 0)], q[footOf(dancer, 1)]);
    return {s.pelvis, yawOf(s.facing)};
  }

  DancerDrive restDrive(int dancer, const Configuration& q, const Rest& rest, const double* foot_yaw) const {
    DancerDrive d;
    d.pelvis = rest.pelvis;
    d.yaw = rest.yaw;
    for (int side = 0; side < 2; ++side) {
      const PoleIndex pole = q[footOf(dancer, side)];
      d.feet[side] = {ankleOn(pole), foot_yaw[footOf(dancer, side)], pole};
    }
    return d;
  }

  // The arc's shape: up fast, over, down onto the pole (0 at both ends, 1 mid-way).
  static double swingLift(double u) { return std::sin(kPi * clamp01(u)); }

  FootDrive swingFoot(const Segment& seg, int foot, double u) const {
    const glm::dvec3 a = ankleOn(seg.from[foot]);
    const glm::dvec3 b = ankleOn(seg.to[foot]);
    const double h = smoothstep(u);
    glm::dvec3 p = a + (b - a) * h;
    p.z += (seg.swing_apex[foot] - p.z) * swingLift(u);
    return {p, lerpAngle(seg.foot_yaw_from[foot], seg.foot_yaw_to[foot], h), kNoPole};
  }

  DancerDrive walkDrive(const Segment& seg, int dancer, double s) const {
    DancerDrive d;
    const Rest& r0 = seg.rest_from[dancer];
    const Rest& r1 = seg.rest_to[dancer];
    const double h = smoothstep(s);
    d.pelvis = r0.pelvis + (r1.pelvis - r0.pelvis) * h;
    d.yaw = lerpAngle(r0.yaw, r1.yaw, h);
    bool swings = false;
    for (int side = 0; side < 2; ++side) {
      const int foot = footOf(dancer, side);
      if (seg.from[foot] == seg.to[foot]) {
        d.feet[side] = {ankleOn(seg.from[foot]), seg.foot_yaw_from[foot], seg.from[foot]};
        continue;
      }
      swings = true;
      if (s <= kLiftAt)
        d.feet[side] = {ankleOn(seg.from[foot]), seg.foot_yaw_from[foot], seg.from[foot]};
      else if (s >= kLandAt)
        d.feet[side] = {ankleOn(seg.to[foot]), seg.foot_yaw_to[foot], seg.to[foot]};
      else
        d.feet[side] = swingFoot(seg, foot, (s - kLiftAt) / (kLandAt - kLiftAt));
    }
    // The pelvis dips while a foot swings: zero, with zero slope, at both ends.
    if (swings) d.pelvis.z -= settings_.pelvis_bob * std::pow(std::sin(kPi * s), 2);
    return d;
  }

  double jumpTotal(const Segment& seg) const {
    const AnimationSettings& a = settings_;
    return a.jump_crouch_duration + a.jump_push_duration + seg.flight + a.jump_landing_duration +
           a.jump_recovery_duration;
  }

  DancerDrive jumpDrive(const Segment& seg, int dancer, double tau) const {
    const DancerJump& j = seg.jump[dancer];
    if (!j.jumps) return restDrive(dancer, seg.from, seg.rest_from[dancer], seg.foot_yaw_from);
    const AnimationSettings& a = settings_;
    const Rest& r0 = seg.rest_from[dancer];
    const Rest& r1 = seg.rest_to[dancer];
    double t = tau - j.delay;
    DancerDrive d = restDrive(dancer, seg.from, r0, seg.foot_yaw_from);
    const glm::dvec3 zero(0.0);
    if (t <= 0) return d;
    if (t < a.jump_crouch_duration) {
      const double s = smoothstep(t / a.jump_crouch_duration);
      d.pelvis = r0.pelvis + (j.crouch0 - r0.pelvis) * s;
      d.crouch = s;
      return d;
    }
    t -= a.jump_crouch_duration;
    if (t < a.jump_push_duration) {
      const double s = t / a.jump_push_duration;
      d.pelvis = hermite(j.crouch0, zero, j.takeoff, j.v_takeoff, a.jump_push_duration, s);
      d.crouch = 1.0 - smoothstep(s);
      return d;
    }
    t -= a.jump_push_duration;
    if (t < seg.flight) {
      // Ballistic: the pelvis follows a parabola under gravity alone.
      const double s = t / seg.flight;
      const double h = smoothstep(s);
      d.pelvis = j.takeoff + j.v_takeoff * t - glm::dvec3(0, 0, 0.5 * a.gravity * t * t);
      d.yaw = lerpAngle(r0.yaw, r1.yaw, h);
      for (int side = 0; side < 2; ++side) {
        const int foot = footOf(dancer, side);
        glm::dvec3 offset = j.offset0[side] + (j.offset1[side] - j.offset0[side]) * h;
        offset.z += a.foot_tuck * std::sin(kPi * s);
        d.feet[side] = {d.pelvis + offset, lerpAngle(seg.foot_yaw_from[foot], seg.foot_yaw_to[foot], h),
                        kNoPole};
      }
      return d;
    }
    t -= seg.flight;
    d = restDrive(dancer, seg.to, r1, seg.foot_yaw_to);
    if (t < a.jump_landing_duration) {
      const double s = t / a.jump_landing_duration;
      d.pelvis = hermite(j.landing, j.v_landing, j.crouch1, zero, a.jump_landing_duration, s);
      d.crouch = smoothstep(s);
      return d;
    }
    t -= a.jump_landing_duration;
    if (t < a.jump_recovery_duration) {
      const double s = smoothstep(t / a.jump_recovery_duration);
      d.pelvis = j.crouch1 + (r1.pelvis - j.crouch1) * s;
      d.crouch = 1.0 - s;
    }
    return d;
  }

  // --- building --------------------------------------------------------------

  int framesFor(double seconds) const { return static_cast<int>(std::ceil(seconds * fps_ - 1e-6)); }

  void push(Segment seg, double seconds) {
    seg.first_frame = next_frame_;
    seg.frame_count = std::max(0, framesFor(seconds));
    seg.start = seg.first_frame / fps_;
    seg.duration = seg.frame_count / fps_;
    for (int dancer = 0; dancer < 2; ++dancer) {
      seg.rest_from[dancer] = restOf(seg.from, dancer);
      seg.rest_to[dancer] = restOf(seg.to, dancer);
    }
    next_frame_ += seg.frame_count;
    segments_.push_back(seg);
  }

  /// Poles that a foot moving from `a` to `b` (world xy) may pass over.
  std::vector<const Pole*> polesNear(const glm::dvec3& a, const glm::dvec3& b, double margin) const {
    std::vector<const Pole*> near;
    const glm::dvec2 a2(a), b2(b), ab = b2 - a2;
    const double len2 = glm::dot(ab, ab);
    for (const Pole& p : scene_.poles) {
      const glm::dvec2 c(p.x, p.y);
      const double s = len2 > 0 ? std::clamp(glm::dot(c - a2, ab) / len2, 0.0, 1.0) : 0.0;
      if (glm::length(c - (a2 + ab * s)) <= p.radius + margin) near.push_back(&p);
    }
    return near;
  }

  /// How far a point of the foot is below the top of a pole it is over (0 when clear).
  static double deficit(const glm::dvec3& point, const std::vector<const Pole*>& poles, double margin) {
    double worst = 0.0;
    for (const Pole* p : poles)
      if (std::hypot(point.x - p->x, point.y - p->y) <= p->radius + margin)
        worst = std::max(worst, p->height + margin - point.z);
    return worst;
  }

  std::array<glm::dvec3, 2> footPoints(const FootDrive& f) const {
    return {f.ankle, f.ankle + forwardOf(f.yaw) * dims_.toe_forward - kUp * dims_.toe_drop};
  }

  void planSwing(Segment& seg, int foot) const {
    const glm::dvec3 a = ankleOn(seg.from[foot]);
    const glm::dvec3 b = ankleOn(seg.to[foot]);
    const double margin = dims_.toe_forward + 0.02;
    const auto poles = polesNear(a, b, margin);
    double top = std::max(a.z, b.z) - settings_.ankle_height;
    for (const Pole* p : poles) top = std::max(top, p->height);
    seg.swing_apex[foot] = top + settings_.swing_clearance + settings_.ankle_height;
    // The arc clears every pole top by the clearance at its apex; make sure
    // its flanks do not dip into a pole either, raising it where they would.
    for (int round = 0; round < 16; ++round) {
      double worst = 0.0;
      for (int i = 1; i < 64; ++i) {
        const double u = i / 64.0;
        for (const glm::dvec3& p : footPoints(swingFoot(seg, foot, u)))
          worst = std::max(worst, deficit(p, poles, 0.01) / std::max(swingLift(u), 0.05));
      }
      if (worst <= 0.0) break;
      seg.swing_apex[foot] += worst + 0.005;
    }
  }

  void addWalk(const Plan& plan, std::size_t k) {
    const Move& move = plan.moves[k];
    const Configuration& q0 = plan.configurations[k];
    const Configuration& q2 = plan.configurations[k + 1];
    const Configuration q1 = move.via;
    const Configuration* ends[3] = {&q0, &q1, &q2};
    double seconds[2];
    for (int phase = 0; phase < 2; ++phase) {
      double longest = 0.0;
      for (int foot = 0; foot < 4; ++foot)
        if ((*ends[phase])[foot] != (*ends[phase + 1])[foot])
          longest = std::max(longest,
                             glm::length(ankleOn((*ends[phase + 1])[foot]) - ankleOn((*ends[phase])[foot])));
      // A phase in which no foot moves takes no time; a long step takes longer.
      seconds[phase] = longest > 0 ? std::max(settings_.walk_phase_duration,
                                              longest / (settings_.walk_foot_speed * (kLandAt - kLiftAt)))
                                   : 0.0;
    }
    if (move.turn && seconds[0] + seconds[1] < settings_.turn_duration) {
      const double stretch = settings_.turn_duration / std::max(seconds[0] + seconds[1], 1e-9);
      if (seconds[0] + seconds[1] > 0) {
        seconds[0] *= stretch;
        seconds[1] *= stretch;
      }
    }
    for (int phase = 0; phase < 2; ++phase) {
      Segment seg;
      seg.kind = SegmentKind::kWalkPhase;
      seg.move = static_cast<int>(k);
      seg.phase = phase + 1;
      seg.turn = move.turn;
      seg.from = *ends[phase];
      seg.to = *ends[phase + 1];
      beginFeet(seg);
      for (int foot = 0; foot < 4; ++foot)
        if (seg.from[foot] != seg.to[foot]) {
          seg.foot_yaw_to[foot] = restOf(seg.to, foot / 2).yaw;
          planSwing(seg, foot);
        }
      endFeet(seg);
      push(seg, seconds[phase]);
    }
  }

  void beginFeet(Segment& seg) const {
    for (int foot = 0; foot < 4; ++foot) seg.foot_yaw_from[foot] = seg.foot_yaw_to[foot] = foot_yaw_[foot];
  }
  void endFeet(const Segment& seg) {
    for (int foot = 0; foot < 4; ++foot) foot_yaw_[foot] = seg.foot_yaw_to[foot];
  }

  void computeJump(Segment& seg, int dancer) const {
    const AnimationSettings& a = settings_;
    DancerJump& j = seg.jump[dancer];
    const Rest r0 = restOf(seg.from, dancer), r1 = restOf(seg.to, dancer);
    const glm::dvec3 down(0, 0, a.jump_crouch_depth);
    j.crouch0 = r0.pelvis - down;
    j.crouch1 = r1.pelvis - down;
    glm::dvec3 dir = r1.pelvis - r0.pelvis;
    dir.z = 0;
    const double distance = glm::length(dir);
    dir = distance > 1e-9 ? dir / distance : glm::dvec3(0.0);
    // Lean into the take-off and out of the landing by as much as keeps the
    // push and the landing monotone (a Hermite segment that does not swing back).
    const double speed = distance / seg.flight;
    const double lean0 = std::min(a.jump_push_duration * speed / 3.0, 0.2 * distance);
    const double lean1 = std::min(a.jump_landing_duration * speed / 3.0, 0.2 * distance);
    j.takeoff = r0.pelvis + dir * lean0;
    j.landing = r1.pelvis - dir * lean1;
    const double t = seg.flight;
    glm::dvec3 v = (j.landing - j.takeoff) / t;
    v.z = (j.landing.z - j.takeoff.z + 0.5 * a.gravity * t * t) / t;
    j.v_takeoff = v;
    j.v_landing = {v.x, v.y, v.z - a.gravity * t};
    for (int side = 0; side < 2; ++side) {
      j.offset0[side] = ankleOn(seg.from[footOf(dancer, side)]) - j.takeoff;
      j.offset1[side] = ankleOn(seg.to[footOf(dancer, side)]) - j.landing;
    }
  }

  /// Flight time of a pelvis rising `rise` above the higher of its two ends.
  double flightTime(const Segment& seg, int dancer, double rise) const {
    const Rest r0 = restOf(seg.from, dancer), r1 = restOf(seg.to, dancer);
    const double apex = std::max(r0.pelvis.z, r1.pelvis.z) + rise;
    const double g = settings_.gravity;
    return std::sqrt(2 * (apex - r0.pelvis.z) / g) + std::sqrt(2 * (apex - r1.pelvis.z) / g);
  }

  void addJump(const Plan& plan, std::size_t k) {
    const Move& move = plan.moves[k];
    Segment seg;
    seg.kind = SegmentKind::kJump;
    seg.move = static_cast<int>(k);
    seg.turn = move.turn;
    seg.from = plan.configurations[k];
    seg.to = plan.configurations[k + 1];
    beginFeet(seg);
    double rise[2] = {0, 0};
    std::vector<const Pole*> poles[2];
    for (int dancer = 0; dancer < 2; ++dancer) {
      DancerJump& j = seg.jump[dancer];
      for (int side = 0; side < 2; ++side)
        j.jumps = j.jumps || seg.from[footOf(dancer, side)] != seg.to[footOf(dancer, side)];
      j.delay = dancer == 1 && seg.jump[0].jumps ? settings_.tail_delay : 0.0;
      if (!j.jumps) continue;
      const double d = horizontalDistance(restOf(seg.from, dancer).pelvis, restOf(seg.to, dancer).pelvis);
      rise[dancer] = std::max(settings_.jump_min_rise, settings_.jump_rise_per_metre * d);
      for (int side = 0; side < 2; ++side) {
        const int foot = footOf(dancer, side);
        seg.foot_yaw_to[foot] = restOf(seg.to, dancer).yaw;
        const auto near = polesNear(ankleOn(seg.from[foot]), ankleOn(seg.to[foot]), dims_.toe_forward + 0.02);
        poles[dancer].insert(poles[dancer].end(), near.begin(), near.end());
      }
    }
    // Both dancers fly for the same time, so the lion stays together; raise
    // the arc until no foot passes through a pole on the way.
    for (int round = 0; round < 24; ++round) {
      seg.flight = 0.0;
      for (int dancer = 0; dancer < 2; ++dancer)
        if (seg.jump[dancer].jumps) seg.flight = std::max(seg.flight, flightTime(seg, dancer, rise[dancer]));
      for (int dancer = 0; dancer < 2; ++dancer)
        if (seg.jump[dancer].jumps) computeJump(seg, dancer);
      double worst = 0.0;
      for (int dancer = 0; dancer < 2; ++dancer) {
        const DancerJump& j = seg.jump[dancer];
        if (!j.jumps) continue;
        const double t0 = j.delay + settings_.jump_crouch_duration + settings_.jump_push_duration;
        for (int i = 1; i < 48; ++i) {
          const DancerDrive d = jumpDrive(seg, dancer, t0 + seg.flight * i / 48.0);
          for (const FootDrive& f : d.feet)
            for (const glm::dvec3& p : footPoints(f))
              worst = std::max(worst, deficit(p, poles[dancer], 0.01));
        }
      }
      if (worst <= 0.0) break;
      for (double& r : rise) r += worst + 0.01;
    }
    endFeet(seg);
    double seconds = 0.0;
    for (const DancerJump& j : seg.jump)
      if (j.jumps) seconds = std::max(seconds, j.delay + jumpTotal(seg));
    push(seg, seconds);
  }

  void build(const Plan& plan) {
    dims_ = skeletonFor(scene_.dancer.leg_length, settings_.thigh_length, settings_.shin_length);
    const Configuration& start = plan.configurations.front();
    for (int foot = 0; foot < 4; ++foot) foot_yaw_[foot] = restOf(start, foot / 2).yaw;
    Segment hold;
    hold.from = hold.to = start;
    beginFeet(hold);
    push(hold, settings_.hold_start);
    for (std::size_t k = 0; k < plan.moves.size(); ++k) {
      if (plan.moves[k].type == MoveType::kJump)
        addJump(plan, k);
      else
        addWalk(plan, k);
    }
    Segment end;
    end.kind = SegmentKind::kHold;
    end.from = end.to = plan.configurations.back();
    beginFeet(end);
    push(end, settings_.hold_end);
    frame_count_ = next_frame_ + 1;
  }

  const Scene& scene_;
  const AnimationSettings& settings_;
  double fps_;
  SkeletonDimensions dims_;
  std::vector<Segment> segments_;
  int next_frame_ = 0;
  int frame_count_ = 1;
  double foot_yaw_[4] = {0, 0, 0, 0};
};

// --- posing ------------------------------------------------------------------

class Poser {
 public:
  Poser(const Scene& scene, const AnimationSettings& settings, const Timeline& timeline)
      : settings_(settings),
        timeline_(timeline),
        dims_(skeletonFor(scene.dancer.leg_length, settings.thigh_length, settings.shin_length)),
        tail_dims_(dims_),
        k_(scene.dancer.leg_length / 0.95) {}

  /// Makes the tail dancer's arms (never shorter than the skeleton's) long
  /// enough to hold the head dancer's waist at every frame: planned
  /// configurations may put the pelvises up to r_u apart.
  void fitTailArms(int frame_count) {
    double needed = 0.0;
    for (int i = 0; i < frame_count; ++i) {
      const double t = i / settings_.fps;
      const Segment& seg = timeline_.segmentAtFrame(i);
      const DancerDrive head = timeline_.drive(seg, 0, t);
      const DancerDrive tail = timeline_.drive(seg, 1, t);
      const HeadWork work = headWork(seg, t, head);
      DancerPose pose;
      posePelvisAndTorso(pose, head, work.torso_yaw, work.lean, 0.5, dims_);
      const auto grips = waistGrips(pose);
      const double yaw = tailTorsoYaw(tail, grips);
      needed = std::max(needed, shoulderToGrips(tail, yaw, grips, closestPitch(tail, yaw, grips)));
    }
    const double arm = tail_dims_.upper_arm_length + tail_dims_.forearm_length;
    const double scale = std::max(1.0, (needed + 1e-3) / (kComfortableReach * arm));
    tail_dims_.upper_arm_length *= scale;
    tail_dims_.forearm_length *= scale;
  }

  MotionFrame frame(int index) const {
    const double t = index / settings_.fps;
    const Segment& seg = timeline_.segmentAtFrame(index);
    MotionFrame f;
    f.time = t;
    const DancerDrive head = timeline_.drive(seg, 0, t);
    const DancerDrive tail = timeline_.drive(seg, 1, t);

    const HeadWork work = headWork(seg, t, head);
    posePelvisAndTorso(f.head, head, work.torso_yaw, work.lean, 0.5, dims_);
    f.lion_head.rotation = work.rotation;
    f.lion_head.position =
        f.head.joints[kChest] + forwardOf(work.torso_yaw) * (0.30 * k_) + kUp * (0.44 * k_ + bob(seg, t));
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? -1.0 : 1.0;
      const glm::dvec3 grip =
          f.lion_head.position + work.rotation * (glm::dvec3(sign * 0.17, -0.1, -0.12) * k_);
      const Joint shoulder = side == 0 ? kLeftShoulder : kRightShoulder;
      const glm::dvec3 bend = rightOf(work.torso_yaw) * sign - kUp;
      poseArm(
          f.head, side,
          solveTwoBoneIk(f.head.joints[shoulder], grip, dims_.upper_arm_length, dims_.forearm_length, bend));
    }
    poseLegs(f.head, head, dims_);

    // Tail dancer: bent forward towards the head dancer's waist, as far as
    // the hands need to hold it.
    const auto grips = waistGrips(f.head);
    const double tail_torso_yaw = tailTorsoYaw(tail, grips);
    const double tail_lean = tailLean(tail, tail_torso_yaw, grips);
    posePelvisAndTorso(f.tail, tail, tail_torso_yaw, tail_lean, 0.85, tail_dims_);
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? -1.0 : 1.0;
      const Joint shoulder = side == 0 ? kLeftShoulder : kRightShoulder;
      const glm::dvec3 bend = rightOf(tail_torso_yaw) * (0.6 * sign) - kUp;
      poseArm(f.tail, side,
              solveTwoBoneIk(f.tail.joints[shoulder], grips[side], tail_dims_.upper_arm_length,
                             tail_dims_.forearm_length, bend));
    }
    poseLegs(f.tail, tail, tail_dims_);

    f.body = body(f, tail_torso_yaw);
    return f;
  }

 private:
  /// Of an arm's full length, what a hand reaches without locking the elbow.
  static constexpr double kComfortableReach = 0.97;

  /// How the head dancer works the lion's head at one time.
  struct HeadWork {
    glm::dquat rotation;  ///< the lion's head
    double torso_yaw;     ///< the head dancer's upper body
    double lean;          ///< rad forward
  };

  HeadWork headWork(const Segment& seg, double t, const DancerDrive& head) const {
    // The lion's head looks where the lion is going: the head dancer's hips'
    // facing a little ahead in time, so it leads into every turn.
    const double look_yaw = timeline_.driveAt(0, t + settings_.head_lead).yaw;
    const double sway_phase = 2 * kPi * t / settings_.lion_head_sway_period;
    const double sway = settings_.lion_head_sway_deg * kDegree;
    const double lion_yaw = look_yaw + 0.5 * sway * std::sin(0.5 * sway_phase);
    const double pitch = -nod(seg, t) * settings_.lion_head_nod_deg * kDegree;
    const double roll = sway * std::sin(sway_phase);
    HeadWork w;
    w.rotation = glm::angleAxis(lion_yaw, kUp) * glm::angleAxis(pitch, glm::dvec3(1, 0, 0)) *
                 glm::angleAxis(roll, glm::dvec3(0, 1, 0));
    // The upper body turns half-way to where the lion looks.
    w.torso_yaw = head.yaw + 0.5 * wrapAngle(lion_yaw - head.yaw);
    w.lean = (8.0 + 14.0 * head.crouch) * kDegree;
    return w;
  }

  static double tailTorsoYaw(const DancerDrive& tail, const std::array<glm::dvec3, 2>& grips) {
    glm::dvec3 toward = 0.5 * (grips[0] + grips[1]) - tail.pelvis;
    toward.z = 0;
    return glm::length(toward) > 1e-6 ? std::atan2(-toward.x, toward.y) : tail.yaw;
  }

 private:
  /// Direction of a torso segment pitched forward by `pitch` from vertical.
  static glm::dvec3 lean(double yaw, double pitch) {
    return kUp * std::cos(pitch) + forwardOf(yaw) * std::sin(pitch);
  }

  /// m: the farther of the tail dancer's shoulders from its grip, leaning
  /// `pitch` (the spine takes half of it), as posePelvisAndTorso places them.
  double shoulderToGrips(const DancerDrive& d, double yaw, const std::array<glm::dvec3, 2>& grips,
                         double pitch) const {
    const SkeletonDimensions& t = tail_dims_;
    const glm::dvec3 forward = forwardOf(yaw), right = rightOf(yaw) * t.shoulder_half_width;
    const glm::dvec3 spine = kUp * std::cos(0.5 * pitch) + forward * std::sin(0.5 * pitch);
    const glm::dvec3 chest = kUp * std::cos(pitch) + forward * std::sin(pitch);
    const glm::dvec3 mid = d.pelvis + spine * t.spine_length + chest * (t.chest_length + t.shoulder_rise);
    return std::max(glm::length(mid - right - grips[0]), glm::length(mid + right - grips[1]));
  }

  static double naturalTailLean(const DancerDrive& d) { return (35.0 + 10.0 * d.crouch) * kDegree; }

  /// The lean, between the natural one and 110°, that brings the shoulders
  /// closest to the grips (golden-section search).
  double closestPitch(const DancerDrive& d, double yaw, const std::array<glm::dvec3, 2>& grips) const {
    // 30 rounds narrow 75° down to 4e-7 rad; each round evaluates once.
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = naturalTailLean(d), b = 110.0 * kDegree;
    double c = b - g * (b - a), e = a + g * (b - a);
    double fc = shoulderToGrips(d, yaw, grips, c), fe = shoulderToGrips(d, yaw, grips, e);
    for (int i = 0; i < 30; ++i) {
      if (fc < fe) {
        b = e;
        e = c;
        fe = fc;
        c = b - g * (b - a);
        fc = shoulderToGrips(d, yaw, grips, c);
      } else {
        a = c;
        c = e;
        fc = fe;
        e = a + g * (b - a);
        fe = shoulderToGrips(d, yaw, grips, e);
      }
    }
    return 0.5 * (a + b);
  }

  static void posePelvisAndTorso(DancerPose& pose, const DancerDrive& d, double torso_yaw, double pitch,
                                 double head_pitch, const SkeletonDimensions& dims) {
    auto& j = pose.joints;
    j[kPelvis] = d.pelvis;
    j[kSpine] = j[kPelvis] + lean(torso_yaw, 0.5 * pitch) * dims.spine_length;
    j[kChest] = j[kSpine] + lean(torso_yaw, pitch) * dims.chest_length;
    j[kNeck] = j[kChest] + lean(torso_yaw, head_pitch * pitch) * dims.neck_length;
    j[kHeadJoint] = j[kNeck] + lean(torso_yaw, head_pitch * pitch) * dims.head_length;
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? -1.0 : 1.0;
      j[side == 0 ? kLeftShoulder : kRightShoulder] = j[kChest] +
                                                      lean(torso_yaw, pitch) * dims.shoulder_rise +
                                                      rightOf(torso_yaw) * (sign * dims.shoulder_half_width);
      j[side == 0 ? kLeftHip : kRightHip] = j[kPelvis] + rightOf(d.yaw) * (sign * dims.hip_half_width);
    }
  }

  static void poseArm(DancerPose& pose, int side, const TwoBoneIkResult& ik) {
    pose.joints[side == 0 ? kLeftElbow : kRightElbow] = ik.middle;
    pose.joints[side == 0 ? kLeftHand : kRightHand] = ik.end;
  }

  static void poseLegs(DancerPose& pose, const DancerDrive& d, const SkeletonDimensions& dims) {
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? -1.0 : 1.0;
      const Joint hip = side == 0 ? kLeftHip : kRightHip;
      // Knees bend forward along the facing, a little outward.
      const glm::dvec3 bend = forwardOf(d.yaw) + rightOf(d.yaw) * (0.15 * sign);
      const FootDrive& foot = d.feet[side];
      const TwoBoneIkResult ik =
          solveTwoBoneIk(pose.joints[hip], foot.ankle, dims.thigh_length, dims.shin_length, bend);
      pose.joints[side == 0 ? kLeftKnee : kRightKnee] = ik.middle;
      pose.joints[side == 0 ? kLeftAnkle : kRightAnkle] = ik.end;
      pose.joints[side == 0 ? kLeftToe : kRightToe] =
          ik.end + forwardOf(foot.yaw) * dims.toe_forward - kUp * dims.toe_drop;
    }
    pose.contact_left = d.feet[0].pole;
    pose.contact_right = d.feet[1].pole;
  }

  /// The tail dancer's forward lean: the least, from a natural 35°, that puts
  /// both hands within comfortable reach of the head dancer's waist.
  double tailLean(const DancerDrive& d, double yaw, const std::array<glm::dvec3, 2>& grips) const {
    const double reach = kComfortableReach * (tail_dims_.upper_arm_length + tail_dims_.forearm_length);
    double lo = naturalTailLean(d);
    if (shoulderToGrips(d, yaw, grips, lo) <= reach) return lo;
    double hi = closestPitch(d, yaw, grips);
    if (shoulderToGrips(d, yaw, grips, hi) > reach) return hi;
    // Bisection: the least lean between the natural one and the closest that reaches.
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (shoulderToGrips(d, yaw, grips, mid) > reach ? lo : hi) = mid;
    }
    return hi;
  }

  /// 0..1: how far the lion's head is nodded down after a landing.
  double nod(const Segment& seg, double t) const {
    if (seg.kind != SegmentKind::kJump || !seg.jump[0].jumps) return 0.0;
    const AnimationSettings& a = settings_;
    const double land =
        seg.start + seg.jump[0].delay + a.jump_crouch_duration + a.jump_push_duration + seg.flight;
    const double s = (t - land) / (a.jump_landing_duration + a.jump_recovery_duration);
    return s > 0 && s < 1 ? std::pow(std::sin(kPi * s), 2) : 0.0;
  }

  /// m the lion's head rises (then dips) with each step of the head dancer.
  double bob(const Segment& seg, double t) const {
    if (seg.kind != SegmentKind::kWalkPhase || seg.duration <= 0) return 0.0;
    if (seg.from[kHeadLeft] == seg.to[kHeadLeft] && seg.from[kHeadRight] == seg.to[kHeadRight]) return 0.0;
    const double s = (t - seg.start) / seg.duration;
    return settings_.lion_head_bob * std::sin(2 * kPi * clamp01(s)) * std::sin(kPi * clamp01(s));
  }

  /// The cloth body's control points: evenly along a line from the back of
  /// the lion's head over both backs to the tail, sagging within each span.
  std::vector<glm::dvec3> body(const MotionFrame& f, double tail_yaw) const {
    const auto& h = f.head.joints;
    const auto& t = f.tail.joints;
    const glm::dvec3 anchors[] = {
        f.lion_head.position + f.lion_head.rotation * (glm::dvec3(0, -0.32, 0.05) * k_),
        h[kChest] + kUp * (0.2 * k_),
        h[kPelvis] + kUp * (0.24 * k_),
        t[kChest] + kUp * (0.2 * k_),
        t[kPelvis] + kUp * (0.16 * k_),
        t[kPelvis] - forwardOf(tail_yaw) * (0.35 * k_) + kUp * (0.02 * k_),
    };
    constexpr int kAnchors = 6;
    double lengths[kAnchors] = {0};
    for (int i = 1; i < kAnchors; ++i) lengths[i] = lengths[i - 1] + glm::length(anchors[i] - anchors[i - 1]);
    const int n = settings_.body_points;
    std::vector<glm::dvec3> points;
    points.reserve(static_cast<std::size_t>(n));
    int span = 1;
    for (int i = 0; i < n; ++i) {
      const double at = lengths[kAnchors - 1] * i / (n - 1);
      while (span < kAnchors - 1 && at > lengths[span]) ++span;
      const double span_length = lengths[span] - lengths[span - 1];
      const double s = span_length > 1e-12 ? clamp01((at - lengths[span - 1]) / span_length) : 0.0;
      glm::dvec3 p = anchors[span - 1] + (anchors[span] - anchors[span - 1]) * s;
      p.z -= settings_.body_sag * span_length * std::sin(kPi * s);
      points.push_back(p);
    }
    return points;
  }

  const AnimationSettings& settings_;
  const Timeline& timeline_;
  SkeletonDimensions dims_;       ///< the head dancer's
  SkeletonDimensions tail_dims_;  ///< the tail dancer's: arms fitted by fitTailArms
  double k_;                      ///< body scale: leg length / 0.95 m
};

void checkPlan(const Scene& scene, const Plan& plan) {
  const std::string file = plan.scene.empty() ? std::string("plan") : "plan of " + plan.scene;
  if (plan.status != SearchStatus::kFound || plan.configurations.empty())
    throw InputError(file, "/status",
                     std::string("the plan has no path to animate (status ") + toString(plan.status) + ")");
  if (plan.moves.size() + 1 != plan.configurations.size())
    throw InputError(file, "/moves", "a plan needs one move between each two configurations");
  const auto check = [&](const Configuration& q, const std::string& pointer) {
    for (std::size_t f = 0; f < 4; ++f)
      if (q[f] < 0 || static_cast<std::size_t>(q[f]) >= scene.poles.size())
        throw InputError(file, pointer + "/" + std::to_string(f),
                         "pole " + std::to_string(q[f]) + " is not in the scene (" +
                             std::to_string(scene.poles.size()) + " poles)");
  };
  for (std::size_t i = 0; i < plan.configurations.size(); ++i)
    check(plan.configurations[i], "/configurations/" + std::to_string(i));
  for (std::size_t i = 0; i < plan.moves.size(); ++i)
    if (plan.moves[i].type == MoveType::kWalk)
      check(plan.moves[i].via, "/moves/" + std::to_string(i) + "/via");
}

const char* eventType(const Segment& seg) {
  switch (seg.kind) {
    case SegmentKind::kHold:
      return "hold";
    case SegmentKind::kWalkPhase:
      return "walk";
    case SegmentKind::kJump:
      return "jump";
  }
  return "hold";
}

}  // namespace

Motion animate(const Scene& scene, const Plan& plan, const AnimationSettings& given) {
  checkPlan(scene, plan);
  AnimationSettings settings = given;
  const Timeline timeline(scene, plan, settings);
  // Legs left automatic (0) are made long enough to reach every planted foot
  // of this plan: the pelvis of eq. 4.10 is farther than R from the lower
  // foot of a dancer whose feet stand at different heights.
  const double chain = std::max(scene.dancer.leg_length, timeline.plantedReach() + 1e-3);
  if (settings.thigh_length <= 0 && settings.shin_length <= 0) {
    settings.thigh_length = settings.shin_length = 0.5 * chain;
  } else if (settings.thigh_length <= 0) {
    settings.thigh_length = std::max(chain - settings.shin_length, 0.1 * scene.dancer.leg_length);
  } else if (settings.shin_length <= 0) {
    settings.shin_length = std::max(chain - settings.thigh_length, 0.1 * scene.dancer.leg_length);
  }
  Poser poser(scene, settings, timeline);
  poser.fitTailArms(timeline.frameCount());

  Motion motion;
  motion.scene = scene.name;
  motion.fps = settings.fps;
  int last_move = -1;
  for (const Segment& seg : timeline.segments()) {
    if (seg.turn && seg.move != last_move) motion.events.push_back({seg.first_frame, seg.move, "turn", 0});
    last_move = seg.move;
    motion.events.push_back({seg.first_frame, seg.move, eventType(seg), seg.phase});
  }
  motion.frames.reserve(static_cast<std::size_t>(timeline.frameCount()));
  for (int i = 0; i < timeline.frameCount(); ++i) motion.frames.push_back(poser.frame(i));
  return motion;
}

}  // namespace liondance
