// A made-up green (採青) added to any motion, independent of the animator's
// routine: for the renderer's and the glTF export's tests and the offscreen
// benchmark. The rod stands beside a pole; the bunch hangs on it for the
// first third of the frames, is pulled off and shrinks to nothing over the
// second, and from the last third on `leaves` leaves fly out of where it was
// eaten and land on the floor around it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "liondance/animator/motion.h"

namespace liondance::test {

/// Where the fixture's pieces are, for tests that look for them.
struct GreenFixture {
  glm::dvec3 hang{0.0};   ///< the bunch's centre while on the rod
  glm::dvec3 eaten{0.0};  ///< where it is eaten, and the leaves fly from
  glm::dvec3 spray{0.0};  ///< the centre of the leaves' ring on the floor
  double spray_radius = 0.0;
  std::size_t bite = 0, spit = 0;  ///< first frame off the rod, first frame of the spray
};

/// Adds the green to `motion` (every frame; times as they are): the rod from
/// the floor 0.6 m to the +x side of (pole_x, pole_y) up to `hang_z` + 0.4 m,
/// the bunch hanging at (pole_x, pole_y, hang_z); the leaves land on the
/// floor within `spray_radius` of `spray` (x, y), spread evenly over the disc.
inline GreenFixture addGreen(Motion& motion, double pole_x, double pole_y, double hang_z, std::size_t leaves,
                             glm::dvec2 spray, double spray_radius = 0.5) {
  GreenFixture g;
  g.hang = {pole_x, pole_y, hang_z};
  g.eaten = g.hang - glm::dvec3(0.0, 0.0, 0.4);
  g.spray = {spray, 0.0};
  g.spray_radius = spray_radius;
  GreenRod rod;
  rod.base = {pole_x + 0.6, pole_y, 0.0};
  rod.tip = {pole_x + 0.6, pole_y, hang_z + 0.4};
  rod.hang = g.hang;
  motion.green_rod = rod;
  const std::size_t n = motion.frames.size();
  g.bite = n / 3;
  g.spit = 2 * n / 3;
  const double spit_time = n > 0 ? motion.frames[std::min(g.spit, n - 1)].time : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    MotionFrame& f = motion.frames[i];
    f.green.reset();
    f.leaves.clear();
    if (i < g.bite) {
      GreenPose pose;
      pose.position = g.hang;
      pose.rotation = glm::angleAxis(0.05 * static_cast<double>(i), glm::dvec3(0.0, 0.0, 1.0));
      f.green = pose;
    } else if (i < g.spit) {
      const double t =
          static_cast<double>(i - g.bite) / static_cast<double>(std::max<std::size_t>(1, g.spit - g.bite));
      GreenPose pose;
      pose.position = glm::mix(g.hang, g.eaten, std::min(1.0, 3.0 * t));
      pose.rotation = glm::angleAxis(0.3 * t, glm::dvec3(1.0, 0.0, 0.0));
      pose.scale = 1.0 - t;
      pose.on_rod = false;
      f.green = pose;
    } else {
      // Each leaf flies for 0.5 s on a parabola from where the green was
      // eaten to its place on the ring, tumbling, and lies flat once landed.
      const double t = std::clamp((f.time - spit_time) / 0.5, 0.0, 1.0);
      for (std::size_t k = 0; k < leaves; ++k) {
        const double a = 2.399963 * static_cast<double>(k);  // the golden angle: an even spread
        const double r =
            spray_radius * std::sqrt((static_cast<double>(k) + 0.5) / static_cast<double>(leaves));
        const glm::dvec3 land(spray.x + r * std::cos(a), spray.y + r * std::sin(a), 0.0);
        LeafPose leaf;
        leaf.position = glm::mix(g.eaten, land, t) + glm::dvec3(0.0, 0.0, 1.2 * t * (1.0 - t));
        leaf.rotation = glm::angleAxis(a, glm::dvec3(0.0, 0.0, 1.0)) *
                        glm::angleAxis(6.0 * (1.0 - t), glm::normalize(glm::dvec3(1.0, 0.3, 0.0)));
        f.leaves.push_back(leaf);
      }
    }
  }
  return g;
}

}  // namespace liondance::test
