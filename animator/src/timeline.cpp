// Building the timeline (stage 2): holds, walk phases and jumps laid end to
// end, each a whole number of frames, with every swing and flight planned to
// clear the poles.

#include "timeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "curves.h"
#include "liondance/base/input_error.h"
#include "liondance/planner/geometry.h"
#include "segment_drive.h"

namespace liondance {

namespace {

// m beyond the toe that a pole counts as under a moving foot's path.
constexpr double kPathMargin = 0.02;
// m around and above a pole top that a foot must keep clear of.
constexpr double kClearMargin = 0.01;
// m a tail hand may slip off its grip for an instant of a jump (take-off,
// landing) before the tail dancer leaves sooner to keep up (the tests allow
// 5 cm; every planned configuration holds the grips exactly).
constexpr double kHandSlip = 0.02;

/// The plan must have a path, a move between each two configurations, and
/// name only the scene's poles.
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

class TimelineBuilder {
 public:
  TimelineBuilder(const Rig& rig, const Scene& scene, const AnimationSettings& settings, Timeline& timeline)
      : scene_(scene), settings_(settings), dims_(rig.head), fps_(settings.fps), timeline_(timeline) {}

  void build(const Plan& plan) {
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
    timeline_.frame_count = next_frame_ + 1;
  }

 private:
  glm::dvec2 feetFacing(const Configuration& q, int dancer) const {
    return stanceOf(scene_, q[footOf(dancer, 0)], q[footOf(dancer, 1)]).facing;
  }

  Rest restOf(const Configuration& q, int dancer) const {
    const DancerStance s = stanceOf(scene_, q[footOf(dancer, 0)], q[footOf(dancer, 1)]);
    return {s.pelvis, yawOf(s.facing)};
  }

  glm::dvec3 ankleOn(PoleIndex pole) const { return liondance::ankleOn(timeline_, pole); }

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
    timeline_.segments.push_back(seg);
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
    const double margin = dims_.toe_forward + kPathMargin;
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
        for (const glm::dvec3& p : footPoints(swingFoot(timeline_, seg, foot, u)))
          worst = std::max(worst, deficit(p, poles, kClearMargin) / std::max(swingLift(u), 0.05));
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
    // In the via each dancer's body (pelvis, torso, the foot just landed)
    // faces midway between his facings before and after the walk, not along
    // his feet line: the planner's midStepFacing, with which it checked the
    // reach and the facing limit there.
    Rest via_rest[2];
    for (int dancer = 0; dancer < 2; ++dancer) {
      via_rest[dancer] = restOf(q1, dancer);
      via_rest[dancer].yaw = yawOf(midStepFacing(feetFacing(q0, dancer), feetFacing(q2, dancer)));
    }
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
          seg.foot_yaw_to[foot] = phase == 0 ? via_rest[foot / 2].yaw : restOf(seg.to, foot / 2).yaw;
          planSwing(seg, foot);
        }
      endFeet(seg);
      push(seg, seconds[phase]);
      Segment& pushed = timeline_.segments.back();
      for (int dancer = 0; dancer < 2; ++dancer)
        (phase == 0 ? pushed.rest_to : pushed.rest_from)[dancer] = via_rest[dancer];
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

  /// Whether at every sampled time of jump `seg` the tail dancer, leaning
  /// as close as he may, has both grips on the head dancer's waist within
  /// arm_length plus kHandSlip (the poser's reach, planner's closestReach),
  /// and the two facings differ by at most max_facing_difference_deg (in a
  /// jump that turns far, a late tail would lag the head's turn past it).
  bool tailHoldsOn(const Segment& seg) const {
    const DancerLimits& d = scene_.dancer;
    double total = 0.0;
    for (const DancerJump& j : seg.jump)
      if (j.jumps) total = std::max(total, j.delay + jumpTotal(settings_, seg));
    // Four samples a frame (at least 96): the facing difference in a far
    // turn moves about 2 degrees a frame, so coarser samples can step over a
    // peak just past the limit.
    const int samples = std::max(96, static_cast<int>(std::ceil(total * fps_ * 4.0)));
    for (int i = 0; i <= samples; ++i) {
      const double tau = total * i / samples;
      const DancerDrive head = jumpDrive(timeline_, seg, 0, tau), tail = jumpDrive(timeline_, seg, 1, tau);
      const glm::dvec3 hf = forwardOf(head.yaw), tf = forwardOf(tail.yaw);
      if (std::abs(wrapAngle(head.yaw - tail.yaw)) > d.max_facing_difference_deg * kPi / 180.0) return false;
      const auto grips = waistGrips(d, head.pelvis, glm::dvec2(hf.x, hf.y));
      const glm::dvec2 toward = towardGrips(tail.pelvis, grips, glm::dvec2(tf.x, tf.y));
      if (closestReach(d, tail.pelvis, toward, grips).distance > d.arm_length + kHandSlip) return false;
    }
    return true;
  }

  void addJump(const Plan& plan, std::size_t k) {
    const Move& move = plan.moves[k];
    Segment seg;
    seg.kind = SegmentKind::kJump;
    seg.move = static_cast<int>(k);
    seg.turn = move.turn;
    seg.from = plan.configurations[k];
    seg.to = plan.configurations[k + 1];
    // The rests now, not only in push(): the arc's pole clearance and
    // tailHoldsOn sample jumpDrive, which starts from and turns between them.
    for (int dancer = 0; dancer < 2; ++dancer) {
      seg.rest_from[dancer] = restOf(seg.from, dancer);
      seg.rest_to[dancer] = restOf(seg.to, dancer);
    }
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
        const auto near =
            polesNear(ankleOn(seg.from[foot]), ankleOn(seg.to[foot]), dims_.toe_forward + kPathMargin);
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
          const DancerDrive d = jumpDrive(timeline_, seg, dancer, t0 + seg.flight * i / 48.0);
          for (const FootDrive& f : d.feet)
            for (const glm::dvec3& p : footPoints(f))
              worst = std::max(worst, deficit(p, poles[dancer], kClearMargin));
        }
      }
      if (worst <= 0.0) break;
      for (double& r : rise) r += worst + 0.01;
    }
    // The tail dancer leaves tail_delay after the head dancer only where his
    // hands can stay on the head dancer's waist throughout; where the head
    // would fly out of his reach, he leaves sooner (at worst with him).
    if (seg.jump[0].jumps && seg.jump[1].jumps)
      for (const double delay : {settings_.tail_delay, 0.5 * settings_.tail_delay, 0.0}) {
        seg.jump[1].delay = delay;
        if (delay == 0.0 || tailHoldsOn(seg)) break;
      }
    endFeet(seg);
    double seconds = 0.0;
    for (const DancerJump& j : seg.jump)
      if (j.jumps) seconds = std::max(seconds, j.delay + jumpTotal(settings_, seg));
    push(seg, seconds);
  }

  const Scene& scene_;
  const AnimationSettings& settings_;
  const SkeletonDimensions& dims_;
  double fps_;
  Timeline& timeline_;
  int next_frame_ = 0;
  double foot_yaw_[4] = {0, 0, 0, 0};
};

}  // namespace

Timeline buildTimeline(const Rig& rig, const Scene& scene, const Plan& plan,
                       const AnimationSettings& settings) {
  checkPlan(scene, plan);
  Timeline timeline;
  timeline.fps = settings.fps;
  timeline.settings = settings;
  timeline.planted_ankles.reserve(scene.poles.size());
  for (const Pole& p : scene.poles)
    timeline.planted_ankles.push_back({p.x, p.y, p.height + settings.ankle_height});
  TimelineBuilder(rig, scene, settings, timeline).build(plan);
  return timeline;
}

}  // namespace liondance
