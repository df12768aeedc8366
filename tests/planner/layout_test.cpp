// The pole generators (layout.h) against the README's table: positions
// computed here from each generator's definition, the splitmix64 stream of
// base for `random`, and the competition array's stated measures.
#include "layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "liondance/base/input_error.h"
#include "liondance/base/split_mix64.h"

namespace liondance {
namespace {

std::vector<Pole> expand(const char* text) {
  std::vector<Pole> out;
  expandPoleEntry(nlohmann::json::parse(text), "scene.json", "/poles/0", out);
  return out;
}

TEST(Layout, APlainPoleIsCopied) {
  const std::vector<Pole> p = expand(R"({"x": 1.5, "y": -2, "height": 1.7, "radius": 0.2})");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].x, 1.5);
  EXPECT_EQ(p[0].y, -2.0);
  EXPECT_EQ(p[0].height, 1.7);
  EXPECT_EQ(p[0].radius, 0.2);
}

TEST(Layout, GridIsRowMajorRowsAlongYColumnsAlongX) {
  const std::vector<Pole> p =
      expand(R"({"generator": "grid", "origin": [1, 2], "rows": 3, "columns": 4, "spacing": [0.5, 0.7]})");
  ASSERT_EQ(p.size(), 12u);
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 4; ++column) {
      const Pole& q = p[static_cast<std::size_t>(row * 4 + column)];
      EXPECT_NEAR(q.x, 1.0 + 0.5 * column, 1e-12) << row << "," << column;
      EXPECT_NEAR(q.y, 2.0 + 0.7 * row, 1e-12) << row << "," << column;
      EXPECT_EQ(q.height, 1.2);
      EXPECT_EQ(q.radius, 0.15);
    }
}

TEST(Layout, GridDefaultsAreFiveByFiveAtSixtyCentimetres) {
  const std::vector<Pole> p = expand(R"({"generator": "grid"})");
  ASSERT_EQ(p.size(), 25u);
  EXPECT_NEAR(p[24].x, 2.4, 1e-12);
  EXPECT_NEAR(p[24].y, 2.4, 1e-12);
}

TEST(Layout, GridHeightJitterIsSeededAndBounded) {
  const char* text =
      R"({"generator": "grid", "rows": 4, "columns": 4, "height": 1.5, "height_jitter": 0.2, "seed": 9})";
  const std::vector<Pole> a = expand(text), b = expand(text);
  bool varies = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].height, b[i].height);
    EXPECT_GE(a[i].height, 1.3);
    EXPECT_LE(a[i].height, 1.7);
    varies = varies || a[i].height != 1.5;
  }
  EXPECT_TRUE(varies);
}

TEST(Layout, LineRunsFromToInclusiveWithARampedHeight) {
  const std::vector<Pole> p =
      expand(R"({"generator": "line", "from": [1, 0], "to": [3, 4], "count": 5, "height": [1, 2]})");
  ASSERT_EQ(p.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const Pole& q = p[static_cast<std::size_t>(i)];
    EXPECT_NEAR(q.x, 1.0 + 0.5 * i, 1e-12);
    EXPECT_NEAR(q.y, 1.0 * i, 1e-12);
    EXPECT_NEAR(q.height, 1.0 + 0.25 * i, 1e-12);
  }
}

TEST(Layout, ArcRunsFromStartToEndAngleOnItsCircle) {
  const std::vector<Pole> p = expand(
      R"({"generator": "arc", "center": [1, -1], "arc_radius": 2, "start_deg": 90, "end_deg": 180, "count": 3})");
  ASSERT_EQ(p.size(), 3u);
  const double r = std::sqrt(0.5) * 2.0;
  EXPECT_NEAR(p[0].x, 1.0, 1e-12);
  EXPECT_NEAR(p[0].y, 1.0, 1e-12);
  EXPECT_NEAR(p[1].x, 1.0 - r, 1e-12);
  EXPECT_NEAR(p[1].y, -1.0 + r, 1e-12);
  EXPECT_NEAR(p[2].x, -1.0, 1e-12);
  EXPECT_NEAR(p[2].y, -1.0, 1e-12);
}

TEST(Layout, RandomIsSeededDartThrowingInsideTheAreaKeepingTheGap) {
  const char* text =
      R"({"generator": "random", "seed": 5, "count": 30, "area": [0, 1, 4, 3], "min_gap": 0.4, "height": [1.2, 1.8]})";
  const std::vector<Pole> p = expand(text);
  ASSERT_EQ(p.size(), 30u);
  // The first dart always lands: x, y, height, drawn in that order.
  SplitMix64 rng{5};
  EXPECT_EQ(p[0].x, rng.uniform(0.0, 4.0));
  EXPECT_EQ(p[0].y, rng.uniform(1.0, 3.0));
  EXPECT_EQ(p[0].height, rng.uniform(1.2, 1.8));
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p[i].x, 0.0);
    EXPECT_LE(p[i].x, 4.0);
    EXPECT_GE(p[i].y, 1.0);
    EXPECT_LE(p[i].y, 3.0);
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE(std::hypot(p[i].x - p[j].x, p[i].y - p[j].y), 0.4) << i << "," << j;
  }
  const std::vector<Pole> again = expand(text);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p[i].x, again[i].x);
  EXPECT_NE(expand(R"({"generator": "random", "seed": 6, "count": 30, "area": [0, 1, 4, 3]})")[0].x, p[0].x);
}

TEST(Layout, RandomThatCannotFitIsAnError) {
  EXPECT_THROW(expand(R"({"generator": "random", "count": 50, "area": [0, 0, 1, 1], "min_gap": 0.5})"),
               InputError);
}

TEST(Layout, Competition21HasTheStatedMeasures) {
  const std::vector<Pole> p = competition21Layout();
  ASSERT_EQ(p.size(), 21u);
  double nearest_min = 1e9, nearest_max = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p[i].height, 1.2 - 1e-12);
    EXPECT_LE(p[i].height, 2.5 + 1e-12);
    EXPECT_NEAR(p[i].radius, 0.15, 1e-12);  // 0.30 m plates
    double nearest = 1e9;
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i) nearest = std::min(nearest, std::hypot(p[i].x - p[j].x, p[i].y - p[j].y));
    nearest_min = std::min(nearest_min, nearest);
    nearest_max = std::max(nearest_max, nearest);
  }
  EXPECT_NEAR(nearest_min, 0.39, 0.01);
  EXPECT_NEAR(nearest_max, 1.80, 0.01);
  // Seven rows of pairs 0.6 m wide, the left pole (2k) at −x, rising along +y.
  for (int k = 0; k < 7; ++k) {
    const Pole &left = p[static_cast<std::size_t>(2 * k)], &right = p[static_cast<std::size_t>(2 * k + 1)];
    EXPECT_NEAR(right.x - left.x, 0.6, 1e-9) << k;
    EXPECT_NEAR(right.y, left.y, 1e-9) << k;
    if (k > 0) {
      EXPECT_GT(left.y, p[static_cast<std::size_t>(2 * k - 2)].y) << k;
      EXPECT_GE(left.height, p[static_cast<std::size_t>(2 * k - 2)].height) << k;
    }
  }
  EXPECT_NEAR(p[0].height, 1.2, 1e-12);
  EXPECT_NEAR(p[13].height, 2.2, 1e-12);
  EXPECT_NEAR(p[2].y - p[0].y, 0.5, 1e-9);
}

TEST(Layout, Competition21GeneratorRotatesAboutItsOrigin) {
  const std::vector<Pole> base = competition21Layout();
  const std::vector<Pole> p =
      expand(R"({"generator": "competition21", "origin": [1, 2], "heading_deg": 90})");
  ASSERT_EQ(p.size(), base.size());
  for (std::size_t i = 0; i < p.size(); ++i) {  // 90° counter-clockwise: (x, y) -> (−y, x)
    EXPECT_NEAR(p[i].x, 1.0 - base[i].y, 1e-9) << i;
    EXPECT_NEAR(p[i].y, 2.0 + base[i].x, 1e-9) << i;
    EXPECT_EQ(p[i].height, base[i].height);
  }
}

TEST(Layout, BadEntriesNameTheirField) {
  try {
    expand(R"({"generator": "grid", "rows": 400, "columns": 400})");
    FAIL() << "160000 poles accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/poles/0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(expand(R"({"generator": "spiral"})"), InputError);
  EXPECT_THROW(expand(R"({"generator": "line", "count": 3, "colour": "red"})"), InputError);
  EXPECT_THROW(expand(R"({"generator": "grid", "spacing": [0.5, 0]})"), InputError);
  EXPECT_THROW(expand(R"({"x": 0, "y": 0})"), InputError);
}

// Moved from scene_test.cpp.

TEST(Layout, GridIsRowMajor) {
  std::vector<Pole> poles;
  expandPoleEntry(
      nlohmann::json::parse(R"({"generator": "grid", "rows": 2, "columns": 3, "spacing": [0.5, 0.7],
                                            "origin": [1, 2], "height": 1.3})"),
      "g.json", "/poles/0", poles);
  ASSERT_EQ(poles.size(), 6u);
  EXPECT_DOUBLE_EQ(poles[4].x, 1.5);
  EXPECT_DOUBLE_EQ(poles[4].y, 2.7);
  EXPECT_DOUBLE_EQ(poles[4].height, 1.3);
}

TEST(Layout, LineRampsHeight) {
  std::vector<Pole> poles;
  expandPoleEntry(nlohmann::json::parse(R"({"generator": "line", "from": [0, 0], "to": [0, 3], "count": 4,
                                            "height": [1.0, 2.5]})"),
                  "l.json", "/poles/0", poles);
  ASSERT_EQ(poles.size(), 4u);
  EXPECT_DOUBLE_EQ(poles[1].y, 1.0);
  EXPECT_DOUBLE_EQ(poles[1].height, 1.5);
  EXPECT_DOUBLE_EQ(poles[3].height, 2.5);
}

TEST(Layout, ArcPlacesPolesOnTheCircle) {
  std::vector<Pole> poles;
  expandPoleEntry(nlohmann::json::parse(R"({"generator": "arc", "center": [1, 1], "arc_radius": 2,
                                            "start_deg": 0, "end_deg": 180, "count": 3})"),
                  "a.json", "/poles/0", poles);
  ASSERT_EQ(poles.size(), 3u);
  EXPECT_NEAR(poles[1].x, 1.0, 1e-12);
  EXPECT_NEAR(poles[1].y, 3.0, 1e-12);
  EXPECT_NEAR(poles[2].x, -1.0, 1e-12);
}

TEST(Layout, RandomFieldIsSeededAndKeepsItsGap) {
  const auto entry = nlohmann::json::parse(R"({"generator": "random", "seed": 42, "count": 60,
                                               "area": [0, 0, 6, 6], "min_gap": 0.5, "height": [1.2, 2.0]})");
  std::vector<Pole> a, b, c;
  expandPoleEntry(entry, "r.json", "/poles/0", a);
  expandPoleEntry(entry, "r.json", "/poles/0", b);
  auto other = entry;
  other["seed"] = 43;
  expandPoleEntry(other, "r.json", "/poles/0", c);
  ASSERT_EQ(a.size(), 60u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_GE(a[i].height, 1.2);
    EXPECT_LE(a[i].height, 2.0);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE(std::hypot(a[i].x - a[j].x, a[i].y - a[j].y), 0.5);
  }
  EXPECT_NE(a[0].x, c[0].x);
}

TEST(Layout, RandomFieldThatCannotFitSaysSo) {
  std::vector<Pole> poles;
  try {
    expandPoleEntry(nlohmann::json::parse(R"({"generator": "random", "count": 100, "area": [0, 0, 1, 1],
                                              "min_gap": 0.5})"),
                    "r.json", "/poles/0", poles);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "/poles/0/count");
  }
}

TEST(Layout, Competition21MatchesTheStandard) {
  const std::vector<Pole> poles = competition21Layout();
  ASSERT_EQ(poles.size(), 21u);
  double lowest = 1e9, highest = 0, min_gap = 1e9, max_gap = 0;
  for (std::size_t i = 0; i < poles.size(); ++i) {
    lowest = std::min(lowest, poles[i].height);
    highest = std::max(highest, poles[i].height);
    EXPECT_EQ(poles[i].radius, 0.15);  // 0.30 m plates
    double nearest = 1e9;
    for (std::size_t j = 0; j < poles.size(); ++j)
      if (i != j) nearest = std::min(nearest, std::hypot(poles[i].x - poles[j].x, poles[i].y - poles[j].y));
    min_gap = std::min(min_gap, nearest);
    max_gap = std::max(max_gap, nearest);
  }
  EXPECT_DOUBLE_EQ(lowest, 1.2);
  EXPECT_DOUBLE_EQ(highest, 2.5);
  EXPECT_GE(min_gap, 0.38);
  EXPECT_LE(max_gap, 1.8 + 1e-9);
  EXPECT_GE(max_gap, 1.7);
}

}  // namespace
}  // namespace liondance
