// Base-colour textures on the GL path, each CPU back end: texels decoded from
// sRGB to linear light, multiplied with baseColorFactor and the tint, with
// glTF's UV orientation (0, 0 at the image's top left).

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "frame_image.h"
#include "frame_renderer.h"
#include "test_support.h"

namespace liondance {
namespace {

float srgbToLinear(std::uint8_t v) {
  const float c = static_cast<float>(v) / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

/// A 2x2 quad facing +z, textured with 2x2 texels: top row red, green;
/// bottom row blue, grey (each 188 in sRGB, i.e. 0.5029 linear).
Model texturedQuad(glm::vec4 factor) {
  auto texture = std::make_shared<Texture>();
  texture->width = 2;
  texture->height = 2;
  texture->rgba = {188, 0, 0, 255, 0, 188, 0, 255, 0, 0, 188, 255, 188, 188, 188, 255};
  texture->wrap_s = texture->wrap_t = 33071;  // clamp: the corners keep their texel's colour
  MeshPart part;
  part.name = "quad";
  part.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  part.normals.assign(4, glm::vec3(0, 0, 1));
  part.uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};  // glTF: v = 0 is the top row
  part.indices = {0, 1, 2, 0, 2, 3};
  part.base_color = factor;
  part.base_color_texture = texture;
  return Model{{part}};
}

/// The quad of texturedQuad (factor 0.5, 1, 1; tint 1, 1, 0.5) seen from
/// z = 3 looking down -z (x right, y up) at 64x64, one sample, linear
/// output, with `extra` models placed as they are. Returns a pixel reader:
/// linear RGB at (x, y), rows bottom-up; the quad spans about 6..58.
std::function<glm::vec3(int, int)> renderQuad(Backend backend, const Lighting& lighting,
                                              const std::vector<Model>& extra = {}) {
  ContextRequest request;
  request.backend = backend;
  std::unique_ptr<GlContext> context = createContext(request);
  auto pixels = std::make_shared<FramePixels>();
  {
    FrameRenderer renderer(*context, 64, 64, 1);
    FrameScene scene;
    scene.camera.eye = {0.0, 0.0, 3.0};
    scene.camera.target = {0.0, 0.0, 0.0};
    scene.lighting = lighting;
    scene.items.push_back({renderer.addModel(texturedQuad({0.5f, 1.0f, 1.0f, 1.0f})), glm::mat4(1.0f),
                           glm::vec4(1.0f, 1.0f, 0.5f, 1.0f)});
    for (const Model& model : extra)
      scene.items.push_back({renderer.addModel(model), glm::mat4(1.0f), glm::vec4(1.0f)});
    renderer.render(scene, false, *pixels);
  }
  return [pixels](int x, int y) {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x));
    return glm::vec3(halfToFloat(pixels->rgba[i]), halfToFloat(pixels->rgba[i + 1]),
                     halfToFloat(pixels->rgba[i + 2]));
  };
}

class TextureOnBackend : public ::testing::TestWithParam<Backend> {};

TEST_P(TextureOnBackend, TexelsAreLinearTimesTheFactorWhereTheUvsPutThem) {
  // No sun; a white fill from everywhere: colour = factor × tint × texel.
  Lighting lighting;
  lighting.color = glm::vec3(0.0f);
  lighting.ambient = lighting.ground = glm::vec3(1.0f);
  lighting.shadows = false;
  const auto at = renderQuad(GetParam(), lighting);
  const float texel = srgbToLinear(188);  // 0.5029; undecoded it would be 0.737
  const glm::vec3 top_left = at(12, 52), top_right = at(52, 52), bottom_left = at(12, 12),
                  bottom_right = at(52, 12);
  EXPECT_NEAR(top_left.r, 0.5f * texel, 0.005f);
  EXPECT_NEAR(top_left.g, 0.0f, 0.005f);
  EXPECT_NEAR(top_right.g, texel, 0.005f);
  EXPECT_NEAR(top_right.r, 0.0f, 0.005f);
  EXPECT_NEAR(bottom_left.b, 0.5f * texel, 0.005f);  // tint's blue 0.5
  EXPECT_NEAR(bottom_right.r, 0.5f * texel, 0.005f);
  EXPECT_NEAR(bottom_right.g, texel, 0.005f);
  EXPECT_NEAR(bottom_right.b, 0.5f * texel, 0.005f);
}

// The same quad under a sun at 45° (from +x), with a caster out of the
// camera's view shading its right half: the program that looks up the
// shadows must still multiply the texture in, lit and shaded alike.
TEST_P(TextureOnBackend, ShadowedAndLitTexelsBothCarryTheTexture) {
  Lighting lighting;
  lighting.direction = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));  // towards the sun
  lighting.color = glm::vec3(1.0f);
  lighting.ambient = lighting.ground = glm::vec3(0.2f);
  lighting.shadows = true;
  // A board at z = 1.5 over x in [1.4, 3.4]: outside the view (its half
  // width there is 0.62 m), its shadow along -(1, 0, 1) falls on x in [-0.1, 1.9].
  MeshPart board;
  board.name = "board";
  board.positions = {{1.4f, -2, 1.5f}, {3.4f, -2, 1.5f}, {3.4f, 2, 1.5f}, {1.4f, 2, 1.5f}};
  board.normals.assign(4, glm::vec3(0, 0, 1));
  board.indices = {0, 1, 2, 0, 2, 3};
  const auto at = renderQuad(GetParam(), lighting, {Model{{board}}});
  const float texel = srgbToLinear(188);
  const float lit = 0.2f + std::sqrt(0.5f);  // fill + sun x cos 45°
  const float shaded = 0.2f;                 // fill only
  const glm::vec3 top_left = at(12, 52), top_right = at(52, 52), bottom_left = at(12, 12),
                  bottom_right = at(52, 12);
  EXPECT_NEAR(top_left.r, 0.5f * texel * lit, 0.01f);  // red texel, factor 0.5
  EXPECT_NEAR(top_left.g, 0.0f, 0.005f);
  EXPECT_NEAR(bottom_left.b, 0.5f * texel * lit, 0.01f);  // blue texel, tint 0.5
  EXPECT_NEAR(bottom_left.r, 0.0f, 0.005f);
  EXPECT_NEAR(top_right.g, texel * shaded, 0.005f);  // green texel, in the board's shadow
  EXPECT_NEAR(top_right.r, 0.0f, 0.005f);
  EXPECT_NEAR(bottom_right.r, 0.5f * texel * shaded, 0.005f);
  EXPECT_NEAR(bottom_right.b, 0.5f * texel * shaded, 0.005f);
}

INSTANTIATE_TEST_SUITE_P(Offscreen, TextureOnBackend, ::testing::ValuesIn(test::cpuBackends()),
                         test::backendName);

}  // namespace
}  // namespace liondance
