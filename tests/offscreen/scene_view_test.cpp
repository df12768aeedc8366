// What a frame shows, without GL: the camera presets keep the lion in frame
// over the default scene's whole motion, the culling test, and the far
// poles' level of detail.

#include "liondance/offscreen/scene_view.h"

#include <gtest/gtest.h>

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

TEST(LevelOfDetail, FarPolesGetTheCoarseMesh) {
  Scene scene = test::tinyScene();
  scene.poles.resize(1);
  scene.poles[0].x = 0.0;
  scene.poles[0].y = 0.0;
  RenderSettings s = parseRenderSettings(scene);
  s.width = 640;
  s.height = 360;
  SceneModels models;
  models.ground = 0;
  models.pole = 1;
  models.pole_coarse = 2;
  Camera camera;
  camera.target = {0.0, 0.0, scene.poles[0].height};
  camera.eye = camera.target + glm::dvec3(0.0, -5.0, 2.0);
  EXPECT_EQ(buildFrame(scene, s, models, nullptr, camera).items[1].model, models.pole);
  camera.eye = camera.target + glm::dvec3(0.0, -150.0, 40.0);
  EXPECT_EQ(buildFrame(scene, s, models, nullptr, camera).items[1].model, models.pole_coarse);
  models.pole_coarse = -1;  // a scene's own pole mesh: no level of detail
  EXPECT_EQ(buildFrame(scene, s, models, nullptr, camera).items[1].model, models.pole);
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
