// What a frame shows, without GL: the follow camera keeps the lion in frame
// over every frame of every shipped scene (and the side, front and top
// presets over the demo's), the culling test, and the far poles' level of
// detail.

#include "liondance/offscreen/scene_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "../green_fixture.h"
#include "../shipped_scenes.h"
#include "default_assets.h"
#include "frame_renderer.h"
#include "liondance/animator/animator.h"
#include "liondance/base/input_error.h"
#include "liondance/offscreen/model.h"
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

// Every shipped scene with a path, planned and animated once (as the program does).
struct Shipped {
  std::string file;
  Scene scene;
  Motion motion;
};

const std::vector<Shipped>& shippedScenes() {
  static const std::vector<Shipped> all = [] {
    const std::vector<std::string> files = test::shippedSceneFiles(LIONDANCE_SCENES_DIR);
    std::vector<Shipped> out;
    for (const std::string& file : files) {
      Shipped s;
      s.file = file;
      s.scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/" + file);
      const Plan plan = planScene(s.scene);
      if (plan.status != SearchStatus::kFound) continue;
      s.motion = animate(s.scene, plan, parseAnimationSettings(s.scene));
      out.push_back(std::move(s));
    }
    return out;
  }();
  return all;
}

// What must be in the picture: not only the points the camera frames (the
// joints, the head's origin, the cloth's centre line) but the lion's extent
// around them: the corners of the head mesh's bounding box where the head
// is, a cube of 0.35 m half-side around each cloth point (the tube is at most
// 0.30 m thick about its centre line today) and of 0.10 m around each joint
// (limbs, shoes).
std::vector<glm::dvec3> lionExtent(const MotionFrame& frame, const Model& head) {
  std::vector<glm::dvec3> out;
  auto cube = [&](const glm::dvec3& c, double h) {
    for (int k = 0; k < 8; ++k)
      out.push_back(c + h * glm::dvec3(k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0));
  };
  for (const DancerPose* d : {&frame.head, &frame.tail})
    for (const glm::dvec3& j : d->joints) cube(j, 0.10);
  for (const glm::dvec3& b : frame.body) cube(b, 0.35);
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const MeshPart& part : head.parts)
    for (const glm::vec3& p : part.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
    out.push_back(frame.lion_head.position + frame.lion_head.rotation * corner);
  }
  return out;
}

// The lion's extent projected with `mode`'s camera in every frame of `motion`
// lies inside the image; with `min_half_height`, the framed points span at
// least that fraction of the image's height; the eye never jumps.
void expectLionInEveryFrame(const Scene& scene, const Motion& motion, CameraMode mode, double min_half_height,
                            const std::string& what) {
  RenderSettings s = parseRenderSettings(scene);
  s.camera.mode = mode;
  const Model head = loadModel(s.assets.lion_head);
  const std::vector<Camera> track = cameraTrack(s, &motion);
  ASSERT_EQ(track.size(), motion.frames.size()) << what;
  const double aspect = static_cast<double>(s.width) / s.height;
  int failures = 0;
  double widest = 0.0, smallest = 1e300;
  for (std::size_t i = 0; i < track.size() && failures < 5; ++i) {
    const glm::dmat4 vp = projectionMatrix(track[i], aspect) * viewMatrix(track[i]);
    auto ndc = [&](const glm::dvec3& p) {
      const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
      return clip.w > 0.0 ? glm::dvec3(clip) / clip.w : glm::dvec3(1e9);
    };
    double worst = 0.0;
    for (const glm::dvec3& p : lionExtent(motion.frames[i], head)) {
      const glm::dvec3 q = ndc(p);
      worst = std::max({worst, std::abs(q.x), std::abs(q.y)});
    }
    double lo = 1e300, hi = -1e300;
    for (const glm::dvec3& p : lionPoints(motion.frames[i])) {
      lo = std::min(lo, ndc(p).y);
      hi = std::max(hi, ndc(p).y);
    }
    EXPECT_LT(worst, 1.0) << what << " frame " << i << ": the lion reaches past the image's edge";
    EXPECT_GE((hi - lo) / 2.0, min_half_height) << what << " frame " << i << ": the lion is too small";
    // Smooth: no cut between frames.
    if (i > 0) {
      EXPECT_LT(glm::length(track[i].eye - track[i - 1].eye), 0.2) << what << " frame " << i;
    }
    if (worst >= 1.0 || (hi - lo) / 2.0 < min_half_height) ++failures;
    widest = std::max(widest, worst);
    smallest = std::min(smallest, (hi - lo) / 2.0);
  }
  std::printf(
      "%s: %zu frames, the lion reaches %.2f of the way to the edge at most, spans %.2f of the height at "
      "least\n",
      what.c_str(), track.size(), widest, smallest);
}

TEST(Camera, FollowKeepsTheWholeLionInEveryFrameOfEveryShippedScene) {
  ASSERT_GE(shippedScenes().size(), 5u);
  for (const Shipped& s : shippedScenes()) {
    ASSERT_GT(s.motion.frames.size(), 30u) << s.file;
    // At least a quarter of the image's height: half of NDC's [-1, 1] span is 0.25.
    expectLionInEveryFrame(s.scene, s.motion, CameraMode::kFollow, 0.25, s.file + " follow");
  }
}

TEST(Camera, FramingPresetsKeepTheWholeLionInEveryFrame) {
  const Motion& motion = defaultMotion();
  ASSERT_GT(motion.frames.size(), 100u);
  const Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/default.json");
  for (CameraMode mode : {CameraMode::kSide, CameraMode::kFront, CameraMode::kTop})
    expectLionInEveryFrame(scene, motion, mode, 0.0, std::string("default.json ") + toString(mode));
}

// The check sees a lion that leaves the picture: the fixed camera looking
// away from the lion, and a follow camera pulled in too close.
TEST(Camera, TheFramingCheckFailsOnALionOutOfFrame) {
  const Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/default.json");
  RenderSettings s = parseRenderSettings(scene);
  s.camera.fill = 1.0;
  s.camera.fov_deg = 20.0;
  const Model head = loadModel(s.assets.lion_head);
  const Motion& motion = defaultMotion();
  const std::vector<Camera> track = cameraTrack(s, &motion);
  Camera close = track[100];
  close.eye = close.target + 0.3 * (close.eye - close.target);
  const glm::dmat4 vp = projectionMatrix(close, static_cast<double>(s.width) / s.height) * viewMatrix(close);
  double worst = 0.0;
  for (const glm::dvec3& p : lionExtent(motion.frames[100], head)) {
    const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
    worst = std::max(worst, clip.w > 0.0 ? std::max(std::abs(clip.x), std::abs(clip.y)) / clip.w : 1e9);
  }
  EXPECT_GT(worst, 1.0);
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
  models.pole_mid = 4;
  models.pole_twin = 5;
  Camera camera;
  camera.target = {0.0, 0.0, scene.poles[0].height};
  // 360 px high, 45 degrees: a 0.15 m plate is 65 px wide over the distance in metres.
  auto poles = [&](const glm::dvec3& offset) {
    camera.eye = camera.target + offset;
    return itemsOf(buildFrame(scene, s, models, nullptr, camera), {1, 2, 3, 4, 5});
  };
  std::vector<DrawItem> near = poles({0.0, -4.0, 1.0});  // ~16 px
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].model, models.pole);
  EXPECT_TRUE(near[0].casts_shadow && near[0].drawn);

  std::vector<DrawItem> coarse = poles({-4.0, -4.0, 2.0});  // ~10.8 px
  ASSERT_EQ(coarse.size(), 2u);
  EXPECT_EQ(coarse[0].model, models.pole_coarse);
  EXPECT_EQ(coarse[1].model, models.pole_twin);

  std::vector<DrawItem> middle = poles({-8.0, -8.0, 3.0});  // ~5.5 px
  ASSERT_EQ(middle.size(), 2u);
  EXPECT_EQ(middle[0].model, models.pole_mid);
  EXPECT_TRUE(middle[0].drawn);
  EXPECT_FALSE(middle[0].casts_shadow);
  // Its face (local -y) turned towards the eye, seen from above.
  const glm::dvec3 face = -glm::normalize(glm::dvec3(glm::dmat4(middle[0].transform)[1]));
  EXPECT_NEAR(glm::dot(face, glm::normalize(glm::dvec3(-1.0, -1.0, 0.0))), 1.0, 1e-6);
  // Its shadow: the bare twin facing the sun, not drawn by the camera.
  EXPECT_EQ(middle[1].model, models.pole_twin);
  EXPECT_FALSE(middle[1].drawn);
  EXPECT_TRUE(middle[1].casts_shadow);
  const glm::dvec3 sun = glm::normalize(glm::dvec3(s.light.direction.x, s.light.direction.y, 0.0));
  EXPECT_NEAR(glm::dot(-glm::normalize(glm::dvec3(glm::dmat4(middle[1].transform)[1])), sun), 1.0, 1e-6);

  std::vector<DrawItem> far = poles({0.0, -60.0, 10.0});  // ~1 px
  ASSERT_EQ(far.size(), 2u);
  EXPECT_EQ(far[0].model, models.pole_far);
  EXPECT_TRUE(far[0].drawn);
  EXPECT_EQ(far[1].model, models.pole_far);  // the far poles' twin is their own impostor
  EXPECT_TRUE(far[1].casts_shadow);

  models.pole_coarse = models.pole_far = models.pole_mid = models.pole_twin =
      -1;  // a scene's own pole mesh: no level of detail
  far = poles({0.0, -60.0, 10.0});
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].model, models.pole);
}

/// Model indices for the floor tests: the ground, a pole, the seamless tile.
SceneModels floorModels() {
  SceneModels models;
  models.ground = 0;
  models.pole = 1;
  models.ground_coarse = 2;
  return models;
}

/// A camera 3.5 m in front of the tiny scene's layout, looking at its middle.
Camera floorCamera() {
  Camera camera;
  camera.target = {1.0, 0.5, 0.0};
  camera.eye = {1.0, -3.0, 2.0};
  return camera;
}

TEST(Floor, TilesCoverTheLayoutAndMarginExactly) {
  Scene scene = test::tinyScene();  // poles at (0, 0) r 0.4 and (2, 1) r 0.3
  RenderSettings s = parseRenderSettings(scene);
  s.ground_margin = 3.0;
  const SceneModels models = floorModels();
  const Camera camera = floorCamera();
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

// floorTiles (what the glTF export lays) is the floor buildFrame draws, tile
// for tile, whichever level of detail each tile gets.
TEST(Floor, FloorTilesAreTheTilesDrawn) {
  const Scene scene = test::tinyScene();
  for (double margin : {3.0, 0.2, 11.0}) {
    RenderSettings s = parseRenderSettings(scene);
    s.ground_margin = margin;
    const SceneModels models = floorModels();
    const Camera camera = floorCamera();
    const std::vector<DrawItem> drawn = itemsOf(buildFrame(scene, s, models, nullptr, camera), {0, 2});
    const std::vector<glm::dmat4> tiles = floorTiles(scene, s);
    ASSERT_EQ(tiles.size(), drawn.size());
    ASSERT_FALSE(tiles.empty());
    for (std::size_t i = 0; i < tiles.size(); ++i)
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(tiles[i][c][r], drawn[i].transform[c][r], 1e-6) << i;
  }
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

// The green's items (buildFrame): the stand in every frame, the cord while
// the bunch hangs, the bunch until eaten (not at scale 0), the leaves once
// spat; none for a frame without a green, and a frame's items are then the
// same as before the green's models were loaded.
TEST(Green, ItemsFollowTheGreensLife) {
  const Scene scene = test::tinyScene();
  const RenderSettings s = parseRenderSettings(scene);
  Motion motion = test::slidingLion();
  const MotionFrame plain = motion.frames[0];
  while (motion.frames.size() < 30) motion.frames.push_back(motion.frames.back());
  const test::GreenFixture green = test::addGreen(motion, 0.0, 0.0, 2.5, 12, {1.0, -1.0});
  SceneModels models;
  models.bone = 0;
  models.lion_body = 1;
  models.lion_head = 2;
  const Camera camera = cameraTrack(s, nullptr)[0];
  const FrameScene before = buildFrame(scene, s, models, &plain, camera);
  models.green_rod = 10;
  models.green_ring = 11;
  models.green_cord = 12;
  models.green_bunch = 13;
  models.green_leaf = 14;
  const FrameScene after = buildFrame(scene, s, models, &plain, camera);
  ASSERT_EQ(before.items.size(), after.items.size());
  for (std::size_t i = 0; i < before.items.size(); ++i) {
    EXPECT_EQ(before.items[i].model, after.items[i].model);
    EXPECT_EQ(before.items[i].transform, after.items[i].transform);
  }
  const GreenRod& rod = *motion.green_rod;
  auto countOf = [&](std::size_t f, int model, const GreenRod* r) {
    std::size_t n = 0;
    for (const DrawItem& item : buildFrame(scene, s, models, &motion.frames[f], camera, r).items)
      if (item.model == model) {
        ++n;
        EXPECT_TRUE(item.casts_shadow && item.drawn);
      }
    return n;
  };
  // The rod is 2.9 m long: rings every 0.4 m up to 2.4 m (none within 0.2 m
  // of the tip), and the arm across to above the hang point.
  for (std::size_t f : {std::size_t{0}, green.bite, green.spit, motion.frames.size() - 1}) {
    EXPECT_EQ(countOf(f, 10, &rod), 2u) << f;  // the rod and its arm
    EXPECT_EQ(countOf(f, 11, &rod), 6u) << f;
    EXPECT_EQ(countOf(f, 10, nullptr), 0u) << f;
  }
  EXPECT_EQ(countOf(0, 12, &rod), 1u);
  EXPECT_EQ(countOf(green.bite, 12, &rod), 0u);
  EXPECT_EQ(countOf(0, 13, &rod), 1u);
  EXPECT_EQ(countOf(green.spit - 1, 13, &rod), 1u);
  EXPECT_EQ(countOf(green.spit, 13, &rod), 0u);
  EXPECT_EQ(countOf(green.spit - 1, 14, &rod), 0u);
  EXPECT_EQ(countOf(green.spit, 14, &rod), 12u);
  // At scale 0 the bunch is not drawn, though the frame has it.
  motion.frames[0].green->scale = 0.0;
  EXPECT_EQ(countOf(0, 13, &rod), 0u);
  // The cord runs from above the hang point down to where the bunch is tied.
  motion.frames[0].green->scale = 1.0;
  const Trs cord = greenCord(rod, &*motion.frames[0].green, greenLook());
  const glm::dmat4 m = cord.matrix();
  EXPECT_LT(glm::length(glm::dvec3(m * glm::dvec4(0, 0, 0, 1)) - glm::dvec3(0.0, 0.0, rod.tip.z)), 1e-9);
  EXPECT_LT(glm::length(glm::dvec3(m * glm::dvec4(0, 0, 1, 1)) -
                        (green.hang + glm::dvec3(0.0, 0.0, greenLook().bunch_top))),
            1e-9);
}

// The green's meshes: every part has triangles and normals, closed ones wind
// outwards; the bunch is about 0.2 m across with its envelope below, a leaf
// 9 cm long, and the cord is tied inside the bunch's top.
TEST(Green, MeshesHaveTheirSizes) {
  const GreenLook& look = greenLook();
  for (const Model* model : {&look.rod, &look.ring, &look.cord, &look.bunch, &look.leaf})
    for (const MeshPart& part : model->parts) {
      EXPECT_GT(part.triangleCount(), 0u) << part.name;
      EXPECT_EQ(part.normals.size(), part.positions.size()) << part.name;
      for (std::size_t i = 0; i < part.positions.size(); ++i) {
        ASSERT_TRUE(std::isfinite(part.positions[i].x) && std::isfinite(part.positions[i].y) &&
                    std::isfinite(part.positions[i].z))
            << part.name << " vertex " << i;
        ASSERT_NEAR(glm::length(part.normals[i]), 1.0f, 1e-4f) << part.name << " vertex " << i;
      }
    }
  auto box = [](const Model& model, const std::string& prefix) {
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const MeshPart& part : model.parts)
      if (part.name.rfind(prefix, 0) == 0)
        for (const glm::vec3& p : part.positions) {
          lo = glm::min(lo, p);
          hi = glm::max(hi, p);
        }
    return std::make_pair(lo, hi);
  };
  const auto [leaves_lo, leaves_hi] = box(look.bunch, "green.leaves");
  EXPECT_NEAR(leaves_hi.x - leaves_lo.x, 0.22, 0.04);
  // The cord is tied into the heart, inside the outer leaves' crown.
  EXPECT_GT(leaves_hi.z, look.bunch_top);
  EXPECT_GT(box(look.bunch, "green.heart").second.z, look.bunch_top);
  const auto [envelope_lo, envelope_hi] = box(look.bunch, "green.envelope");
  EXPECT_LT(envelope_lo.z, leaves_lo.z - 0.1f);
  const auto [leaf_lo, leaf_hi] = box(look.leaf, "green.leaf");
  EXPECT_NEAR(leaf_hi.x - leaf_lo.x, 0.09, 1e-6);
  EXPECT_GE(leaf_lo.z, 0.0f);
  std::size_t triangles = 0;
  for (const MeshPart& part : look.bunch.parts) triangles += part.triangleCount();
  // Drawn every frame it hangs and 40 times over for the spray: llvmpipe pays
  // per triangle (offscreen/README.md, "The green": the cost measured).
  EXPECT_EQ(triangles, 270u);
  EXPECT_EQ(look.leaf.parts.at(0).triangleCount(), 4u);
}

}  // namespace
}  // namespace liondance
