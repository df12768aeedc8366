// The GL code path on each CPU back end: known things land on known pixels
// with the colours the lighting model gives, depth matches geometry, MSAA
// resolves.

#include "frame_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "frame_image.h"
#include "liondance/base/input_error.h"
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

Rendered renderTiny(Backend backend, int samples, const Scene& scene = test::tinyScene(),
                    ColorOutputs outputs = {}) {
  ContextRequest request;
  request.backend = backend;
  std::unique_ptr<GlContext> context = createContext(request);
  RenderSettings settings = parseRenderSettings(scene);
  Rendered r;
  {
    FrameRenderer renderer(*context, settings.width, settings.height, samples, outputs);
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

TEST_P(RendererOnBackend, DisplayOutputIsThePngOfTheLinearOne) {
  // Both outputs of one frame: the display one (tone mapped per sample, 8
  // bits of its square root) and the PNG's tone map of the linear one agree
  // to a code inside surfaces (sqrt quantisation, then the nearest sRGB
  // code) and differ only at edges (averaged before or after the tone map).
  const FramePixels both = renderTiny(GetParam(), 4, test::tinyScene(), ColorOutputs{true, true}).pixels;
  const FramePixels display_only =
      renderTiny(GetParam(), 4, test::tinyScene(), ColorOutputs{true, false}).pixels;
  ASSERT_EQ(both.display.size(), both.rgba.size());
  EXPECT_TRUE(display_only.rgba.empty());
  EXPECT_EQ(display_only.display, both.display) << "the display output depends on the other one";
  const auto& srgb = displayToSrgb8();
  int within_one = 0, far = 0;
  const int channels = static_cast<int>(both.rgba.size() / 4 * 3);
  for (std::size_t i = 0; i < both.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const int shown = srgb[both.display[i]];
    const int png = toneMappedSrgb8(halfToFloat(both.rgba[i]), both.exposure);
    if (std::abs(shown - png) <= 1) ++within_one;
    if (std::abs(shown - png) > 24) ++far;
  }
  EXPECT_GT(within_one, channels * 95 / 100);
  EXPECT_LT(far, channels / 100) << "more than edges differ";
}

TEST(DisplayCodes, MapToTheNearestSrgbCodeOfTheirSquare) {
  const auto& srgb = displayToSrgb8();
  EXPECT_EQ(srgb[0], 0);
  EXPECT_EQ(srgb[255], 255);
  for (int code = 1; code < 256; ++code) {
    EXPECT_GE(srgb[code], srgb[code - 1]) << code;
    const float root = static_cast<float>(code) / 255.0f;
    EXPECT_EQ(srgb[code], linearToSrgb8(root * root)) << code;
  }
  // Any tone-mapped value y stored as round(255 sqrt(y)) comes back within
  // one sRGB code of y's own.
  for (int i = 0; i <= 10000; ++i) {
    const float y = static_cast<float>(i) / 10000.0f;
    const int code = static_cast<int>(std::lround(255.0 * std::sqrt(y)));
    EXPECT_LE(std::abs(static_cast<int>(srgb[code]) - static_cast<int>(linearToSrgb8(y))), 1) << y;
  }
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
  FrameRenderer renderer(*context, settings.width, settings.height, 1);
  const SceneModels models = loadSceneModels(renderer, settings.assets);
  const Camera camera = cameraTrack(settings, nullptr)[0];
  FramePixels without, with;
  FrameTimings t_without, t_with;
  const FrameScene plain = buildFrame(scene, settings, models, nullptr, camera);
  renderer.render(plain, false, without, &t_without);
  // The pole goes straight into the drawn list (a pole in the scene would
  // also stretch the ground, and with it the shadow map's fit).
  FrameScene view = plain;
  DrawItem far = view.items.back();
  far.transform = glm::translate(glm::mat4(1.0f), glm::vec3(camera.eye.x, camera.eye.y - 30.0, 0.0)) *
                  glm::scale(glm::mat4(1.0f), glm::vec3(0.4f, 0.4f, 1.5f));
  far.model = models.pole;
  view.items.push_back(far);
  renderer.render(view, false, with, &t_with);
  EXPECT_EQ(view.items.size(), plain.items.size() + 1);
  EXPECT_GT(t_with.triangles, 0u);
  EXPECT_EQ(t_with.triangles, t_without.triangles);
  EXPECT_EQ(with.rgba, without.rgba);
}

/// The tiny scene with `light` merged into its light section.
Scene tinyWithLight(const nlohmann::json& light) {
  Scene scene = test::tinyScene();
  scene.render["light"].update(light);
  return scene;
}

TEST_P(RendererOnBackend, ShadowsFallBehindThePole) {
  // Sun at 45 degrees from -x: pole A (1.5 m, plate radius 0.4, post 0.16)
  // throws its plate's shadow along +x over x in [1.1, 1.9], |y| < 0.4 (its
  // post's over |y| < 0.16); the floor at (1.5, -0.2) lies in the plate's
  // shadow and in view, the floor at (-1.5, -2) is open. At 160x90 pole A is
  // an impostor: the shadow comes from its sun-facing twin. Open: fill 0.2 + sun
  // 0.707; shadowed: the fill only, 0.22 of it. Measured on llvmpipe: 0.2205
  // of it in every channel (the floor is uniformly shadowed there, no
  // leaks); asserted below 0.4 of it, and equal to the fill-only colour.
  const nlohmann::json sun = {{"direction", {-1.0, 0.0, 1.0}}};
  const Rendered on = renderTiny(GetParam(), 4, tinyWithLight(sun));
  const glm::vec3 base(on.ground.parts[0].base_color);
  const glm::vec3 open = linearAt(on, project(on, {-1.5, -2.0, 0.0}));
  const glm::vec3 under = linearAt(on, project(on, {1.5, -0.2, 0.0}));
  expectColour(open, base * (0.2f + 0.70711f), "open floor");
  for (int c = 0; c < 3; ++c) EXPECT_LT(under[c], 0.4f * open[c]) << "channel " << c;
  expectColour(under, base * 0.2f, "shadowed floor (fill only)");
  // Without shadows the same floor is lit like the open floor.
  nlohmann::json plain = sun;
  plain["shadows"] = false;
  const Rendered off = renderTiny(GetParam(), 4, tinyWithLight(plain));
  expectColour(linearAt(off, project(off, {1.5, -0.2, 0.0})), open, "floor with shadows off");
}

TEST_P(RendererOnBackend, NoShadowAcneOnALitPlane) {
  // An oblique sun (45 degrees to the floor's normal and to the plate's): a
  // flat open floor patch of 11x5 pixels and the plate's centre must be
  // uniformly lit. Self-shadowing (acne) would darken some pixels by up to
  // the sun's share (~80 %). Asserted: every pixel within 1 % of the
  // unshadowed Lambert value; measured on llvmpipe: at most 0.08 % off it
  // (the half float's rounding).
  const Rendered r = renderTiny(GetParam(), 4, tinyWithLight({{"direction", {-0.5, -0.5, 0.7071}}}));
  const glm::ivec2 centre = project(r, {-1.5, -2.0, 0.0});
  const glm::vec3 base(r.ground.parts[0].base_color);
  const glm::vec3 lambert = base * (0.2f + 0.7071f);
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -5; dx <= 5; ++dx) {
      const glm::vec3 c = linearAt(r, centre + glm::ivec2(dx, dy));
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(c[k], lambert[k], 0.01f * lambert[k]) << "floor pixel " << dx << "," << dy;
    }
  const glm::vec3 plate = linearAt(r, project(r, {0.0, 0.0, 1.5}));
  expectColour(plate, glm::vec3(r.pole.parts.back().base_color) * (0.2f + 0.7071f), "plate in the sun");
}

TEST_P(RendererOnBackend, SkyGradientFromHorizonToZenith) {
  // Looking up: the sky above the horizon blends towards the zenith colour
  // by the square root of the ray's elevation; depth there stays 1.
  Scene scene = test::tinyScene();
  scene.render["camera"] = {{"mode", "fixed"}, {"eye", {0, -6, 1}}, {"target", {0, 0, 4}}, {"fov_deg", 40}};
  scene.render["light"]["zenith"] = {0.0, 0.0, 1.0};
  const Rendered r = renderTiny(GetParam(), 1, scene);
  const double aspect = static_cast<double>(r.pixels.width) / r.pixels.height;
  const glm::dmat4 inverse =
      glm::inverse(projectionMatrix(r.view.camera, aspect) * viewMatrix(r.view.camera));
  for (int y : {60, 89}) {
    const glm::dvec2 ndc(2.0 * 80.5 / 160 - 1.0, 2.0 * (y + 0.5) / 90 - 1.0);
    const glm::dvec4 a = inverse * glm::dvec4(ndc, -1.0, 1.0), b = inverse * glm::dvec4(ndc, 1.0, 1.0);
    const double e = glm::normalize(glm::dvec3(b) / b.w - glm::dvec3(a) / a.w).z;
    const float t = static_cast<float>(std::sqrt(std::max(e, 0.0)));
    expectColour(linearAt(r, {80, y}), glm::mix(glm::vec3(0.2f, 0.4f, 0.8f), glm::vec3(0.0f, 0.0f, 1.0f), t),
                 "sky");
    EXPECT_EQ(r.pixels.depth[static_cast<std::size_t>(y) * 160 + 80], 1.0f);
  }
}

/// A 2x2 quad at z = 0 wound counter-clockwise seen from +z (its normals'
/// side), white, `double_sided` as given.
Model quadFacingUp(bool double_sided) {
  MeshPart part;
  part.name = "quad";
  part.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  part.normals.assign(4, glm::vec3(0, 0, 1));
  part.indices = {0, 1, 2, 0, 2, 3};
  part.double_sided = double_sided;
  return Model{{part}};
}

/// The centre pixel's linear colour of `model` placed by `transform`, seen
/// from `eye` (on the z axis) at 32x32, lit by a white fill alone, with a
/// black sky: black where nothing is drawn.
glm::vec3 centreOf(Backend backend, const Model& model, const glm::mat4& transform, double eye) {
  ContextRequest request;
  request.backend = backend;
  std::unique_ptr<GlContext> context = createContext(request);
  FramePixels pixels;
  FrameRenderer renderer(*context, 32, 32, 4);
  FrameScene scene;
  scene.camera.eye = {0.0, 0.0, eye};
  scene.camera.target = {0.0, 0.0, 0.0};
  scene.lighting.color = glm::vec3(0.0f);
  scene.lighting.ambient = scene.lighting.ground = glm::vec3(1.0f);
  scene.lighting.background = scene.lighting.zenith = glm::vec3(0.0f);
  scene.lighting.shadows = false;
  scene.items.push_back({renderer.addModel(model), transform, glm::vec4(1.0f)});
  renderer.render(scene, false, pixels);
  const std::size_t i = 4 * (16 * 32 + 16);
  return {halfToFloat(pixels.rgba[i]), halfToFloat(pixels.rgba[i + 1]), halfToFloat(pixels.rgba[i + 2])};
}

// A part that is not double-sided draws its front faces only (glTF's
// default), so a closed mesh does not shade its hidden back half; a
// double-sided one shows from behind too; a mirroring transform (negative
// determinant) turns the winding round, and its front faces still draw.
TEST_P(RendererOnBackend, OneSidedPartsCullTheirBackFaces) {
  const glm::mat4 none(1.0f);
  EXPECT_GT(centreOf(GetParam(), quadFacingUp(false), none, 3.0).g, 0.9f) << "front, one-sided";
  EXPECT_LT(centreOf(GetParam(), quadFacingUp(false), none, -3.0).g, 0.01f) << "back, one-sided";
  EXPECT_GT(centreOf(GetParam(), quadFacingUp(true), none, -3.0).g, 0.9f) << "back, double-sided";
  const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
  EXPECT_GT(centreOf(GetParam(), quadFacingUp(false), mirror, 3.0).g, 0.9f) << "front, mirrored";
  EXPECT_LT(centreOf(GetParam(), quadFacingUp(false), mirror, -3.0).g, 0.01f) << "back, mirrored";
}

INSTANTIATE_TEST_SUITE_P(Offscreen, RendererOnBackend, ::testing::ValuesIn(test::cpuBackends()),
                         test::backendName);

}  // namespace
}  // namespace liondance
