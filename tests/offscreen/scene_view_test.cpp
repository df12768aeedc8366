// What a frame shows, without GL: the camera presets keep the lion in frame
// over the default scene's whole motion, the culling test, and the far
// poles' level of detail.

#include "liondance/offscreen/scene_view.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "liondance/animator/animator.h"
#include "liondance/base/input_error.h"
#include "liondance/offscreen/default_assets.h"
#include "liondance/planner/search.h"
#include "test_support.h"

namespace liondance {
namespace {

const Motion& defaultMotion() {
  static const Motion motion = [] {
    const Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/default.json");
    return animate(scene, planScene(scene), parseAnimationSettings(scene));
  }();
  return motion;
}

RenderSettings defaultSettings(CameraMode mode) {
  RenderSettings s = parseRenderSettings(loadScene(std::string(LIONDANCE_SCENES_DIR) + "/default.json"));
  s.camera.mode = mode;
  return s;
}

TEST(CameraValidity, UnknownPresetListsTheChoices) {
  try {
    parseName(kCameraModeNames, "crane", "", "--camera");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find(R"("fixed", "follow", "orbit", "side", "front", "top" (got "crane"))"),
        std::string::npos)
        << e.what();
  }
}

TEST(Camera, PresetsParseFromTheSceneFileAndTheCommandLine) {
  for (const char* name : {"side", "front", "top", "follow"}) {
    Scene scene = test::tinyScene();
    scene.render = {{"camera", {{"mode", name}, {"fill", 0.5}, {"smoothing", 1.0}}}};
    const RenderSettings s = parseRenderSettings(scene);
    EXPECT_STREQ(toString(s.camera.mode), name);
    EXPECT_DOUBLE_EQ(s.camera.fill, 0.5);
    EXPECT_DOUBLE_EQ(s.camera.smoothing, 1.0);
    RenderSettings fixed = parseRenderSettings(test::tinyScene());
    EXPECT_EQ(fixed.camera.mode, CameraMode::kFixed);  // the scene file's default
    RenderOverrides o;
    o.camera = parseName(kCameraModeNames, name, "", "--camera");
    applyRenderOverrides(o, fixed);
    EXPECT_STREQ(toString(fixed.camera.mode), name);
  }
}

// Every lion point of every frame, projected with the frame's camera, lies
// inside the image, and the lion is at least a quarter of the image high.
TEST(Camera, FramingPresetsKeepTheWholeLionInEveryFrame) {
  const Motion& motion = defaultMotion();
  ASSERT_GT(motion.frames.size(), 100u);
  for (CameraMode mode : {CameraMode::kFollow, CameraMode::kSide, CameraMode::kFront, CameraMode::kTop}) {
    const RenderSettings s = defaultSettings(mode);
    const std::vector<Camera> track = cameraTrack(s, &motion);
    ASSERT_EQ(track.size(), motion.frames.size());
    const double aspect = static_cast<double>(s.width) / s.height;
    for (std::size_t i = 0; i < track.size(); ++i) {
      const glm::dmat4 vp = projectionMatrix(track[i], aspect) * viewMatrix(track[i]);
      double lo = 1e300, hi = -1e300;
      for (const glm::dvec3& p : lionPoints(motion.frames[i])) {
        const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
        ASSERT_GT(clip.w, 0.0) << toString(mode) << " frame " << i;
        const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
        ASSERT_LT(std::abs(ndc.x), 1.0) << toString(mode) << " frame " << i;
        ASSERT_LT(std::abs(ndc.y), 1.0) << toString(mode) << " frame " << i;
        lo = std::min(lo, ndc.y);
        hi = std::max(hi, ndc.y);
      }
      if (mode == CameraMode::kFollow) {
        EXPECT_GE((hi - lo) / 2.0, 0.25) << "frame " << i;
      }
      // Smooth: no cut between frames.
      if (i > 0) {
        EXPECT_LT(glm::length(track[i].eye - track[i - 1].eye), 0.2) << toString(mode) << " " << i;
      }
    }
  }
}

TEST(Camera, SideLooksAcrossTheTravelAndTopFromAbove) {
  const Motion& motion = defaultMotion();
  const glm::dvec3 travel = lionPoints(motion.frames.back())[0] - lionPoints(motion.frames.front())[0];
  const Camera side = cameraTrack(defaultSettings(CameraMode::kSide), &motion)[100];
  const Camera top = cameraTrack(defaultSettings(CameraMode::kTop), &motion)[100];
  // The travel is measured on the pelvis here, on the bounding box's centre by the camera.
  const glm::dvec3 look = glm::normalize(side.target - side.eye);
  EXPECT_LT(std::abs(glm::dot(glm::normalize(glm::dvec3(travel.x, travel.y, 0.0)), look)), 0.2);
  EXPECT_GT(glm::normalize(top.eye - top.target).z, 0.999);
}

TEST(Culling, SphereOutsideTheFrustum) {
  Camera camera;  // at (0, -8, 4) looking at the origin
  const glm::dmat4 vp = projectionMatrix(camera, 16.0 / 9.0) * viewMatrix(camera);
  EXPECT_FALSE(sphereOutsideFrustum(vp, {0.0, 0.0, 0.0}, 0.5));
  EXPECT_TRUE(sphereOutsideFrustum(vp, {0.0, -20.0, 4.0}, 1.0));  // behind the eye
  EXPECT_TRUE(sphereOutsideFrustum(vp, {50.0, 0.0, 0.0}, 1.0));   // far to the right
  EXPECT_FALSE(sphereOutsideFrustum(vp, {0.0, -8.0, 4.0}, 1.0));  // around the eye
}

/// The items of `view` drawn with one of `models`.
std::vector<DrawItem> itemsOf(const FrameScene& view, std::initializer_list<int> models) {
  std::vector<DrawItem> out;
  for (const DrawItem& item : view.items)
    if (std::find(models.begin(), models.end(), item.model) != models.end()) out.push_back(item);
  return out;
}

TEST(LevelOfDetail, FarPolesGetImpostorsThatFaceTheCamera) {
  Scene scene = test::tinyScene();
  scene.poles.resize(1);
  scene.poles[0].x = 0.0;
  scene.poles[0].y = 0.0;
  scene.poles[0].radius = 0.15;
  RenderSettings s = parseRenderSettings(scene);
  s.width = 640;
  s.height = 360;
  s.light.direction = {-0.4, -0.6, 0.7};
  SceneModels models;
  models.ground = 0;
  models.pole = 1;
  models.pole_coarse = 2;
  models.pole_far = 3;
  Camera camera;
  camera.target = {0.0, 0.0, scene.poles[0].height};
  // 360 px high, 45 degrees: a 0.15 m plate is 65 px wide over the distance in metres.
  auto poles = [&](const glm::dvec3& offset) {
    camera.eye = camera.target + offset;
    return itemsOf(buildFrame(scene, s, models, nullptr, camera), {1, 2, 3});
  };
  std::vector<DrawItem> near = poles({0.0, -4.0, 1.0});  // ~16 px
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].model, models.pole);
  EXPECT_TRUE(near[0].casts_shadow && near[0].drawn);

  std::vector<DrawItem> middle = poles({-8.0, -8.0, 3.0});  // ~5.5 px
  ASSERT_EQ(middle.size(), 2u);
  EXPECT_EQ(middle[0].model, models.pole_coarse);
  EXPECT_TRUE(middle[0].drawn);
  EXPECT_FALSE(middle[0].casts_shadow);
  // Its face (local -y) turned towards the eye, seen from above.
  const glm::dvec3 face = -glm::normalize(glm::dvec3(glm::dmat4(middle[0].transform)[1]));
  EXPECT_NEAR(glm::dot(face, glm::normalize(glm::dvec3(-1.0, -1.0, 0.0))), 1.0, 1e-6);
  // Its shadow: the bare impostor facing the sun, not drawn by the camera.
  EXPECT_EQ(middle[1].model, models.pole_far);
  EXPECT_FALSE(middle[1].drawn);
  EXPECT_TRUE(middle[1].casts_shadow);
  const glm::dvec3 sun = glm::normalize(glm::dvec3(s.light.direction.x, s.light.direction.y, 0.0));
  EXPECT_NEAR(glm::dot(-glm::normalize(glm::dvec3(glm::dmat4(middle[1].transform)[1])), sun), 1.0, 1e-6);

  std::vector<DrawItem> far = poles({0.0, -60.0, 10.0});  // ~1 px
  ASSERT_EQ(far.size(), 2u);
  EXPECT_EQ(far[0].model, models.pole_far);
  EXPECT_TRUE(far[0].drawn);

  models.pole_coarse = models.pole_far = -1;  // a scene's own pole mesh: no level of detail
  far = poles({0.0, -60.0, 10.0});
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].model, models.pole);
}

TEST(Floor, TilesCoverTheLayoutAndMarginExactly) {
  Scene scene = test::tinyScene();  // poles at (0, 0) r 0.4 and (2, 1) r 0.3
  RenderSettings s = parseRenderSettings(scene);
  s.ground_margin = 3.0;
  SceneModels models;
  models.ground = 0;
  models.pole = 1;
  models.ground_coarse = 2;
  Camera camera;
  camera.target = {1.0, 0.5, 0.0};
  camera.eye = {1.0, -3.0, 2.0};
  const std::vector<DrawItem> tiles = itemsOf(buildFrame(scene, s, models, nullptr, camera), {0, 2});
  // The layout spans x -0.4..2.3, y -0.4..1.3; plus 3 m: 8.7 x 7.7 m, in
  // tiles of about 2 m: 4 x 4.
  ASSERT_EQ(tiles.size(), 16u);
  glm::dvec2 lo(1e9), hi(-1e9);
  double area = 0.0;
  int near = 0;
  for (const DrawItem& t : tiles) {
    const glm::dmat4 m(t.transform);
    const glm::dvec2 c(m[3]), half(m[0][0], m[1][1]);
    lo = glm::min(lo, c - half);
    hi = glm::max(hi, c + half);
    area += 4.0 * half.x * half.y;
    EXPECT_FALSE(t.casts_shadow);  // the floor receives shadows, casts none
    if (t.model == models.ground) ++near;
  }
  EXPECT_NEAR(lo.x, -3.4, 1e-5);
  EXPECT_NEAR(lo.y, -3.4, 1e-5);
  EXPECT_NEAR(hi.x, 5.3, 1e-5);
  EXPECT_NEAR(hi.y, 4.3, 1e-5);
  EXPECT_NEAR(area, 8.7 * 7.7, 1e-3);  // no overlaps, no gaps
  // At 160x90 the seams fade within a few metres: near tiles keep them, far ones not.
  EXPECT_GT(near, 0);
  EXPECT_LT(near, 16);
}

// The jaw turns about its hinge and the eyelids about their eyes, in the
// head's frame; a head without moving parts is one item.
TEST(LionHead, MovingPartsTurnAboutTheirHinges) {
  const Scene scene = test::tinyScene();
  const RenderSettings s = parseRenderSettings(scene);
  MotionFrame frame = test::slidingLion().frames[0];
  frame.lion_head.jaw = 1.0;
  frame.lion_head.eyelids = 0.5;
  SceneModels models;
  models.bone = 0;
  models.lion_body = 1;
  models.lion_head = 2;
  auto itemsOf = [&](int model) {
    std::vector<DrawItem> out;
    for (const DrawItem& item : buildFrame(scene, s, models, &frame, cameraTrack(s, nullptr)[0]).items)
      if (item.model == model) out.push_back(item);
    return out;
  };
  EXPECT_EQ(itemsOf(2).size(), 1u);
  EXPECT_TRUE(itemsOf(3).empty());
  models.lion_jaw = 3;
  models.lion_eyelid_left = 4;
  models.lion_eyelid_right = 5;
  const glm::mat4 head = itemsOf(2).at(0).transform;
  const glm::mat4 jaw = itemsOf(3).at(0).transform;
  const glm::mat4 lid = itemsOf(4).at(0).transform;
  auto at = [](const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); };
  // The hinge stays; the jaw's front goes down by 35°.
  EXPECT_LT(glm::length(at(jaw, kLionJawHinge) - at(head, kLionJawHinge)), 1e-5f);
  const glm::vec3 front = kLionJawHinge + glm::vec3(0.0f, 0.3f, 0.0f);
  const glm::vec3 moved = at(jaw, front) - at(jaw, kLionJawHinge);
  EXPECT_NEAR(moved.z, -0.3f * std::sin(glm::radians(kLionJawOpenDeg)), 1e-4f);
  EXPECT_LT(glm::length(at(lid, kLionEyeLeft) - at(head, kLionEyeLeft)), 1e-5f);
  const glm::vec3 top = at(lid, kLionEyeLeft + glm::vec3(0.0f, 0.0f, 0.1f)) - at(lid, kLionEyeLeft);
  EXPECT_GT(top.y, 0.09f);  // half shut: the lid's top has come forward
  EXPECT_EQ(itemsOf(5).size(), 1u);
}

}  // namespace
}  // namespace liondance
