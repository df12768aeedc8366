// The frame's CPU steps, without GL (render_passes.h): which items the camera
// may see (cullToFrustum), and the sun's map fitted to them (fitSunShadow):
// the casters, the items drawn with and without the lookups, the map's matrix.

#include "render_passes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace liondance {
namespace {

/// A unit sphere model (bounds: centre 0, radius 1) placed at `at`.
DrawItem itemAt(const glm::vec3& at) {
  DrawItem item;
  item.transform = glm::translate(glm::mat4(1.0f), at);
  return item;
}

/// The default camera ((0, -8, 4) looking at the origin), the sun straight
/// above, shadows on.
FrameScene sceneOf(const std::vector<DrawItem>& items) {
  FrameScene scene;
  scene.items = items;
  scene.lighting.direction = glm::vec3(0.0f, 0.0f, 1.0f);
  scene.lighting.shadows = true;
  scene.lighting.shadow_map_size = 256;
  return scene;
}

const std::vector<glm::vec4> kUnitBounds = {glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)};

glm::dmat4 viewProjection(const FrameScene& scene) {
  return projectionMatrix(scene.camera, 16.0 / 9.0) * viewMatrix(scene.camera);
}

bool contains(const std::vector<std::size_t>& list, std::size_t i) {
  return std::find(list.begin(), list.end(), i) != list.end();
}

TEST(CullToFrustum, KeepsWhatTheCameraMaySeeAndSizesEveryItem) {
  DrawItem hidden = itemAt({0.0f, 0.0f, 0.0f});
  hidden.drawn = false;  // a shadow twin: never seen
  DrawItem scaled = itemAt({1.0f, 0.0f, 0.0f});
  scaled.transform = glm::scale(scaled.transform, glm::vec3(2.0f));
  const FrameScene scene =
      sceneOf({itemAt({0.0f, 0.0f, 0.0f}), itemAt({0.0f, -20.0f, 0.0f}),  // behind the eye
               hidden, scaled, itemAt({400.0f, 0.0f, 0.0f})});            // far off to the side
  const Culled culled = cullToFrustum(scene, kUnitBounds, viewProjection(scene));
  ASSERT_EQ(culled.spheres.size(), scene.items.size());
  EXPECT_EQ(culled.seen, (std::vector<std::size_t>{0, 3}));
  EXPECT_NEAR(culled.spheres[3].x, 1.0, 1e-6);
  EXPECT_NEAR(culled.spheres[3].w, 2.0, 1e-3);  // scaled, a little over for safety
  EXPECT_GE(culled.spheres[3].w, 2.0);
}

TEST(FitSunShadow, WithoutShadowsEverySeenItemDrawsWithoutAMap) {
  FrameScene scene = sceneOf({itemAt({0.0f, 0.0f, 0.0f}), itemAt({1.0f, 1.0f, 0.0f})});
  scene.lighting.shadows = false;
  const Culled culled = cullToFrustum(scene, kUnitBounds, viewProjection(scene));
  const SunShadow sun = fitSunShadow(scene, culled);
  EXPECT_FALSE(sun.shadows);
  EXPECT_EQ(sun.mapped, culled.seen);
  EXPECT_TRUE(sun.unshadowed.empty());
  EXPECT_TRUE(sun.casters.empty());
  EXPECT_EQ(sun.fade, 1.0f);
}

TEST(FitSunShadow, CastersIncludeWhatIsOutOfViewAboveTheSeenAndNotTheNonCasters) {
  DrawItem above = itemAt({0.0f, 0.0f, 6.0f});  // between the seen item and the sun
  above.drawn = false;
  DrawItem floor = itemAt({0.5f, 0.0f, 0.0f});
  floor.casts_shadow = false;
  const FrameScene scene = sceneOf({itemAt({0.0f, 0.0f, 0.0f}), above, floor, itemAt({30.0f, 0.0f, 0.0f})});
  const Culled culled = cullToFrustum(scene, kUnitBounds, viewProjection(scene));
  ASSERT_TRUE(contains(culled.seen, 0));
  ASSERT_FALSE(contains(culled.seen, 3));  // out of view, and not over anything seen
  const SunShadow sun = fitSunShadow(scene, culled);
  ASSERT_TRUE(sun.shadows);
  EXPECT_TRUE(contains(sun.casters, 0));
  EXPECT_TRUE(contains(sun.casters, 1));
  EXPECT_FALSE(contains(sun.casters, 2));
  EXPECT_FALSE(contains(sun.casters, 3));
  EXPECT_EQ(sun.fade, 1.0f);  // everything seen is within the reach
  EXPECT_GT(sun.texel_world, 0.0f);
  // The seen items' centres land inside the map, in texture coordinates.
  for (std::size_t i : sun.mapped) {
    const glm::vec4 p = sun.shadow_matrix * glm::vec4(glm::vec3(culled.spheres[i]), 1.0f);
    EXPECT_GT(p.x, 0.0f);
    EXPECT_LT(p.x, 1.0f);
    EXPECT_GT(p.y, 0.0f);
    EXPECT_LT(p.y, 1.0f);
    EXPECT_GT(p.z, 0.0f);
    EXPECT_LT(p.z, 1.0f);
  }
  // The caster above is nearer the sun: a smaller depth in the map.
  const glm::vec4 seen = sun.shadow_matrix * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  const glm::vec4 caster = sun.shadow_matrix * glm::vec4(0.0f, 0.0f, 6.0f, 1.0f);
  EXPECT_LT(caster.z, seen.z);
}

TEST(FitSunShadow, PastTheReachTheMapFadesAndWhatLiesBesideItDrawsWithoutLookups) {
  // The camera looks at the origin from ~8.9 m: the reach is ~36 m. A line
  // of items along the view, the farthest beyond the reach.
  std::vector<DrawItem> items;
  for (int k = 0; k <= 12; ++k) items.push_back(itemAt({0.0f, 5.0f * static_cast<float>(k), 0.0f}));
  const FrameScene scene = sceneOf(items);
  const Culled culled = cullToFrustum(scene, kUnitBounds, viewProjection(scene));
  ASSERT_TRUE(contains(culled.seen, 12));  // 60 m away, seen, past the reach
  const SunShadow sun = fitSunShadow(scene, culled);
  ASSERT_TRUE(sun.shadows);
  EXPECT_LT(sun.fade, 1.0f);
  EXPECT_TRUE(contains(sun.unshadowed, 12));
  EXPECT_TRUE(contains(sun.mapped, 0));
  EXPECT_EQ(sun.mapped.size() + sun.unshadowed.size(), culled.seen.size());
}

}  // namespace
}  // namespace liondance
