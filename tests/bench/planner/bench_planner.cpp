// Planning time and search effort on square fields of 25 to 6400 poles,
// crossed corner to corner, and on the 21-pole competition array.
//   build/release/tests/bench/planner/bench_planner
// Counters: expanded and generated configurations, moves in the plan.

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "liondance/planner/layout.h"
#include "liondance/planner/pole_graph.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"

namespace liondance {
namespace {

// A side × side grid, columns 0.6 m apart (x), rows 0.5 m apart (y): the
// lion starts in the (0, 0) corner facing +y, head on row 2, tail on row 0,
// and must reach the far corner.
Scene squareField(int side) {
  std::vector<Pole> poles;
  expandPoleEntry({{"generator", "grid"},
                   {"rows", side},
                   {"columns", side},
                   {"spacing", {0.6, 0.5}},
                   {"height", 1.5},
                   {"height_jitter", 0.1},
                   {"seed", 5}},
                  "bench", "", poles);
  Scene s;
  s.name = "square" + std::to_string(side * side);
  s.poles = std::move(poles);
  auto at = [side](int row, int column) { return static_cast<PoleIndex>(row * side + column); };
  s.start = {at(2, 0), at(2, 1), at(0, 0), at(0, 1)};
  s.goal = {at(side - 1, side - 2), at(side - 1, side - 1), at(side - 3, side - 2), at(side - 3, side - 1)};
  return s;
}

void report(benchmark::State& state, const Plan& plan) {
  state.counters["expanded"] = static_cast<double>(plan.stats.expanded);
  state.counters["generated"] = static_cast<double>(plan.stats.generated);
  state.counters["moves"] = static_cast<double>(plan.moves.size());
  state.counters["found"] = plan.status == SearchStatus::kFound ? 1 : 0;
}

void BM_SquareField(benchmark::State& state) {
  const Scene scene = squareField(static_cast<int>(state.range(0)));
  Plan plan;
  for (auto _ : state) {
    plan = planScene(scene);
    benchmark::DoNotOptimize(plan);
  }
  report(state, plan);
  state.SetLabel(std::to_string(scene.poles.size()) + " poles");
}
BENCHMARK(BM_SquareField)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);

// A shipped scene file, planned as the command line plans it.
void BM_SceneFile(benchmark::State& state, const char* file) {
  const Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/" + file);
  Plan plan;
  for (auto _ : state) {
    plan = planScene(scene);
    benchmark::DoNotOptimize(plan);
  }
  report(state, plan);
}
BENCHMARK_CAPTURE(BM_SceneFile, competition21, "competition21.json")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneFile, default, "default.json")->Unit(benchmark::kMillisecond);

void BM_LinkTenThousandPoles(benchmark::State& state) {
  std::vector<Pole> poles;
  expandPoleEntry({{"generator", "random"}, {"count", 10000}, {"area", {0, 0, 60, 60}}, {"min_gap", 0.0}},
                  "bench", "", poles);
  for (auto _ : state) {
    PoleGraph graph(poles, 0.9, 2.0);
    benchmark::DoNotOptimize(graph);
  }
}
BENCHMARK(BM_LinkTenThousandPoles)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace liondance

BENCHMARK_MAIN();
