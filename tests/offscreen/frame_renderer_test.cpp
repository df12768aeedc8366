// The GL code path on each CPU back end: known things land on known pixels
// with the colours the lighting model gives, depth matches geometry, MSAA
// resolves.

#include "liondance/offscreen/frame_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "liondance/base/input_error.h"
#include "liondance/offscreen/frame_image.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/offscreen/scene_view.h"
#include "test_support.h"

namespace liondance {
namespace {

struct Rendered {
  FramePixels pixels;
  FrameScene view;
  Model pole, ground;
};

Rendered renderTiny(Backend backend, int samples) {
  ContextRequest request;
  request.backend = backend;
  std::unique_ptr<GlContext> context = createContext(request);
  const Scene scene = test::tinyScene();
  RenderSettings settings = parseRenderSettings(scene);
  Rendered r;
  {
    FrameRenderer renderer(*context, settings.width, settings.height, samples);
    const SceneModels models = loadSceneModels(renderer, settings.assets);
    r.view = buildFrame(scene, settings, models, nullptr, cameraTrack(settings, nullptr)[0]);
    renderer.render(r.view, true, r.pixels);
  }
  r.pole = loadModel(settings.assets.pole);
  r.ground = loadModel(settings.assets.ground);
  return r;
}

/// The pixel (column, row from the bottom, as GL stores it) where `p` projects.
glm::ivec2 project(const Rendered& r, const glm::dvec3& p) {
  const double aspect = static_cast<double>(r.pixels.width) / r.pixels.height;
  const glm::dvec4 clip =
      projectionMatrix(r.view.camera, aspect) * viewMatrix(r.view.camera) * glm::dvec4(p, 1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {static_cast<int>(std::floor((ndc.x + 1.0) * 0.5 * r.pixels.width)),
          static_cast<int>(std::floor((ndc.y + 1.0) * 0.5 * r.pixels.height))};
}

glm::vec3 linearAt(const Rendered& r, glm::ivec2 px) {
  const std::size_t i = 4 * (static_cast<std::size_t>(px.y) * static_cast<std::size_t>(r.pixels.width) +
                             static_cast<std::size_t>(px.x));
  return {halfToFloat(r.pixels.rgba[i]), halfToFloat(r.pixels.rgba[i + 1]),
          halfToFloat(r.pixels.rgba[i + 2])};
}

/// What the shader gives a surface facing +z under the tiny scene's light
/// (sun straight down, colour 1; ambient 0.2 scaled by 0.6 + 0.4 n.z).
glm::vec3 litFacingUp(const glm::vec4& base) { return glm::vec3(base) * (0.2f * 1.0f + 1.0f); }

void expectColour(glm::vec3 actual, glm::vec3 expected, const char* what) {
  // Half floats keep 11 significant bits: 0.1 % plus a little slack.
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(actual[c], expected[c], 2e-3f + 2e-3f * expected[c]) << what << " channel " << c;
}

class RendererOnBackend : public ::testing::TestWithParam<Backend> {};

TEST_P(RendererOnBackend, RejectsMoreSamplesThanTheContextHas) {
  ContextRequest request;
  request.backend = GetParam();
  std::unique_ptr<GlContext> context = createContext(request);
  EXPECT_THROW(FrameRenderer(*context, 160, 90, 64), InputError);
  EXPECT_THROW(FrameRenderer(*context, 160, 90, 0), InputError);
  EXPECT_THROW(FrameRenderer(*context, 1 << 20, 90, 1), InputError);
}

TEST_P(RendererOnBackend, SkyGroundAndPlateWhereTheyProject) {
  const Rendered r = renderTiny(GetParam(), 4);
  ASSERT_EQ(r.pixels.width, 160);
  ASSERT_EQ(r.pixels.height, 90);
  // Sky: the top row looks over the end of the ground.
  expectColour(linearAt(r, {80, 89}), {0.2f, 0.4f, 0.8f}, "sky");
  // Ground in front of the poles.
  const glm::ivec2 ground = project(r, {-1.5, -2.0, 0.0});
  ASSERT_TRUE(ground.x > 0 && ground.x < 160 && ground.y > 0 && ground.y < 90);
  expectColour(linearAt(r, ground), litFacingUp(r.ground.parts[0].base_color), "ground");
  // Pole A's plate: its top centre at (0, 0, 1.5).
  const glm::ivec2 plate = project(r, {0.0, 0.0, 1.5});
  expectColour(linearAt(r, plate), litFacingUp(r.pole.parts.back().base_color), "plate");
  // Pole B (1 m) is lower than A (1.5 m): just above B's plate is no pole.
  const glm::ivec2 above_b = project(r, {2.0, 1.0, 1.25});
  const glm::vec3 c = linearAt(r, above_b);
  EXPECT_GT(c.b, c.r) << "expected sky or ground above pole B, found pole colour";
}

/// Analytic distance from the eye to the plane z = `height` along the ray
/// through window point `window` (pixels, GL rows from the bottom).
double distanceToPlane(const Rendered& r, glm::dvec2 window, double height) {
  const double aspect = static_cast<double>(r.pixels.width) / r.pixels.height;
  const glm::dmat4 inverse =
      glm::inverse(projectionMatrix(r.view.camera, aspect) * viewMatrix(r.view.camera));
  const glm::dvec4 far_point = inverse * glm::dvec4(2.0 * window.x / r.pixels.width - 1.0,
                                                    2.0 * window.y / r.pixels.height - 1.0, 1.0, 1.0);
  const glm::dvec3 eye = r.view.camera.eye;
  const glm::dvec3 direction = glm::normalize(glm::dvec3(far_point) / far_point.w - eye);
  return (height - eye.z) / direction.z;
}

TEST_P(RendererOnBackend, DepthIsTheDistanceToThePlate) {
  const Rendered r = renderTiny(GetParam(), 1);
  const glm::ivec2 px = project(r, {0.0, 0.0, 1.5});
  const std::vector<float> distance = cameraDistance(r.pixels);
  const float actual = distance[static_cast<std::size_t>(px.y) * 160 + static_cast<std::size_t>(px.x)];
  // One sample sits at the pixel's centre. 32-bit float depth at ~6 m with
  // near = 0.05: well under a millimetre.
  EXPECT_NEAR(actual, distanceToPlane(r, glm::dvec2(px) + 0.5, 1.5), 1e-3) << "pixel " << px.x << "," << px.y;
  EXPECT_TRUE(std::isinf(distance[89 * 160 + 80])) << "the sky has no surface";
}

TEST_P(RendererOnBackend, MultisampledDepthIsAtThePixelCentre) {
  // With MSAA the depth read back comes from a single-sample depth pass, so
  // it is the surface at the pixel's centre, as with one sample.
  const Rendered r = renderTiny(GetParam(), 4);
  const glm::ivec2 px = project(r, {0.0, 0.0, 1.5});
  const float actual =
      cameraDistance(r.pixels)[static_cast<std::size_t>(px.y) * 160 + static_cast<std::size_t>(px.x)];
  EXPECT_NEAR(actual, distanceToPlane(r, glm::dvec2(px) + 0.5, 1.5), 1e-3);
}

TEST_P(RendererOnBackend, MultisamplingSmoothsEdges) {
  const Rendered one = renderTiny(GetParam(), 1);
  const Rendered four = renderTiny(GetParam(), 4);
  // Resolved edge pixels blend the surfaces that share them; inside a
  // surface one sample and four agree.
  int differ = 0;
  for (std::size_t i = 0; i < one.pixels.rgba.size(); i += 4)
    if (std::abs(halfToFloat(one.pixels.rgba[i]) - halfToFloat(four.pixels.rgba[i])) > 0.01f) ++differ;
  EXPECT_GT(differ, 60) << "no edge was antialiased";
  EXPECT_LT(differ, 160 * 90 / 10) << "more than edges changed";
  const glm::ivec2 plate = project(one, {0.0, 0.0, 1.5});
  expectColour(linearAt(one, plate), linearAt(four, plate), "plate, 1 vs 4 samples");
}

TEST_P(RendererOnBackend, SameInputSamePixels) {
  const Rendered a = renderTiny(GetParam(), 4);
  const Rendered b = renderTiny(GetParam(), 4);
  EXPECT_EQ(a.pixels.rgba, b.pixels.rgba);
  EXPECT_EQ(a.pixels.depth, b.pixels.depth);
}

// A pole far behind the camera is culled: the frame draws the same
// triangles and pixels as without it.
TEST_P(RendererOnBackend, CullsPolesOutsideTheView) {
  ContextRequest request;
  request.backend = GetParam();
  std::unique_ptr<GlContext> context = createContext(request);
  const Scene scene = test::tinyScene();
  const RenderSettings settings = parseRenderSettings(scene);
  Scene behind = scene;
  Pole far = scene.poles[0];
  far.x = settings.camera.eye.x;
  far.y = settings.camera.eye.y - 30.0;
  behind.poles.push_back(far);
  FrameRenderer renderer(*context, settings.width, settings.height, 1);
  const SceneModels models = loadSceneModels(renderer, settings.assets);
  const Camera camera = cameraTrack(settings, nullptr)[0];
  FramePixels without, with;
  FrameTimings t_without, t_with;
  renderer.render(buildFrame(scene, settings, models, nullptr, camera), false, without, &t_without);
  const FrameScene view = buildFrame(behind, settings, models, nullptr, camera);
  renderer.render(view, false, with, &t_with);
  EXPECT_EQ(view.items.size(), 1 + behind.poles.size());
  EXPECT_GT(t_with.triangles, 0u);
  EXPECT_EQ(t_with.triangles, t_without.triangles);
  EXPECT_EQ(with.rgba, without.rgba);
}

INSTANTIATE_TEST_SUITE_P(Offscreen, RendererOnBackend, ::testing::ValuesIn(test::cpuBackends()),
                         test::backendName);

}  // namespace
}  // namespace liondance
