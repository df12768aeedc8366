// Planning time and search effort on square fields of 25 to 6400 poles,
// crossed corner to corner, and on the shipped scenes, by both searches
// (planner.search: best_first, fewest_moves).
//   build/release/tests/bench/planner/bench_planner
// Counters: expanded and generated configurations, moves in the plan, and
// peak_MiB: the most heap memory live at once during one plan (counted by
// the allocation hooks below, so it is the planner's own, not the process's).
// Targets for fewest_moves (issue 11): the competition array <= 10 ms, the
// 20 x 20 field <= 200 ms, the 80 x 80 field <= 5 s.

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>

namespace {
std::atomic<std::size_t> live_bytes{0}, peak_bytes{0};
}  // namespace

void* operator new(std::size_t size) {
  void* p = std::malloc(size == 0 ? 1 : size);
  if (!p) throw std::bad_alloc();
  const std::size_t now = live_bytes += malloc_usable_size(p);
  std::size_t peak = peak_bytes.load();
  while (now > peak && !peak_bytes.compare_exchange_weak(peak, now)) {
  }
  return p;
}
void operator delete(void* p) noexcept {
  if (!p) return;
  live_bytes -= malloc_usable_size(p);
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

#include "layout.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "pole_graph.h"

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

const SearchKind kSearches[2] = {SearchKind::kBestFirst, SearchKind::kFewestMoves};

// One plan, measured for its peak heap.
Plan planMeasured(const Scene& scene, double& peak_mib) {
  const std::size_t before = live_bytes.load();
  peak_bytes = before;
  Plan plan = planScene(scene);
  peak_mib = static_cast<double>(peak_bytes.load() - before) / (1024.0 * 1024.0);
  return plan;
}

void report(benchmark::State& state, const Plan& plan, double peak_mib) {
  state.counters["peak_MiB"] = peak_mib;
  state.counters["expanded"] = static_cast<double>(plan.stats.expanded);
  state.counters["generated"] = static_cast<double>(plan.stats.generated);
  state.counters["moves"] = static_cast<double>(plan.moves.size());
  state.counters["found"] = plan.status == SearchStatus::kFound ? 1 : 0;
}

// Arguments: the field's side, then the search (0 best_first, 1 fewest_moves).
void BM_SquareField(benchmark::State& state) {
  Scene scene = squareField(static_cast<int>(state.range(0)));
  scene.planner.search = kSearches[state.range(1)];
  Plan plan;
  double peak_mib = 0.0;
  for (auto _ : state) {
    plan = planMeasured(scene, peak_mib);
    benchmark::DoNotOptimize(plan);
  }
  report(state, plan, peak_mib);
  state.SetLabel(std::to_string(scene.poles.size()) + " poles, " +
                 nameOf(kSearchKindNames, scene.planner.search));
}
BENCHMARK(BM_SquareField)
    ->ArgsProduct({{5, 10, 20, 40, 80}, {0, 1}})
    ->ArgNames({"side", "search"})
    ->Unit(benchmark::kMillisecond);

// The same fields walked only (moves.jumps false): the fewest-moves search's
// hard case. Its heuristic counts each foot's links, but a lion that may not
// walk backwards needs about twice that to cross a field diagonally, so A*
// expands a wide plateau of equal f (80 x 80 walks only: about 1.7 million
// expansions). The third argument is the anytime search's first ε (x10).
void BM_SquareFieldWalksOnly(benchmark::State& state) {
  Scene scene = squareField(static_cast<int>(state.range(0)));
  scene.moves.jumps = false;
  scene.planner.search = kSearches[state.range(1)];
  scene.planner.epsilon = static_cast<double>(state.range(2)) / 10.0;
  Plan plan;
  double peak_mib = 0.0;
  for (auto _ : state) {
    plan = planMeasured(scene, peak_mib);
    benchmark::DoNotOptimize(plan);
  }
  report(state, plan, peak_mib);
  state.counters["first_solution_expanded"] =
      plan.search.solutions.empty() ? 0.0 : static_cast<double>(plan.search.solutions.front().expanded);
  state.SetLabel(std::to_string(scene.poles.size()) + " poles, walks only, " +
                 nameOf(kSearchKindNames, scene.planner.search));
}
BENCHMARK(BM_SquareFieldWalksOnly)
    ->Args({10, 0, 10})
    ->Args({10, 1, 10})
    ->Args({20, 0, 10})
    ->Args({20, 1, 10})
    ->Args({20, 1, 30})
    ->ArgNames({"side", "search", "epsilon_x10"})
    ->Unit(benchmark::kMillisecond);

// A shipped scene file, planned as the command line plans it (and with
// fewest_moves when the argument is 1).
void BM_SceneFile(benchmark::State& state, const char* file) {
  Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/" + file);
  if (state.range(0) == 1) scene.planner.search = SearchKind::kFewestMoves;
  Plan plan;
  double peak_mib = 0.0;
  for (auto _ : state) {
    plan = planMeasured(scene, peak_mib);
    benchmark::DoNotOptimize(plan);
  }
  report(state, plan, peak_mib);
  state.SetLabel(nameOf(kSearchKindNames, scene.planner.search));
}
BENCHMARK_CAPTURE(BM_SceneFile, competition21, "competition21.json")
    ->Arg(0)
    ->Arg(1)
    ->ArgName("search")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneFile, default, "default.json")
    ->Arg(0)
    ->Arg(1)
    ->ArgName("search")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneFile, ring, "ring.json")
    ->Arg(0)
    ->Arg(1)
    ->ArgName("search")
    ->Unit(benchmark::kMillisecond);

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
