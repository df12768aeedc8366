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
#include <glm/gtc/quaternion.hpp>

#include "body_dimensions.h"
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
    if (scene_.routine) {
      buildRoutine(plan, *scene_.routine);
      return;
    }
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

  /// Lays `seg` after the last segment: `seconds` rounded up to whole frames
  /// without a routine; on a routine's beat grid, the beats that hold it
  /// (beatsFor), from the frame nearest its first beat to the frame nearest
  /// the beat after its last.
  void push(Segment seg, double seconds) {
    if (beat_s_ > 0.0) {
      pushBeats(seg, beatsFor(seconds));
      return;
    }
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

  /// Whole beats that last at least `seconds` (0 for none).
  int beatsFor(double seconds) const {
    return seconds <= 0.0 ? 0 : std::max(1, static_cast<int>(std::ceil(seconds / beat_s_ - 1e-9)));
  }
  double beatTime(int beat) const { return beat * beat_s_; }
  int frameOfBeat(int beat) const { return nearestFrame(timeline_, beatTime(beat)); }

  void pushBeats(Segment seg, int beats) {
    seg.beat = beat_;
    seg.step = step_;
    seg.first_frame = frameOfBeat(beat_);
    seg.frame_count = frameOfBeat(beat_ + beats) - seg.first_frame;
    seg.start = seg.first_frame / fps_;
    seg.duration = seg.frame_count / fps_;
    for (int dancer = 0; dancer < 2; ++dancer) {
      seg.rest_from[dancer] = restOf(seg.from, dancer);
      seg.rest_to[dancer] = restOf(seg.to, dancer);
    }
    next_frame_ = seg.first_frame + seg.frame_count;
    beat_ += beats;
    timeline_.segments.push_back(seg);
  }

  void event(int beat, int move, const char* type, int phase = 0, const char* name = "") {
    TimelineEvent e;
    e.beat = beat;
    e.time = beatTime(beat);
    e.move = move;
    e.type = type;
    e.phase = phase;
    e.name = name;
    timeline_.events.push_back(e);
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
      if (beat_s_ > 0.0) {
        if (phase == 0 && move.turn) event(beat_, seg.move, "turn");
        event(beat_, seg.move, "walk", seg.phase);
      }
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
    seg.crouch_duration = settings_.jump_crouch_duration;
    seg.recovery_duration[0] = seg.recovery_duration[1] = settings_.jump_recovery_duration;
    // On a routine's beat the head dancer takes off on a beat: the crouch
    // stretches from the segment's first frame to the beat that leaves the
    // push its own duration (at least one beat from the start).
    int beats_to_takeoff = 0;
    if (beat_s_ > 0.0) {
      beats_to_takeoff = beatsFor(settings_.jump_crouch_duration + settings_.jump_push_duration);
      const double start = frameOfBeat(beat_) / fps_;
      seg.crouch_duration = beatTime(beat_ + beats_to_takeoff) - start - settings_.jump_push_duration;
    }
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
      // On a routine's beat the landing falls on a beat: the flight lasts
      // the whole number of beats nearest to the one the rise asks for (at
      // least one); the loop raises it further if a foot would touch a pole.
      if (beat_s_ > 0.0) seg.flight = std::max(1.0, std::round(seg.flight / beat_s_)) * beat_s_;
      for (int dancer = 0; dancer < 2; ++dancer)
        if (seg.jump[dancer].jumps) computeJump(seg, dancer);
      double worst = 0.0;
      for (int dancer = 0; dancer < 2; ++dancer) {
        const DancerJump& j = seg.jump[dancer];
        if (!j.jumps) continue;
        const double t0 = j.delay + seg.crouch_duration + settings_.jump_push_duration;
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
    for (int dancer = 0; dancer < 2; ++dancer)
      if (seg.jump[dancer].jumps)
        seconds = std::max(seconds, seg.jump[dancer].delay + jumpTotal(settings_, seg, dancer));
    if (beat_s_ <= 0.0) {
      push(seg, seconds);
      return;
    }
    // On the beat: the landing's crouch and the standing up last to the
    // next beat, each dancer's recovery stretched to the segment's end.
    const int takeoff_beat = beat_ + beats_to_takeoff;
    const int landing_beat = takeoff_beat + static_cast<int>(std::lround(seg.flight / beat_s_));
    const int beats =
        landing_beat - beat_ + beatsFor(seconds - (beatTime(landing_beat) - frameOfBeat(beat_) / fps_));
    if (seg.turn) event(beat_, seg.move, "turn");
    event(beat_, seg.move, "jump");
    event(takeoff_beat, seg.move, "takeoff");
    event(landing_beat, seg.move, "landing");
    pushBeats(seg, beats);
    Segment& pushed = timeline_.segments.back();
    for (int dancer = 0; dancer < 2; ++dancer) {
      const DancerJump& j = pushed.jump[dancer];
      const double before = j.delay + pushed.crouch_duration + settings_.jump_push_duration + pushed.flight +
                            settings_.jump_landing_duration;
      pushed.recovery_duration[dancer] = std::max(0.05, pushed.duration - before);
    }
  }

  // --- a routine ---------------------------------------------------------

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    throw InputError(plan_file_, pointer, what);
  }

  /// The steps of the plan in order, each on its beat: holds of whole beats
  /// at the start and the end, travels' moves, gestures and holds in place,
  /// the green's approach and acts.
  void buildRoutine(const Plan& plan, const Routine& routine) {
    plan_file_ = plan.scene.empty() ? std::string("plan") : "plan of " + plan.scene;
    beat_s_ = routine.beat();
    timeline_.beat = beat_s_;
    timeline_.tempo_bpm = routine.tempo_bpm;
    if (plan.steps.empty() && !routine.steps.empty())
      fail("/steps", "the plan has no steps for the scene's routine of " +
                         std::to_string(routine.steps.size()) +
                         " (a plan of format 1.3 made for this routine)");
    const Configuration& start = plan.configurations.front();
    for (int foot = 0; foot < 4; ++foot) foot_yaw_[foot] = restOf(start, foot / 2).yaw;
    addHold(start, -1, beatsFor(settings_.hold_start));
    std::size_t move = 0;
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
      const PlanStep& ps = plan.steps[i];
      const std::string pointer = "/steps/" + std::to_string(i);
      if (ps.step < 0 || static_cast<std::size_t>(ps.step) >= routine.steps.size())
        fail(pointer + "/step", "step " + std::to_string(ps.step) + " is not in the scene's routine (" +
                                    std::to_string(routine.steps.size()) + " steps)");
      if (ps.first_move != static_cast<int>(move) || ps.move_count < 0 ||
          move + static_cast<std::size_t>(ps.move_count) > plan.moves.size())
        fail(pointer + "/first_move", "the steps' moves must follow each other: expected move " +
                                          std::to_string(move) + " of " + std::to_string(plan.moves.size()));
      if (ps.configuration != static_cast<int>(move))
        fail(pointer + "/configuration", "the step must begin on configuration " + std::to_string(move));
      const RoutineStep& rs = routine.steps[static_cast<std::size_t>(ps.step)];
      if (ps.kind != rs.kind)
        fail(pointer + "/kind", std::string("the plan's step is a ") + nameOf(kStepKindNames, ps.kind) +
                                    ", the routine's step " + std::to_string(ps.step) + " a " +
                                    nameOf(kStepKindNames, rs.kind));
      if ((rs.kind == StepKind::kGesture || rs.kind == StepKind::kHold) && ps.move_count != 0)
        fail(pointer + "/move_count", "a gesture or a hold owns no moves");
      step_ = ps.step;
      if (rs.kind == StepKind::kGreen)
        event(beat_, ps.move_count > 0 ? ps.first_move : -1, "green", 0, "approach");
      for (int m = 0; m < ps.move_count; ++m, ++move) {
        if (plan.moves[move].type == MoveType::kJump)
          addJump(plan, move);
        else
          addWalk(plan, move);
      }
      const Configuration& q = plan.configurations[move];
      switch (rs.kind) {
        case StepKind::kTravel:
          break;
        case StepKind::kHold:
          event(beat_, -1, "hold");
          addHold(q, -1, std::max(0, rs.hold_beats));
          break;
        case StepKind::kGesture: {
          const RoutineStep* next = i + 1 < plan.steps.size()
                                        ? &routine.steps[static_cast<std::size_t>(plan.steps[i + 1].step)]
                                        : nullptr;
          addGesture(q, rs, next);
          break;
        }
        case StepKind::kGreen:
          addGreen(q, rs, pointer);
          break;
      }
    }
    if (move != plan.moves.size())
      fail("/steps", "the steps own " + std::to_string(move) + " of the plan's " +
                         std::to_string(plan.moves.size()) + " moves");
    step_ = -1;
    event(beat_, -1, "hold");
    addHold(plan.configurations.back(), -1, beatsFor(settings_.hold_end));
    timeline_.frame_count = next_frame_ + 1;
  }

  void addHold(const Configuration& q, int move, int beats) {
    if (timeline_.events.empty()) event(beat_, move, "hold");
    Segment hold;
    hold.kind = SegmentKind::kHold;
    hold.from = hold.to = q;
    beginFeet(hold);
    pushBeats(hold, beats);
  }

  Segment gestureSegment(const Configuration& q, Act act) const {
    Segment seg;
    seg.kind = SegmentKind::kGesture;
    seg.act = act;
    seg.from = seg.to = q;
    beginFeet(seg);
    for (int dancer = 0; dancer < 2; ++dancer)
      seg.rest_from[dancer] = seg.rest_to[dancer] = restOf(q, dancer);
    return seg;
  }

  /// m: how far dancer's pelvis can rise straight up before the longer of
  /// his two hip-to-ankle distances reaches `legs` (both feet planted).
  double pelvisSlack(const Segment& seg, int dancer, double legs) const {
    double slack = 1e9;
    const Rest& r = seg.rest_from[dancer];
    for (int side = 0; side < 2; ++side) {
      const glm::dvec3 hip = r.pelvis + rightOf(r.yaw) * ((side == 0 ? -1.0 : 1.0) * dims_.hip_half_width);
      const glm::dvec3 v = ankleOn(seg.from[footOf(dancer, side)]) - hip;
      // |v − δ z|² = legs²: δ = v.z + sqrt(v.z² − |v|² + legs²).
      const double disc = v.z * v.z - glm::dot(v, v) + legs * legs;
      slack = std::min(slack, disc > 0 ? std::max(0.0, v.z + std::sqrt(disc)) : 0.0);
    }
    return slack;
  }

  /// Whether the tail dancer's hands stay on the head dancer's waist
  /// (closest reach within arm_length) at every sampled time of gesture `seg`.
  bool tailReachesThroughout(const Segment& seg) const {
    const DancerLimits& d = scene_.dancer;
    for (int i = 0; i <= 64; ++i) {
      const double tau = seg.duration * i / 64.0;
      const DancerDrive head = gestureDrive(timeline_, seg, 0, tau),
                        tail = gestureDrive(timeline_, seg, 1, tau);
      const glm::dvec3 hf = forwardOf(head.yaw), tf = forwardOf(tail.yaw);
      const auto grips = waistGrips(d, head.pelvis, glm::dvec2(hf.x, hf.y));
      const glm::dvec2 toward = towardGrips(tail.pelvis, grips, glm::dvec2(tf.x, tf.y));
      if (closestReach(d, tail.pelvis, toward, grips).distance > d.arm_length - 0.005) return false;
    }
    return true;
  }

  /// A rise's heights: the head dancer's pelvis up to `wanted` m (less where
  /// the tail dancer's arms would leave his waist), the tail dancer's up to
  /// straight knees.
  void planRise(Segment& seg, double wanted) const {
    const double legs = settings_.thigh_length > 0 && settings_.shin_length > 0
                            ? settings_.thigh_length + settings_.shin_length
                            : scene_.dancer.leg_length;
    for (int dancer = 0; dancer < 2; ++dancer) seg.slack[dancer] = pelvisSlack(seg, dancer, legs - 0.005);
    seg.tail_push = 0.9 * seg.slack[1];
    // The lengths of the segment matter for the samples only through u.
    seg.rise = wanted;
    if (tailReachesThroughout(seg)) return;
    double lo = 0.0, hi = wanted;
    for (int i = 0; i < 24; ++i) {
      seg.rise = 0.5 * (lo + hi);
      (tailReachesThroughout(seg) ? lo : hi) = seg.rise;
    }
    seg.rise = lo;
  }

  void addGesture(const Configuration& q, const RoutineStep& rs, const RoutineStep* next) {
    static const std::array<std::pair<Gesture, Act>, 7> kActs{{{Gesture::kBow, Act::kBow},
                                                               {Gesture::kShake, Act::kShake},
                                                               {Gesture::kLook, Act::kLook},
                                                               {Gesture::kLick, Act::kLick},
                                                               {Gesture::kSleep, Act::kSleep},
                                                               {Gesture::kWake, Act::kWake},
                                                               {Gesture::kRise, Act::kRise}}};
    Act act = Act::kBow;
    for (const auto& [g, a] : kActs)
      if (g == rs.gesture) act = a;
    Segment seg = gestureSegment(q, act);
    seg.times = std::max(1, rs.times);
    seg.side = rs.side == Side::kLeft ? 1.0 : -1.0;
    if (act == Act::kSleep)  // stays asleep when a wake follows
      seg.times = next && next->kind == StepKind::kGesture && next->gesture == Gesture::kWake ? 1 : 0;
    if (act == Act::kWake) {
      const Segment& before = timeline_.segments.back();
      seg.times =
          before.kind == SegmentKind::kGesture && before.act == Act::kSleep && before.times == 1 ? 1 : 0;
    }
    const int beats = std::max(1, rs.beats);
    seg.duration = beats * beat_s_;
    if (act == Act::kRise) planRise(seg, 0.4 * scene_.dancer.leg_length / kReferenceLegLength);
    event(beat_, -1, "gesture", 0, nameOf(kGestureNames, rs.gesture));
    pushBeats(seg, beats);
  }

  /// The green: its rod beside pole k, then the lion rises to the bunch
  /// (2 beats), bites and pulls it down (2), chews (4), spits (2) and bows (2).
  void addGreen(const Configuration& q, const RoutineStep& rs, const std::string& pointer) {
    if (rs.green_pole < 0 || static_cast<std::size_t>(rs.green_pole) >= scene_.poles.size())
      fail(pointer, "the green's pole " + std::to_string(rs.green_pole) + " is not in the scene");
    const Pole& pole = scene_.poles[static_cast<std::size_t>(rs.green_pole)];
    const Rest head = restOf(q, 0);
    const glm::dvec3 hang(pole.x, pole.y, pole.height + rs.green_height);
    const double k = scene_.dancer.leg_length / kReferenceLegLength;
    // How high the head dancer must rise for the lion's head to come level
    // with the bunch (its centre stands about spine + chest + the head's
    // height above his pelvis), at least a little, at most 0.45 m (scaled).
    const LionHeadDimensions lion = LionHeadDimensions{}.scaled(k);
    const double head_z = head.pelvis.z + dims_.spine_length + dims_.chest_length + lion.above_chest;
    const double wanted = std::clamp(hang.z - head_z - 0.1 * k, 0.1 * k, 0.45 * k);

    const bool first = !timeline_.green;
    if (first) {
      TimelineGreen g;
      g.rod = greenRod(rs.green_pole, hang, head);
      timeline_.green = g;
    }
    Segment rise = gestureSegment(q, Act::kGreenRise);
    rise.duration = 2 * beat_s_;
    planRise(rise, wanted);
    Segment pull = gestureSegment(q, Act::kPull);
    pull.duration = 2 * beat_s_;
    pull.rise = rise.rise;
    pull.tail_push = rise.tail_push;
    for (int dancer = 0; dancer < 2; ++dancer) pull.slack[dancer] = rise.slack[dancer];
    event(beat_, -1, "green", 0, "rise");
    if (first) {
      timeline_.green->rise_start = beatTime(beat_);
      timeline_.green->rise_segment = static_cast<int>(timeline_.segments.size());
    }
    pushBeats(rise, 2);
    if (first) timeline_.green->bite = beatTime(beat_);
    event(beat_, -1, "bite");
    event(beat_, -1, "pull");
    pushBeats(pull, 2);
    if (first) timeline_.green->chew_start = beatTime(beat_);
    event(beat_, -1, "chew");
    pushBeats(gestureSegment(q, Act::kChew), 4);
    if (first) {
      timeline_.green->chew_end = beatTime(beat_);
      timeline_.green->spit = beatTime(beat_);
    }
    event(beat_, -1, "spit");
    pushBeats(gestureSegment(q, Act::kSpit), 2);
    event(beat_, -1, "gesture", 0, "bow");
    pushBeats(gestureSegment(q, Act::kBow), 2);
  }

  /// The rod stands on the floor beside pole k and leans in over it to a tip
  /// kCord above the bunch. Of 32 directions round the pole it takes the one
  /// along which the rod passes highest over the lion's room above every
  /// other pole (the lion stands up to about 2.3 m, scaled, above a pole
  /// top, and half a metre either side of its feet), preferring the side
  /// away from where the head dancer stands for the green; its foot is
  /// about half the tip's height out (a rod some 65° up), and out of every pole.
  GreenRod greenRod(PoleIndex k, const glm::dvec3& hang, const Rest& head) const {
    constexpr double kCord = 0.45;
    const double scale = scene_.dancer.leg_length / kReferenceLegLength;
    const double lion_height = 2.3 * scale, lion_half_width = 0.5 * scale;
    GreenRod rod;
    rod.pole = k;
    rod.hang = hang;
    rod.tip = hang + kUp * kCord;
    glm::dvec3 away(hang.x - head.pelvis.x, hang.y - head.pelvis.y, 0.0);
    away = glm::length(away) > 0.05 ? glm::normalize(away) : forwardOf(head.yaw);
    const auto baseAlong = [&](const glm::dvec3& dir) {
      double out = std::max(1.0, 0.45 * rod.tip.z);
      for (int i = 0; i < 100; ++i) {
        const glm::dvec3 base = glm::dvec3(hang.x, hang.y, 0.0) + dir * out;
        bool inside = false;
        for (const Pole& p : scene_.poles)
          inside = inside || std::hypot(base.x - p.x, base.y - p.y) < p.radius + 0.1;
        if (!inside) break;
        out += 0.1;
      }
      return glm::dvec3(hang.x, hang.y, 0.0) + dir * out;
    };
    // m: how far the rod from `base` passes above the lion's room over the
    // other poles (negative: through it); 1 when it passes over none.
    const auto clearance = [&](const glm::dvec3& base) {
      double least = 1.0;
      for (std::size_t i = 0; i < scene_.poles.size(); ++i) {
        if (static_cast<PoleIndex>(i) == k) continue;
        const Pole& p = scene_.poles[i];
        for (int n = 0; n <= 40; ++n) {
          const glm::dvec3 at = base + (rod.tip - base) * (n / 40.0);
          if (std::hypot(at.x - p.x, at.y - p.y) < p.radius + lion_half_width)
            least = std::min(least, at.z - (p.height + lion_height));
        }
      }
      return least;
    };
    double best = -1e300;
    for (int i = 0; i < 32; ++i) {
      const double angle = 2 * kPi * i / 32;
      const glm::dvec3 dir = glm::angleAxis(angle, kUp) * away;
      const glm::dvec3 base = baseAlong(dir);
      const double score = std::min(clearance(base), 0.5) + 0.2 * glm::dot(dir, away);
      if (score > best + 1e-12) {
        best = score;
        rod.base = base;
      }
    }
    return rod;
  }

  const Scene& scene_;
  std::string plan_file_ = "plan";
  const AnimationSettings& settings_;
  const SkeletonDimensions& dims_;
  double fps_;
  Timeline& timeline_;
  int next_frame_ = 0;
  double foot_yaw_[4] = {0, 0, 0, 0};
  // A routine's beat grid: s per beat (0 without a routine), the next beat, the step being laid.
  double beat_s_ = 0.0;
  int beat_ = 0;
  int step_ = -1;
};

}  // namespace

Timeline buildTimeline(const Rig& rig, const Scene& scene, const Plan& plan,
                       const AnimationSettings& settings) {
  checkPlan(scene, plan);
  Timeline timeline;
  timeline.fps = settings.fps;
  timeline.settings = settings;
  if (scene.routine) timeline.poles = scene.poles;
  timeline.planted_ankles.reserve(scene.poles.size());
  for (const Pole& p : scene.poles)
    timeline.planted_ankles.push_back({p.x, p.y, p.height + settings.ankle_height});
  TimelineBuilder(rig, scene, settings, timeline).build(plan);
  return timeline;
}

}  // namespace liondance
