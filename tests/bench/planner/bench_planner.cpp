// Planning time and search effort on square fields of 25 to 6400 poles,
// crossed corner to corner, and on the shipped scenes, by both searches
// (planner.search: best_first, fewest_moves).
//   build/release/tests/bench/planner/bench_planner
// Counters: expanded and generated configurations, moves in the plan, and
// peak_MiB: the most heap memory live at once during one plan (counted by
// the allocation hooks below, so it is the planner's own, not the process's).
// Targets for fewest_moves (issue 11): the competition array <= 10 ms, the
// 20 x 20 field <= 200 ms, the 80 x 80 field <= 5 s.
// Every case knows what it measures: before timing it plans once and checks
// the status and the number of moves it expects (kExpected below); a case
// that no longer matches is skipped with an error and the program exits 1,
// so a change of rules cannot leave it timing a different problem (the
// ctest bench.planner runs every fast case once).

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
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

// What each case must find: its scene's name (squareN for the fields, with
// "/walks" when walked only), then the search; -1 moves for no path.
const std::map<std::string, int> kExpected = {
    {"square25 best_first", 2},
    {"square25 fewest_moves", 2},
    {"square100 best_first", 4},
    {"square100 fewest_moves", 4},
    {"square400 best_first", 8},
    {"square400 fewest_moves", 8},
    {"square1600 best_first", 17},
    {"square1600 fewest_moves", 17},
    {"square6400 best_first", 34},
    {"square6400 fewest_moves", 34},
    {"square100/walks best_first", 29},
    {"square100/walks fewest_moves", 25},
    {"square400/walks best_first", 61},
    {"square400/walks fewest_moves", 55},
    {"square6400/walks best_first", 242},
    {"square6400/walks fewest_moves", 235},
    {"competition21 best_first", 3},
    {"competition21 fewest_moves", 3},
    {"travel best_first", 7},
    {"travel fewest_moves", 5},
    {"ring best_first", 9},
    {"ring fewest_moves", 5},
};

int mismatches = 0;

// Plans `scene` once and checks it against kExpected[key]; on a mismatch
// skips the benchmark with the reason (and main exits 1). True when it matches.
bool planAsExpected(benchmark::State& state, const Scene& scene, const std::string& key) {
  const auto expected = kExpected.find(key);
  std::string why;
  if (expected == kExpected.end()) {
    why = "no expected result for " + key;
  } else {
    const Plan plan = planScene(scene);
    const int moves = plan.status == SearchStatus::kFound ? static_cast<int>(plan.moves.size()) : -1;
    if (moves != expected->second)
      why = key + ": expected " +
            (expected->second < 0 ? std::string("no path") : std::to_string(expected->second) + " moves") +
            ", got " + nameOf(kSearchStatusNames, plan.status) +
            (moves < 0 ? std::string() : " with " + std::to_string(moves) + " moves");
  }
  if (why.empty()) return true;
  ++mismatches;
  state.SkipWithError(why.c_str());
  return false;
}

std::string keyOf(const Scene& scene) {
  return scene.name + " " + nameOf(kSearchKindNames, scene.planner.search);
}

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
  if (!planAsExpected(state, scene, keyOf(scene))) return;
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
// expands a wide plateau of equal f (80 x 80 walks only: about 370 000
// expansions). The third argument is the anytime search's first ε (x10).
void BM_SquareFieldWalksOnly(benchmark::State& state) {
  Scene scene = squareField(static_cast<int>(state.range(0)));
  scene.name += "/walks";
  scene.moves.jumps = false;
  scene.planner.search = kSearches[state.range(1)];
  scene.planner.epsilon = static_cast<double>(state.range(2)) / 10.0;
  if (!planAsExpected(state, scene, keyOf(scene))) return;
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
    ->Args({80, 0, 10})
    ->Args({80, 1, 10})
    ->ArgNames({"side", "search", "epsilon_x10"})
    ->Unit(benchmark::kMillisecond);

// A shipped scene file, planned as the command line plans it (and with
// fewest_moves when the argument is 1).
void BM_SceneFile(benchmark::State& state, const char* file) {
  Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/" + file);
  if (state.range(0) == 1) scene.planner.search = SearchKind::kFewestMoves;
  if (!planAsExpected(state, scene, keyOf(scene))) return;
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
BENCHMARK_CAPTURE(BM_SceneFile, travel, "travel.json")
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

// The number of cases that did not find what they expect.
int benchmarkMismatches() { return mismatches; }

}  // namespace liondance

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (liondance::benchmarkMismatches() > 0) {
    std::fprintf(stderr, "bench_planner: %d case(s) did not find what they measure\n",
                 liondance::benchmarkMismatches());
    return 1;
  }
  return 0;
}
