#include "layout.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "liondance/base/json.h"
#include "liondance/base/split_mix64.h"

namespace liondance {
namespace {

// "height": a number, or [from, to] ramped along the generator's order.
struct HeightRamp {
  double from = 1.2, to = 1.2;
  double at(std::size_t i, std::size_t count) const {
    return count > 1 ? from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1) : from;
  }
};

HeightRamp readHeight(ObjectReader& r) {
  HeightRamp ramp;
  const nlohmann::json* v = r.raw("height");
  if (!v) return ramp;
  if (v->is_array()) {
    if (v->size() != 2) r.fail("height", "must be a number or [from, to]");
    ramp.from = finiteNumberAt((*v)[0], r.file(), childPointer(r.pointerTo("height"), 0));
    ramp.to = finiteNumberAt((*v)[1], r.file(), childPointer(r.pointerTo("height"), 1));
  } else {
    ramp.from = ramp.to = finiteNumberAt(*v, r.file(), r.pointerTo("height"));
  }
  if (!(ramp.from > 0.0) || !(ramp.to > 0.0)) r.fail("height", "must be > 0");
  return ramp;
}

void checkRoom(ObjectReader& r, const std::vector<Pole>& out, std::int64_t count) {
  if (static_cast<std::uint64_t>(count) + out.size() > kMaxPoles)
    r.fail("", "would make more than " + std::to_string(kMaxPoles) + " poles");
}

void readPole(ObjectReader& r, std::vector<Pole>& out) {
  Pole p;
  for (const char* key : {"x", "y", "height"}) r.required(key);
  p.x = r.number("x", 0.0);
  p.y = r.number("y", 0.0);
  p.height = r.positive("height", p.height);
  p.radius = r.positive("radius", p.radius);
  r.finish();
  if (out.size() >= kMaxPoles) r.fail("", "more than " + std::to_string(kMaxPoles) + " poles");
  out.push_back(p);
}

void grid(ObjectReader& r, std::vector<Pole>& out) {
  const auto origin = r.numbers<2>("origin", {0.0, 0.0});
  const std::int64_t rows = r.integer("rows", 5, 1, static_cast<std::int64_t>(kMaxPoles));
  const std::int64_t columns = r.integer("columns", 5, 1, static_cast<std::int64_t>(kMaxPoles));
  std::array<double, 2> spacing{0.6, 0.6};
  if (const nlohmann::json* s = r.raw("spacing"); s && s->is_number())
    spacing[0] = spacing[1] = r.positive("spacing", 0.6);
  else
    spacing = r.numbers<2>("spacing", spacing);
  if (!(spacing[0] > 0.0) || !(spacing[1] > 0.0)) r.fail("spacing", "must be > 0");
  const double height = r.positive("height", 1.2);
  const double jitter = r.number("height_jitter", 0.0, 0.0, 10.0);
  SplitMix64 rng{static_cast<std::uint64_t>(r.integer("seed", 1, 0, INT64_MAX))};
  const double radius = r.positive("radius", 0.15);
  r.finish();
  if (rows * columns > static_cast<std::int64_t>(kMaxPoles)) r.fail("", "would make more than 100000 poles");
  checkRoom(r, out, rows * columns);
  for (std::int64_t row = 0; row < rows; ++row)
    for (std::int64_t column = 0; column < columns; ++column) {
      Pole p;
      p.x = origin[0] + static_cast<double>(column) * spacing[0];
      p.y = origin[1] + static_cast<double>(row) * spacing[1];
      p.height = jitter > 0.0 ? std::max(0.05, height + rng.uniform(-jitter, jitter)) : height;
      p.radius = radius;
      out.push_back(p);
    }
}

void line(ObjectReader& r, std::vector<Pole>& out) {
  const auto from = r.numbers<2>("from", {0.0, 0.0});
  const auto to = r.numbers<2>("to", {0.0, 4.0});
  const std::int64_t count = r.integer("count", 5, 1, static_cast<std::int64_t>(kMaxPoles));
  const HeightRamp height = readHeight(r);
  const double radius = r.positive("radius", 0.15);
  r.finish();
  checkRoom(r, out, count);
  for (std::int64_t i = 0; i < count; ++i) {
    const double t = count > 1 ? static_cast<double>(i) / static_cast<double>(count - 1) : 0.0;
    out.push_back({from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1]),
                   height.at(static_cast<std::size_t>(i), static_cast<std::size_t>(count)), radius});
  }
}

void arc(ObjectReader& r, std::vector<Pole>& out) {
  const auto center = r.numbers<2>("center", {0.0, 0.0});
  const double arc_radius = r.positive("arc_radius", 2.0);
  const double start_deg = r.number("start_deg", 0.0);
  const double end_deg = r.number("end_deg", 90.0);
  const std::int64_t count = r.integer("count", 5, 1, static_cast<std::int64_t>(kMaxPoles));
  const HeightRamp height = readHeight(r);
  const double radius = r.positive("radius", 0.15);
  r.finish();
  checkRoom(r, out, count);
  for (std::int64_t i = 0; i < count; ++i) {
    const double t = count > 1 ? static_cast<double>(i) / static_cast<double>(count - 1) : 0.0;
    const double a = (start_deg + t * (end_deg - start_deg)) * M_PI / 180.0;
    out.push_back({center[0] + arc_radius * std::cos(a), center[1] + arc_radius * std::sin(a),
                   height.at(static_cast<std::size_t>(i), static_cast<std::size_t>(count)), radius});
  }
}

// Dart throwing with a bounded number of tries, in a fixed order.
void random(ObjectReader& r, std::vector<Pole>& out) {
  const std::int64_t count = r.integer("count", 20, 1, static_cast<std::int64_t>(kMaxPoles));
  const auto area = r.numbers<4>("area", {0.0, 0.0, 5.0, 5.0});
  const double min_gap = r.number("min_gap", 0.4, 0.0, 1e6);
  const auto heights = r.range("height", {1.2, 1.2}, 1e-9);
  const double radius = r.positive("radius", 0.15);
  const std::uint64_t seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, INT64_MAX));
  r.finish();
  if (!(area[2] > area[0]) || !(area[3] > area[1]))
    r.fail("area", "must be [x_min, y_min, x_max, y_max] with max > min");
  checkRoom(r, out, count);
  SplitMix64 rng{seed};
  std::vector<Pole> placed;
  // Placed poles by square cell of side >= min_gap: a pole closer than
  // min_gap to a new one lies in the 3x3 cells around it. (Testing against
  // every placed pole made 100 000 poles take minutes; the layout is the same.)
  const double cell = std::max({min_gap, (area[2] - area[0]) / 1048576.0, (area[3] - area[1]) / 1048576.0});
  auto cellOf = [&](double v, double from) {
    const double q = std::floor((v - from) / cell);
    return q >= 0.0 ? static_cast<std::int64_t>(std::min(q, 1048577.0)) : std::int64_t{0};  // NaN: 0
  };
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>> cells;
  const std::int64_t max_tries = count * 200;
  for (std::int64_t tries = 0; static_cast<std::int64_t>(placed.size()) < count && tries < max_tries;
       ++tries) {
    Pole p;
    p.x = rng.uniform(area[0], area[2]);
    p.y = rng.uniform(area[1], area[3]);
    p.height = rng.uniform(heights[0], heights[1]);
    p.radius = radius;
    const std::int64_t cx = cellOf(p.x, area[0]), cy = cellOf(p.y, area[1]);
    bool fits = true;
    for (std::int64_t i = cx - 1; fits && i <= cx + 1; ++i)
      for (std::int64_t j = cy - 1; fits && j <= cy + 1; ++j) {
        const auto near = cells.find({i, j});
        if (near == cells.end()) continue;
        for (std::size_t k : near->second) {
          const Pole& q = placed[k];
          if ((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y) < min_gap * min_gap) {
            fits = false;
            break;
          }
        }
      }
    if (fits) {
      cells[{cx, cy}].push_back(placed.size());
      placed.push_back(p);
    }
  }
  if (static_cast<std::int64_t>(placed.size()) < count)
    r.fail("count", "only " + std::to_string(placed.size()) + " of " + std::to_string(count) +
                        " poles fit in the area with min_gap " + std::to_string(min_gap));
  out.insert(out.end(), placed.begin(), placed.end());
}

void competition(ObjectReader& r, std::vector<Pole>& out) {
  const auto origin = r.numbers<2>("origin", {0.0, 0.0});
  const double heading = r.number("heading_deg", 0.0) * M_PI / 180.0;
  r.finish();
  checkRoom(r, out, 21);
  const double c = std::cos(heading), s = std::sin(heading);
  for (Pole p : competition21Layout()) {
    const double x = p.x, y = p.y;
    p.x = origin[0] + c * x - s * y;
    p.y = origin[1] + s * x + c * y;
    out.push_back(p);
  }
}

}  // namespace

std::vector<Pole> competition21Layout() {
  std::vector<Pole> poles;
  auto pair = [&](double y, double height) {
    poles.push_back({-0.3, y, height, 0.15});
    poles.push_back({0.3, y, height, 0.15});
  };
  // The straight: rows 0.5 m apart, so the tail dancer walks two rows behind
  // the head on poles of its own; rising, then a 1.0 m gap that no step
  // (step_reach 0.9) crosses.
  pair(0.0, 1.2);
  pair(0.5, 1.3);
  pair(1.0, 1.4);
  pair(1.5, 1.5);
  pair(2.0, 1.6);
  pair(3.0, 2.0);
  pair(3.5, 2.2);
  // The curve: pairs on circles of radius 1.35 (outer, left foot) and 0.75
  // (inner, right foot) about (1.05, 3.5), 30° apart, ending facing +x.
  const double heights[3] = {2.5, 2.3, 2.0};
  for (int k = 1; k <= 3; ++k) {
    const double a = (180.0 - 30.0 * k) * M_PI / 180.0;
    poles.push_back({1.05 + 1.35 * std::cos(a), 3.5 + 1.35 * std::sin(a), heights[k - 1], 0.15});
    poles.push_back({1.05 + 0.75 * std::cos(a), 3.5 + 0.75 * std::sin(a), heights[k - 1], 0.15});
  }
  // A finale pole one long jump (1.8 m) past the curve's end.
  poles.push_back({2.83, 4.5, 1.5, 0.15});
  return poles;
}

void expandPoleEntry(const nlohmann::json& entry, const std::string& file, const std::string& pointer,
                     std::vector<Pole>& out) {
  ObjectReader r(entry, file, pointer);
  if (!r.has("generator")) return readPole(r, out);
  const std::string kind = r.string("generator", "", {"grid", "line", "arc", "random", "competition21"});
  if (kind == "grid") return grid(r, out);
  if (kind == "line") return line(r, out);
  if (kind == "arc") return arc(r, out);
  if (kind == "random") return random(r, out);
  return competition(r, out);
}

}  // namespace liondance
