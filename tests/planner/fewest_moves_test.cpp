#include "fewest_moves.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <vector>

#include "independent_checker.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/base/split_mix64.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "search_parts.h"
#include "test_scenes.h"

namespace liondance {
namespace {

// ---------------------------------------------------------------------------
// An exhaustive breadth-first search over the moves of SPEC §4, written here
// from the resolved scene JSON. It shares no code with the planner's search
// or move generation: legality of a configuration comes from the independent
// checker (which shares none with the planner's rules), reach and rule 6 are
// computed here, and every legal configuration of the small layout is
// tabulated up front.
class IndependentBfs {
 public:
  explicit IndependentBfs(const nlohmann::json& scene) : checker_(scene) {
    for (const auto& p : scene["poles"]) xy_.push_back({p["x"].get<double>(), p["y"].get<double>()});
    n_ = static_cast<int>(xy_.size());
    const auto& m = scene["moves"];
    const double step = m["step_reach"], jump = m["jump_reach"];
    jumps_ = m["jumps"];
    when_needed_ = m["jump_policy"] == "when_needed";
    step_.resize(static_cast<std::size_t>(n_));
    jump_.resize(static_cast<std::size_t>(n_));
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j) {
        const double dx = xy_[i][0] - xy_[j][0], dy = xy_[i][1] - xy_[j][1];
        const double d2 = dx * dx + dy * dy;
        // A foot may stay, or go to a pole within reach (horizontal distance).
        if (i == j || d2 <= step * step) step_[i].push_back(j);
        if (i == j || d2 <= jump * jump) jump_[i].push_back(j);
      }
    legal_.assign(static_cast<std::size_t>(n_ * n_ * n_ * n_), 0);
    shape_.assign(static_cast<std::size_t>(n_ * n_ * n_ * n_), 0);
    for (int k = 0; k < n_ * n_ * n_ * n_; ++k) {
      legal_[k] = checker_.configuration(decode(k)).empty();
      shape_[k] = checker_.configuration(decode(k), nullptr, false).empty();
    }
  }

  using Q = std::array<int, 4>;
  int encode(const Q& q) const { return ((q[0] * n_ + q[1]) * n_ + q[2]) * n_ + q[3]; }
  Q decode(int k) const { return {k / (n_ * n_ * n_), k / (n_ * n_) % n_, k / n_ % n_, k % n_}; }
  bool legal(const Q& q) const { return legal_[static_cast<std::size_t>(encode(q))] != 0; }
  // Legal but for the facing limit and the reach, which a via takes with
  // its bodies' facings (the checker's via()).
  bool shapeLegal(const Q& q) const { return shape_[static_cast<std::size_t>(encode(q))] != 0; }
  std::vector<Q> legalConfigurations() const {
    std::vector<Q> out;
    for (int k = 0; k < n_ * n_ * n_ * n_; ++k)
      if (legal_[k]) out.push_back(decode(k));
    return out;
  }

  // Rule 6: the head's midpoint moves along the head's facing in `a`. The
  // midpoints are subtracted, not the four feet summed, so that a head that
  // does not move has D = 0 exactly (and the move is not forward).
  bool forward(const Q& a, const Q& b) const {
    const auto &hl = xy_[a[0]], &hr = xy_[a[1]];
    const double ex = hl[1] - hr[1], ey = -(hl[0] - hr[0]);
    const double dx = (xy_[b[0]][0] + xy_[b[1]][0]) / 2 - (hl[0] + hr[0]) / 2;
    const double dy = (xy_[b[0]][1] + xy_[b[1]][1]) / 2 - (hl[1] + hr[1]) / 2;
    return dx * ex + dy * ey > 0;
  }

  // Every configuration one move from the legal configuration `a`.
  std::vector<Q> successors(const Q& a) const {
    std::vector<Q> out;
    // Walks: phase 1 moves feet {0, 3} (HL+TR) or {1, 2} (HR+TL), phase 2 the
    // other two; the configuration between the phases must be legal too,
    // with the bodies' mid-step facings.
    const int orders[2][4] = {{0, 3, 1, 2}, {1, 2, 0, 3}};
    for (const auto& o : orders)
      for (int p : step_[a[o[0]]])
        for (int q : step_[a[o[1]]]) {
          Q via = a;
          via[o[0]] = p;
          via[o[1]] = q;
          if (!shapeLegal(via)) continue;
          for (int r : step_[a[o[2]]])
            for (int s : step_[a[o[3]]]) {
              Q b = via;
              b[o[2]] = r;
              b[o[3]] = s;
              if (b != a && legal(b) && forward(a, b) && checker_.via(a, via, b).empty()) out.push_back(b);
            }
        }
    if (!jumps_ || (when_needed_ && !out.empty())) return out;
    for (int p0 : jump_[a[0]])
      for (int p1 : jump_[a[1]])
        for (int p2 : jump_[a[2]])
          for (int p3 : jump_[a[3]]) {
            const Q b{p0, p1, p2, p3};
            if (b != a && legal(b) && forward(a, b)) out.push_back(b);
          }
    return out;
  }

  /// Fewest moves from `start` to every configuration (-1: unreachable).
  std::vector<int> distances(const Q& start) const {
    std::vector<int> d(legal_.size(), -1);
    std::deque<Q> queue{start};
    d[static_cast<std::size_t>(encode(start))] = 0;
    while (!queue.empty()) {
      const Q a = queue.front();
      queue.pop_front();
      const int next = d[static_cast<std::size_t>(encode(a))] + 1;
      for (const Q& b : successors(a))
        if (d[static_cast<std::size_t>(encode(b))] < 0) {
          d[static_cast<std::size_t>(encode(b))] = next;
          queue.push_back(b);
        }
    }
    return d;
  }

 private:
  independent::Checker checker_;
  std::vector<std::array<double, 2>> xy_;
  int n_ = 0;
  bool jumps_ = true, when_needed_ = false;
  std::vector<std::vector<int>> step_, jump_;
  std::vector<char> legal_, shape_;
};

// The layouts' own generator (base), plus a draw below n.
struct Random : SplitMix64 {
  explicit Random(std::uint64_t seed) : SplitMix64{seed} {}
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

// A small layout of 8 to 12 poles: a jittered lane of pairs, a jittered
// 3-column grid, or a jittered arc of pairs, with uneven heights and random
// move settings. Small enough that every configuration can be tabulated.
Scene randomLayout(std::uint64_t seed) {
  Random r{seed};
  std::vector<Pole> poles;
  const int kind = r.below(3);
  auto pole = [&](double x, double y) {
    poles.push_back({x + r.uniform(-0.08, 0.08), y + r.uniform(-0.08, 0.08), r.uniform(1.3, 1.8), 0.15});
  };
  if (kind == 0) {
    const int rows = 4 + r.below(3);
    const double dy = r.uniform(0.4, 0.6), width = r.uniform(0.5, 0.7);
    for (int k = 0; k < rows; ++k) {
      pole(-width / 2, dy * k);
      pole(width / 2, dy * k);
    }
  } else if (kind == 1) {
    const int rows = 3 + r.below(2);
    for (int k = 0; k < rows; ++k)
      for (int c = 0; c < 3; ++c) pole(0.55 * c, 0.5 * k);
  } else {
    const int pairs = 4 + r.below(3);
    const double step = r.uniform(0.22, 0.3);
    for (int k = 0; k < pairs; ++k) {
      const double a = step * k;
      pole(1.5 * std::cos(a), 1.5 * std::sin(a));
      pole(2.1 * std::cos(a), 2.1 * std::sin(a));
    }
  }
  Scene s = test::sceneWith(std::move(poles));
  s.moves.jumps = r.below(3) != 0;
  s.moves.jump_reach = r.uniform(1.1, 1.6);
  s.moves.jump_policy = r.below(2) ? JumpPolicy::kWhenNeeded : JumpPolicy::kScored;
  s.planner.search = SearchKind::kFewestMoves;
  return s;
}

struct Case {
  Scene scene;
  int fewest = -1;  // the breadth-first search's answer, -1 for no path
};

// Seeded random layouts, each with a start and, as the goal, the legal
// configuration farthest from it (in the breadth-first search's moves); a
// layout whose starts reach nothing two moves away is skipped.
std::vector<Case> randomCases(int count) {
  std::vector<Case> cases;
  for (std::uint64_t seed = 1; static_cast<int>(cases.size()) < count && seed < 100'000; ++seed) {
    Scene scene = randomLayout(seed);
    const IndependentBfs bfs(sceneToJson(scene));
    const auto legal = bfs.legalConfigurations();
    if (legal.size() < 2) continue;
    Random r{seed * 7919};
    for (int attempt = 0; attempt < 8; ++attempt) {
      const auto start = legal[static_cast<std::size_t>(r.below(static_cast<int>(legal.size())))];
      const std::vector<int> d = bfs.distances(start);
      int far = 0, picked = -1, ties = 0;
      for (std::size_t k = 0; k < d.size(); ++k)
        if (d[k] > far)
          far = d[k], picked = static_cast<int>(k), ties = 1;
        else if (d[k] == far && far > 0 && r.below(++ties) == 0)
          picked = static_cast<int>(k);
      if (far < 2) continue;
      const auto goal = bfs.decode(picked);
      scene.start = {start[0], start[1], start[2], start[3]};
      scene.goal = {goal[0], goal[1], goal[2], goal[3]};
      cases.push_back({scene, far});
      // Every few layouts also ask for a legal goal the start cannot reach.
      if (seed % 4 == 0)
        for (const auto& q : legal)
          if (d[static_cast<std::size_t>(bfs.encode(q))] < 0) {
            scene.goal = {q[0], q[1], q[2], q[3]};
            cases.push_back({scene, -1});
            break;
          }
      break;
    }
  }
  return cases;
}

int moveCount(const Plan& plan) { return static_cast<int>(plan.moves.size()); }

TEST(FewestMoves, EqualsAnIndependentBreadthFirstSearchOnRandomLayouts) {
  const std::vector<Case> cases = randomCases(70);
  ASSERT_GE(cases.size(), 70u);
  int found = 0, no_path = 0, shorter_than_best_first = 0, with_jumps = 0;
  for (const Case& c : cases) {
    const std::string label = "layout of " + std::to_string(c.scene.poles.size()) + " poles, start [" +
                              std::to_string(c.scene.start[0]) + ", ...], expected " +
                              std::to_string(c.fewest);
    const Plan plan = planScene(c.scene);
    EXPECT_EQ(plan.search.kind, SearchKind::kFewestMoves);
    if (c.fewest < 0) {
      ++no_path;
      EXPECT_EQ(plan.status, SearchStatus::kNoPath) << label;
      continue;
    }
    ++found;
    ASSERT_EQ(plan.status, SearchStatus::kFound) << label;
    EXPECT_EQ(moveCount(plan), c.fewest) << label;
    EXPECT_EQ(plan.search.epsilon, 1.0) << label;
    const independent::Checker checker(sceneToJson(c.scene));
    EXPECT_EQ(checker.plan(planToJson(plan, false)), "") << label;
    for (const Move& m : plan.moves) with_jumps += m.type == MoveType::kJump;

    Scene best = c.scene;
    best.planner.search = SearchKind::kBestFirst;
    const Plan greedy = planScene(best);
    ASSERT_EQ(greedy.status, SearchStatus::kFound) << label;
    EXPECT_GE(moveCount(greedy), c.fewest) << label;
    shorter_than_best_first += moveCount(greedy) > c.fewest;
  }
  EXPECT_GE(found, 55);  // each from a layout of its own seed
  EXPECT_GE(no_path, 5);
  EXPECT_GT(with_jumps, 0);
  // The layouts are not all ones where the two searches agree.
  EXPECT_GT(shorter_than_best_first, 0);
  std::printf("%d layouts found (%d shorter than best-first), %d without a path\n", found,
              shorter_than_best_first, no_path);
}

// Whether `plan` found `fewest` moves (counted in `found`), or, for
// fewest < 0, has no path as it should (counted in `no_path`).
bool hasTheFewestMoves(const Plan& plan, int fewest, const std::string& label, int& found, int& no_path) {
  if (fewest < 0) {
    ++no_path;
    EXPECT_EQ(plan.status, SearchStatus::kNoPath) << label;
    return false;
  }
  ++found;
  EXPECT_EQ(plan.status, SearchStatus::kFound) << label;
  EXPECT_EQ(moveCount(plan), fewest) << label;
  return plan.status == SearchStatus::kFound;
}

TEST(FewestMoves, EqualsTheBreadthFirstSearchOnWalkOnlyLayouts) {
  // The same random layouts with jumps off: the search's hard case, where a
  // lion that may not walk backwards needs more moves than its feet's links.
  int found = 0, no_path = 0;
  for (std::uint64_t seed = 1; seed < 400 && found < 40; ++seed) {
    Scene scene = randomLayout(seed);
    scene.moves.jumps = false;
    const IndependentBfs bfs(sceneToJson(scene));
    const auto legal = bfs.legalConfigurations();
    if (legal.size() < 2) continue;
    Random r{seed * 104729};
    const auto start = legal[static_cast<std::size_t>(r.below(static_cast<int>(legal.size())))];
    const std::vector<int> d = bfs.distances(start);
    const auto goal = legal[static_cast<std::size_t>(r.below(static_cast<int>(legal.size())))];
    if (goal == start) continue;
    scene.start = {start[0], start[1], start[2], start[3]};
    scene.goal = {goal[0], goal[1], goal[2], goal[3]};
    const int fewest = d[static_cast<std::size_t>(bfs.encode(goal))];
    const Plan plan = planScene(scene);
    const std::string label = "seed " + std::to_string(seed) + ", expected " + std::to_string(fewest);
    if (!hasTheFewestMoves(plan, fewest, label, found, no_path)) continue;
    for (const Move& m : plan.moves) EXPECT_EQ(m.type, MoveType::kWalk) << label;
  }
  EXPECT_GE(found, 30);
  EXPECT_GT(no_path, 0);
}

TEST(FewestMoves, AGoalRegionCostsTheFewestMovesToAnyOfItsConfigurations) {
  // head_on: the head's two poles given, the tail free. The fewest moves to
  // the region are the least breadth-first distance to any legal
  // configuration in it, and the plan ends in it.
  int found = 0, no_path = 0;
  for (std::uint64_t seed = 1; seed < 400 && found < 40; ++seed) {
    Scene scene = randomLayout(seed);
    if (seed % 2 == 0) scene.moves.jumps = false;
    const IndependentBfs bfs(sceneToJson(scene));
    const auto legal = bfs.legalConfigurations();
    if (legal.size() < 2) continue;
    Random r{seed * 15485863};
    const auto start = legal[static_cast<std::size_t>(r.below(static_cast<int>(legal.size())))];
    const auto target = legal[static_cast<std::size_t>(r.below(static_cast<int>(legal.size())))];
    const GoalRegion region = GoalRegion::headOn(target[0], target[1]);
    const std::vector<int> d = bfs.distances(start);
    int fewest = -1;
    for (const auto& q : legal)
      if (q[0] == target[0] && q[1] == target[1]) {
        const int k = d[static_cast<std::size_t>(bfs.encode(q))];
        if (k >= 0 && (fewest < 0 || k < fewest)) fewest = k;
      }
    scene.start = {start[0], start[1], start[2], start[3]};
    scene.goal = {target[0], target[1], target[2], target[3]};
    const test::SearchParts parts(scene);
    const MoveDistance distance(parts.graph, region);
    EXPECT_EQ(distance.hops(kTailLeft, scene.start[kTailLeft]), 0u);
    const Plan plan = fewestMovesSearch(parts.checker, parts.moves, parts.costTo(scene.goal), distance,
                                        scene.start, region, 2'000'000);
    const std::string label = "seed " + std::to_string(seed) + ", expected " + std::to_string(fewest);
    if (!hasTheFewestMoves(plan, fewest, label, found, no_path)) continue;
    ASSERT_FALSE(plan.configurations.empty());
    EXPECT_TRUE(region.contains(plan.configurations.back())) << label;
    EXPECT_EQ(plan.goal, plan.configurations.back()) << label;
    for (std::size_t k = 0; k < plan.moves.size(); ++k)
      EXPECT_TRUE(parts.moves.isLegalMove(plan.configurations[k], plan.moves[k], plan.configurations[k + 1]))
          << label;
  }
  EXPECT_GE(found, 30);
}

TEST(FewestMoves, AnytimeSolutionsKeepTheirBound) {
  const std::vector<Case> cases = randomCases(30);
  int improved = 0;
  for (const Case& c : cases) {
    if (c.fewest < 0) continue;
    Scene scene = c.scene;
    scene.planner.epsilon = 3.0;
    scene.planner.epsilon_step = 1.0;
    const Plan plan = planScene(scene);
    ASSERT_EQ(plan.status, SearchStatus::kFound);
    ASSERT_FALSE(plan.search.solutions.empty());
    std::uint64_t previous_expanded = 0;
    for (const AnytimeSolution& s : plan.search.solutions) {
      EXPECT_LE(s.epsilon, 3.0);
      EXPECT_GE(s.epsilon, 1.0);
      EXPECT_LE(static_cast<double>(s.moves), s.epsilon * c.fewest + 1e-9);
      EXPECT_GE(s.expanded, previous_expanded);
      previous_expanded = s.expanded;
    }
    improved += plan.search.solutions.front().moves > plan.search.solutions.back().moves;
    // The schedule runs down to ε = 1, so the last solution has the fewest moves.
    EXPECT_EQ(plan.search.solutions.back().epsilon, 1.0);
    EXPECT_EQ(moveCount(plan), c.fewest);
    const independent::Checker checker(sceneToJson(scene));
    EXPECT_EQ(checker.plan(planToJson(plan, false)), "");

    // Cut short after the first solution: it stands, with its bound.
    scene.planner.max_expansions = plan.search.solutions.front().expanded + 1;
    const Plan cut = planScene(scene);
    ASSERT_EQ(cut.status, SearchStatus::kFound);
    EXPECT_LE(moveCount(cut), cut.search.epsilon * c.fewest + 1e-9);
    EXPECT_EQ(static_cast<std::uint64_t>(moveCount(cut)), cut.search.solutions.back().moves);
  }
  std::printf("%d of the layouts improved after the first anytime solution\n", improved);

  // On the demo scene the first solution is longer than the last.
  Scene scene = loadScene(test::scenePath("travel.json"));
  scene.planner.search = SearchKind::kFewestMoves;
  const Plan fewest = planScene(scene);
  scene.planner.epsilon = 3.0;
  const Plan anytime = planScene(scene);
  ASSERT_EQ(anytime.status, SearchStatus::kFound);
  ASSERT_GE(anytime.search.solutions.size(), 2u);
  for (const AnytimeSolution& s : anytime.search.solutions) {
    EXPECT_LE(static_cast<double>(s.moves), s.epsilon * static_cast<double>(fewest.moves.size()) + 1e-9);
    EXPECT_GE(s.moves, fewest.moves.size());
  }
  EXPECT_EQ(anytime.moves.size(), fewest.moves.size());
  EXPECT_LT(anytime.search.solutions.front().expanded, fewest.stats.expanded);
}

TEST(FewestMoves, HeuristicFallsByAtMostOnePerMove) {
  // The premise of admissibility and consistency: over every legal
  // configuration of random layouts, no move of the planner's generator
  // carries any foot over more than one link.
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Scene scene = randomLayout(seed);
    const IndependentBfs bfs(sceneToJson(scene));
    const PoleGraph graph(scene);
    const ConfigurationChecker checker(scene);
    const MoveGenerator moves(scene, graph, checker);
    const auto legal = bfs.legalConfigurations();
    ASSERT_FALSE(legal.empty());
    const Configuration goal{legal[0][0], legal[0][1], legal[0][2], legal[0][3]};
    const MoveDistance distance(graph, goal);
    EXPECT_EQ(distance.at(goal), 0u);
    std::vector<Successor> out;
    for (const auto& a : legal) {
      const Configuration q{a[0], a[1], a[2], a[3]};
      out.clear();
      moves.successors(q, out);
      for (const Successor& s : out)
        for (int f = 0; f < 4; ++f) {
          const std::uint32_t before = distance.hops(static_cast<Foot>(f), q[static_cast<std::size_t>(f)]);
          const std::uint32_t after = distance.hops(static_cast<Foot>(f), s.to[static_cast<std::size_t>(f)]);
          if (before == MoveDistance::kUnreachable) {
            EXPECT_EQ(after, MoveDistance::kUnreachable);
            continue;
          }
          EXPECT_LE(before, after + 1) << "seed " << seed;
          EXPECT_LE(after, before + 1) << "seed " << seed;
        }
    }
  }
}

TEST(FewestMoves, HeuristicNeverExceedsTheTrueRemainingMoves) {
  // On walk-only layouts (the fewest-moves search's hard case), h of every
  // legal configuration is at most its fewest moves to the goal, found here
  // by a breadth-first search backwards over the independent search's moves,
  // and never unreachable where the goal can be reached. A stronger
  // heuristic (issue 21) must pass this too.
  using Q = IndependentBfs::Q;
  int layouts = 0, configurations = 0;
  for (std::uint64_t seed = 1; seed <= 40 && layouts < 10; ++seed) {
    Scene scene = randomLayout(seed);
    scene.moves.jumps = false;
    const IndependentBfs bfs(sceneToJson(scene));
    const auto legal = bfs.legalConfigurations();
    if (legal.size() < 8) continue;
    const Q goal = legal.back();
    std::map<Q, std::vector<Q>> predecessors;
    for (const Q& a : legal)
      for (const Q& b : bfs.successors(a)) predecessors[b].push_back(a);
    std::map<Q, int> remaining{{goal, 0}};
    std::deque<Q> queue{goal};
    while (!queue.empty()) {
      const Q b = queue.front();
      queue.pop_front();
      for (const Q& a : predecessors[b])
        if (remaining.emplace(a, remaining[b] + 1).second) queue.push_back(a);
    }
    const PoleGraph graph(scene);
    const Configuration g{goal[0], goal[1], goal[2], goal[3]};
    const MoveDistance distance(graph, g);
    for (const Q& a : legal) {
      const Configuration q{a[0], a[1], a[2], a[3]};
      const std::uint32_t h = distance.at(q);
      const auto it = remaining.find(a);
      if (it != remaining.end()) {
        ASSERT_NE(h, MoveDistance::kUnreachable) << "seed " << seed;
        EXPECT_LE(h, static_cast<std::uint32_t>(it->second)) << "seed " << seed;
        ++configurations;
      }
    }
    ++layouts;
  }
  EXPECT_GE(layouts, 5);
  EXPECT_GT(configurations, 2 * layouts);
}

TEST(FewestMoves, ShippedScenesAreLegalAndNoLongerThanBestFirst) {
  for (const char* file : {"travel.json", "competition21.json", "lane.json", "grid.json", "gap.json",
                           "curve.json", "ring.json"}) {
    Scene scene = loadScene(test::scenePath(file));
    const Plan best = planScene(scene);
    scene.planner.search = SearchKind::kFewestMoves;
    const Plan fewest = planScene(scene);
    ASSERT_EQ(best.status, SearchStatus::kFound) << file;
    ASSERT_EQ(fewest.status, SearchStatus::kFound) << file;
    EXPECT_LE(fewest.moves.size(), best.moves.size()) << file;
    const independent::Checker checker(sceneToJson(scene));
    EXPECT_EQ(checker.plan(planToJson(fewest, false)), "") << file;
    EXPECT_EQ(planToJson(fewest, false).dump(), planToJson(planScene(scene), false).dump()) << file;
  }
}

TEST(FewestMoves, TheRingIsWhereTheSearchesDiffer) {
  Scene scene = loadScene(test::scenePath("ring.json"));
  const Plan best = planScene(scene);
  scene.planner.search = SearchKind::kFewestMoves;
  const Plan fewest = planScene(scene);
  ASSERT_EQ(best.status, SearchStatus::kFound);
  ASSERT_EQ(fewest.status, SearchStatus::kFound);
  EXPECT_LT(fewest.moves.size(), best.moves.size());
}

TEST(FewestMoves, StatusesMatchTheBestFirstSearch) {
  Scene scene = loadScene(test::scenePath("unreachable.json"));
  scene.planner.search = SearchKind::kFewestMoves;
  EXPECT_EQ(planScene(scene).status, SearchStatus::kNoPath);

  scene = loadScene(test::scenePath("gap.json"));
  scene.planner.search = SearchKind::kFewestMoves;
  scene.moves.jumps = false;
  EXPECT_EQ(planScene(scene).status, SearchStatus::kNoPath);

  // Reachable only by walking backwards: the open list runs dry.
  scene = test::sceneWith(test::lanePairs(6), {8, 9, 4, 5}, {4, 5, 0, 1});
  scene.planner.search = SearchKind::kFewestMoves;
  const Plan backwards = planScene(scene);
  EXPECT_EQ(backwards.status, SearchStatus::kNoPath);
  EXPECT_GT(backwards.stats.expanded, 0u);

  scene = loadScene(test::scenePath("lane.json"));
  scene.planner.search = SearchKind::kFewestMoves;
  scene.planner.max_expansions = 2;
  const Plan gave_up = planScene(scene);
  EXPECT_EQ(gave_up.status, SearchStatus::kGaveUp);
  EXPECT_EQ(gave_up.stats.expanded, 2u);
  EXPECT_TRUE(gave_up.configurations.empty());

  const Scene lane = test::sceneWith(test::lanePairs(6), {4, 5, 0, 1}, {10, 11, 6, 7});
  const test::SearchParts parts(lane);
  const PoleGraph& graph = parts.graph;
  const ConfigurationChecker& checker = parts.checker;
  const MoveGenerator& moves = parts.moves;
  const CostModel cost = parts.costTo(lane.goal);
  const MoveDistance distance(graph, lane.goal);
  EXPECT_EQ(fewestMovesSearch(checker, moves, cost, distance, {0, 0, 1, 2}, lane.goal, 100).status,
            SearchStatus::kInvalidStart);
  EXPECT_EQ(fewestMovesSearch(checker, moves, cost, distance, lane.start, {1, 0, 2, 3}, 100).status,
            SearchStatus::kInvalidGoal);
  const Plan same = fewestMovesSearch(checker, moves, cost, distance, lane.start, lane.start, 100);
  EXPECT_EQ(same.status, SearchStatus::kFound);
  EXPECT_EQ(same.configurations.size(), 1u);
  const Plan walk = fewestMovesSearch(checker, moves, cost, distance, lane.start, lane.goal, 1000);
  ASSERT_EQ(walk.status, SearchStatus::kFound);
  // The heuristic is a lower bound on the moves.
  EXPECT_GE(walk.moves.size(), distance.at(lane.start));
}

TEST(FewestMoves, TheBreadthFirstSearchSeesThePlannersMoves) {
  // The two enumerations of SPEC §4 agree destination for destination on
  // every legal configuration of random layouts, so the lengths compared
  // above are lengths over the same moves.
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Scene scene = randomLayout(seed);
    const IndependentBfs bfs(sceneToJson(scene));
    const PoleGraph graph(scene);
    const ConfigurationChecker checker(scene);
    const MoveGenerator moves(scene, graph, checker);
    std::vector<Successor> out;
    for (const auto& a : bfs.legalConfigurations()) {
      const Configuration q{a[0], a[1], a[2], a[3]};
      ASSERT_TRUE(checker.isLegal(q)) << "seed " << seed;
      std::set<std::array<int, 4>> planner, independent;
      for (const auto& b : bfs.successors(a)) independent.insert(b);
      out.clear();
      moves.successors(q, out);
      for (const Successor& s : out) planner.insert({s.to[0], s.to[1], s.to[2], s.to[3]});
      ASSERT_EQ(planner, independent)
          << "seed " << seed << " from [" << a[0] << ", " << a[1] << ", " << a[2] << ", " << a[3] << "]";
    }
  }
}

TEST(FewestMoves, SceneFieldsReadAndResolve) {
  nlohmann::json doc = readJsonFile(test::scenePath("ring.json"));
  doc["planner"] = {{"search", "fewest_moves"}, {"epsilon", 2.5}, {"epsilon_step", 0.25}};
  const Scene scene = parseScene(doc, "ring.json");
  EXPECT_EQ(scene.planner.search, SearchKind::kFewestMoves);
  EXPECT_EQ(scene.planner.epsilon, 2.5);
  EXPECT_EQ(scene.planner.epsilon_step, 0.25);
  const nlohmann::json resolved = sceneToJson(scene);
  EXPECT_EQ(resolved["planner"]["search"], "fewest_moves");
  EXPECT_EQ(sceneToJson(parseScene(resolved, "r.json"))["planner"], resolved["planner"]);
  EXPECT_EQ(sceneToJson(loadScene(test::scenePath("ring.json")))["planner"]["search"], "best_first");

  auto error = [&](const nlohmann::json& planner) {
    nlohmann::json bad = doc;
    bad["planner"] = planner;
    try {
      parseScene(bad, "bad.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({{"search", "a_star"}}),
            "bad.json: /planner/search: must be one of \"best_first\", \"fewest_moves\" (got \"a_star\")");
  EXPECT_NE(error({{"epsilon", 0.5}}).find("bad.json: /planner/epsilon: "), std::string::npos);
  EXPECT_NE(error({{"epsilon_step", 0}}).find("bad.json: /planner/epsilon_step: "), std::string::npos);
}

}  // namespace
}  // namespace liondance
