#pragma once
// The lion dance's percussion from a motion: the big drum (大鼓) on every
// beat, the cymbals (鈸) and the gong (鑼), and the accented hits where the
// lion does something (see audio/README.md for the rules). Two stages a test
// can inspect apart: scoreDrums (motion -> timed hits) and synthesiseDrums
// (hits -> samples). Deterministic: the same motion gives the same samples.

#include <string>
#include <vector>

#include "liondance/animator/motion.h"

namespace liondance {

/// The sample rate everything is synthesised at, Hz.
constexpr int kDrumSampleRate = 48000;

enum class Instrument {
  kDrum,     ///< the big drum's head (大鼓)
  kRim,      ///< a stroke on the drum's wooden rim (鼓邊)
  kCymbals,  ///< the pair of cymbals clashed and let ring briefly (鈸)
  kCrash,    ///< the cymbals clashed full and left to ring (a landing)
  kGong,     ///< the gong (鑼)
};

/// One stroke.
struct DrumHit {
  double time = 0.0;  ///< seconds from the motion's first frame
  Instrument instrument = Instrument::kDrum;
  double level = 1.0;  ///< loudness, 0..1: 1 an accent, about 0.1..0.3 the groove
  /// Seconds after the hit at which the player damps it (the next accent
  /// comes); 0: it rings out.
  double damp_after = 0.0;
};

/// An accented hit: where the motion's events, take-offs and landings fall.
struct DrumAccent {
  double time = 0.0;  ///< seconds from the motion's first frame
  /// What it marks: the event types ("walk", "turn", "bite", ...) and
  /// "take-off" / "landing", joined by '+' where several fall together.
  std::string what;
};

struct DrumScore {
  double tempo_bpm = 120.0;         ///< the motion's tempo, else 120
  double duration = 0.0;            ///< seconds: the clip's length, frame count / fps
  std::vector<DrumAccent> accents;  ///< sorted by time, at least kAccentSpacing apart
  std::vector<DrumHit> hits;        ///< every stroke, accents and groove, sorted by time
};

/// Accented hits closer than this (seconds) are played as one, at the first.
constexpr double kAccentSpacing = 0.06;

/// A dancer's flight, from the frames' foot contacts: a run of frames in
/// which the dancer has neither foot on a pole. Its take-off and landing are
/// the instants half a frame before the first frame in the air and the first
/// back on a pole (between the two frames of each change), in seconds.
struct Flight {
  bool head = true;  ///< the head dancer's, else the tail dancer's
  double take_off = 0.0;
  double landing = 0.0;  ///< the clip's end when the motion ends in the air
  bool lands = true;     ///< false when the motion ends in the air
};
/// Both dancers' flights, sorted by take-off (the head's first on a tie).
std::vector<Flight> dancerFlights(const Motion& motion);

/// The lion's jumps: the dancers' overlapping flights joined. The lion takes
/// off with the first dancer to leave the poles and lands with the first back
/// on them (the tail dancer may leave and land a moment after the head
/// dancer: the drummer plays the lion's jump, once). `head`: who left first.
std::vector<Flight> lionJumps(const Motion& motion);

/// The score of `motion`: its tempo (120 bpm without one), the groove on the
/// beats from time 0, the accents, a roll into each take-off, a crash on
/// each landing, the gong at each bite.
DrumScore scoreDrums(const Motion& motion);

/// Interleaved stereo samples, in [-1, 1].
struct AudioBuffer {
  int sample_rate = kDrumSampleRate;
  int channels = 2;
  std::vector<float> samples;  ///< frames() * channels values, frame by frame
  std::size_t frames() const { return channels > 0 ? samples.size() / channels : 0; }
};

/// The score played: round(duration * sample_rate) sample frames, each hit
/// synthesised (noise, resonant filters, decaying sines; the noise from
/// SplitMix64 seeded by the hit) and mixed.
AudioBuffer synthesiseDrums(const DrumScore& score, int sample_rate = kDrumSampleRate);

}  // namespace liondance
