#include "fewest_moves.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <queue>
#include <vector>

#include "search_run.h"

namespace liondance {

MoveDistance::MoveDistance(const PoleGraph& graph, const GoalRegion& region) {
  const Configuration& goal = region.configuration;
  const std::size_t n = graph.poleCount();
  std::vector<PoleIndex> frontier;
  for (std::size_t foot = 0; foot < 4; ++foot) {
    std::vector<std::uint32_t>& hops = hops_[foot];
    if (foot >= region.fixedFeet()) {  // a foot the region leaves free
      hops.assign(n, 0);
      continue;
    }
    hops.assign(n, kUnreachable);
    const PoleIndex g = goal[foot];
    if (g < 0 || static_cast<std::size_t>(g) >= n) continue;
    // Links are symmetric (both lists are built by horizontal distance), so a
    // search from the goal gives every pole's distance to it.
    frontier.assign(1, g);
    hops[static_cast<std::size_t>(g)] = 0;
    for (std::size_t k = 0; k < frontier.size(); ++k) {
      const PoleIndex i = frontier[k];
      const std::uint32_t next = hops[static_cast<std::size_t>(i)] + 1;
      auto visit = [&](PoleRange links) {
        for (PoleIndex j : links)
          if (hops[static_cast<std::size_t>(j)] == kUnreachable) {
            hops[static_cast<std::size_t>(j)] = next;
            frontier.push_back(j);
          }
      };
      visit(graph.stepNeighbours(i));
      visit(graph.jumpNeighbours(i));
    }
  }
}

namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;

enum class State : std::uint8_t {
  kOpen,          // in the open list (its newest heap entry is live)
  kClosed,        // expanded in this round
  kInconsistent,  // improved after it was closed in this round (ARA*'s INCONS)
  kSeen,          // closed in an earlier round and not improved since
};

struct Node {
  Configuration q;
  double cost;           // eq. 4.9: the tie-break
  std::uint32_t g;       // moves from the start along the parent links
  std::uint32_t h;       // MoveDistance
  std::uint32_t parent;  // node index, kNone for the start
  State state;
  std::uint8_t label;  // the move from the parent: Label below
};

// A move is known from its two ends but for its type and phase order: a
// walk's `via` holds the phase-1 feet of its end and the phase-2 feet of its
// start (moves.cpp), and the turn label follows from the two facings.
enum Label : std::uint8_t { kWalkHeadLeftFirst, kWalkHeadRightFirst, kJump };

Label labelOf(const Move& m) {
  if (m.type == MoveType::kJump) return kJump;
  return m.order == WalkOrder::kHeadLeftTailRightFirst ? kWalkHeadLeftFirst : kWalkHeadRightFirst;
}

Move moveOf(const MoveGenerator& moves, const Configuration& from, const Configuration& to,
            std::uint8_t label) {
  Move m;
  if (label == kJump) {
    m.type = MoveType::kJump;
  } else {
    m.type = MoveType::kWalk;
    const bool hl_first = label == kWalkHeadLeftFirst;
    m.order = hl_first ? WalkOrder::kHeadLeftTailRightFirst : WalkOrder::kHeadRightTailLeftFirst;
    m.via = from;
    for (const Foot f : {hl_first ? kHeadLeft : kHeadRight, hl_first ? kTailRight : kTailLeft})
      m.via[f] = to[f];
  }
  moves.labelTurn(from, to, m);
  return m;
}

struct Entry {
  double f;
  double cost;
  std::uint64_t order;  // insertion into the open list
  std::uint32_t node;
  std::uint32_t g;  // the node's g when inserted: an older entry is stale
  bool operator>(const Entry& o) const {
    if (f != o.f) return f > o.f;
    if (cost != o.cost) return cost > o.cost;
    return order > o.order;
  }
};

// Configuration keys: four pole indices packed into 64 bits (16 each) when
// the scene has at most 65 536 poles, otherwise the four indices themselves.
struct PackedKey {
  using Key = std::uint64_t;
  static Key of(const Configuration& q) {
    return static_cast<std::uint64_t>(static_cast<std::uint16_t>(q[0])) |
           static_cast<std::uint64_t>(static_cast<std::uint16_t>(q[1])) << 16 |
           static_cast<std::uint64_t>(static_cast<std::uint16_t>(q[2])) << 32 |
           static_cast<std::uint64_t>(static_cast<std::uint16_t>(q[3])) << 48;
  }
  static std::uint64_t hash(Key k) {  // splitmix64's finaliser
    k ^= k >> 30;
    k *= 0xBF58476D1CE4E5B9ull;
    k ^= k >> 27;
    k *= 0x94D049BB133111EBull;
    return k ^ (k >> 31);
  }
};

struct WideKey {
  using Key = Configuration;
  static Key of(const Configuration& q) { return q; }
  static std::uint64_t hash(const Key& k) { return ConfigurationHash{}(k); }
};

// Open addressing with linear probing: configuration key → node index.
template <typename Keys>
class NodeTable {
 public:
  using Key = typename Keys::Key;
  NodeTable() { rehash(1u << 12); }
  /// The node index for `key`, or kNone.
  std::uint32_t find(const Key& key) const {
    for (std::size_t i = Keys::hash(key) & mask_;; i = (i + 1) & mask_) {
      if (slots_[i].node == kNone) return kNone;
      if (slots_[i].key == key) return slots_[i].node;
    }
  }
  /// Records `key` → `node`; `key` must be absent.
  void insert(const Key& key, std::uint32_t node) {
    if (2 * (size_ + 1) > slots_.size()) rehash(2 * slots_.size());
    place(key, node);
    ++size_;
  }

 private:
  struct Slot {
    Key key{};
    std::uint32_t node = kNone;
  };
  void place(const Key& key, std::uint32_t node) {
    std::size_t i = Keys::hash(key) & mask_;
    while (slots_[i].node != kNone) i = (i + 1) & mask_;
    slots_[i] = {key, node};
  }
  void rehash(std::size_t capacity) {
    std::vector<Slot> old(capacity);
    old.swap(slots_);
    mask_ = capacity - 1;
    for (const Slot& s : old)
      if (s.node != kNone) place(s.key, s.node);
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

template <typename Keys>
Plan search(const ConfigurationChecker& checker, const MoveGenerator& moves, const CostModel& cost,
            const MoveDistance& distance, const Configuration& start, const GoalRegion& goal,
            std::uint64_t max_expansions, const AnytimeSchedule& schedule) {
  SearchRun run(start, goal.configuration);
  Plan& plan = run.plan();
  plan.search.kind = SearchKind::kFewestMoves;
  auto finish = [&run](SearchStatus status) { return run.finish(status); };
  if (!goal.head_only) {
    if (const std::optional<SearchStatus> settled = run.settledBeforeSearch(checker)) {
      if (*settled == SearchStatus::kFound) plan.search.solutions.push_back({1.0, 0, 0});
      return finish(*settled);
    }
  } else {  // a region: its head pair was checked where it was read
    if (!checker.isLegal(start)) return finish(SearchStatus::kInvalidStart);
    if (goal.contains(start)) {
      plan.goal = start;
      plan.configurations.push_back(start);
      plan.search.solutions.push_back({1.0, 0, 0});
      return finish(SearchStatus::kFound);
    }
  }
  const std::uint32_t h_start = distance.at(start);
  const double c_start = cost.cost(start);
  if (h_start == MoveDistance::kUnreachable || !std::isfinite(c_start)) return finish(SearchStatus::kNoPath);

  double epsilon = std::max(1.0, schedule.epsilon);
  std::vector<Node> nodes;
  NodeTable<Keys> table;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::uint64_t order = 0;
  auto push = [&](std::uint32_t n) {
    const Node& node = nodes[n];
    open.push({node.g + epsilon * node.h, node.cost, order++, n, node.g});
  };
  nodes.push_back({start, c_start, 0, h_start, kNone, State::kOpen, kJump});
  table.insert(Keys::of(start), 0);
  push(0);

  // The configuration of the goal (region) reached with the fewest moves so far.
  std::uint32_t goal_node = kNone;
  auto consider_goal = [&](std::uint32_t n) {
    if (goal.contains(nodes[n].q) && (goal_node == kNone || nodes[n].g < nodes[goal_node].g)) goal_node = n;
  };
  std::vector<Successor> successors;
  // One round of weighted A* (ARA*'s ImprovePath). False when the budget ran out.
  auto improve = [&]() {
    while (!open.empty()) {
      const Entry top = open.top();
      if (nodes[top.node].state != State::kOpen || nodes[top.node].g != top.g) {
        open.pop();  // stale: the node was improved or closed since
        continue;
      }
      if (goal_node != kNone && static_cast<double>(nodes[goal_node].g) <= top.f) return true;
      if (plan.stats.expanded >= max_expansions) return false;
      open.pop();
      ++plan.stats.expanded;
      nodes[top.node].state = State::kClosed;
      const Configuration from = nodes[top.node].q;
      const std::uint32_t g = nodes[top.node].g + 1;
      successors.clear();
      moves.successors(from, successors);
      for (const Successor& s : successors) {
        std::uint32_t n = table.find(Keys::of(s.to));
        if (n == kNone) {
          const std::uint32_t h = distance.at(s.to);
          if (h == MoveDistance::kUnreachable) continue;  // a foot that cannot reach its goal pole
          const double c = cost.cost(s.to);
          if (!std::isfinite(c)) continue;
          n = static_cast<std::uint32_t>(nodes.size());
          nodes.push_back({s.to, c, g, h, top.node, State::kOpen, labelOf(s.move)});
          table.insert(Keys::of(s.to), n);
          ++plan.stats.generated;
          push(n);
          consider_goal(n);
          continue;
        }
        Node& node = nodes[n];
        if (g >= node.g) continue;  // keeps the shorter route (the first of equals)
        node.g = g;
        node.parent = top.node;
        node.label = labelOf(s.move);
        consider_goal(n);
        if (node.state == State::kClosed)
          node.state = State::kInconsistent;  // reopened in the next round
        else if (node.state != State::kInconsistent) {
          node.state = State::kOpen;
          push(n);
        }
      }
    }
    return true;
  };

  auto read_path = [&]() {
    std::vector<std::uint32_t> chain;
    for (std::uint32_t n = goal_node; n != kNone; n = nodes[n].parent) chain.push_back(n);
    std::reverse(chain.begin(), chain.end());
    plan.configurations.clear();
    plan.moves.clear();
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const Node& node = nodes[chain[k]];
      plan.configurations.push_back(node.q);
      // The move whose route was kept: the first from the parent that lands
      // here (a later route of equal length never replaces it).
      if (k > 0) plan.moves.push_back(moveOf(moves, nodes[chain[k - 1]].q, node.q, node.label));
    }
  };

  // The first round must end for any answer: a goal reached but not yet
  // proven within ε of the fewest moves is no answer.
  if (!improve()) return finish(SearchStatus::kGaveUp);
  if (goal_node == kNone) return finish(SearchStatus::kNoPath);
  while (true) {
    // ARA*'s bound for this round: the fewest moves are at least the least
    // g + h of any configuration still open or inconsistent.
    const double g_goal = static_cast<double>(nodes[goal_node].g);
    double least = g_goal;
    for (const Node& node : nodes)
      if (node.state == State::kOpen || node.state == State::kInconsistent)
        least = std::min(least, static_cast<double>(node.g) + node.h);
    const double bound = std::min(epsilon, g_goal / least);
    plan.search.epsilon = bound;
    plan.search.solutions.push_back({bound, nodes[goal_node].g, plan.stats.expanded});
    read_path();
    plan.goal = nodes[goal_node].q;
    if (!(bound > 1.0)) break;
    epsilon = std::max(1.0, bound - schedule.step);  // below what is proven, or the round proves nothing new
    // Next round: reopen the inconsistent, forget this round's closed list,
    // and re-key the open list with the new ε.
    open = {};
    for (std::uint32_t n = 0; n < nodes.size(); ++n) {
      Node& node = nodes[n];
      if (node.state == State::kInconsistent) node.state = State::kOpen;
      if (node.state == State::kClosed) node.state = State::kSeen;
      if (node.state == State::kOpen) push(n);
    }
    if (!improve()) break;  // the budget ran out: the last solution stands, with its bound
  }
  return finish(SearchStatus::kFound);
}

}  // namespace

Plan fewestMovesSearch(const ConfigurationChecker& checker, const MoveGenerator& moves, const CostModel& cost,
                       const MoveDistance& distance, const Configuration& start, const GoalRegion& goal,
                       std::uint64_t max_expansions, const AnytimeSchedule& schedule) {
  if (checker.scene().poles.size() <= 0x10000u)
    return search<PackedKey>(checker, moves, cost, distance, start, goal, max_expansions, schedule);
  return search<WideKey>(checker, moves, cost, distance, start, goal, max_expansions, schedule);
}

}  // namespace liondance
