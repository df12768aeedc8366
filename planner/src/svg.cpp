#include "liondance/planner/svg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

#include "liondance/base/format.h"
#include "pole_graph.h"
#include "potential_field.h"

namespace liondance {
namespace {

std::string num(double v) { return formatFixed(v, 3); }

}  // namespace

std::string drawTopView(const Scene& scene, const Plan& plan) {
  const PoleGraph graph(scene);
  // The head feet's fields; a pole shows the nearer of its two potentials,
  // so both of the head's goal poles are white. The goal is the scene's; a
  // routine's is where the lion is headed: the failed travel's goal, else
  // where the plan ends (its `goal` is only the scene's default there).
  std::array<PoleIndex, 2> head = {scene.goal[kHeadLeft], scene.goal[kHeadRight]};
  if (scene.routine) {
    if (plan.failure && plan.failure->goal.configuration[kHeadLeft] != kNoPole)
      head = {plan.failure->goal.configuration[kHeadLeft], plan.failure->goal.configuration[kHeadRight]};
    else if (!plan.configurations.empty())
      head = {plan.configurations.back()[kHeadLeft], plan.configurations.back()[kHeadRight]};
  }
  const PotentialField left = PotentialField::spread(scene, graph, head[0], scene.planner.potential);
  const PotentialField right = PotentialField::spread(scene, graph, head[1], scene.planner.potential);
  const double top = std::max(std::max(left.maximum(), right.maximum()), 1e-9);

  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Pole& p : scene.poles) {
    x0 = std::min(x0, p.x - p.radius);
    y0 = std::min(y0, p.y - p.radius);
    x1 = std::max(x1, p.x + p.radius);
    y1 = std::max(y1, p.y + p.radius);
  }
  const double margin = 0.5;
  x0 -= margin, y0 -= margin, x1 += margin, y1 += margin;
  const double scale = 100.0;  // pixels per metre
  // SVG's y grows downward; world y grows upward.
  auto sx = [&](double x) { return num((x - x0) * scale); };
  auto sy = [&](double y) { return num((y1 - y) * scale); };

  std::string svg;
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num((x1 - x0) * scale) + "\" height=\"" +
         num((y1 - y0) * scale) + "\" font-family=\"sans-serif\">\n";
  svg += "<title>" + scene.name + ": " + toString(plan.status) + ", " + std::to_string(plan.moves.size()) +
         " moves</title>\n<rect width=\"100%\" height=\"100%\" fill=\"#f4f1ea\"/>\n";
  for (std::size_t i = 0; i < scene.poles.size(); ++i) {
    const Pole& p = scene.poles[i];
    const auto k = static_cast<PoleIndex>(i);
    std::string fill = "#b0b0b0";
    if (left.reachable(k) || right.reachable(k)) {
      const double t = std::clamp(std::min(left.at(k), right.at(k)) / top, 0.0, 1.0);
      const int r = static_cast<int>(std::lround(255 - t * (255 - 20)));
      const int g = static_cast<int>(std::lround(255 - t * (255 - 110)));
      const int b = static_cast<int>(std::lround(255 - t * (255 - 40)));
      char color[16];
      std::snprintf(color, sizeof color, "#%02x%02x%02x", r, g, b);
      fill = color;
    }
    svg += "<circle cx=\"" + sx(p.x) + "\" cy=\"" + sy(p.y) + "\" r=\"" + num(p.radius * scale) +
           "\" fill=\"" + fill + "\" stroke=\"#333\" stroke-width=\"1\"><title>pole " + std::to_string(i) +
           ", height " + num(p.height) + " m</title></circle>\n";
  }
  // Footholds: head feet red and orange, tail feet blue and green. Each
  // (pole, foot) gets one label listing the configurations that used it,
  // so a foot that stays put is not drawn over itself.
  static const char* colors[4] = {"#c0392b", "#e67e22", "#2471a3", "#17a589"};
  std::map<std::pair<PoleIndex, std::size_t>, std::string> labels;
  for (std::size_t c = 0; c < plan.configurations.size(); ++c)
    for (std::size_t f = 0; f < 4; ++f) {
      std::string& text = labels[{plan.configurations[c][f], f}];
      text += (text.empty() ? "" : ",") + std::to_string(c);
    }
  for (const auto& [where, text] : labels) {
    const Pole& p = scene.poles[static_cast<std::size_t>(where.first)];
    const double angle = static_cast<double>(where.second) * M_PI / 2.0 + M_PI / 4.0;
    const double ox = p.x + 0.6 * p.radius * std::cos(angle), oy = p.y + 0.6 * p.radius * std::sin(angle);
    static const char* feet[4] = {"HL", "HR", "TL", "TR"};
    svg += "<text x=\"" + sx(ox) + "\" y=\"" + sy(oy) +
           "\" font-size=\"11\" text-anchor=\"middle\" stroke=\"#fff\" stroke-width=\"3\" "
           "paint-order=\"stroke\" fill=\"" +
           colors[where.second] + "\">" + text + "<title>" + feet[where.second] + " in configurations " +
           text + "</title></text>\n";
  }
  // A failed travel: the configuration it got closest to, a dashed ring
  // round each of its four poles in the foot's colour.
  if (plan.failure) {
    const PlanFailure& f = *plan.failure;
    static const char* feet[4] = {"HL", "HR", "TL", "TR"};
    const std::string where = f.pointer.empty() ? std::string("the travel") : f.pointer;
    svg += "<g id=\"closest\"><title>" + where + ": no path; closest configuration " +
           formatFixed(100.0 * f.progress, 0) + "% of the way</title>\n";
    for (std::size_t foot = 0; foot < 4; ++foot) {
      const Pole& p = scene.poles[static_cast<std::size_t>(f.closest[foot])];
      svg += "<circle cx=\"" + sx(p.x) + "\" cy=\"" + sy(p.y) + "\" r=\"" + num(p.radius * scale + 6.0) +
             "\" fill=\"none\" stroke=\"" + colors[foot] +
             "\" stroke-width=\"2.5\" stroke-dasharray=\"6 4\">" + "<title>closest: " + feet[foot] +
             " on pole " + std::to_string(f.closest[foot]) + "</title></circle>\n";
    }
    svg += "</g>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace liondance
