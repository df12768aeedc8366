#include "moves.h"

#include <cmath>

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
  const Foot phase1[2] = {hl_first ? kHeadLeft : kHeadRight, hl_first ? kTailRight : kTailLeft};
  const Foot phase2[2] = {kPartner[phase1[0]], kPartner[phase1[1]]};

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

  std::vector<PoleIndex> first_a, first_b, second_a, second_b;
  options(phase1[0], from[kPartner[phase1[0]]], first_a);
  options(phase1[1], from[kPartner[phase1[1]]], first_b);
  for (PoleIndex a : first_a)
    for (PoleIndex b : first_b) {
      Configuration via = from;
      via[phase1[0]] = a;
      via[phase1[1]] = b;
      // The via's body facings depend on where the walk ends: its rules
      // from the body are checked with each destination below.
      if (!checker_.viaShapeLegal(via)) continue;
      options(phase2[0], via[kPartner[phase2[0]]], second_a);
      options(phase2[1], via[kPartner[phase2[1]]], second_b);
      for (PoleIndex c : second_a)
        for (PoleIndex d : second_b) {
          Configuration to = via;
          to[phase2[0]] = c;
          to[phase2[1]] = d;
          if (to == from || !walksForward(scene_, from, to) || !checker_.isLegal(to) ||
              !checker_.viaBodyLegal(from, via, to))
            continue;
          Successor s;
          s.to = to;
          s.move.type = MoveType::kWalk;
          s.move.order = order;
          s.move.via = via;
          labelTurn(from, to, s.move);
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
