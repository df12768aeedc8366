// The instruments, procedurally: decaying sines (the drum's membrane modes,
// the gong's and the cymbals' partials), noise through resonant band-pass
// filters (the stick, the cymbals' wash, the gong's mallet), mixed in stereo.
// Only +, * and a few libm calls per hit (std::sin per sample for the drum's
// falling pitch), in a fixed order: the same score gives the same samples.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "liondance/audio/drums.h"
#include "liondance/base/split_mix64.h"

namespace liondance {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMasterGain = 0.42;
constexpr double kKnee = 0.85;  // above it a sample is softly limited (a bite's drum, crash and gong at once)
constexpr double kDampTau = 0.012;  // seconds: a damped drum or cymbal's 1/e time
constexpr double kFade = 0.01;
// A decay is followed for this many 1/e times (60 dB down), then cut.
constexpr double kRingOut = 7.0;
constexpr double kCymbalsTau = 0.28;  // seconds: the cymbals damped against the chest
constexpr double kCrashTau = 0.75;    // seconds: the cymbals let ring
constexpr double kGongTau = 1.6;      // seconds: the gong's fundamental

/// The big drum's 1/e time, seconds: a harder stroke rings longer.
double drumTau(double level) {
  return 0.14 + 0.2 * level;
}  // seconds: the clip's last samples fade out (no click at the cut)

/// A decaying sine: amplitude `amp`, frequency `freq` (Hz), 1/e time `tau` (s).
struct Mode {
  double freq;
  double amp;
  double tau;
};

/// RBJ's band-pass (constant 0 dB peak gain), direct form I.
class BandPass {
 public:
  BandPass(double freq, double q, double rate) {
    const double w = 2.0 * kPi * freq / rate;
    const double alpha = std::sin(w) / (2.0 * q);
    const double a0 = 1.0 + alpha;
    b0_ = alpha / a0;
    a1_ = -2.0 * std::cos(w) / a0;
    a2_ = (1.0 - alpha) / a0;
  }
  double operator()(double x) {
    const double y = b0_ * (x - x2_) - a1_ * y1_ - a2_ * y2_;
    x2_ = x1_;
    x1_ = x;
    y2_ = y1_;
    y1_ = y;
    return y;
  }

 private:
  double b0_, a1_, a2_;
  double x1_ = 0.0, x2_ = 0.0, y1_ = 0.0, y2_ = 0.0;
};

/// One voice being written: `out` holds its samples from its start.
class Voice {
 public:
  Voice(std::size_t length, double rate, std::uint64_t seed) : out(length, 0.0), rate_(rate), noise_{seed} {}

  /// Adds decaying sines, by rotation (no libm call per sample), each for
  /// kRingOut of its decay times.
  void modes(const Mode* list, std::size_t count, double gain) {
    for (std::size_t m = 0; m < count; ++m) {
      const Mode& mode = list[m];
      if (mode.freq >= 0.45 * rate_) continue;
      const double w = 2.0 * kPi * mode.freq / rate_;
      const double r = std::exp(-1.0 / (mode.tau * rate_));
      rotate(0, samplesFor(kRingOut * mode.tau), r * std::cos(w), r * std::sin(w), 1.0, 0.0, gain * mode.amp);
    }
  }

  /// Adds a sine whose pitch falls from freq * (1 + drop) to freq with 1/e
  /// time `drop_tau`, decaying with `tau` (a struck membrane): std::sin while
  /// the pitch falls, then by rotation from the phase it reached.
  void fallingSine(double freq, double drop, double drop_tau, double tau, double amp) {
    const double w = 2.0 * kPi * freq / rate_;
    const double d = std::exp(-1.0 / (drop_tau * rate_));
    const double r = std::exp(-1.0 / (tau * rate_));
    const std::size_t n = samplesFor(kRingOut * tau);
    const std::size_t bent = std::min(n, samplesFor(8.0 * drop_tau));  // the bend is then 0.03 % of it
    double bend = drop, env = amp, phase = 0.0;
    for (std::size_t i = 0; i < bent; ++i) {
      out[i] += env * std::sin(phase);
      phase += w * (1.0 + bend);
      bend *= d;
      env *= r;
    }
    rotate(bent, n, r * std::cos(w), r * std::sin(w), std::cos(phase), std::sin(phase), env);
  }

  /// Adds white noise through a band-pass at `freq` (Hz) with quality `q`,
  /// rising over `attack` s and decaying with `tau` s.
  void noise(double freq, double q, double attack, double tau, double amp) {
    BandPass filter(freq, q, rate_);
    const double r = std::exp(-1.0 / (tau * rate_));
    const auto rise = static_cast<std::size_t>(std::max(1.0, attack * rate_));
    double env = amp;
    const std::size_t n = std::min(out.size(), static_cast<std::size_t>(10.0 * tau * rate_) + rise);
    for (std::size_t i = 0; i < n; ++i) {
      const double shape = i < rise ? static_cast<double>(i + 1) / static_cast<double>(rise) : 1.0;
      out[i] += env * shape * filter(noise_.uniform(-1.0, 1.0));
      if (i >= rise) env *= r;
    }
  }

  std::vector<double> out;

 private:
  /// Samples in `seconds`, at most the voice's length.
  std::size_t samplesFor(double seconds) const {
    return std::min(out.size(), static_cast<std::size_t>(seconds * rate_));
  }

  /// Adds amp * Im(z) over [from, to), z starting at (re, im) and multiplied
  /// by (c + i s) each sample.
  void rotate(std::size_t from, std::size_t to, double c, double s, double re, double im, double amp) {
    for (std::size_t i = from; i < to; ++i) {
      out[i] += amp * im;
      const double next = re * c - im * s;
      im = re * s + im * c;
      re = next;
    }
  }

  double rate_;
  SplitMix64 noise_;
};

/// Seconds a voice lasts: kRingOut of its longest decay time.
double voiceLength(Instrument instrument, double level) {
  switch (instrument) {
    case Instrument::kDrum:
      return kRingOut * drumTau(level);
    case Instrument::kRim:
      return 0.2;
    case Instrument::kCymbals:
      return kRingOut * kCymbalsTau;
    case Instrument::kCrash:
      return kRingOut * kCrashTau;
    case Instrument::kGong:
      return kRingOut * kGongTau;
  }
  return 1.0;
}

/// Left and right gains: the drum in the middle, the cymbals left, the gong right.
void pan(Instrument instrument, double& left, double& right) {
  switch (instrument) {
    case Instrument::kDrum:
      left = right = 0.75;
      return;
    case Instrument::kRim:
      left = 0.68, right = 0.8;
      return;
    case Instrument::kCymbals:
    case Instrument::kCrash:
      left = 0.85, right = 0.6;
      return;
    case Instrument::kGong:
      left = 0.6, right = 0.85;
      return;
  }
  left = right = 0.7;
}

void play(Voice& v, Instrument instrument, double level) {
  switch (instrument) {
    case Instrument::kDrum: {
      // The big drum: a low membrane (its (0,1) mode falling in pitch as the
      // head relaxes, the higher modes of a circular membrane) and the
      // stick's knock; a harder stroke rings longer and brighter.
      const double f = 92.0;
      const double tau = drumTau(level);
      v.fallingSine(f, 0.55, 0.018, tau, 0.9 * level);
      const Mode higher[] = {{1.59 * f, 0.42, 0.45 * tau},
                             {2.14 * f, 0.24, 0.3 * tau},
                             {2.30 * f, 0.14, 0.25 * tau},
                             {2.65 * f, 0.12, 0.2 * tau},
                             {3.16 * f, 0.06, 0.15 * tau}};
      v.modes(higher, std::size(higher), level);
      v.noise(1700.0, 0.8, 0.0005, 0.005, (0.8 + 0.8 * level) * level);
      v.noise(4200.0, 1.0, 0.0003, 0.003, 0.9 * level * level);  // a hard stroke's crack
      v.noise(450.0, 1.2, 0.0005, 0.012, 0.9 * level);
      return;
    }
    case Instrument::kRim: {
      // The wooden rim: a dry knock.
      const Mode wood[] = {{1120.0, 0.35, 0.016}, {1730.0, 0.2, 0.01}, {2610.0, 0.1, 0.007}};
      v.modes(wood, std::size(wood), level);
      v.noise(2900.0, 2.5, 0.0003, 0.006, 1.6 * level);
      return;
    }
    case Instrument::kCymbals:
    case Instrument::kCrash: {
      // Two cymbals clashed: inharmonic partials and a wash of bright noise;
      // let ring on a landing, damped against the chest otherwise.
      const bool crash = instrument == Instrument::kCrash;
      const double tau = crash ? kCrashTau : kCymbalsTau;
      const Mode partials[] = {{527.0, 0.10, tau},         {811.0, 0.09, 0.95 * tau},
                               {1187.0, 0.08, 0.9 * tau},  {1633.0, 0.08, 0.8 * tau},
                               {2281.0, 0.07, 0.75 * tau}, {3019.0, 0.06, 0.7 * tau},
                               {3877.0, 0.05, 0.6 * tau},  {4943.0, 0.05, 0.55 * tau},
                               {6211.0, 0.04, 0.5 * tau},  {7459.0, 0.04, 0.45 * tau}};
      v.modes(partials, std::size(partials), level);
      v.noise(5200.0, 0.9, 0.0008, 0.7 * tau, 0.9 * level);
      v.noise(8600.0, 1.3, 0.0008, 0.5 * tau, 0.7 * level);
      v.noise(3400.0, 1.0, 0.0005, 0.02, 1.2 * level);  // the clash itself
      return;
    }
    case Instrument::kGong: {
      // The gong: slow partials over a mallet's soft thump.
      const double f = 262.0;
      const Mode partials[] = {{f, 0.34, kGongTau},   {1.46 * f, 0.24, 1.2}, {2.03 * f, 0.18, 0.9},
                               {2.63 * f, 0.13, 0.7}, {3.27 * f, 0.10, 0.5}, {4.11 * f, 0.07, 0.35},
                               {5.20 * f, 0.05, 0.25}};
      v.modes(partials, std::size(partials), level);
      v.noise(700.0, 0.7, 0.001, 0.01, 0.6 * level);
      return;
    }
  }
}

/// `x` unchanged up to kKnee, then bent smoothly towards 1 (never past it).
double limited(double x) {
  const double a = std::abs(x);
  if (a <= kKnee) return x;
  const double bent = kKnee + (1.0 - kKnee) * std::tanh((a - kKnee) / (1.0 - kKnee));
  return x < 0.0 ? -bent : bent;
}

}  // namespace

AudioBuffer synthesiseDrums(const DrumScore& score, int sample_rate) {
  AudioBuffer buffer;
  buffer.sample_rate = sample_rate;
  buffer.channels = 2;
  const double rate = sample_rate;
  const auto frames = static_cast<std::size_t>(std::llround(std::max(0.0, score.duration) * rate));
  std::vector<double> left(frames, 0.0), right(frames, 0.0);
  for (const DrumHit& hit : score.hits) {
    if (hit.time < 0.0 || hit.level <= 0.0) continue;
    const auto start = static_cast<std::size_t>(std::llround(hit.time * rate));
    if (start >= frames) continue;
    double seconds = voiceLength(hit.instrument, hit.level);
    if (hit.damp_after > 0.0) seconds = std::min(seconds, hit.damp_after + kRingOut * kDampTau);
    const auto length = std::min(frames - start, static_cast<std::size_t>(seconds * rate));
    // Seeded by where and what it is: a hit sounds the same whatever else plays.
    const std::uint64_t seed = (static_cast<std::uint64_t>(start) << 8) ^
                               static_cast<std::uint64_t>(hit.instrument) ^ 0x6c696f6e64616e63ull;
    Voice voice(length, rate, seed);
    play(voice, hit.instrument, hit.level);
    if (hit.damp_after > 0.0) {
      // A hand on the head or the cymbals: gone in a few tens of milliseconds.
      const double r = std::exp(-1.0 / (kDampTau * rate));
      double g = 1.0;
      for (auto i = static_cast<std::size_t>(hit.damp_after * rate); i < length; ++i)
        voice.out[i] *= (g *= r);
    }
    double gl = 0.0, gr = 0.0;
    pan(hit.instrument, gl, gr);
    for (std::size_t i = 0; i < length; ++i) {
      left[start + i] += gl * voice.out[i];
      right[start + i] += gr * voice.out[i];
    }
  }
  const auto fade = static_cast<std::size_t>(kFade * rate);
  buffer.samples.resize(2 * frames);
  for (std::size_t i = 0; i < frames; ++i) {
    const double g =
        kMasterGain * (frames - i < fade ? static_cast<double>(frames - i) / static_cast<double>(fade) : 1.0);
    buffer.samples[2 * i] = static_cast<float>(limited(g * left[i]));
    buffer.samples[2 * i + 1] = static_cast<float>(limited(g * right[i]));
  }
  return buffer;
}

}  // namespace liondance
