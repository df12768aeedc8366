// The top view (svg.h, like the thesis's Fig. 4.2): every pole a circle to
// scale at its place (100 px per metre, y up, half a metre of margin), shaded
// by the head feet's potential, and one label per (pole, foot) listing the
// configurations that stood there.
#include "liondance/planner/svg.h"

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "test_scenes.h"

namespace liondance {
namespace {

struct Circle {
  double cx, cy, r;
  std::string fill;
};

std::vector<Circle> circles(const std::string& svg) {
  std::vector<Circle> out;
  const std::regex re(R"re(<circle cx="([-0-9.]+)" cy="([-0-9.]+)" r="([-0-9.]+)" fill="(#[0-9a-f]{6})")re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), (*it)[4]});
  return out;
}

/// The label texts of foot `foot` ("HL", ...), in the order drawn (by pole).
std::vector<std::string> labels(const std::string& svg, const std::string& foot) {
  std::vector<std::string> out;
  const std::regex re(">([0-9,]+)<title>" + foot + " in configurations ([0-9,]+)</title>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) {
    EXPECT_EQ((*it)[1], (*it)[2]);
    out.push_back((*it)[1]);
  }
  return out;
}

// A lane of four rows, goal at the far row, and one pole too far away to be
// reached by any move (no potential).
Scene lane() {
  std::vector<Pole> poles = test::lanePairs(4);
  poles.push_back({6.0, 1.0, 1.5, 0.2});
  Scene s = test::sceneWith(poles, {2, 3, 0, 1}, {6, 7, 2, 3});
  s.name = "svg_lane";
  return s;
}

Plan twoConfigurations() {
  Plan p;
  p.status = SearchStatus::kFound;
  p.configurations = {{2, 3, 0, 1}, {4, 3, 0, 1}, {4, 5, 2, 1}};
  return p;
}

TEST(Svg, EveryPoleIsACircleToScaleAtItsPlace) {
  const Scene s = lane();
  const std::string svg = drawTopView(s, twoConfigurations());
  const std::vector<Circle> c = circles(svg);
  ASSERT_EQ(c.size(), s.poles.size());
  // Extent: x from -0.3 - 0.15 to 6.0 + 0.2, y from -0.15 to 1.5 + 0.15, each with 0.5 m of margin.
  const double x0 = -0.45 - 0.5, y1 = 1.65 + 0.5;
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_NEAR(c[i].cx, (s.poles[i].x - x0) * 100.0, 0.0005) << i;
    EXPECT_NEAR(c[i].cy, (y1 - s.poles[i].y) * 100.0, 0.0005) << i;
    EXPECT_NEAR(c[i].r, s.poles[i].radius * 100.0, 0.0005) << i;
  }
  EXPECT_NE(svg.find("width=\"765.000\" height=\"280.000\""), std::string::npos) << svg.substr(0, 200);
  EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
  EXPECT_NE(svg.find("<title>svg_lane: "), std::string::npos);
}

TEST(Svg, PolesAreShadedByTheHeadFeetsPotential) {
  const Scene s = lane();
  const std::vector<Circle> c = circles(drawTopView(s, twoConfigurations()));
  ASSERT_EQ(c.size(), 9u);
  EXPECT_EQ(c[6].fill, "#ffffff");  // the head's goal poles: potential 0
  EXPECT_EQ(c[7].fill, "#ffffff");
  EXPECT_EQ(c[8].fill, "#b0b0b0");  // out of reach: no potential
  // Farther from the goal is deeper green: the green channel falls.
  auto green = [&](std::size_t i) { return std::stoi(c[i].fill.substr(3, 2), nullptr, 16); };
  EXPECT_GT(green(4), green(2));
  EXPECT_GT(green(2), green(0));
  EXPECT_EQ(c[0].fill.substr(0, 1), "#");
}

TEST(Svg, EachFootholdIsLabelledOnceWithItsConfigurations) {
  const std::string svg = drawTopView(lane(), twoConfigurations());
  // HL: pole 2 in 0, pole 4 in 1 and 2. HR: pole 3 in 0, 1; pole 5 in 2.
  // TL: pole 0 in 0, 1; pole 2 in 2. TR stays on pole 1.
  EXPECT_EQ(labels(svg, "HL"), (std::vector<std::string>{"0", "1,2"}));
  EXPECT_EQ(labels(svg, "HR"), (std::vector<std::string>{"0,1", "2"}));
  EXPECT_EQ(labels(svg, "TL"), (std::vector<std::string>{"0,1", "2"}));
  EXPECT_EQ(labels(svg, "TR"), (std::vector<std::string>{"0,1,2"}));
}

TEST(Svg, AnEmptyPlanDrawsOnlyThePoles) {
  Plan none;
  none.status = SearchStatus::kNoPath;
  const std::string svg = drawTopView(lane(), none);
  EXPECT_EQ(circles(svg).size(), 9u);
  EXPECT_EQ(svg.find("<text"), std::string::npos);
  EXPECT_NE(svg.find(", 0 moves</title>"), std::string::npos);
}

}  // namespace
}  // namespace liondance
