#pragma once
// Exact distances between points, segments and triangles, and an upward ray
// test (Ericson, Real-Time Collision Detection, 5.1 and 5.3.6): what the
// animator's cloth check and the tests that measure the cloth's clearance
// share, so both measure with one geometry.

#include <glm/vec3.hpp>

namespace liondance {

/// The point of triangle abc closest to p (Ericson 5.1.5).
glm::dvec3 closestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c);
/// Distance between segments p1q1 and p2q2 (Ericson 5.1.9); degenerate
/// segments are points.
double segmentSegmentDistance(const glm::dvec3& p1, const glm::dvec3& q1, const glm::dvec3& p2,
                              const glm::dvec3& q2);
/// Distance from segment pq to triangle abc: 0 when it passes through.
double segmentTriangleDistance(const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& a,
                               const glm::dvec3& b, const glm::dvec3& c);
/// Distance from point x to segment ab.
double pointSegmentDistance(const glm::dvec3& x, const glm::dvec3& a, const glm::dvec3& b);
/// Whether the ray from o straight up (+z) hits triangle abc beyond o
/// (Möller–Trumbore); a ray in the triangle's plane does not.
bool upwardRayHits(const glm::dvec3& o, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

}  // namespace liondance
