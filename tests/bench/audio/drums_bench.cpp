// 60 s of a routine's drums at 120 bpm (goal: under 1 s): a busy motion, an
// accent on every beat, a jump every eight beats (its roll and crash), a
// gong every sixteen; scored, synthesised at 48 kHz and encoded as a WAV.

#include <benchmark/benchmark.h>

#include "liondance/audio/drums.h"
#include "liondance/audio/wav.h"

namespace liondance {
namespace {

Motion busyMinute() {
  Motion m;
  m.scene = "bench";
  m.fps = 30.0;
  m.tempo_bpm = 120.0;
  const int frames = 60 * 30;
  for (int i = 0; i < frames; ++i) {
    MotionFrame f;
    f.time = i / m.fps;
    const int beat = i / 15;
    const bool flying = beat % 8 == 6;  // in the air over the 7th beat of every 8
    f.head.contact_left = f.head.contact_right = flying ? kNoPole : 0;
    f.tail.contact_left = f.tail.contact_right = flying ? kNoPole : 2;
    m.frames.push_back(f);
  }
  for (int beat = 0; beat < 120; ++beat) {
    MotionEvent e;
    e.frame = beat * 15;
    e.beat = beat;
    e.type = beat % 16 == 12 ? "bite" : beat % 8 == 4 ? "jump" : beat % 8 == 6 ? "hold" : "walk";
    m.events.push_back(e);
  }
  return m;
}

void BM_DrumsFor60Seconds(benchmark::State& state) {
  const Motion motion = busyMinute();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const DrumScore score = scoreDrums(motion);
    const std::string wav = encodeWav(synthesiseDrums(score));
    bytes = wav.size();
    benchmark::DoNotOptimize(wav.data());
  }
  state.counters["wav_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_DrumsFor60Seconds)->Unit(benchmark::kMillisecond);

void BM_SynthesiseOnly60Seconds(benchmark::State& state) {
  const DrumScore score = scoreDrums(busyMinute());
  for (auto _ : state) benchmark::DoNotOptimize(synthesiseDrums(score).samples.data());
  state.counters["strokes"] = static_cast<double>(score.hits.size());
}
BENCHMARK(BM_SynthesiseOnly60Seconds)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace liondance
