#pragma once
// A second, independent reading of SPEC §2–4, used only by the tests to
// re-check every plan the planner finds. It shares no code with the planner:
// it reads the resolved scene and the plan as JSON documents and does its own
// arithmetic on plain arrays, so a slip in the planner's rules cannot hide
// behind the same slip here.

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace independent {

struct P3 {
  double x, y, z;
};

/// Unit facings (xy) of the two dancers' bodies, head and tail.
struct Facings {
  double hx, hy, tx, ty;
};

class Checker {
 public:
  /// `scene`: the resolved scene (liondance scene --resolved).
  explicit Checker(const nlohmann::json& scene) {
    if (scene.contains("routine")) routine_ = scene["routine"]["steps"];
    for (const auto& p : scene["poles"])
      poles_.push_back({p["x"].get<double>(), p["y"].get<double>(), p["height"].get<double>()});
    const auto& d = scene["dancer"];
    R_ = d["leg_length"];
    dl_ = d["foot_spacing"][0];
    du_ = d["foot_spacing"][1];
    h_ = d["max_height_difference"];
    rl_ = d["body_distance"][0];
    ru_ = d["body_distance"][1];
    arm_ = d["arm_length"];
    shoulder_h_ = d["shoulder_height"];
    shoulder_w_ = d["shoulder_width"];
    lean_max_ = d["tail_max_lean_deg"].get<double>() * M_PI / 180.0;
    grip_w_ = d["waist_grip_width"];
    grip_h_ = d["waist_grip_height"];
    grip_b_ = d["waist_grip_behind"];
    facing_max_ = d["max_facing_difference_deg"];
    const auto& m = scene["moves"];
    step_ = m["step_reach"];
    jump_ = m["jump_reach"];
    jumps_ = m["jumps"];
    turn_ = m["turn_threshold_deg"];
  }

  /// Empty when legal; otherwise which rule failed. `body`: the bodies'
  /// facings for the facing limit and the reach (null: the feet lines');
  /// `body_rules` false skips those two.
  std::string configuration(const std::array<int, 4>& q, const Facings* body = nullptr,
                            bool body_rules = true) const {
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (q[i] == q[j]) return "rule 1";
    const P3 hl = at(q[0]), hr = at(q[1]), tl = at(q[2]), tr = at(q[3]);
    if (cross(hl, hr, tl, tr)) return "rule 2a";
    const double ax = hl.x - hr.x, ay = hl.y - hr.y;
    const double cx = (hl.x + hr.x) / 2 - (tl.x + tr.x) / 2, cy = (hl.y + hr.y) / 2 - (tl.y + tr.y) / 2;
    if (!(ay * cx - ax * cy > 0)) return "rule 2b";
    const double bx = tl.x - tr.x, by = tl.y - tr.y;
    if (!(ax * bx + ay * by > 0)) return "rule 2c";
    // Beyond the chapter: the two facings (a and b turned alike) differ by at most the limit.
    const double cos_facing = body ? body->hx * body->tx + body->hy * body->ty
                                   : (ax * bx + ay * by) / (std::hypot(ax, ay) * std::hypot(bx, by));
    if (body_rules && std::acos(std::fmin(1.0, cos_facing)) * 180.0 / M_PI > facing_max_)
      return "rule 2c (facing difference)";
    const double sh = dist(hl, hr), st = dist(tl, tr);
    if (sh < dl_ || sh > du_ || st < dl_ || st > du_) return "rule 3";
    if (std::fabs(hl.z - hr.z) > h_ || std::fabs(tl.z - tr.z) > h_) return "rule 4";
    const P3 ph = pelvis(hl, hr, sh), pt = pelvis(tl, tr, st);
    const double pelvises = dist(ph, pt);
    if (pelvises < rl_ || pelvises > ru_) return "rule 5";
    const Facings feet = {ay / std::hypot(ax, ay), -ax / std::hypot(ax, ay), by / std::hypot(bx, by),
                          -bx / std::hypot(bx, by)};
    if (body_rules && shortestReach(ph, pt, body ? *body : feet) > arm_) return "rule 5 (reach)";
    return "";
  }

  /// The README's body facing in a walk's via: each dancer's facing halfway
  /// (the short way) between his feet lines' facings before (`a`) and after
  /// (`b`) the walk, i.e. along their sum; opposite facings: `a`'s turned
  /// by +90 degrees.
  Facings midStep(const std::array<int, 4>& a, const std::array<int, 4>& b) const {
    auto facing = [&](const std::array<int, 4>& q, int left) {
      const P3 l = at(q[left]), r = at(q[left + 1]);
      const double fx = l.y - r.y, fy = -(l.x - r.x), n = std::hypot(fx, fy);
      return std::array<double, 2>{fx / n, fy / n};
    };
    Facings f{};
    for (int dancer = 0; dancer < 2; ++dancer) {
      const auto u = facing(a, 2 * dancer), v = facing(b, 2 * dancer);
      double x = u[0] + v[0], y = u[1] + v[1];
      const double n = std::hypot(x, y);
      if (n < 1e-12) {
        x = -u[1];
        y = u[0];
      } else {
        x /= n;
        y /= n;
      }
      (dancer == 0 ? f.hx : f.tx) = x;
      (dancer == 0 ? f.hy : f.ty) = y;
    }
    return f;
  }

  /// Empty when `via` is legal between the phases of a walk from `a` to `b`.
  std::string via(const std::array<int, 4>& a, const std::array<int, 4>& via,
                  const std::array<int, 4>& b) const {
    const Facings body = midStep(a, b);
    return configuration(via, &body);
  }

  /// Empty when `move` legally takes `a` to `b`; otherwise why not.
  std::string move(const std::array<int, 4>& a, const nlohmann::json& move,
                   const std::array<int, 4>& b) const {
    if (a == b) return "the move changes no foot";
    if (auto e = configuration(b); !e.empty()) return "destination breaks " + e;
    const std::string type = move["type"];
    if (type == "walk") {
      const std::array<int, 4> via = move["via"].get<std::array<int, 4>>();
      if (auto e = this->via(a, via, b); !e.empty()) return "between the phases: " + e;
      const std::string order = move["order"];
      const bool hl_first = order == "HL+TR";
      if (!hl_first && order != "HR+TL") return "unknown order " + order;
      for (int f = 0; f < 4; ++f) {
        const bool first = hl_first ? (f == 0 || f == 3) : (f == 1 || f == 2);
        if (first) {
          if (via[f] != b[f] || !near(a[f], via[f], step_)) return "phase 1 foot " + std::to_string(f);
        } else {
          if (via[f] != a[f] || !near(a[f], b[f], step_)) return "phase 2 foot " + std::to_string(f);
        }
      }
    } else if (type == "jump") {
      if (!jumps_) return "jumps are off in this scene";
      for (int f = 0; f < 4; ++f)
        if (!near(a[f], b[f], jump_)) return "jump foot " + std::to_string(f) + " out of reach";
    } else {
      return "unknown move type " + type;
    }
    // Rule 6: the head's midpoint advances along the head's facing.
    const P3 hl = at(a[0]), hr = at(a[1]);
    const double ex = hl.y - hr.y, ey = -(hl.x - hr.x);
    const P3 nl = at(b[0]), nr = at(b[1]);
    // Midpoint minus midpoint: a head that does not move gives D = 0 exactly
    // (summing the four feet can leave a rounding residue that passes > 0).
    const double dx = (nl.x + nr.x) / 2 - (hl.x + hr.x) / 2, dy = (nl.y + nr.y) / 2 - (hl.y + hr.y) / 2;
    if (!(dx * ex + dy * ey > 0)) return "rule 6";
    // The turn label.
    const double before = std::atan2(ey, ex), after = std::atan2(-(nl.x - nr.x), nl.y - nr.y);
    double change = (after - before) * 180.0 / M_PI;
    while (change > 180.0) change -= 360.0;
    while (change <= -180.0) change += 360.0;
    if (std::fabs(change - move["facing_change_deg"].get<double>()) > 1e-6) return "facing_change_deg";
    if ((std::fabs(change) > turn_) != move["turn"].get<bool>()) return "turn label";
    return "";
  }

  /// Empty when the plan is a legal connected path from start to goal.
  std::string plan(const nlohmann::json& plan) const {
    const auto& cs = plan["configurations"];
    const auto& ms = plan["moves"];
    if (cs.empty()) return "no configurations";
    if (routine_.is_null()) {
      if (cs.front() != plan["start"] || cs.back() != plan["goal"]) return "does not run from start to goal";
    } else {
      // A routine: from the start, each travel ending where its step says.
      if (cs.front() != plan["start"]) return "does not run from the start";
      if (!plan.contains("steps") || plan["steps"].size() != routine_.size()) return "not one step per routine step";
      for (const auto& step : plan["steps"]) {
        const auto& wanted = routine_.at(step["step"].get<std::size_t>());
        if (!wanted.contains("travel")) continue;
        const auto& end = cs.at(step["configuration"].get<std::size_t>() + step["move_count"].get<std::size_t>());
        const auto& travel = wanted["travel"];
        if (travel.contains("to") ? end != travel["to"]
                                  : (end[0] != travel["head_on"][0] || end[1] != travel["head_on"][1]))
          return "travel step " + step["step"].dump() + " does not end where the routine says";
      }
    }
    if (ms.size() + 1 != cs.size()) return "moves and configurations disagree";
    for (std::size_t k = 0; k < cs.size(); ++k)
      if (auto e = configuration(cs[k].get<std::array<int, 4>>()); !e.empty())
        return "configuration " + std::to_string(k) + " breaks " + e;
    for (std::size_t k = 0; k < ms.size(); ++k)
      if (auto e = move(cs[k].get<std::array<int, 4>>(), ms[k], cs[k + 1].get<std::array<int, 4>>());
          !e.empty())
        return "move " + std::to_string(k) + ": " + e;
    return "";
  }

 private:
  nlohmann::json routine_;  // the resolved scene's routine steps; null without a routine
  P3 at(int i) const { return poles_.at(static_cast<std::size_t>(i)); }
  static double dist(const P3& a, const P3& b) {
    return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
  }
  P3 pelvis(const P3& l, const P3& r, double s) const {
    return {(l.x + r.x) / 2, (l.y + r.y) / 2, (l.z + r.z) / 2 + std::sqrt(R_ * R_ - s * s / 4)};
  }
  bool near(int a, int b, double reach) const {
    const P3 p = at(a), q = at(b);
    return a == b || (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) <= reach * reach;
  }
  static double side(const P3& o, const P3& a, const P3& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  }
  // Closed segments ab and cd meet (collinear overlap included).
  static bool cross(const P3& a, const P3& b, const P3& c, const P3& d) {
    const double s1 = side(c, d, a), s2 = side(c, d, b), s3 = side(a, b, c), s4 = side(a, b, d);
    if (s1 * s2 < 0 && s3 * s4 < 0) return true;
    auto within = [](const P3& p, const P3& q, const P3& r) {
      return std::fmin(p.x, q.x) <= r.x && r.x <= std::fmax(p.x, q.x) && std::fmin(p.y, q.y) <= r.y &&
             r.y <= std::fmax(p.y, q.y);
    };
    return (s1 == 0 && within(c, d, a)) || (s2 == 0 && within(c, d, b)) || (s3 == 0 && within(a, b, c)) ||
           (s4 == 0 && within(a, b, d));
  }

  // Rule 5 from the body, as the README words it: the grips sit on the head
  // dancer's waist (half the grip width to each side of his pelvis, across his
  // body's facing f.h; the grip height above; the grip distance behind); the
  // tail dancer's upper body turns (in the ground plane) to face their
  // midpoint from his pelvis and leans, back straight, between upright and
  // his limit; each shoulder (the shoulder height up the torso, half the
  // shoulder width to its side) must be within arm_length of its grip at one
  // lean. Returns the farther shoulder's distance at the best lean, found by
  // sampling every degree and narrowing around the best sample.
  double shortestReach(const P3& ph, const P3& pt, const Facings& f) const {
    const double fx = f.hx, fy = f.hy;
    // Its right is the facing turned by -90 degrees again.
    const double rx = fy, ry = -fx;
    P3 grip[2];
    for (int s = 0; s < 2; ++s) {
      const double side = s == 0 ? -0.5 : 0.5;
      grip[s] = {ph.x - fx * grip_b_ + rx * side * grip_w_, ph.y - fy * grip_b_ + ry * side * grip_w_,
                 ph.z + grip_h_};
    }
    double gx = (grip[0].x + grip[1].x) / 2 - pt.x, gy = (grip[0].y + grip[1].y) / 2 - pt.y;
    double gn = std::hypot(gx, gy);
    if (gn < 1e-9) {  // straight above: the tail's own facing
      gx = f.tx;
      gy = f.ty;
      gn = 1.0;
    }
    gx /= gn;
    gy /= gn;
    const double sx = gy, sy = -gx;  // the torso's right
    auto farther = [&](double lean) {
      double worst = 0;
      for (int s = 0; s < 2; ++s) {
        const double side = s == 0 ? -0.5 : 0.5;
        const P3 shoulder{pt.x + gx * shoulder_h_ * std::sin(lean) + sx * side * shoulder_w_,
                          pt.y + gy * shoulder_h_ * std::sin(lean) + sy * side * shoulder_w_,
                          pt.z + shoulder_h_ * std::cos(lean)};
        worst = std::fmax(worst, dist(shoulder, grip[s]));
      }
      return worst;
    };
    const double step = M_PI / 180.0;
    double best_lean = 0, best = farther(0);
    for (double lean = step; lean < lean_max_ + step; lean += step) {
      const double l = std::fmin(lean, lean_max_);
      if (farther(l) < best) best = farther(best_lean = l);
    }
    double lo = std::fmax(0.0, best_lean - step), hi = std::fmin(lean_max_, best_lean + step);
    for (int i = 0; i < 100; ++i) {
      const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
      if (farther(a) < farther(b))
        hi = b;
      else
        lo = a;
    }
    return std::fmin(best, farther((lo + hi) / 2));
  }

  std::vector<P3> poles_;
  double R_, dl_, du_, h_, rl_, ru_, step_, jump_, turn_;
  double arm_, shoulder_h_, shoulder_w_, lean_max_, grip_w_, grip_h_, grip_b_, facing_max_;
  bool jumps_;
};

}  // namespace independent
