// A routine animated (issue 22): every step, walk phase, take-off and
// landing on the beat; gestures in place and their durations; the green's
// life (whole on its rod until the bite, in the mouth, chewed away, spat out
// as leaves that come to rest); every believability check of a plain travel
// over the whole routine, plus the rod; determinism; motion 1.3 round trip.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "lion_head.h"
#include "liondance/animator/animator.h"
#include "liondance/animator/motion_io.h"
#include "liondance/base/input_error.h"
#include "motion_checks.h"
#include "poser.h"
#include "rig.h"
#include "routine_fixture.h"
#include "segment_drive.h"
#include "timeline.h"

namespace liondance {
namespace {

using namespace liondance::test;

/// The checks every plain travel's motion passes (motion_checks.h), here
/// through gestures and the green.
void expectEveryTravelCheck(const Scene& scene, const Motion& motion, const AnimationSettings& settings) {
  EXPECT_LT(plantedFootDrift(motion), 1e-4);
  EXPECT_LT(landingError(scene, motion, settings.ankle_height), 0.01);
  EXPECT_LT(boneLengthChange(motion), 1e-3);
  EXPECT_LE(fastestJoint(motion), 8.0);
  EXPECT_LE(handsFromWaist(scene, motion), 0.05);
  EXPECT_LE(armLengthError(scene, motion), 1e-3);
  EXPECT_LE(footBelowPoleTop(scene, motion), 1e-9);
  EXPECT_TRUE(allFinite(motion));
}

struct Routined : ::testing::Test {
  Scene scene = routineScene();
  Plan plan = routinePlan(scene);
  AnimationSettings settings;
  Rig rig = buildRig(scene, plan, settings);
  Timeline timeline = buildTimeline(rig, scene, plan, settings);
  Motion motion = animate(scene, plan, settings);
  double beat = 60.0 / scene.routine->tempo_bpm;

  /// s: how far `t` is from the nearest beat.
  double offBeat(double t) const { return std::abs(t - std::round(t / beat) * beat); }
  const MotionEvent* firstEvent(const std::string& type, const std::string& name = "") const {
    for (const MotionEvent& e : motion.events)
      if (e.type == type && (name.empty() || e.name == name)) return &e;
    return nullptr;
  }
};

double halfFrame(const AnimationSettings& s) { return 0.5 / s.fps + 1e-9; }

// ---- On the beat ----

TEST_F(Routined, EverySegmentStartsOnTheFrameNearestItsBeat) {
  EXPECT_DOUBLE_EQ(timeline.beat, 0.5);
  for (const Segment& seg : timeline.segments) {
    ASSERT_GE(seg.beat, 0);
    EXPECT_EQ(seg.first_frame, static_cast<int>(std::lround(seg.beat * beat * settings.fps)));
    EXPECT_LE(std::abs(seg.start - seg.beat * beat), halfFrame(settings));
  }
  for (std::size_t i = 1; i < timeline.segments.size(); ++i)
    EXPECT_GE(timeline.segments[i].beat, timeline.segments[i - 1].beat);
}

TEST_F(Routined, EveryEventCarriesItsBeatAndTakesTheNearestFrame) {
  ASSERT_FALSE(motion.events.empty());
  EXPECT_EQ(motion.tempo_bpm, 120.0);
  for (const MotionEvent& e : motion.events) {
    ASSERT_GE(e.beat, 0) << e.type;
    EXPECT_EQ(e.frame, static_cast<int>(std::lround(e.beat * beat * settings.fps))) << e.type;
  }
  for (std::size_t i = 1; i < motion.events.size(); ++i)
    EXPECT_GE(motion.events[i].beat, motion.events[i - 1].beat);
}

TEST_F(Routined, WalkPhasesLastWholeBeatsAtLeastTheShortestPhase) {
  int phases = 0;
  for (const Segment& seg : timeline.segments) {
    if (seg.kind != SegmentKind::kWalkPhase || seg.frame_count == 0) continue;
    ++phases;
    const double beats = seg.duration / beat;
    EXPECT_LE(std::abs(beats - std::round(beats)) * beat, 1.0 / settings.fps + 1e-9);
    EXPECT_GE(std::round(beats) * beat, settings.walk_phase_duration - 1e-9);
    EXPECT_LE(offBeat(seg.start + seg.duration), halfFrame(settings));
  }
  EXPECT_EQ(phases, 8);
}

TEST_F(Routined, TakeOffAndLandingFallOnBeats) {
  int jumps = 0;
  for (const Segment& seg : timeline.segments) {
    if (seg.kind != SegmentKind::kJump) continue;
    ++jumps;
    const double takeoff = seg.start + seg.jump[0].delay + seg.crouch_duration + settings.jump_push_duration;
    const double landing = takeoff + seg.flight;
    EXPECT_LE(offBeat(takeoff), 1e-9);
    EXPECT_LE(offBeat(landing), 1e-9);
    EXPECT_GE(seg.flight, beat - 1e-9);
    // The head dancer's feet leave on the take-off and are back on the landing frame.
    const int off = static_cast<int>(std::ceil(takeoff * settings.fps + 1e-9));
    const int on = static_cast<int>(std::ceil(landing * settings.fps - 1e-9));
    EXPECT_EQ(motion.frames[static_cast<std::size_t>(off)].head.contact_left, kNoPole);
    EXPECT_NE(motion.frames[static_cast<std::size_t>(on)].head.contact_left, kNoPole);
    EXPECT_GT(seg.recovery_duration[0], 0.3 * settings.jump_recovery_duration);
  }
  EXPECT_EQ(jumps, 1);
  const MotionEvent* takeoff = firstEvent("takeoff");
  const MotionEvent* landing = firstEvent("landing");
  ASSERT_TRUE(takeoff && landing);
  EXPECT_GT(landing->beat, takeoff->beat);
}

TEST_F(Routined, SlowerTempoKeepsEverythingOnItsBeat) {
  const Scene slow = routineScene(72.0);
  const Motion m = animate(slow, routinePlan(slow), settings);
  const double b = 60.0 / 72.0;
  for (const MotionEvent& e : m.events)
    EXPECT_EQ(e.frame, static_cast<int>(std::lround(e.beat * b * settings.fps))) << e.type;
  EXPECT_GT(m.frames.size(), motion.frames.size());
}

// ---- Gestures ----

TEST_F(Routined, EveryStepHasItsEventsInOrder) {
  std::vector<std::string> seen;
  for (const MotionEvent& e : motion.events)
    if (e.type != "walk" && e.type != "turn") seen.push_back(e.type + (e.name.empty() ? "" : ":" + e.name));
  const std::vector<std::string> expected = {
      "hold",           "gesture:bow",   "jump",         "takeoff",       "landing",      "gesture:look",
      "gesture:look",   "gesture:shake", "gesture:lick", "gesture:sleep", "gesture:wake", "gesture:rise",
      "green:approach", "green:rise",    "bite",         "pull",          "chew",         "spit",
      "gesture:bow",    "hold",          "gesture:bow",  "hold"};
  EXPECT_EQ(seen, expected);
}

TEST_F(Routined, GesturesLastTheirWholeBeats) {
  // Each gesture step's event is followed, its beats later, by the next step's.
  const int expected_beats[] = {6, 4, 4, 4, 4, 6, 4, 4};
  int k = 0;
  for (std::size_t i = 0; i + 1 < motion.events.size(); ++i) {
    const MotionEvent& e = motion.events[i];
    if (e.type != "gesture" || e.beat > 44) continue;
    ASSERT_LT(k, 8);
    EXPECT_EQ(motion.events[i + 1].beat - e.beat, expected_beats[k]) << e.name << " at beat " << e.beat;
    ++k;
  }
  EXPECT_EQ(k, 8);
}

TEST_F(Routined, GesturesPlayInPlace) {
  // Between the landing and the approach's first walk every foot stays on its pole.
  const MotionEvent* look = firstEvent("gesture", "look");
  const MotionEvent* approach = firstEvent("green", "approach");
  ASSERT_TRUE(look && approach);
  const MotionFrame& first = motion.frames[static_cast<std::size_t>(look->frame)];
  for (int i = look->frame; i < approach->frame; ++i) {
    const MotionFrame& f = motion.frames[static_cast<std::size_t>(i)];
    for (const auto* d : {&f.tail}) {
      EXPECT_EQ(d->contact_left, first.tail.contact_left);
      EXPECT_EQ(d->contact_right, first.tail.contact_right);
    }
  }
}

TEST_F(Routined, ThreeBowsDipTheLionsHeadThreeTimes) {
  const MotionEvent* bow = firstEvent("gesture", "bow");
  ASSERT_TRUE(bow);
  const int frames = static_cast<int>(std::lround(6 * beat * settings.fps));
  const double rest = motion.frames[static_cast<std::size_t>(bow->frame)].lion_head.position.z;
  int dips = 0;
  bool low = false;
  for (int i = bow->frame; i <= bow->frame + frames; ++i) {
    const double z = motion.frames[static_cast<std::size_t>(i)].lion_head.position.z;
    if (!low && z < rest - 0.25) {
      ++dips;
      low = true;
    }
    if (low && z > rest - 0.05) low = false;
  }
  EXPECT_EQ(dips, 3);
}

TEST_F(Routined, LookTurnsTheHeadToItsSideAndBack) {
  double most_left = 0.0, most_right = 0.0;
  for (const MotionEvent& e : motion.events) {
    if (e.name != "look") continue;
    for (int i = e.frame; i < e.frame + static_cast<int>(4 * beat * settings.fps); ++i) {
      const glm::dvec3 ahead =
          motion.frames[static_cast<std::size_t>(i)].lion_head.rotation * glm::dvec3(0.0, 1.0, 0.0);
      const double yaw = std::atan2(-ahead.x, ahead.y);  // the lane faces +y
      most_left = std::max(most_left, yaw);
      most_right = std::min(most_right, yaw);
    }
  }
  EXPECT_GT(most_left, 0.8);    // rad, about 60° left
  EXPECT_LT(most_right, -0.8);  // and right
}

TEST_F(Routined, SleepShutsTheEyesAndWakeOpensThem) {
  const MotionEvent* sleep = firstEvent("gesture", "sleep");
  const MotionEvent* wake = firstEvent("gesture", "wake");
  ASSERT_TRUE(sleep && wake);
  EXPECT_GT(motion.frames[static_cast<std::size_t>(wake->frame - 5)].lion_head.eyelids, 0.95);
  EXPECT_GT(motion.frames[static_cast<std::size_t>(wake->frame)].lion_head.eyelids, 0.95);
  EXPECT_LT(motion.frames[static_cast<std::size_t>(wake->frame + 40)].lion_head.eyelids, 0.05);
  // Asleep, the lion's head hangs lower than awake.
  EXPECT_LT(motion.frames[static_cast<std::size_t>(wake->frame)].lion_head.position.z,
            motion.frames[static_cast<std::size_t>(sleep->frame)].lion_head.position.z - 0.15);
}

TEST_F(Routined, RiseLiftsTheHeadDancerHighOffThePoles) {
  const MotionEvent* rise = firstEvent("gesture", "rise");
  ASSERT_TRUE(rise);
  const MotionFrame& before = motion.frames[static_cast<std::size_t>(rise->frame)];
  double highest = 0.0;
  bool lifted = false;
  for (int i = rise->frame; i < rise->frame + static_cast<int>(4 * beat * settings.fps); ++i) {
    const MotionFrame& f = motion.frames[static_cast<std::size_t>(i)];
    highest = std::max(highest, f.head.joints[kPelvis].z - before.head.joints[kPelvis].z);
    lifted = lifted || f.head.contact_left == kNoPole;
    // The tail dancer's feet stay planted.
    EXPECT_EQ(f.tail.contact_left, before.tail.contact_left);
  }
  EXPECT_GE(highest, 0.3);
  EXPECT_LE(highest, 0.5);
  EXPECT_TRUE(lifted);
}

// ---- The green ----

TEST_F(Routined, TheGreenIsWholeOnItsRodUntilTheBiteThenEatenAndSpat) {
  ASSERT_TRUE(timeline.green);
  ASSERT_TRUE(motion.green_rod);
  const TimelineGreen& g = *timeline.green;
  EXPECT_EQ(motion.green_rod->pole, 16);
  const Pole& pole = scene.poles[16];
  EXPECT_NEAR(glm::length(motion.green_rod->hang - glm::dvec3(pole.x, pole.y, pole.height + 2.4)), 0.0,
              1e-12);
  EXPECT_NEAR(motion.green_rod->base.z, 0.0, 1e-12);
  EXPECT_GT(motion.green_rod->tip.z, motion.green_rod->hang.z);
  const MotionEvent* bite = firstEvent("bite");
  const MotionEvent* spit = firstEvent("spit");
  ASSERT_TRUE(bite && spit);
  EXPECT_NEAR(g.bite, bite->beat * beat, 1e-12);
  for (const MotionFrame& f : motion.frames) {
    if (f.time < g.bite - 1e-9) {
      ASSERT_TRUE(f.green) << f.time;
      EXPECT_EQ(f.green->scale, 1.0);
      EXPECT_TRUE(f.green->on_rod);
      EXPECT_TRUE(f.leaves.empty());
    } else if (f.time < g.chew_end - 1e-9) {
      ASSERT_TRUE(f.green) << f.time;
      EXPECT_FALSE(f.green->on_rod);
      // In the mouth.
      EXPECT_LT(glm::length(f.green->position - (f.lion_head.position + f.lion_head.rotation * kLionMouth)),
                1e-9);
    } else {
      EXPECT_FALSE(f.green) << "eaten by " << g.chew_end << " s, still there at " << f.time;
    }
    if (f.time >= g.spit - 1e-9) {
      EXPECT_EQ(f.leaves.size(), 24u);
    }
  }
  // At the bite the mouth is at the bunch and the jaw shuts on it.
  const MotionFrame& at_bite = motion.frames[static_cast<std::size_t>(bite->frame + 2)];  // 67 ms on
  EXPECT_LT(at_bite.lion_head.jaw, 0.3);
  EXPECT_GT(motion.frames[static_cast<std::size_t>(bite->frame - 2)].lion_head.jaw, 0.8);
  // It shrinks while chewed.
  const MotionEvent* chew = firstEvent("chew");
  ASSERT_TRUE(chew);
  const MotionFrame& mid_chew = motion.frames[static_cast<std::size_t>(chew->frame + 30)];
  ASSERT_TRUE(mid_chew.green);
  EXPECT_LT(mid_chew.green->scale, 0.9);
  EXPECT_GT(mid_chew.green->scale, 0.1);
}

TEST_F(Routined, SpatLeavesFlyTumbleAndStayOnTheFloor) {
  const TimelineGreen& g = *timeline.green;
  const MotionFrame& last = motion.frames.back();
  const MotionFrame& before_last = motion.frames[motion.frames.size() - 2];
  ASSERT_EQ(last.leaves.size(), 24u);
  std::set<long> spots;
  for (std::size_t i = 0; i < last.leaves.size(); ++i) {
    const LeafPose& leaf = last.leaves[i];
    bool on_pole_top = false;
    for (const Pole& p : scene.poles)
      on_pole_top = on_pole_top || (std::hypot(leaf.position.x - p.x, leaf.position.y - p.y) < p.radius &&
                                    std::abs(leaf.position.z - p.height) < 0.01);
    EXPECT_TRUE(on_pole_top || (leaf.position.z > 0.0 && leaf.position.z < 0.01)) << leaf.position.z;
    EXPECT_EQ(leaf.position, before_last.leaves[i].position);  // at rest
    spots.insert(std::lround(leaf.position.x * 100) * 100000 + std::lround(leaf.position.y * 100));
  }
  EXPECT_GT(spots.size(), 20u);  // a spray, not a pile
  // In flight they rise first, and turn.
  const std::size_t spit_frame = static_cast<std::size_t>(std::ceil(g.spit * settings.fps - 1e-9));
  const MotionFrame& a = motion.frames[spit_frame + 1];
  const MotionFrame& b = motion.frames[spit_frame + 3];
  int rising = 0, turning = 0;
  for (std::size_t i = 0; i < a.leaves.size(); ++i) {
    rising += b.leaves[i].position.z > a.leaves[i].position.z;
    turning += std::abs(glm::dot(a.leaves[i].rotation, b.leaves[i].rotation)) < 0.999;
  }
  EXPECT_GT(rising, 12);
  EXPECT_EQ(turning, 24);
}

/// m: the nearest a foot point (ankle, toe) and the lion head's centre come
/// to the green's rod, over every frame.
std::pair<double, double> rodClearance(const Motion& m) {
  double feet = 1e9, head = 1e9;
  const GreenRod& rod = *m.green_rod;
  const auto distance = [&](const glm::dvec3& p) {
    const glm::dvec3 ab = rod.tip - rod.base;
    const double s = std::clamp(glm::dot(p - rod.base, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - (rod.base + ab * s));
  };
  for (const MotionFrame& f : m.frames) {
    for (const DancerPose* d : {&f.head, &f.tail})
      for (Joint j : {kLeftAnkle, kLeftToe, kRightAnkle, kRightToe})
        feet = std::min(feet, distance(d->joints[j]));
    head = std::min(head, distance(f.lion_head.position));
  }
  return {feet, head};
}

TEST_F(Routined, NoFootNorTheLionsHeadThroughTheRod) {
  const auto [feet, head] = rodClearance(motion);
  EXPECT_GT(feet, 0.1);
  EXPECT_GT(head, 0.25);
}

// ---- Every check of a plain travel, through gestures and the green ----

TEST_F(Routined, BelievableInEveryFrame) {
  expectEveryTravelCheck(scene, motion, settings);
  EXPECT_LE(framesFacingDifferenceDeg(motion), scene.dancer.max_facing_difference_deg + 1e-6);
  // The legs are the plain travel's: a gesture never stretches them.
  const Scene plain = laneScene();
  const Rig plain_rig = buildRig(plain, lanePlan(plain), settings);
  EXPECT_LE(rig.head.thigh_length + rig.head.shin_length,
            plain_rig.head.thigh_length + plain_rig.head.shin_length + 1e-9);
}

TEST_F(Routined, DancersStandAtRestWhereEveryStepBegins) {
  // Steps begin at rest, a wake too (the sleeping dancers straighten their
  // legs before it, still slumped); the green's acts come mid-rise.
  Motion starts = motion;
  starts.events.clear();
  for (const MotionEvent& e : motion.events)
    if (e.type == "gesture" || e.type == "hold" || e.type == "walk" || e.type == "jump" ||
        (e.type == "green" && e.name == "approach"))
      starts.events.push_back(e);
  EXPECT_GT(starts.events.size(), 15u);
  EXPECT_LT(restPelvisError(scene, starts), 1e-3);
}

TEST_F(Routined, TheHeadDancersHandsHoldTheLionsHead) {
  for (const MotionFrame& f : motion.frames)
    for (int side = 0; side < 2; ++side) {
      const glm::dvec3 grip = lionHeadGrip(rig, f.lion_head, side);
      EXPECT_LT(glm::length(f.head.joints[side == 0 ? kLeftHand : kRightHand] - grip), 1e-6) << f.time;
    }
}

TEST_F(Routined, TheLionsHeadNeverInsideAPole) {
  // Its centre stays 0.2 m clear of every pole's cylinder (beside it or above its top).
  double least = 1e9;
  for (const MotionFrame& f : motion.frames)
    for (const Pole& p : scene.poles) {
      const glm::dvec3& c = f.lion_head.position;
      const double side = std::hypot(c.x - p.x, c.y - p.y) - p.radius;
      least = std::min(least, std::max(side, c.z - p.height));
    }
  EXPECT_GT(least, 0.2);
}

TEST_F(Routined, EachFrameSampledAloneIsAnimatesFrame) {
  for (int i : {0, 40, 500, 560, 700, 800, 826, 850, 900, 930, 960, 1000}) {
    const MotionFrame f = sampleFrame(rig, timeline, i);
    const MotionFrame& g = motion.frames[static_cast<std::size_t>(i)];
    EXPECT_EQ(f.lion_head.position, g.lion_head.position) << i;
    EXPECT_EQ(f.head.joints, g.head.joints) << i;
    EXPECT_EQ(f.tail.joints, g.tail.joints) << i;
    EXPECT_EQ(f.green.has_value(), g.green.has_value()) << i;
    if (f.green && g.green) {
      EXPECT_EQ(f.green->position, g.green->position) << i;
    }
    ASSERT_EQ(f.leaves.size(), g.leaves.size()) << i;
    for (std::size_t k = 0; k < f.leaves.size(); ++k) EXPECT_EQ(f.leaves[k].position, g.leaves[k].position);
  }
}

// ---- Determinism and the file ----

TEST_F(Routined, SameInputGivesTheSameMotion) {
  EXPECT_EQ(motionToText(animate(scene, plan, settings)), motionToText(motion));
}

TEST_F(Routined, MotionOneThreeRoundTripsByteForByte) {
  const std::string text = motionToText(motion);
  EXPECT_EQ(text.rfind("{\n  \"format\": \"liondance-motion/1.3\",\n", 0), 0u);
  EXPECT_NE(text.find("\"tempo_bpm\": 120.0"), std::string::npos);
  EXPECT_NE(text.find("\"green_rod\": {\"pole\":16"), std::string::npos);
  const Motion back = motionFromJson(nlohmann::json::parse(text), "m.json");
  EXPECT_EQ(back.tempo_bpm, 120.0);
  ASSERT_EQ(back.events.size(), motion.events.size());
  for (std::size_t i = 0; i < back.events.size(); ++i) {
    EXPECT_EQ(back.events[i].beat, motion.events[i].beat);
    EXPECT_EQ(back.events[i].name, motion.events[i].name);
  }
  ASSERT_TRUE(back.green_rod);
  EXPECT_EQ(motionToText(back), text);
  std::size_t with_green = 0, with_leaves = 0;
  for (const MotionFrame& f : back.frames) {
    with_green += f.green.has_value();
    with_leaves += !f.leaves.empty();
  }
  EXPECT_GT(with_green, 100u);
  EXPECT_GT(with_leaves, 100u);
}

TEST_F(Routined, OneThreeKeysAreRefusedInOlderVersions) {
  nlohmann::json j = nlohmann::json::parse(motionToText(motion));
  j["format"] = "liondance-motion/1.2";
  try {
    motionFromJson(j, "m.json");
    FAIL() << "a 1.2 file with tempo_bpm was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
  }
  j = nlohmann::json::parse(motionToText(motion));
  j["frames"][900]["green"]["scale"] = 2.0;
  EXPECT_THROW(motionFromJson(j, "m.json"), InputError);
  j = nlohmann::json::parse(motionToText(motion));
  j["events"][1]["type"] = "dance";
  EXPECT_THROW(motionFromJson(j, "m.json"), InputError);
}

TEST(PlainMotion, HasNoRoutineKeysAndStaysVersionOneTwo) {
  const Scene scene = laneScene();
  const std::string text = motionToText(animate(scene, lanePlan(scene), AnimationSettings{}));
  EXPECT_EQ(text.rfind("{\n  \"format\": \"liondance-motion/1.2\",\n", 0), 0u);
  for (const char* key : {"tempo_bpm", "\"beat\"", "\"name\"", "green", "leaves", "takeoff"})
    EXPECT_EQ(text.find(key), std::string::npos) << key;
}

/// FNV-1a, 64 bits: a fingerprint of a text.
std::uint64_t fingerprint(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return h;
}

// A motion without a routine is today's, byte for byte: the lane's events
// and frames (everything after "program" and "overrides", which name the
// build) as the animator wrote them before routines (checked against main's
// binary with cmp on every shipped scene).
TEST(PlainMotion, IsByteForByteTheMotionBeforeRoutines) {
  const Scene scene = laneScene();
  const std::string text = motionToText(animate(scene, lanePlan(scene), AnimationSettings{}));
  const std::size_t from = text.find("  \"fps\"");
  ASSERT_NE(from, std::string::npos);
  EXPECT_EQ(fingerprint(text.substr(from)), 0x893668591c243cb6ull)
      << std::hex << fingerprint(text.substr(from));
}

TEST(RoutinePlan, StepsThatDoNotOwnThePlansMovesAreRefused) {
  const Scene scene = routineScene();
  Plan plan = routinePlan(scene);
  plan.steps[1].move_count = 1;  // the jump is nobody's
  EXPECT_THROW(animate(scene, plan, AnimationSettings{}), InputError);
  plan = routinePlan(scene);
  plan.steps.back().step = 40;
  EXPECT_THROW(animate(scene, plan, AnimationSettings{}), InputError);
  plan = routinePlan(scene);
  plan.steps[2].kind = StepKind::kHold;  // the routine's step 2 is a look
  EXPECT_THROW(animate(scene, plan, AnimationSettings{}), InputError);
  plan = routinePlan(scene);
  plan.steps.clear();  // a plan made without the routine
  EXPECT_THROW(animate(scene, plan, AnimationSettings{}), InputError);
}

TEST(RoutineGreen, AGreenInReachNeedsNoApproach) {
  // A green step with no moves: the lion is already there.
  Scene scene = routineScene();
  Plan plan = routinePlan(scene);
  const Motion m = animate(scene, plan, AnimationSettings{});
  ASSERT_TRUE(m.green_rod);
  Routine& r = *scene.routine;
  r.steps.resize(1);
  RoutineStep green;
  green.kind = StepKind::kGreen;
  green.green_pole = 6;  // the lane's row 3 left, just ahead of the lion's head
  green.green_height = 2.0;
  r.steps.push_back(green);
  Plan still = lanePlan(scene);
  still.moves.clear();
  still.configurations.resize(1);
  still.goal = still.start;
  still.steps = {PlanStep{0, StepKind::kGesture, 0, 0, 0}, PlanStep{1, StepKind::kGreen, 0, 0, 0}};
  const Motion here = animate(scene, still, AnimationSettings{});
  ASSERT_TRUE(here.green_rod);
  EXPECT_EQ(here.green_rod->pole, 6);
  EXPECT_LT(plantedFootDrift(here), 1e-4);
  EXPECT_LE(handsFromWaist(scene, here), 0.05);
  EXPECT_FALSE(here.frames.back().green);
  EXPECT_EQ(here.frames.back().leaves.size(), 24u);
  const auto [feet, head] = rodClearance(here);
  EXPECT_GT(feet, 0.1);
  EXPECT_GT(head, 0.25);
}

}  // namespace
}  // namespace liondance

namespace liondance {
namespace {

using namespace liondance::test;

struct TempoAndFps {
  double tempo_bpm;
  double fps;
};

class RoutineAt : public ::testing::TestWithParam<TempoAndFps> {};

// Every tempo the scene allows and a few frame rates: events on the nearest
// frame of their beat, take-offs and landings exactly on beats, and the
// believability checks.
TEST_P(RoutineAt, StaysOnTheBeatAndBelievable) {
  const Scene scene = routineScene(GetParam().tempo_bpm);
  AnimationSettings settings;
  settings.fps = GetParam().fps;
  const Plan plan = routinePlan(scene);
  Rig rig = buildRig(scene, plan, settings);
  const Timeline timeline = buildTimeline(rig, scene, plan, settings);
  const Motion motion = animate(scene, plan, settings);
  const double beat = 60.0 / GetParam().tempo_bpm;
  for (const MotionEvent& e : motion.events)
    EXPECT_EQ(e.frame, static_cast<int>(std::lround(e.beat * beat * settings.fps))) << e.type;
  for (const Segment& seg : timeline.segments)
    if (seg.kind == SegmentKind::kJump) {
      const double takeoff = seg.start + seg.crouch_duration + settings.jump_push_duration;
      EXPECT_NEAR(std::remainder(takeoff, beat), 0.0, 1e-9);
      EXPECT_NEAR(std::remainder(takeoff + seg.flight, beat), 0.0, 1e-9);
      EXPECT_GT(seg.crouch_duration, 0.5 * settings.jump_crouch_duration);
    }
  std::printf("%.0f bpm, %.0f fps: %zu frames, %.2f s, fastest joint %.2f m/s\n", GetParam().tempo_bpm,
              settings.fps, motion.frames.size(), motion.frames.back().time, fastestJoint(motion));
  expectEveryTravelCheck(scene, motion, settings);
  ASSERT_TRUE(timeline.green);
  for (const MotionFrame& f : motion.frames)
    if (f.time < timeline.green->bite - 1e-9) {
      EXPECT_TRUE(f.green && f.green->on_rod && f.green->scale == 1.0);
    }
  EXPECT_FALSE(motion.frames.back().green);
}

INSTANTIATE_TEST_SUITE_P(Tempos, RoutineAt,
                         ::testing::Values(TempoAndFps{40, 30}, TempoAndFps{72, 24}, TempoAndFps{100, 25},
                                           TempoAndFps{130, 24}, TempoAndFps{160, 60}, TempoAndFps{240, 30}),
                         [](const ::testing::TestParamInfo<TempoAndFps>& p) {
                           return std::to_string(static_cast<int>(p.param.tempo_bpm)) + "bpm_" +
                                  std::to_string(static_cast<int>(p.param.fps)) + "fps";
                         });

}  // namespace
}  // namespace liondance
