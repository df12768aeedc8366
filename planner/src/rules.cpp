#include "rules.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "liondance/planner/geometry.h"

namespace liondance {
namespace {

double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool onSegment(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Whether segments ab and cd share a point in the plane (touching counts).
bool segmentsIntersect(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && onSegment(c, d, a)) || (d2 == 0 && onSegment(c, d, b)) ||
         (d3 == 0 && onSegment(a, b, c)) || (d4 == 0 && onSegment(a, b, d));
}

glm::dvec2 xy(const glm::dvec3& v) { return {v.x, v.y}; }

// Rule 2's three parts; 0 when all hold, else 'a', 'b' or 'c'.
char tailBehindHead(const DancerStance& head, const DancerStance& tail) {
  if (segmentsIntersect(xy(head.left), xy(head.right), xy(tail.left), xy(tail.right))) return 'a';
  const glm::dvec2 a = xy(head.left - head.right);
  const glm::dvec2 a_turned(a.y, -a.x);
  const glm::dvec2 c = xy(head.mid - tail.mid);
  if (!(a_turned.x * c.x + a_turned.y * c.y > 0.0)) return 'b';
  const glm::dvec2 b = xy(tail.left - tail.right);
  if (!(a.x * b.x + a.y * b.y > 0.0)) return 'c';
  return 0;
}

// The facings the two extensions from the body use: the feet lines' in a
// configuration stood on, midStepFacing in a walk's via.
struct BodyFacings {
  glm::dvec2 head, tail;
};

BodyFacings feetLineFacings(const DancerStance& head, const DancerStance& tail) {
  return {head.facing, tail.facing};
}

double facingDifferenceDeg(const BodyFacings& f) {
  const double dot = f.head.x * f.tail.x + f.head.y * f.tail.y;
  return std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / M_PI;
}

// facingDifferenceDeg(f) > limit_deg, with no arc cosine where the cosines
// are clearly apart: acos falls monotonically, and within 1e-9 of the
// limit's cosine the degrees are compared exactly as facingDifferenceDeg does.
bool facingsDifferMoreThan(const BodyFacings& f, double limit_deg, double limit_cos) {
  const double dot = f.head.x * f.tail.x + f.head.y * f.tail.y;
  if (dot > limit_cos + 1e-9) return false;
  if (dot < limit_cos - 1e-9) return true;
  return facingDifferenceDeg(f) > limit_deg;
}

// Rule 5 from the body: how close the tail dancer's farther shoulder comes
// to its grip on the head dancer's waist, both standing at rest (eq. 4.10),
// their bodies facing `f`.
TailReach restReach(const DancerStance& head, const DancerStance& tail, const BodyFacings& f,
                    const DancerLimits& d) {
  const auto grips = waistGrips(d, head.pelvis, f.head);
  return closestReach(d, tail.pelvis, towardGrips(tail.pelvis, grips, f.tail), grips);
}

// restReach(head, tail, f, d).distance <= d.arm_length, deciding most cases
// without closestReach's trigonometry. The farther shoulder within reach at
// any one lean of [0, tail_max_lean] proves it (the least over the leans is
// no more); `leans` holds the cosines and sines of a few such leans. A
// shoulder whose grip is farther than arm + shoulder height from the
// shoulder's base disproves it (that shoulder swings on a circle of radius
// shoulder_height around its base). Both bounds keep a margin of 1e-9; in
// between closestReach decides. The answer is restReach's.
bool restReaches(const DancerStance& head, const DancerStance& tail, const BodyFacings& f,
                 const DancerLimits& d, const std::vector<glm::dvec2>& leans) {
  const auto grips = waistGrips(d, head.pelvis, f.head);
  const glm::dvec2 forward = towardGrips(tail.pelvis, grips, f.tail);
  const double h = d.shoulder_height, arm2 = d.arm_length * d.arm_length;
  const glm::dvec3 right(forward.y, -forward.x, 0.0);
  double c[2], u[2], v[2], below = 0.0;
  for (int i = 0; i < 2; ++i) {
    const glm::dvec3 base = tail.pelvis + right * ((i == 0 ? -0.5 : 0.5) * d.shoulder_width);
    const glm::dvec3 D = grips[static_cast<std::size_t>(i)] - base;
    const double D2 = glm::dot(D, D);
    c[i] = D2 + h * h;
    u[i] = D.z;
    v[i] = D.x * forward.x + D.y * forward.y;
    const double gap = std::sqrt(D2) - h;
    if (gap > 0.0) below = std::max(below, gap * gap);
  }
  if (below > arm2 * (1.0 + 1e-9) + 1e-12) return false;
  for (const glm::dvec2& lean : leans) {  // (cos, sin)
    const double larger = std::max(c[0] - 2 * h * (u[0] * lean.x + v[0] * lean.y),
                                   c[1] - 2 * h * (u[1] * lean.x + v[1] * lean.y));
    if (larger <= arm2 * (1.0 - 1e-9)) return true;
  }
  return closestReach(d, tail.pelvis, forward, grips).distance <= d.arm_length;
}

// Rules 1–5 in the chapter's order, with the facing limit after rule 2 and
// the reach after rule 5's coarse bound, both with the body facing `body`
// (both skipped when it is null); kNone when all hold.
Rule configurationRules(const Configuration& q, const DancerStance& head, const DancerStance& tail,
                        const BodyFacings* body, const DancerLimits& d) {
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (q[static_cast<std::size_t>(i)] == q[static_cast<std::size_t>(j)]) return Rule::kDistinctPoles;
  if (tailBehindHead(head, tail)) return Rule::kTailBehindHead;
  if (body && facingsDifferMoreThan(*body, d.max_facing_difference_deg,
                                    std::cos(d.max_facing_difference_deg * M_PI / 180.0)))
    return Rule::kTailBehindHead;
  for (const DancerStance* s : {&head, &tail})
    if (s->spacing < d.foot_spacing_min || s->spacing > d.foot_spacing_max) return Rule::kFootSpacing;
  for (const DancerStance* s : {&head, &tail})
    if (std::abs(s->left.z - s->right.z) > d.max_height_difference) return Rule::kLevelFeet;
  const double distance = glm::length(head.pelvis - tail.pelvis);
  if (distance < d.body_distance_min || distance > d.body_distance_max) return Rule::kCoupling;
  if (body && restReach(head, tail, *body, d).distance > d.arm_length) return Rule::kCoupling;
  return Rule::kNone;
}

BodyFacings viaFacings(const Scene& scene, const Configuration& from, const Configuration& to) {
  return {midStepFacing(headStance(scene, from).facing, headStance(scene, to).facing),
          midStepFacing(tailStance(scene, from).facing, tailStance(scene, to).facing)};
}

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

}  // namespace

const char* ruleName(Rule rule) {
  switch (rule) {
    case Rule::kNone:
      return "legal";
    case Rule::kDistinctPoles:
      return "distinct poles";
    case Rule::kTailBehindHead:
      return "tail behind head";
    case Rule::kFootSpacing:
      return "foot spacing";
    case Rule::kLevelFeet:
      return "level feet";
    case Rule::kCoupling:
      return "coupling";
    case Rule::kNoWalkingBackwards:
      return "no walking backwards";
  }
  return "?";
}

bool ConfigurationChecker::dancerFeetLegal(PoleIndex left, PoleIndex right) const {
  if (left == right) return false;
  const Pole& l = scene_.poles[static_cast<std::size_t>(left)];
  const Pole& r = scene_.poles[static_cast<std::size_t>(right)];
  const DancerLimits& d = scene_.dancer;
  const double dx = l.x - r.x, dy = l.y - r.y, dz = l.height - r.height;
  const double spacing2 = dx * dx + dy * dy + dz * dz;
  if (spacing2 < d.foot_spacing_min * d.foot_spacing_min ||
      spacing2 > d.foot_spacing_max * d.foot_spacing_max)
    return false;
  return std::abs(dz) <= d.max_height_difference;
}

Rule ConfigurationChecker::check(const Configuration& q) const {
  const DancerStance head = headStance(scene_, q), tail = tailStance(scene_, q);
  const BodyFacings facings = feetLineFacings(head, tail);
  return configurationRules(q, head, tail, &facings, scene_.dancer);
}

Rule ConfigurationChecker::checkVia(const Configuration& from, const Configuration& via,
                                    const Configuration& to) const {
  const DancerStance head = headStance(scene_, via), tail = tailStance(scene_, via);
  const BodyFacings facings = viaFacings(scene_, from, to);
  return configurationRules(via, head, tail, &facings, scene_.dancer);
}

bool ConfigurationChecker::viaShapeLegal(const Configuration& via) const {
  return configurationRules(via, headStance(scene_, via), tailStance(scene_, via), nullptr, scene_.dancer) ==
         Rule::kNone;
}

ConfigurationChecker::ConfigurationChecker(const Scene& scene)
    : scene_(scene), facing_limit_cos_(std::cos(scene.dancer.max_facing_difference_deg * M_PI / 180.0)) {
  // Leans inside [0, tail_max_lean], a hair from its ends, for restReaches' proof of reach.
  const double hi = scene.dancer.tail_max_lean_deg * M_PI / 180.0;
  for (int k = 0; k <= 8; ++k) {
    const double t = hi * (0.001 + 0.998 * k / 8.0);
    leans_.push_back({std::cos(t), std::sin(t)});
  }
}

bool ConfigurationChecker::viaShapeLegalWith(const Configuration& via, const DancerStance& head,
                                             const DancerStance& tail) const {
  return configurationRules(via, head, tail, nullptr, scene_.dancer) == Rule::kNone;
}

bool ConfigurationChecker::isLegalWith(const Configuration& q, const DancerStance& head,
                                       const DancerStance& tail) const {
  // configurationRules' rules, cheapest first (legality does not depend on the order).
  const DancerLimits& d = scene_.dancer;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (q[static_cast<std::size_t>(i)] == q[static_cast<std::size_t>(j)]) return false;
  for (const DancerStance* s : {&head, &tail})
    if (s->spacing < d.foot_spacing_min || s->spacing > d.foot_spacing_max ||
        std::abs(s->left.z - s->right.z) > d.max_height_difference)
      return false;
  const double distance = glm::length(head.pelvis - tail.pelvis);
  if (distance < d.body_distance_min || distance > d.body_distance_max) return false;
  if (tailBehindHead(head, tail)) return false;
  const BodyFacings facings = feetLineFacings(head, tail);
  if (facingsDifferMoreThan(facings, d.max_facing_difference_deg, facing_limit_cos_)) return false;
  return restReaches(head, tail, facings, d, leans_);
}

bool ConfigurationChecker::viaBodyLegalWith(const DancerStance& via_head, const DancerStance& via_tail,
                                            const glm::dvec2& head_body, const glm::dvec2& tail_body) const {
  const BodyFacings facings{head_body, tail_body};
  if (facingsDifferMoreThan(facings, scene_.dancer.max_facing_difference_deg, facing_limit_cos_))
    return false;
  return restReaches(via_head, via_tail, facings, scene_.dancer, leans_);
}

bool ConfigurationChecker::viaBodyLegal(const Configuration& from, const Configuration& via,
                                        const Configuration& to) const {
  const DancerStance head = headStance(scene_, via), tail = tailStance(scene_, via);
  const BodyFacings facings = viaFacings(scene_, from, to);
  if (facingsDifferMoreThan(facings, scene_.dancer.max_facing_difference_deg, facing_limit_cos_))
    return false;
  return restReach(head, tail, facings, scene_.dancer).distance <= scene_.dancer.arm_length;
}

std::string ConfigurationChecker::explain(const Configuration& q) const {
  const Rule rule = check(q);
  const std::string prefix = "rule " + std::to_string(static_cast<int>(rule)) + " (" + ruleName(rule) + "): ";
  const DancerLimits& d = scene_.dancer;
  switch (rule) {
    case Rule::kNone:
      return "legal";
    case Rule::kDistinctPoles: {
      static const char* names[] = {"HL", "HR", "TL", "TR"};
      for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = i + 1; j < 4; ++j)
          if (q[i] == q[j])
            return prefix + names[i] + " and " + names[j] + " both stand on pole " + std::to_string(q[i]);
      break;
    }
    case Rule::kTailBehindHead: {
      const DancerStance head = headStance(scene_, q), tail = tailStance(scene_, q);
      const char part = tailBehindHead(head, tail);
      if (part == 'a') return prefix + "(a) the head dancer's and the tail dancer's feet lines cross";
      if (part == 'b') return prefix + "(b) the tail dancer is not behind the head dancer (eq. 4.1)";
      if (part == 'c') return prefix + "(c) the tail dancer does not face the head dancer's way (eq. 4.2)";
      return prefix + format(
                          "(c, beyond the chapter) the dancers' facings differ by %.1f degrees, more than "
                          "max_facing_difference_deg %.1f",
                          facingDifferenceDeg(feetLineFacings(head, tail)), d.max_facing_difference_deg);
    }
    case Rule::kFootSpacing:
      for (int k = 0; k < 2; ++k) {
        const DancerStance s = k == 0 ? headStance(scene_, q) : tailStance(scene_, q);
        if (s.spacing < d.foot_spacing_min || s.spacing > d.foot_spacing_max)
          return prefix + (k == 0 ? "the head dancer's" : "the tail dancer's") +
                 format(" feet are %.3f m apart, outside foot_spacing [%.3f, %.3f]", s.spacing,
                        d.foot_spacing_min, d.foot_spacing_max);
      }
      break;
    case Rule::kLevelFeet:
      for (int k = 0; k < 2; ++k) {
        const DancerStance s = k == 0 ? headStance(scene_, q) : tailStance(scene_, q);
        const double dz = std::abs(s.left.z - s.right.z);
        if (dz > d.max_height_difference)
          return prefix + (k == 0 ? "the head dancer's" : "the tail dancer's") +
                 format(" feet differ in height by %.3f m, more than max_height_difference %.3f", dz,
                        d.max_height_difference);
      }
      break;
    case Rule::kCoupling: {
      const DancerStance head = headStance(scene_, q), tail = tailStance(scene_, q);
      const double body = glm::length(head.pelvis - tail.pelvis);
      if (body < d.body_distance_min || body > d.body_distance_max)
        return prefix + format("the dancers' pelves are %.3f m apart, outside body_distance [%.3f, %.3f]",
                               body, d.body_distance_min, d.body_distance_max);
      const TailReach reach = restReach(head, tail, feetLineFacings(head, tail), d);
      return prefix +
             format(
                 "the tail dancer's hands do not reach the head dancer's waist: leaning %.0f degrees "
                 "his farther shoulder is still %.3f m from its grip, more than arm_length %.3f",
                 reach.lean * 180.0 / M_PI, reach.distance, d.arm_length);
    }
    case Rule::kNoWalkingBackwards:
      break;
  }
  return prefix;
}

namespace {

std::optional<Rejection> feetBreach(const DancerStance& s, PoleIndex left, PoleIndex right,
                                    const DancerLimits& d) {
  if (left == right) return Rejection::kDistinctPoles;
  if (s.spacing < d.foot_spacing_min || s.spacing > d.foot_spacing_max) return Rejection::kFootSpacing;
  if (std::abs(s.left.z - s.right.z) > d.max_height_difference) return Rejection::kLevelFeet;
  return std::nullopt;
}

std::optional<Rejection> breach(const Configuration& q, const DancerStance& head, const DancerStance& tail,
                                const BodyFacings& body, const DancerLimits& d) {
  if (auto r = feetBreach(head, q[kHeadLeft], q[kHeadRight], d)) return r;
  if (auto r = feetBreach(tail, q[kTailLeft], q[kTailRight], d)) return r;
  for (std::size_t h = 0; h < 2; ++h)
    for (std::size_t t = 2; t < 4; ++t)
      if (q[h] == q[t]) return Rejection::kDistinctPoles;
  if (tailBehindHead(head, tail)) return Rejection::kTailBehindHead;
  if (facingDifferenceDeg(body) > d.max_facing_difference_deg) return Rejection::kFacingDifference;
  const double distance = glm::length(head.pelvis - tail.pelvis);
  if (distance < d.body_distance_min || distance > d.body_distance_max) return Rejection::kReach;
  if (restReach(head, tail, body, d).distance > d.arm_length) return Rejection::kReach;
  return std::nullopt;
}

}  // namespace

std::optional<Rejection> firstBreach(const Scene& scene, const Configuration& q) {
  const DancerStance head = headStance(scene, q), tail = tailStance(scene, q);
  return breach(q, head, tail, feetLineFacings(head, tail), scene.dancer);
}

std::optional<Rejection> firstBreachVia(const Scene& scene, const Configuration& from,
                                        const Configuration& via, const Configuration& to) {
  return breach(via, headStance(scene, via), tailStance(scene, via), viaFacings(scene, from, to),
                scene.dancer);
}

std::optional<Rejection> dancerFeetBreach(const Scene& scene, PoleIndex left, PoleIndex right) {
  return feetBreach(stanceOf(scene, left, right), left, right, scene.dancer);
}

bool walksForward(const Scene& scene, const Configuration& from, const Configuration& to) {
  const DancerStance before = headStance(scene, from);
  const glm::dvec3 after_mid = 0.5 * (poleTop(scene.poles[static_cast<std::size_t>(to[kHeadLeft])]) +
                                      poleTop(scene.poles[static_cast<std::size_t>(to[kHeadRight])]));
  const double dx = after_mid.x - before.mid.x, dy = after_mid.y - before.mid.y;
  return dx * before.facing.x + dy * before.facing.y > 0.0;
}

}  // namespace liondance
