// The drums' two stages apart: the score (which strokes, when, how loud)
// from small motions made here, and the synthesis and the WAV bytes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "liondance/audio/drums.h"
#include "liondance/audio/wav.h"

namespace liondance::test {
namespace {

/// `count` frames at 30 fps, all four feet on poles.
Motion standing(int count, double tempo_bpm = 0.0) {
  Motion m;
  m.scene = "test";
  m.fps = 30.0;
  m.tempo_bpm = tempo_bpm;
  for (int i = 0; i < count; ++i) {
    MotionFrame f;
    f.time = i / m.fps;
    f.head.contact_left = 0;
    f.head.contact_right = 1;
    f.tail.contact_left = 2;
    f.tail.contact_right = 3;
    m.frames.push_back(f);
  }
  return m;
}

/// Both of a dancer's feet off the poles over frames [from, to).
void fly(Motion& m, bool head, int from, int to) {
  for (int i = from; i < to; ++i) {
    DancerPose& d = head ? m.frames[i].head : m.frames[i].tail;
    d.contact_left = d.contact_right = kNoPole;
  }
}

MotionEvent event(int frame, const std::string& type, int beat = -1, const std::string& name = "") {
  MotionEvent e;
  e.frame = frame;
  e.type = type;
  e.beat = beat;
  e.name = name;
  return e;
}

std::vector<const DrumHit*> hitsOf(const DrumScore& s, Instrument instrument) {
  std::vector<const DrumHit*> out;
  for (const DrumHit& h : s.hits)
    if (h.instrument == instrument) out.push_back(&h);
  return out;
}

const DrumHit* hitAt(const DrumScore& s, Instrument instrument, double time) {
  for (const DrumHit& h : s.hits)
    if (h.instrument == instrument && std::abs(h.time - time) < 1e-9) return &h;
  return nullptr;
}

// --- flights -----------------------------------------------------------------

TEST(DancerFlights, TakeOffAndLandingAreHalfAFrameBeforeTheChange) {
  Motion m = standing(60);
  fly(m, true, 20, 35);
  fly(m, false, 21, 36);
  const std::vector<Flight> flights = dancerFlights(m);
  ASSERT_EQ(flights.size(), 2u);
  EXPECT_TRUE(flights[0].head);
  EXPECT_NEAR(flights[0].take_off, 19.5 / 30.0, 1e-12);
  EXPECT_NEAR(flights[0].landing, 34.5 / 30.0, 1e-12);
  EXPECT_FALSE(flights[1].head);
  EXPECT_NEAR(flights[1].take_off, 20.5 / 30.0, 1e-12);
}

TEST(LionJumps, TheLionLeavesWithTheFirstDancerAndLandsWithTheFirstBack) {
  Motion m = standing(90);
  fly(m, true, 20, 35);
  fly(m, false, 23, 38);  // the tail a tenth of a second after the head
  fly(m, true, 60, 70);
  fly(m, false, 85, 90);  // still in the air at the end
  const std::vector<Flight> jumps = lionJumps(m);
  ASSERT_EQ(jumps.size(), 3u);
  EXPECT_NEAR(jumps[0].take_off, 19.5 / 30.0, 1e-12);
  EXPECT_NEAR(jumps[0].landing, 34.5 / 30.0, 1e-12);
  EXPECT_TRUE(jumps[0].lands);
  EXPECT_NEAR(jumps[1].take_off, 59.5 / 30.0, 1e-12);
  EXPECT_FALSE(jumps[2].head);
  EXPECT_FALSE(jumps[2].lands);
}

TEST(DancerFlights, OneFootUpIsNoFlight) {
  Motion m = standing(30);
  for (int i = 5; i < 15; ++i) m.frames[i].head.contact_left = kNoPole;
  EXPECT_TRUE(dancerFlights(m).empty());
}

// --- the score -----------------------------------------------------------------

TEST(ScoreDrums, WithoutATempoBeatsAt120FromZeroAndAccentsAtTheEvents) {
  Motion m = standing(90);  // 3 s
  m.events = {event(0, "hold"), event(20, "walk"), event(41, "turn")};
  const DrumScore s = scoreDrums(m);
  EXPECT_EQ(s.tempo_bpm, 120.0);
  EXPECT_NEAR(s.duration, 3.0, 1e-12);
  ASSERT_EQ(s.accents.size(), 3u);
  EXPECT_NEAR(s.accents[1].time, 20 / 30.0, 1e-12);
  EXPECT_EQ(s.accents[2].what, "turn");
  // Each accent is a full drum stroke; the turn's has the cymbals too.
  for (const DrumAccent& a : s.accents) ASSERT_NE(hitAt(s, Instrument::kDrum, a.time), nullptr) << a.time;
  EXPECT_NE(hitAt(s, Instrument::kCymbals, 41 / 30.0), nullptr);
  // The groove: the drum on the beats away from the accents, far quieter.
  const DrumHit* beat_2_5 = hitAt(s, Instrument::kDrum, 2.5);
  ASSERT_NE(beat_2_5, nullptr);
  EXPECT_LT(beat_2_5->level, 0.4);
  EXPECT_EQ(hitAt(s, Instrument::kDrum, 1.5), nullptr) << "1.5 s is 0.13 s after the turn's accent";
  EXPECT_TRUE(std::is_sorted(s.hits.begin(), s.hits.end(),
                             [](const DrumHit& a, const DrumHit& b) { return a.time < b.time; }));
}

TEST(ScoreDrums, NoGrooveStrokeCrowdsAnAccent) {
  Motion m = standing(300);
  for (int f = 7; f < 290; f += 23) m.events.push_back(event(f, "walk"));
  const DrumScore s = scoreDrums(m);
  for (const DrumHit& h : s.hits) {
    if (h.level >= 0.8) continue;
    for (const DrumAccent& a : s.accents) {
      EXPECT_FALSE(h.time > a.time - 0.09 && h.time < a.time + 0.16)
          << "a stroke at " << h.time << " beside the accent at " << a.time;
    }
  }
}

TEST(ScoreDrums, AJumpRollsIntoItsTakeOffAndCrashesOnItsLanding) {
  Motion m = standing(120);
  m.events = {event(30, "jump")};
  fly(m, true, 45, 70);
  fly(m, false, 46, 71);
  const DrumScore s = scoreDrums(m);
  const double take_off = 44.5 / 30.0, landing = 69.5 / 30.0;
  ASSERT_EQ(s.accents.size(), 2u) << "the jump's event is no accent; the lion jumps once";
  EXPECT_NEAR(s.accents[0].time, take_off, 1e-12);
  EXPECT_EQ(s.accents[0].what, "take-off");
  EXPECT_NEAR(s.accents[1].time, landing, 1e-12);
  EXPECT_EQ(s.accents[1].what, "landing");
  EXPECT_NE(hitAt(s, Instrument::kCymbals, take_off), nullptr);
  EXPECT_NE(hitAt(s, Instrument::kCrash, landing), nullptr);
  // The roll: drum strokes an eighth of a beat apart from the jump's event
  // (1 s) up to a gap before the take-off, growing, all under an accent.
  std::vector<const DrumHit*> roll;
  for (const DrumHit* h : hitsOf(s, Instrument::kDrum))
    if (h->time >= 1.0 - 1e-9 && h->time < take_off) roll.push_back(h);
  ASSERT_GE(roll.size(), 5u);
  for (std::size_t i = 1; i < roll.size(); ++i) {
    EXPECT_NEAR(roll[i]->time - roll[i - 1]->time, 0.5 / 8, 1e-9);
    EXPECT_GT(roll[i]->level, roll[i - 1]->level);
  }
  EXPECT_LT(roll.back()->level, 0.4);
  EXPECT_NEAR(take_off - roll.back()->time, 2 * 0.5 / 8, 1e-9);
}

TEST(ScoreDrums, ARoutinesTakeOffAndLandingEventsAreTheContactsOnes) {
  Motion m = standing(90, 120.0);  // a beat is 15 frames
  m.events = {event(15, "jump", 1), event(30, "takeoff", 2), event(60, "landing", 4)};
  fly(m, true, 30, 60);
  fly(m, false, 33, 63);
  const DrumScore s = scoreDrums(m);
  ASSERT_EQ(s.accents.size(), 2u);
  EXPECT_EQ(s.accents[0].time, 1.0);
  EXPECT_EQ(s.accents[0].what, "take-off");
  EXPECT_EQ(s.accents[1].time, 2.0);
  EXPECT_EQ(s.accents[1].what, "landing");
}

TEST(ScoreDrums, CuesCloserThanTheSpacingAreOneAccent) {
  Motion m = standing(60);
  m.events = {event(30, "turn"), event(30, "walk"), event(31, "hold")};
  const DrumScore s = scoreDrums(m);
  ASSERT_EQ(s.accents.size(), 1u);
  EXPECT_EQ(s.accents[0].what, "turn+walk+hold");
}

TEST(ScoreDrums, ARoutinesEventsFallOnTheirExactBeats) {
  Motion m = standing(150, 100.0);  // a beat is 0.6 s
  m.events = {event(0, "hold", 0), event(18, "gesture", 1, "bow"), event(54, "bite", 3),
              event(72, "spit", 4)};
  // In the air from the frame nearest beat 5 (3 s) to beat 6's.
  fly(m, true, 90, 108);
  const DrumScore s = scoreDrums(m);
  EXPECT_EQ(s.tempo_bpm, 100.0);
  std::vector<double> times;
  for (const DrumAccent& a : s.accents) times.push_back(a.time);
  const std::vector<double> beats{0.0, 0.6, 1.8, 2.4, 3.0, 3.6};
  ASSERT_EQ(times.size(), beats.size());
  for (std::size_t i = 0; i < beats.size(); ++i) EXPECT_NEAR(times[i], beats[i], 1e-12) << i;
  // The gong at the bite (and the bow); a crash on the spit.
  EXPECT_NE(hitAt(s, Instrument::kGong, 1.8), nullptr);
  EXPECT_NE(hitAt(s, Instrument::kGong, 0.6), nullptr);
  EXPECT_NE(hitAt(s, Instrument::kCrash, 2.4), nullptr);
  EXPECT_NE(hitAt(s, Instrument::kCrash, 3.6), nullptr) << "the landing";
}

TEST(ScoreDrums, HitsStayInsideTheClip) {
  Motion m = standing(30);
  m.events = {event(29, "walk"), event(45, "walk")};  // the second past the last frame
  fly(m, true, 20, 30);                               // ends in the air: no landing
  const DrumScore s = scoreDrums(m);
  for (const DrumHit& h : s.hits) EXPECT_LT(h.time, s.duration);
  for (const DrumAccent& a : s.accents) EXPECT_NE(a.what, "landing");
}

// --- the synthesis -----------------------------------------------------------

TEST(SynthesiseDrums, AsLongAsTheClipAndTheSameEachTime) {
  Motion m = standing(100);
  m.events = {event(10, "walk"), event(40, "bite"), event(70, "turn")};
  fly(m, true, 50, 60);
  const DrumScore s = scoreDrums(m);
  const AudioBuffer a = synthesiseDrums(s), b = synthesiseDrums(s);
  EXPECT_EQ(a.sample_rate, 48000);
  EXPECT_EQ(a.channels, 2);
  EXPECT_EQ(a.frames(), 160000u);  // 100 frames at 30 fps
  EXPECT_EQ(a.samples, b.samples);
  for (float v : a.samples) ASSERT_TRUE(v >= -1.0f && v <= 1.0f);
}

TEST(SynthesiseDrums, SilentBeforeTheFirstStrokeAndAccentsLouderThanTheGroove) {
  DrumScore s;
  s.duration = 2.0;
  s.hits = {{0.5, Instrument::kDrum, 0.22, 0.0}, {1.2, Instrument::kDrum, 1.0, 0.0}};
  const AudioBuffer a = synthesiseDrums(s);
  const auto peak = [&](double from, double to) {
    float p = 0.0f;
    for (std::size_t i = static_cast<std::size_t>(from * 48000) * 2;
         i < static_cast<std::size_t>(to * 48000) * 2; ++i)
      p = std::max(p, std::abs(a.samples[i]));
    return p;
  };
  EXPECT_EQ(peak(0.0, 0.5), 0.0f);
  EXPECT_GT(peak(1.2, 1.3), 3.0f * peak(0.5, 0.6));
}

TEST(SynthesiseDrums, EveryInstrumentSounds) {
  for (const Instrument i :
       {Instrument::kDrum, Instrument::kRim, Instrument::kCymbals, Instrument::kCrash, Instrument::kGong}) {
    DrumScore s;
    s.duration = 1.0;
    s.hits = {{0.1, i, 1.0, 0.0}};
    const AudioBuffer a = synthesiseDrums(s);
    double energy = 0.0;
    for (float v : a.samples) energy += static_cast<double>(v) * v;
    EXPECT_GT(energy, 1.0) << static_cast<int>(i);
  }
}

TEST(SynthesiseDrums, ADampedStrokeStopsRinging) {
  DrumScore s;
  s.duration = 1.0;
  s.hits = {{0.0, Instrument::kCrash, 1.0, 0.2}};
  const AudioBuffer damped = synthesiseDrums(s);
  s.hits[0].damp_after = 0.0;
  const AudioBuffer ringing = synthesiseDrums(s);
  const auto peakAfter = [](const AudioBuffer& a, double t) {
    float p = 0.0f;
    for (std::size_t i = static_cast<std::size_t>(t * 48000) * 2; i < a.samples.size(); ++i)
      p = std::max(p, std::abs(a.samples[i]));
    return p;
  };
  EXPECT_LT(peakAfter(damped, 0.4), 0.01f * peakAfter(ringing, 0.4));
}

// --- the WAV file ----------------------------------------------------------------

std::uint32_t le32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
  return v;
}

TEST(EncodeWav, RiffPcm16StereoAt48kHzTheSameBytesEachTime) {
  AudioBuffer a;
  a.samples = {0.0f, 0.5f, -0.5f, 1.0f, -1.0f, 0.25f};
  const std::string bytes = encodeWav(a);
  EXPECT_EQ(bytes, encodeWav(a));
  ASSERT_GE(bytes.size(), 44u + 12u);
  EXPECT_EQ(bytes.substr(0, 4), "RIFF");
  EXPECT_EQ(bytes.substr(8, 4), "WAVE");
  EXPECT_EQ(le32(bytes, 4), bytes.size() - 8);
  const std::size_t fmt = bytes.find("fmt ");
  ASSERT_NE(fmt, std::string::npos);
  EXPECT_EQ(le32(bytes, fmt + 8) & 0xffff, 1u);  // PCM
  EXPECT_EQ(le32(bytes, fmt + 8) >> 16, 2u);     // channels
  EXPECT_EQ(le32(bytes, fmt + 12), 48000u);      // sample rate
  EXPECT_EQ(le32(bytes, fmt + 20) >> 16, 16u);   // bits per sample
  const std::size_t data = bytes.find("data");
  ASSERT_NE(data, std::string::npos);
  ASSERT_EQ(le32(bytes, data + 4), 12u);
  // 0.5 -> round(0.5 * 32767) = 16384; -1 -> -32767
  EXPECT_EQ(static_cast<unsigned char>(bytes[data + 10]), 0x00);
  EXPECT_EQ(static_cast<unsigned char>(bytes[data + 11]), 0x40);
  EXPECT_EQ(static_cast<unsigned char>(bytes[data + 16]), 0x01);
  EXPECT_EQ(static_cast<unsigned char>(bytes[data + 17]), 0x80);
}

TEST(SaveWav, AFailedWriteThrowsNamingThePathAndLeavesNoFile) {
  AudioBuffer a;
  a.samples.assign(96000, 0.1f);
  const std::string path = "/nonexistent/liondance_drums_test/d.wav";
  try {
    saveWav(path, a);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace liondance::test
