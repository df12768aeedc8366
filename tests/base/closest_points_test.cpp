// closest_points.h against distances worked out by hand.

#include "liondance/base/closest_points.h"

#include <cmath>

#include <gtest/gtest.h>

namespace liondance {
namespace {

const glm::dvec3 kA(0, 0, 0), kB(1, 0, 0), kC(0, 1, 0);  // a right triangle in z = 0

TEST(ClosestPoints, PointOverTheTriangleDropsOntoIt) {
  const glm::dvec3 p = closestOnTriangle({0.25, 0.25, 2.0}, kA, kB, kC);
  EXPECT_DOUBLE_EQ(p.x, 0.25);
  EXPECT_DOUBLE_EQ(p.y, 0.25);
  EXPECT_DOUBLE_EQ(p.z, 0.0);
}

TEST(ClosestPoints, PointBeyondAnEdgeOrAVertexLandsOnIt) {
  const glm::dvec3 edge = closestOnTriangle({1.0, 1.0, 0.0}, kA, kB, kC);  // nearest the hypotenuse
  EXPECT_NEAR(edge.x, 0.5, 1e-15);
  EXPECT_NEAR(edge.y, 0.5, 1e-15);
  const glm::dvec3 vertex = closestOnTriangle({-1.0, -2.0, 0.5}, kA, kB, kC);
  EXPECT_EQ(vertex, kA);
}

TEST(ClosestPoints, SegmentsCrossingSkewOrParallel) {
  EXPECT_DOUBLE_EQ(segmentSegmentDistance({-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}), 0.0);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance({-1, 0, 0}, {1, 0, 0}, {0, -1, 3}, {0, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(segmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {1, 2, 0}), 2.0);  // parallel
  EXPECT_DOUBLE_EQ(segmentSegmentDistance({0, 0, 0}, {1, 0, 0}, {4, 4, 0}, {4, 4, 0}), 5.0);  // to a point
  EXPECT_DOUBLE_EQ(segmentSegmentDistance({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0}), 5.0);  // two points
}

TEST(ClosestPoints, SegmentThroughTheTriangleIsAtZero) {
  EXPECT_DOUBLE_EQ(segmentTriangleDistance({0.2, 0.2, -1}, {0.2, 0.2, 1}, kA, kB, kC), 0.0);
  // Above it, not reaching down: the nearer end's height.
  EXPECT_DOUBLE_EQ(segmentTriangleDistance({0.2, 0.2, 0.5}, {0.2, 0.2, 1}, kA, kB, kC), 0.5);
  // Passing the plane outside the triangle: the distance to its nearest edge.
  EXPECT_NEAR(segmentTriangleDistance({2, -1, -1}, {2, -1, 1}, kA, kB, kC), std::sqrt(2.0), 1e-12);
}

TEST(ClosestPoints, PointToSegmentClampsToTheEnds) {
  EXPECT_DOUBLE_EQ(pointSegmentDistance({0.5, 2, 0}, kA, kB), 2.0);
  EXPECT_DOUBLE_EQ(pointSegmentDistance({4, 4, 0}, kA, kB), 5.0);
  EXPECT_DOUBLE_EQ(pointSegmentDistance({3, 4, 0}, kA, kA), 5.0);
}

TEST(ClosestPoints, UpwardRayHitsOnlyWhatIsAboveAndUnder) {
  const glm::dvec3 a(0, 0, 1), b(1, 0, 1), c(0, 1, 1);
  EXPECT_TRUE(upwardRayHits({0.2, 0.2, 0}, a, b, c));
  EXPECT_FALSE(upwardRayHits({0.2, 0.2, 2}, a, b, c));                          // the triangle is below
  EXPECT_FALSE(upwardRayHits({0.8, 0.8, 0}, a, b, c));                          // beside it
  EXPECT_FALSE(upwardRayHits({0.2, 0.2, 0}, {0, 0, 0}, {1, 0, 1}, {1, 0, 0}));  // a vertical triangle
}

}  // namespace
}  // namespace liondance
