// The lion's expression: its jaw and its eyelids (LOOK.md: a southern lion
// blinks, snaps its mouth, and its eyes flash as it turns). Deterministic
// functions of the timeline and the time, so any frame can be sampled alone.

#include "expression.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "curves.h"
#include "liondance/base/split_mix64.h"
#include "segment_drive.h"

namespace liondance {

namespace {

/// A smooth pulse: 1 at the centre, 0 at ±half_width and beyond.
double pulse(double x, double half_width) {
  const double s = std::fabs(x) / half_width;
  return s >= 1.0 ? 0.0 : 1.0 - smoothstep(s);
}

/// Deterministic 0..1 from an integer (splitmix64), so blinks are irregular
/// but the same on every run and every machine.
double jitter(std::uint64_t k) {
  return static_cast<double>(SplitMix64{k}.next() >> 11) * (1.0 / 9007199254740992.0);
}

/// The head dancer's take-off and landing in a jump segment (s).
void jumpTimes(const AnimationSettings& a, const Segment& seg, double& takeoff, double& landing) {
  takeoff = seg.start + seg.jump[0].delay + seg.crouch_duration + a.jump_push_duration;
  landing = takeoff + seg.flight;
}

/// A gesture's expression: the jaw it asks for and how much (jaw_weight),
/// eyelids likewise, and whether the eyes stay wide open (no blinks).
struct GestureFace {
  double jaw = 0.0, jaw_weight = 0.0;
  double eyelids = 0.0, eyelid_weight = 0.0;
  double wide = 0.0;
};

GestureFace gestureFace(const Timeline& timeline, const Segment& seg, double t) {
  GestureFace f;
  if (seg.kind != SegmentKind::kGesture || seg.duration <= 0) return f;
  const auto [tau, u, beat, beats] = gestureClock(timeline, seg, t);
  const double e = envelope(u, 0.15, 0.15);
  switch (seg.act) {
    case Act::kBow:
      f = {0.12, e, 0.0, 0.0, 0.0};
      break;
    case Act::kShake:
      f = {0.5 + 0.4 * std::sin(2 * kPi * 2 * beats * u), e, 0.0, 0.0, e};
      break;
    case Act::kLook:
      f = {0.35, e, 0.0, 0.0, e};
      break;
    case Act::kLick:
      f = {0.6 + 0.3 * std::sin(2 * kPi * 2 * beats * u), e, 0.0, 0.0, 0.0};
      break;
    case Act::kSleep: {
      const double shut = seg.times == 1 ? smoothstep(u / 0.25) : envelope(u, 0.25, 0.25);
      f = {0.08, shut, 1.0, shut, shut};
      break;
    }
    case Act::kWake: {
      // The eyes open (from sleep), then flash wide through the shiver.
      const double shut = seg.times == 1 ? 1.0 - smoothstep(u / 0.3) : 0.0;
      const double snap = u > 0.35 ? 0.3 + 0.3 * std::sin(2 * kPi * 7.0 * tau) : 0.08;
      f = {snap, envelope(u, 0.05, 0.2), 1.0, shut, envelope(u, 0.3, 0.2)};
      break;
    }
    case Act::kRise:
      f = {0.6, e, 0.0, 0.0, e};
      break;
    case Act::kGreenRise:
      // Opens wide towards the bunch.
      f = {0.95, smoothstep(u / 0.4), 0.0, 0.0, smoothstep(u / 0.4)};
      break;
    case Act::kPull:
      // The bite: snaps shut on the bunch (60 ms) and holds it.
      f = {0.95 - 0.83 * clamp01(tau / 0.06), 1.0, 0.0, 0.0, 1.0};
      break;
    case Act::kChew:
      f = {0.12 + 0.3 * (0.5 - 0.5 * std::cos(2 * kPi * 2 * beats * u)), 1.0, 0.0, 0.0, 0.0};
      break;
    case Act::kSpit:
      // Gapes at the spit, then eases back to work.
      f = {0.12 + 0.88 * std::sin(kPi * std::min(1.0, u / 0.5)), 1.0 - smoothstep((u - 0.5) / 0.5), 0.0, 0.0,
           0.0};
      if (u > 0.5) f.jaw = 0.12;
      break;
    case Act::kNone:
      break;
  }
  return f;
}

}  // namespace

LionExpression expressionAt(const Timeline& timeline, double t) {
  const AnimationSettings& a = timeline.settings;
  // At work: the jaw breathes half-open.
  double jaw = 0.25 + 0.08 * std::sin(2 * kPi * t / 2.7);
  double eyes_wide = 0.0;  // 1 suppresses blinks: the eyes flash open in a turn
  double impact = 0.0;     // the eyes squeeze shut on a landing
  // Turns first: a jump that also turns still snaps shut on its landing.
  for (const Segment& seg : timeline.segments) {
    if (seg.turn && seg.duration > 0.0) {
      // Snaps open into the turn (0.1 s), holds, and closes back by its end.
      const double s = (t - seg.start) / seg.duration;
      if (s >= 0.0 && s < 1.0) {
        const double into = clamp01((t - seg.start) / 0.1);
        const double out = s > 0.5 ? smoothstep((s - 0.5) / 0.5) : 0.0;
        jaw += (1.0 - jaw) * into * (1.0 - out);
        eyes_wide = std::max(eyes_wide, into * (1.0 - out));
      }
    }
  }
  for (const Segment& seg : timeline.segments) {
    if (seg.kind == SegmentKind::kJump && seg.jump[0].jumps) {
      double takeoff = 0.0, landing = 0.0;
      jumpTimes(a, seg, takeoff, landing);
      // Gathers (mouth shut) in the crouch, gapes in flight, snaps shut on the
      // landing (within 60 ms) and eases back to work over 0.45 s.
      if (t >= seg.start && t < takeoff) {
        jaw += (0.05 - jaw) * smoothstep(clamp01((t - seg.start) / (takeoff - seg.start)));
      } else if (t >= takeoff && t < landing) {
        jaw = 0.05 + 0.9 * smoothstep(clamp01((t - takeoff) / std::max(0.1, 0.5 * (landing - takeoff))));
      } else if (t >= landing && t < landing + 0.06) {
        jaw = 0.95 * (1.0 - clamp01((t - landing) / 0.06));
      } else if (t >= landing + 0.06 && t < landing + 0.51) {
        jaw *= smoothstep(clamp01((t - landing - 0.06) / 0.45));
      }
      impact = std::max(impact, pulse(t - landing - 0.05, 0.09));
    }
  }
  // Blinks every blink_interval s on average, ±35 %, each blink_duration long.
  double blink = 0.0;
  const double interval = a.blink_interval;
  const auto k0 = static_cast<std::int64_t>(std::floor(t / interval)) - 1;
  for (std::int64_t k = std::max<std::int64_t>(0, k0); k <= k0 + 2; ++k) {
    const double centre =
        (static_cast<double>(k) + 0.5 + 0.7 * (jitter(static_cast<std::uint64_t>(k)) - 0.5)) * interval;
    blink = std::max(blink, pulse(t - centre, 0.5 * a.blink_duration));
  }
  LionExpression e;
  if (timeline.beat > 0.0) {
    const Segment& seg = timeline.segmentAtTime(t);
    if (seg.kind == SegmentKind::kGesture) {
      const GestureFace g = gestureFace(timeline, seg, t);
      jaw += (g.jaw - jaw) * g.jaw_weight;
      eyes_wide = std::max(eyes_wide, g.wide);
      e.jaw = clamp01(jaw);
      const double lids = std::max(blink * (1.0 - eyes_wide), impact);
      e.eyelids = clamp01(lids + (g.eyelids - lids) * g.eyelid_weight);
      return e;
    }
  }
  e.jaw = clamp01(jaw);
  e.eyelids = clamp01(std::max(blink * (1.0 - eyes_wide), impact));
  return e;
}

}  // namespace liondance
