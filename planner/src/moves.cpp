#include "moves.h"

#include <cmath>
#include <optional>

#include "liondance/planner/geometry.h"

namespace liondance {
namespace {

constexpr Foot kPartner[4] = {kHeadRight, kHeadLeft, kTailRight, kTailLeft};

bool isLeft(Foot f) { return f == kHeadLeft || f == kTailLeft; }

}  // namespace

MoveGenerator::MoveGenerator(const Scene& scene, const PoleGraph& graph, const ConfigurationChecker& checker)
    : scene_(scene), graph_(graph), checker_(checker) {}

void MoveGenerator::labelTurn(const Configuration& from, const Configuration& to, Move& move) const {
  const double change = signedAngle(headStance(scene_, from).facing, headStance(scene_, to).facing);
  move.facing_change_deg = change * 180.0 / M_PI;
  move.turn = std::abs(move.facing_change_deg) > scene_.moves.turn_threshold_deg;
}

void MoveGenerator::successors(const Configuration& from, std::vector<Successor>& out) const {
  const std::size_t before = out.size();
  walks(from, WalkOrder::kHeadLeftTailRightFirst, out);
  walks(from, WalkOrder::kHeadRightTailLeftFirst, out);
  if (!scene_.moves.jumps || !graph_.hasJumpLinks()) return;
  if (scene_.moves.jump_policy == JumpPolicy::kWhenNeeded && out.size() > before) return;
  jumps(from, out);
}

// A walk: phase 1 moves feet (a, b), phase 2 the other two (SPEC §4). Each
// moved foot stays or goes to a step neighbour.
void MoveGenerator::walks(const Configuration& from, WalkOrder order, std::vector<Successor>& out) const {
  const bool hl_first = order == WalkOrder::kHeadLeftTailRightFirst;
  // Each phase moves one foot of each dancer: phase1[0] and phase2[0] are the
  // head dancer's, phase1[1] and phase2[1] the tail dancer's. So a dancer's
  // stance in the via depends on his phase-1 foot alone, and at the end on
  // both his feet alone: each is computed once below, not once per pair.
  const Foot phase1[2] = {hl_first ? kHeadLeft : kHeadRight, hl_first ? kTailRight : kTailLeft};
  const Foot phase2[2] = {kPartner[phase1[0]], kPartner[phase1[1]]};
  const DancerStance head_from = headStance(scene_, from), tail_from = tailStance(scene_, from);

  // Poles a foot may go to given its partner's pole, pruned by the dancer's own rules.
  auto options = [&](Foot foot, PoleIndex partner, std::vector<PoleIndex>& into) {
    into.clear();
    const PoleIndex here = from[foot];
    auto consider = [&](PoleIndex p) {
      if (isLeft(foot) ? checker_.dancerFeetLegal(p, partner) : checker_.dancerFeetLegal(partner, p))
        into.push_back(p);
    };
    consider(here);
    for (PoleIndex p : graph_.stepNeighbours(here)) consider(p);
  };
  // A dancer's stance with `foot` on `pole` and his other foot on `partner`.
  auto stanceWith = [&](Foot foot, PoleIndex pole, PoleIndex partner) {
    return isLeft(foot) ? stanceOf(scene_, pole, partner) : stanceOf(scene_, partner, pole);
  };
  // One dancer after his phase-1 foot went to `pole`: his via stance and
  // where his phase-2 foot may end (for the head dancer only where the walk
  // goes forward: rule 6 depends on the head alone), ends[first, last).
  // The body's mid-step facing of an end is computed when first needed.
  struct End {
    PoleIndex pole;
    DancerStance stance;
    bool has_mid = false;
    glm::dvec2 mid{0.0};
  };
  struct Half {
    PoleIndex pole;
    DancerStance via;
    std::size_t first, last;
  };
  // Scratch kept between calls: no allocation once warm.
  thread_local std::vector<PoleIndex> poles, second;
  thread_local std::vector<End> ends;
  thread_local std::vector<Half> heads, tails;
  ends.clear();
  auto halves = [&](int dancer, std::vector<Half>& into) {
    const Foot f1 = phase1[dancer], f2 = phase2[dancer];
    options(f1, from[f2], poles);
    into.clear();
    for (PoleIndex a : poles) {
      Half h{a, stanceWith(f1, a, from[f2]), ends.size(), 0};
      options(f2, a, second);
      for (PoleIndex c : second) {
        const DancerStance end = stanceWith(f2, c, a);
        // walksForward(from, to), from the stances: the same arithmetic.
        if (dancer == 0 && !((end.mid.x - head_from.mid.x) * head_from.facing.x +
                                 (end.mid.y - head_from.mid.y) * head_from.facing.y >
                             0.0))
          continue;
        ends.push_back({c, end});
      }
      h.last = ends.size();
      into.push_back(h);
    }
  };
  auto midOf = [&](End& e, const glm::dvec2& before) -> const glm::dvec2& {
    if (!e.has_mid) {
      e.mid = midStepFacing(before, e.stance.facing);
      e.has_mid = true;
    }
    return e.mid;
  };
  halves(0, heads);
  halves(1, tails);
  for (const Half& a : heads)
    for (const Half& b : tails) {
      Configuration via = from;
      via[phase1[0]] = a.pole;
      via[phase1[1]] = b.pole;
      // The via's body facings depend on where the walk ends: its rules
      // from the body are checked with each destination below.
      if (a.first == a.last || !checker_.viaShapeLegalWith(via, a.via, b.via)) continue;
      for (std::size_t i = a.first; i < a.last; ++i)
        for (std::size_t j = b.first; j < b.last; ++j) {
          End& c = ends[i];
          End& d = ends[j];
          Configuration to = via;
          to[phase2[0]] = c.pole;
          to[phase2[1]] = d.pole;
          if (to == from || !checker_.isLegalWith(to, c.stance, d.stance) ||
              !checker_.viaBodyLegalWith(a.via, b.via, midOf(c, head_from.facing),
                                         midOf(d, tail_from.facing)))
            continue;
          Successor s;
          s.to = to;
          s.move.type = MoveType::kWalk;
          s.move.order = order;
          s.move.via = via;
          const double change = signedAngle(head_from.facing, c.stance.facing);  // labelTurn's
          s.move.facing_change_deg = change * 180.0 / M_PI;
          s.move.turn = std::abs(s.move.facing_change_deg) > scene_.moves.turn_threshold_deg;
          out.push_back(s);
        }
    }
}

// A jump: each dancer's two feet leave and land together, each foot on a
// jump neighbour of its pole or its own pole (SPEC §4).
void MoveGenerator::jumps(const Configuration& from, std::vector<Successor>& out) const {
  struct Pair {
    PoleIndex left, right;
    glm::dvec3 pelvis;
  };
  auto pairs = [&](Foot left, Foot right, bool head, std::vector<Pair>& into) {
    into.clear();
    auto reach = [&](Foot f, std::vector<PoleIndex>& poles) {
      poles.assign(1, from[f]);
      for (PoleIndex p : graph_.jumpNeighbours(from[f])) poles.push_back(p);
    };
    std::vector<PoleIndex> ls, rs;
    reach(left, ls);
    reach(right, rs);
    for (PoleIndex l : ls)
      for (PoleIndex r : rs) {
        if (!checker_.dancerFeetLegal(l, r)) continue;
        if (head) {
          Configuration probe = from;
          probe[kHeadLeft] = l;
          probe[kHeadRight] = r;
          if (!walksForward(scene_, from, probe)) continue;  // rule 6 depends on the head alone
        }
        into.push_back({l, r, stanceOf(scene_, l, r).pelvis});
      }
  };
  std::vector<Pair> heads, tails;
  pairs(kHeadLeft, kHeadRight, true, heads);
  if (heads.empty()) return;
  pairs(kTailLeft, kTailRight, false, tails);

  const DancerLimits& d = scene_.dancer;
  const double body_min2 = d.body_distance_min * d.body_distance_min;
  const double body_max2 = d.body_distance_max * d.body_distance_max;
  for (const Pair& h : heads)
    for (const Pair& t : tails) {
      const glm::dvec3 e = h.pelvis - t.pelvis;
      const double body2 = e.x * e.x + e.y * e.y + e.z * e.z;
      if (body2 < body_min2 || body2 > body_max2) continue;  // rule 5, cheaply first
      const Configuration to{h.left, h.right, t.left, t.right};
      if (to == from || !checker_.isLegal(to)) continue;
      Successor s;
      s.to = to;
      s.move.type = MoveType::kJump;
      labelTurn(from, to, s.move);
      out.push_back(s);
    }
}

MoveCensus MoveGenerator::census(const Configuration& from,
                                 const std::function<bool(const Configuration&)>& has_potential) const {
  MoveCensus c;
  auto count = [&c](Rejection r, std::uint64_t n = 1) { c.rejected[static_cast<std::size_t>(r)] += n; };
  auto landed = [&](const Configuration& to) {
    if (!walksForward(scene_, from, to))
      count(Rejection::kBackwards);
    else if (!has_potential(to))
      count(Rejection::kNoPotential);
    else
      ++c.legal;
  };
  auto options = [&](Foot foot, bool jump) {
    std::vector<PoleIndex> poles{from[foot]};
    for (PoleIndex p : jump ? graph_.jumpNeighbours(from[foot]) : graph_.stepNeighbours(from[foot]))
      poles.push_back(p);
    return poles;
  };
  bool walked = false;
  for (const WalkOrder order : {WalkOrder::kHeadLeftTailRightFirst, WalkOrder::kHeadRightTailLeftFirst}) {
    const bool hl_first = order == WalkOrder::kHeadLeftTailRightFirst;
    const Foot phase1[2] = {hl_first ? kHeadLeft : kHeadRight, hl_first ? kTailRight : kTailLeft};
    const Foot phase2[2] = {kPartner[phase1[0]], kPartner[phase1[1]]};
    const auto a_poles = options(phase1[0], false), b_poles = options(phase1[1], false);
    const auto c_poles = options(phase2[0], false), d_poles = options(phase2[1], false);
    for (PoleIndex a : a_poles)
      for (PoleIndex b : b_poles)
        for (PoleIndex pc : c_poles)
          for (PoleIndex pd : d_poles) {
            Configuration via = from;
            via[phase1[0]] = a;
            via[phase1[1]] = b;
            Configuration to = via;
            to[phase2[0]] = pc;
            to[phase2[1]] = pd;
            if (to == from) continue;
            if (const auto r = firstBreachVia(scene_, from, via, to)) {
              count(*r);
            } else if (const auto r2 = firstBreach(scene_, to)) {
              count(*r2);
            } else {
              walked = walked || walksForward(scene_, from, to);  // a legal walk: no jump is needed
              landed(to);
            }
          }
  }
  if (!scene_.moves.jumps || !graph_.hasJumpLinks()) return c;
  if (scene_.moves.jump_policy == JumpPolicy::kWhenNeeded && walked) return c;
  struct Pair {
    PoleIndex left, right;
    std::optional<Rejection> own;
  };
  auto pairs = [&](Foot left, Foot right) {
    std::vector<Pair> out;
    for (PoleIndex l : options(left, true))
      for (PoleIndex r : options(right, true)) out.push_back({l, r, dancerFeetBreach(scene_, l, r)});
    return out;
  };
  const std::vector<Pair> heads = pairs(kHeadLeft, kHeadRight), tails = pairs(kTailLeft, kTailRight);
  for (const Pair& h : heads) {
    if (h.own) {
      count(*h.own, tails.size());
      continue;
    }
    for (const Pair& t : tails) {
      const Configuration to{h.left, h.right, t.left, t.right};
      if (to == from) continue;
      if (t.own)
        count(*t.own);
      else if (const auto r = firstBreach(scene_, to))
        count(*r);
      else
        landed(to);
    }
  }
  return c;
}

bool MoveGenerator::isLegalMove(const Configuration& from, const Move& move, const Configuration& to) const {
  auto within = [&](PoleIndex a, PoleIndex b, bool jump) {
    if (a == b) return true;
    const PoleRange r = jump ? graph_.jumpNeighbours(a) : graph_.stepNeighbours(a);
    for (PoleIndex p : r)
      if (p == b) return true;
    return false;
  };
  if (to == from || !checker_.isLegal(from) || !checker_.isLegal(to) || !walksForward(scene_, from, to))
    return false;
  if (move.type == MoveType::kJump) {
    if (!scene_.moves.jumps) return false;
    for (std::size_t f = 0; f < 4; ++f)
      if (!within(from[f], to[f], true)) return false;
    if (scene_.moves.jump_policy == JumpPolicy::kWhenNeeded) {
      std::vector<Successor> walks_from;
      walks(from, WalkOrder::kHeadLeftTailRightFirst, walks_from);
      walks(from, WalkOrder::kHeadRightTailLeftFirst, walks_from);
      if (!walks_from.empty()) return false;  // a walk was possible, so no jump was needed
    }
    return true;
  }
  if (move.order == WalkOrder::kNone || checker_.checkVia(from, move.via, to) != Rule::kNone) return false;
  const bool hl_first = move.order == WalkOrder::kHeadLeftTailRightFirst;
  for (std::size_t f = 0; f < 4; ++f) {
    const bool in_phase1 =
        hl_first ? (f == kHeadLeft || f == kTailRight) : (f == kHeadRight || f == kTailLeft);
    // Phase 1 feet: from -> via, then still; phase 2 feet: still, then via -> to.
    if (in_phase1 ? !(within(from[f], move.via[f], false) && move.via[f] == to[f])
                  : !(move.via[f] == from[f] && within(from[f], to[f], false)))
      return false;
  }
  return true;
}

}  // namespace liondance
