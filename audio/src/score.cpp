// From a motion to the drummer's score: the groove on the beats, the
// accents where the lion acts, the roll into each take-off (audio/README.md).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <tuple>
#include <vector>

#include "liondance/audio/drums.h"

namespace liondance {

namespace {

constexpr double kDefaultTempo = 120.0;  // bpm, for a motion without a routine

// The groove's loudness: far under an accent's 1, so that a listener (and an
// onset detector) hears the lion's actions above the beat.
constexpr double kDownbeat = 0.30;   // the drum on the first beat of a bar of 4
constexpr double kBeat = 0.22;       // the drum on the other beats
constexpr double kPickup = 0.15;     // the drum's "and" after the third beat
constexpr double kRimLevel = 0.16;   // the rim on the "and" after the first beat
constexpr double kOffCymbal = 0.12;  // the cymbals on the off-beats of beats 2 and 4
constexpr double kSoftGong = 0.16;   // the gong on the first beat of every second bar
constexpr double kFigure = 0.12;     // the rolling figure ending each phrase of four bars grows from this
constexpr double kRollFirst = 0.06;  // a roll grows from this ...
constexpr double kRollLast = 0.26;   // ... to this, one stroke before the take-off

// No groove stroke this close before (or after) an accent: the accent stands alone.
constexpr double kClearBefore = 0.09;  // seconds
constexpr double kClearAfter = 0.16;   // seconds

bool airborne(const DancerPose& pose) {
  return pose.contact_left == kNoPole && pose.contact_right == kNoPole;
}

double frameTime(const Motion& motion, int frame) {
  if (frame >= 0 && static_cast<std::size_t>(frame) < motion.frames.size())
    return motion.frames[static_cast<std::size_t>(frame)].time;
  return frame / motion.fps;
}

/// What one accent plays.
struct Voicing {
  bool drum = true;
  bool cymbals = false;
  bool crash = false;
  bool gong = false;
};

Voicing voicingOf(const std::string& what, const std::string& name) {
  Voicing v;
  if (what == "landing" || what == "spit") v.crash = true;
  if (what == "take-off" || what == "turn" || what == "gesture" || what == "green" || what == "pull")
    v.cymbals = true;
  if (what == "bite" || (what == "gesture" && name == "bow")) v.gong = true;
  if (what == "bite") v.cymbals = true;
  return v;
}

struct Cue {
  double time;
  std::string what;
  Voicing voicing;
};

}  // namespace

std::vector<Flight> dancerFlights(const Motion& motion) {
  std::vector<Flight> flights;
  const double half = motion.fps > 0.0 ? 0.5 / motion.fps : 0.0;
  for (const bool head : {true, false}) {
    std::size_t start = 0;
    bool flying = false;
    for (std::size_t i = 0; i <= motion.frames.size(); ++i) {
      const bool up =
          i < motion.frames.size() && airborne(head ? motion.frames[i].head : motion.frames[i].tail);
      if (up && !flying) start = i;
      if (!up && flying) {
        const double take_off = start > 0 ? motion.frames[start].time - half : motion.frames[start].time;
        const double landing =
            i < motion.frames.size() ? motion.frames[i].time - half : motion.frames[i - 1].time + half;
        flights.push_back({head, take_off, landing, i < motion.frames.size()});
      }
      flying = up;
    }
  }
  std::stable_sort(flights.begin(), flights.end(),
                   [](const Flight& a, const Flight& b) { return a.take_off < b.take_off; });
  return flights;
}

std::vector<Flight> lionJumps(const Motion& motion) {
  std::vector<Flight> jumps;
  double airborne_until = 0.0;  // the last landing of the jump being joined
  for (const Flight& f : dancerFlights(motion)) {
    if (!jumps.empty() && f.take_off <= airborne_until) {
      Flight& j = jumps.back();
      if (f.lands && (!j.lands || f.landing < j.landing)) j.landing = f.landing;
      j.lands = j.lands || f.lands;
      airborne_until = std::max(airborne_until, f.landing);
      continue;
    }
    jumps.push_back(f);
    airborne_until = f.landing;
  }
  return jumps;
}

DrumScore scoreDrums(const Motion& motion) {
  DrumScore score;
  score.tempo_bpm = motion.tempo_bpm > 0.0 ? motion.tempo_bpm : kDefaultTempo;
  score.duration = motion.fps > 0.0 ? static_cast<double>(motion.frames.size()) / motion.fps : 0.0;
  const double beat = 60.0 / score.tempo_bpm;
  const bool on_beat = motion.tempo_bpm > 0.0;
  // A time within a frame of a beat is that beat, in a routine's motion: the
  // animator put it there, and the frame only rounds it.
  const auto snapped = [&](double t) {
    if (!on_beat) return t;
    const double nearest = std::round(t / beat) * beat;
    return std::abs(nearest - t) <= 1.0 / motion.fps ? nearest : t;
  };

  // The cues: the events (a jump's own event is where its roll may start),
  // the lion's take-offs and landings.
  std::vector<Cue> cues;
  std::vector<double> jump_starts;
  for (const MotionEvent& e : motion.events) {
    const double t = on_beat && e.beat >= 0 ? e.beat * beat : frameTime(motion, e.frame);
    if (e.type == "jump") {
      jump_starts.push_back(t);
      continue;
    }
    // A routine's motion names its take-offs and landings as events too
    // (on the beat where the contacts below leave and return): one accent each.
    const std::string what = e.type == "takeoff" ? "take-off" : e.type;
    cues.push_back({t, what, voicingOf(what, e.name)});
  }
  for (const Flight& f : lionJumps(motion)) {
    cues.push_back({snapped(f.take_off), "take-off", voicingOf("take-off", "")});
    if (f.lands) cues.push_back({snapped(f.landing), "landing", voicingOf("landing", "")});
  }
  std::stable_sort(cues.begin(), cues.end(), [](const Cue& a, const Cue& b) { return a.time < b.time; });

  // Merged: cues within kAccentSpacing of a group's first are played with it.
  std::vector<Cue> merged;
  for (const Cue& c : cues) {
    if (c.time < 0.0 || c.time >= score.duration) continue;
    if (!merged.empty() && c.time - merged.back().time < kAccentSpacing) {
      Cue& m = merged.back();
      if (m.what.find(c.what) == std::string::npos) m.what += "+" + c.what;
      m.voicing.cymbals |= c.voicing.cymbals;
      m.voicing.crash |= c.voicing.crash;
      m.voicing.gong |= c.voicing.gong;
      continue;
    }
    merged.push_back(c);
  }

  std::vector<DrumHit>& hits = score.hits;
  for (std::size_t i = 0; i < merged.size(); ++i) {
    const Cue& c = merged[i];
    score.accents.push_back({c.time, c.what});
    // The drum and the cymbals are damped when the next accent comes, so that
    // each accent starts clean; the gong rings on.
    const double damp = i + 1 < merged.size() ? merged[i + 1].time - c.time : 0.0;
    if (c.voicing.drum) hits.push_back({c.time, Instrument::kDrum, 1.0, damp});
    if (c.voicing.crash)
      hits.push_back({c.time, Instrument::kCrash, 1.0, damp});
    else if (c.voicing.cymbals)
      hits.push_back({c.time, Instrument::kCymbals, 0.8, damp});
    if (c.voicing.gong) hits.push_back({c.time, Instrument::kGong, 1.0});
  }

  // The rolls: strokes on the drum at eighths of a beat, growing, over the two
  // beats before each take-off (from the jump's own event when it is later,
  // and clear of the accent before), the last an eighth-beat's gap before it.
  std::vector<std::pair<double, double>> rolls;  // [from, to): no groove there
  const double step = beat / 8.0;
  for (std::size_t a = 0; a < score.accents.size(); ++a) {
    if (score.accents[a].what.find("take-off") == std::string::npos) continue;
    const double take_off = score.accents[a].time;
    double from = take_off - 2.0 * beat;
    for (double j : jump_starts)
      if (j <= take_off && j > from && take_off - j >= 0.5 * beat) from = j;
    if (a > 0) from = std::max(from, score.accents[a - 1].time + kClearAfter);
    const int strokes = static_cast<int>(std::floor((take_off - from) / step + 1e-9)) - 1;
    for (int k = strokes; k >= 1; --k) {
      const double t = take_off - (k + 1) * step;
      if (t < 0.0) continue;
      const double grow = strokes > 1 ? static_cast<double>(strokes - k) / (strokes - 1) : 1.0;
      hits.push_back({t, Instrument::kDrum, kRollFirst + (kRollLast - kRollFirst) * grow, 0.0});
    }
    rolls.emplace_back(from - step, take_off);
  }

  // The groove on the beats, from time 0, except where an accent or a roll is.
  const auto clear = [&](double t) {
    for (const auto& [from, to] : rolls)
      if (t >= from && t < to) return false;
    const auto next = std::lower_bound(score.accents.begin(), score.accents.end(), t - kClearAfter,
                                       [](const DrumAccent& a, double v) { return a.time < v; });
    return next == score.accents.end() || next->time > t + kClearBefore;
  };
  const auto groove = [&](double t, Instrument instrument, double level) {
    if (t < score.duration && clear(t)) hits.push_back({t, instrument, level, 0.0});
  };
  for (int b = 0; b * beat < score.duration; ++b) {
    const double t = b * beat;
    const int in_bar = b % 4;
    if (b % 16 == 15) {
      // The end of a phrase of four bars: a rolling figure of three
      // sixteenths, growing, and a sixteenth's rest before the next phrase.
      for (int k = 0; k < 3; ++k) groove(t + 0.25 * k * beat, Instrument::kDrum, kFigure + 0.03 * k);
      continue;
    }
    groove(t, Instrument::kDrum, in_bar == 0 ? kDownbeat : kBeat);
    if (in_bar == 0 && b % 8 == 0) groove(t, Instrument::kGong, kSoftGong);
    if (in_bar == 0) groove(t + 0.5 * beat, Instrument::kRim, kRimLevel);
    if (in_bar == 1 || in_bar == 3) groove(t + 0.5 * beat, Instrument::kCymbals, kOffCymbal);
    if (in_bar == 2) groove(t + 0.5 * beat, Instrument::kDrum, kPickup);
  }

  std::stable_sort(hits.begin(), hits.end(), [](const DrumHit& a, const DrumHit& b) {
    return std::tie(a.time, a.instrument) < std::tie(b.time, b.instrument);
  });
  return score;
}

}  // namespace liondance
