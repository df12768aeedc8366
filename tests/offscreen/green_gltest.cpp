// The green (採青) shows: a made-up motion (../green_fixture.h) over the tiny
// scene's pole A, the lion out of sight, rendered on OSMesa (llvmpipe) and
// looked at where the pieces project: the bunch's leaves and its red envelope
// at the hang point while it hangs and nothing there once eaten, the leaves
// of the spray on the floor after the spit and not before, the rod in every
// frame, and the bunch's shadow on the plate under it (the sun straight
// above). Writes the pictures under the test's scratch directory for a look.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "../green_fixture.h"
#include "frame_image.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/offscreen/scene_view.h"
#include "test_support.h"

namespace liondance {
namespace {

constexpr std::size_t kLeaves = 40;

struct GreenView {
  Scene scene = test::tinyScene();
  RenderSettings settings;
  Camera camera;
  std::unique_ptr<GlContext> context;
  std::unique_ptr<FrameRenderer> renderer;
  SceneModels models;
  Motion motion;
  test::GreenFixture green;

  GreenView() {
    settings = parseRenderSettings(scene);
    settings.width = 480;
    settings.height = 270;
    camera.eye = {0.3, -4.5, 3.0};
    camera.target = {0.3, -0.2, 1.2};
    camera.fov_deg = 50.0;
    ContextRequest request;
    request.backend = Backend::kOsmesa;
    context = createContext(request);
    renderer = std::make_unique<FrameRenderer>(*context, settings.width, settings.height, 4);
    models = loadSceneModels(*renderer, settings.assets, true);
    // 60 frames of a lion far behind the camera (culled), the green over pole A.
    for (int i = 0; i < 60; ++i) {
      MotionFrame frame;
      frame.time = i / 30.0;
      for (DancerPose* pose : {&frame.head, &frame.tail})
        for (glm::dvec3& joint : pose->joints) joint = {0.0, -30.0, 0.0};
      frame.lion_head.position = {0.0, -30.0, 1.0};
      motion.frames.push_back(frame);
    }
    green = test::addGreen(motion, 0.0, 0.0, 2.5, kLeaves, {0.8, -0.9}, 0.45);
  }

  FramePixels render(const MotionFrame& frame, const GreenRod* rod) {
    FramePixels pixels;
    renderer->render(buildFrame(scene, settings, models, &frame, camera, rod), false, pixels);
    return pixels;
  }
  FramePixels render(std::size_t f) { return render(motion.frames.at(f), &*motion.green_rod); }

  /// Where a world point lands: column, row from the bottom.
  glm::dvec2 project(const glm::dvec3& p) const {
    const double aspect = static_cast<double>(settings.width) / settings.height;
    const glm::dvec4 clip = projectionMatrix(camera, aspect) * viewMatrix(camera) * glm::dvec4(p, 1.0);
    return {(clip.x / clip.w + 1.0) * 0.5 * settings.width, (clip.y / clip.w + 1.0) * 0.5 * settings.height};
  }
  /// Pixels per metre at the distance of `p`.
  double metre(const glm::dvec3& p) const {
    return glm::length(project(p) - project(p + glm::dvec3(0.0, 0.0, 1.0)));
  }
};

glm::vec3 at(const FramePixels& f, int x, int y) {
  const std::size_t i =
      4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(f.width) + static_cast<std::size_t>(x));
  return {halfToFloat(f.rgba[i]), halfToFloat(f.rgba[i + 1]), halfToFloat(f.rgba[i + 2])};
}

// Leaves: green well above red and blue (the floor is brown, the sky blue,
// the poles red and gold, the rod tan). The envelope: red well above both.
bool leafGreen(const glm::vec3& c) { return c.g > 1.5f * c.r && c.g > 1.5f * c.b; }
bool envelopeRed(const glm::vec3& c) { return c.r > 4.0f * c.g && c.r > 4.0f * c.b && c.r > 0.05f; }

/// Pixels within `radius` px of `centre` that `is` accepts.
template <typename Is>
int count(const FramePixels& f, glm::dvec2 centre, double radius, Is is) {
  int n = 0;
  for (int y = std::max(0, static_cast<int>(centre.y - radius));
       y <= std::min(f.height - 1, static_cast<int>(centre.y + radius)); ++y)
    for (int x = std::max(0, static_cast<int>(centre.x - radius));
         x <= std::min(f.width - 1, static_cast<int>(centre.x + radius)); ++x)
      if (glm::length(glm::dvec2(x + 0.5, y + 0.5) - centre) <= radius && is(at(f, x, y))) ++n;
  return n;
}

TEST(Green, HangsWithItsEnvelopeUntilEatenThenIsGone) {
  GreenView view;
  const FramePixels hanging = view.render(0), chewed = view.render((view.green.bite + view.green.spit) / 2),
                    eaten = view.render(view.motion.frames.size() - 1);
  const auto dir = test::scratchDir();
  writePng(hanging, (dir / "hanging.png").string(), 1);
  writePng(chewed, (dir / "chewed.png").string(), 1);
  writePng(eaten, (dir / "eaten.png").string(), 1);
  const double m = view.metre(view.green.hang);
  const glm::dvec2 bunch = view.project(view.green.hang);
  const glm::dvec2 envelope = view.project(view.green.hang - glm::dvec3(0.0, 0.0, 0.15));
  // The bunch (about 0.2 m across) and the envelope (9 by 17 cm) below it.
  EXPECT_GT(count(hanging, bunch, 0.1 * m, leafGreen), static_cast<int>(0.01 * m * m)) << m << " px/m";
  EXPECT_GT(count(hanging, envelope, 0.05 * m, envelopeRed), static_cast<int>(0.002 * m * m));
  // Once eaten: neither there (the lion, which ate it, is far away).
  EXPECT_EQ(count(eaten, bunch, 0.15 * m, leafGreen), 0);
  EXPECT_EQ(count(eaten, envelope, 0.1 * m, envelopeRed), 0);
  // Bitten off, it has left the hang point for the mouth (0.4 m lower) and shrunk.
  EXPECT_EQ(count(chewed, bunch, 0.05 * m, leafGreen), 0);
  EXPECT_GT(count(chewed, view.project(view.green.eaten), 0.1 * m, leafGreen), 0);
}

TEST(Green, LeavesLieOnTheFloorAfterTheSpit) {
  GreenView view;
  const FramePixels before = view.render(view.green.spit - 1),
                    after = view.render(view.motion.frames.size() - 1);
  writePng(after, (test::scratchDir() / "spray.png").string(), 1);
  const double m = view.metre(view.green.spray);
  const glm::dvec2 spray = view.project(view.green.spray);
  const int none = count(before, spray, 0.5 * m, leafGreen), some = count(after, spray, 0.5 * m, leafGreen);
  EXPECT_EQ(none, 0);
  // 40 leaves of 9 x 5 cm (about 0.003 m² each, seen at a slant).
  EXPECT_GT(some, static_cast<int>(40 * 0.001 * m * m)) << m << " px/m";
  // Nothing green far from the spray and the bunch's path: the leaves are where they landed.
  const glm::dvec2 far = view.project(view.green.spray + glm::dvec3(-1.6, -0.6, 0.0));
  EXPECT_EQ(count(after, far, 0.3 * m, leafGreen), 0);
}

TEST(Green, RodStandsInEveryFrame) {
  GreenView view;
  const GreenRod& rod = *view.motion.green_rod;
  const glm::dvec3 middle = 0.5 * (rod.base + rod.tip) + glm::dvec3(0.0, 0.0, 0.2);
  for (std::size_t f : {std::size_t{0}, view.motion.frames.size() - 1}) {
    const FramePixels with = view.render(f), without = view.render(view.motion.frames[f], nullptr);
    const glm::dvec2 p = view.project(middle);
    const glm::vec3 a = at(with, static_cast<int>(p.x), static_cast<int>(p.y));
    const glm::vec3 b = at(without, static_cast<int>(p.x), static_cast<int>(p.y));
    EXPECT_GT(glm::length(a - b), 0.05f) << f;
    EXPECT_GT(a.r, a.b) << f;  // tan bamboo
  }
}

TEST(Green, CastsItsShadowOnThePlateUnderIt) {
  // The tiny scene's sun is straight above: the bunch's shadow falls on pole
  // A's plate, 1 m under it, at the plate's centre.
  GreenView view;
  MotionFrame bare = view.motion.frames[0];
  bare.green.reset();
  const FramePixels lit = view.render(bare, nullptr), shaded = view.render(0);
  const glm::dvec2 p = view.project({0.0, 0.0, 1.5});
  const auto brightness = [&](const FramePixels& f) {
    double sum = 0.0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const glm::vec3 c = at(f, static_cast<int>(p.x) + dx, static_cast<int>(p.y) + dy);
        sum += c.r + c.g + c.b;
      }
    return sum;
  };
  EXPECT_LT(brightness(shaded), 0.6 * brightness(lit));
  // It is the shadow, not the bunch drawn there: the plate's colour, darker.
  const glm::vec3 c = at(shaded, static_cast<int>(p.x), static_cast<int>(p.y));
  EXPECT_FALSE(leafGreen(c));
  EXPECT_GT(c.r, c.g);
}

}  // namespace
}  // namespace liondance
