// Animating a 100-move plan at 60 fps: 90 walks of one row and 10 jumps of
// two rows down a long lane (goal: under 50 ms per animation), writing its
// motion file and reading it back with the strict reader.

#include <benchmark/benchmark.h>

#include "liondance/animator/animator.h"
#include "liondance/animator/gltf_export.h"
#include "liondance/animator/motion_io.h"
#include "liondance/base/json.h"
#include "test_scenes.h"

namespace liondance {
namespace {

using test::leftPole;
using test::rightPole;
using test::rows;

Plan longPlan(const Scene& scene, int moves) {
  Plan p;
  p.scene = scene.name;
  p.status = SearchStatus::kFound;
  int head = 2, tail = 0;
  p.configurations.push_back(rows(head, tail));
  for (int k = 0; k < moves; ++k) {
    Move m;
    if (k % 10 == 9) {
      m.type = MoveType::kJump;
      head += 2;
      tail += 2;
    } else {
      m.type = MoveType::kWalk;
      m.order = WalkOrder::kHeadLeftTailRightFirst;
      m.via = {leftPole(head + 1), rightPole(head), leftPole(tail), rightPole(tail + 1)};
      ++head;
      ++tail;
    }
    p.moves.push_back(m);
    p.configurations.push_back(rows(head, tail));
  }
  p.start = p.configurations.front();
  p.goal = p.configurations.back();
  return p;
}

struct Fixture {
  Scene scene = test::laneScene(120);
  Plan plan = longPlan(scene, 100);
  AnimationSettings settings = [] {
    AnimationSettings s;
    s.fps = 60;
    return s;
  }();
};

void BM_Animate100MovesAt60Fps(benchmark::State& state) {
  const Fixture f;
  std::size_t frames = 0;
  for (auto _ : state) {
    const Motion m = animate(f.scene, f.plan, f.settings);
    frames = m.frames.size();
    benchmark::DoNotOptimize(m.frames.data());
  }
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_Animate100MovesAt60Fps)->Unit(benchmark::kMillisecond);

void BM_MotionToText100Moves(benchmark::State& state) {
  const Fixture f;
  const Motion m = animate(f.scene, f.plan, f.settings);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = motionToText(m);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_MotionToText100Moves)->Unit(benchmark::kMillisecond);

// Parsing the text and checking every key and number, as loadMotion does.
void BM_MotionFromText100Moves(benchmark::State& state) {
  const Fixture f;
  const std::string text = motionToText(animate(f.scene, f.plan, f.settings));
  std::size_t frames = 0;
  for (auto _ : state) {
    const Motion m = motionFromJson(parseJsonText(text, "bench.json"), "bench.json");
    frames = m.frames.size();
    benchmark::DoNotOptimize(m.frames.data());
  }
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_MotionFromText100Moves)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace liondance
