// The default lion head articulates: seen close up from the front, opening
// the jaw changes pixels around the mouth and nowhere far from it, shutting
// the eyelids changes pixels around the eyes and nowhere else. Writes the
// pictures under the test's scratch directory for a look.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "default_assets.h"
#include "frame_image.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/offscreen/scene_view.h"
#include "test_support.h"

namespace liondance {
namespace {

const glm::dvec3 kHeadAt{0.0, 0.0, 2.0};

struct CloseUp {
  RenderSettings settings;
  Camera camera;
  std::unique_ptr<GlContext> context;
  std::unique_ptr<FrameRenderer> renderer;
  SceneModels models;

  CloseUp() {
    Scene scene = test::tinyScene();
    scene.poles.clear();
    settings = parseRenderSettings(scene);
    settings.width = 160;
    settings.height = 120;
    settings.light.direction = glm::normalize(glm::dvec3(0.3, 0.8, 0.6));
    camera.eye = kHeadAt + glm::dvec3(0.25, 1.4, 0.25);
    camera.target = kHeadAt;
    camera.fov_deg = 35.0;
    ContextRequest request;
    request.backend = Backend::kEgl;
    context = createContext(request);
    renderer = std::make_unique<FrameRenderer>(*context, settings.width, settings.height, 4);
    models = loadSceneModels(*renderer, settings.assets);
  }

  /// The head alone (the dancers' bones are all of zero length) with `jaw` and `eyelids`.
  FramePixels render(double jaw, double eyelids) {
    MotionFrame frame;
    for (DancerPose* pose : {&frame.head, &frame.tail})
      for (glm::dvec3& joint : pose->joints) joint = {0.0, -3.0, 0.0};
    frame.lion_head.position = kHeadAt;
    frame.lion_head.jaw = jaw;
    frame.lion_head.eyelids = eyelids;
    FramePixels pixels;
    renderer->render(buildFrame(test::tinyScene(), settings, models, &frame, camera), false, pixels);
    return pixels;
  }

  /// Where a point of the head's frame lands: column, row from the bottom.
  glm::dvec2 project(const glm::vec3& local) const {
    const double aspect = static_cast<double>(settings.width) / settings.height;
    const glm::dvec4 clip =
        projectionMatrix(camera, aspect) * viewMatrix(camera) * glm::dvec4(kHeadAt + glm::dvec3(local), 1.0);
    return {(clip.x / clip.w + 1.0) * 0.5 * settings.width, (clip.y / clip.w + 1.0) * 0.5 * settings.height};
  }
};

/// Pixels where any channel differs by more than 2 %.
std::vector<glm::dvec2> changed(const FramePixels& a, const FramePixels& b) {
  std::vector<glm::dvec2> out;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const std::size_t i =
          4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(a.width) + static_cast<std::size_t>(x));
      for (std::size_t c = 0; c < 3; ++c)
        if (std::abs(halfToFloat(a.rgba[i + c]) - halfToFloat(b.rgba[i + c])) > 0.02f) {
          out.push_back({x + 0.5, y + 0.5});
          break;
        }
    }
  return out;
}

double nearest(const glm::dvec2& p, const std::vector<glm::dvec2>& centres) {
  double d = 1e300;
  for (const glm::dvec2& c : centres) d = std::min(d, glm::length(p - c));
  return d;
}

TEST(LionHead, DefaultHeadHasItsMovingParts) {
  CloseUp view;
  EXPECT_GE(view.models.lion_head, 0);
  EXPECT_GE(view.models.lion_jaw, 0);
  EXPECT_GE(view.models.lion_eyelid_left, 0);
  EXPECT_GE(view.models.lion_eyelid_right, 0);
  std::size_t triangles = 0;
  for (int m : {view.models.lion_head, view.models.lion_jaw, view.models.lion_eyelid_left,
                view.models.lion_eyelid_right})
    triangles += view.renderer->triangleCount(m);
  EXPECT_LT(triangles, 6000u);
}

TEST(LionHead, JawOpensAroundTheMouthOnly) {
  CloseUp view;
  const FramePixels shut = view.render(0.0, 0.0), open = view.render(1.0, 0.0);
  const auto dir = test::scratchDir();
  writePng(shut, (dir / "jaw_shut.png").string(), 1);
  writePng(open, (dir / "jaw_open.png").string(), 1);
  const std::vector<glm::dvec2> moved = changed(shut, open);
  EXPECT_GT(moved.size(), 150u);
  // The jaw's front end (the beard's tips) swings furthest; nothing changes
  // far from the jaw's reach, such as at the eyes, mirror or horn.
  const double metre = glm::length(view.project({0.0f, 0.3f, 0.0f}) - view.project({0.0f, 0.3f, 1.0f}));
  const std::vector<glm::dvec2> jaw = {view.project({0.0f, 0.25f, -0.2f}), view.project({0.0f, 0.2f, -0.4f}),
                                       view.project({-0.15f, 0.2f, -0.3f}),
                                       view.project({0.15f, 0.2f, -0.3f})};
  for (const glm::dvec2& p : moved) ASSERT_LT(nearest(p, jaw), 0.2 * metre) << p.x << ", " << p.y;
  // And the mouth itself (below the muzzle, in front) did change.
  EXPECT_LT(nearest(view.project({0.0f, 0.3f, -0.2f}), moved), 0.03 * metre);
}

TEST(LionHead, EyelidsCoverTheEyesOnly) {
  CloseUp view;
  const FramePixels awake = view.render(0.0, 0.0), asleep = view.render(0.0, 1.0);
  const auto dir = test::scratchDir();
  writePng(asleep, (dir / "eyelids_shut.png").string(), 1);
  const std::vector<glm::dvec2> moved = changed(awake, asleep);
  EXPECT_GT(moved.size(), 60u);
  const double metre = glm::length(view.project({0.0f, 0.3f, 0.0f}) - view.project({0.0f, 0.3f, 1.0f}));
  const std::vector<glm::dvec2> eyes = {view.project(kLionEyeLeft), view.project(kLionEyeRight)};
  for (const glm::dvec2& p : moved) ASSERT_LT(nearest(p, eyes), 0.12 * metre) << p.x << ", " << p.y;
  // Both pupils are hidden: each eye's front changed.
  for (const glm::vec3& eye : {kLionEyeLeft, kLionEyeRight})
    EXPECT_LT(nearest(view.project(eye + glm::vec3(0.0f, 0.07f, 0.0f)), moved), 0.02 * metre);
}

}  // namespace
}  // namespace liondance
