// Base-colour textures on the GL path, each CPU back end: texels decoded from
// sRGB to linear light, multiplied with baseColorFactor and the tint, with
// glTF's UV orientation (0, 0 at the image's top left).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "liondance/offscreen/frame_image.h"
#include "liondance/offscreen/frame_renderer.h"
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

class TextureOnBackend : public ::testing::TestWithParam<Backend> {};

TEST_P(TextureOnBackend, TexelsAreLinearTimesTheFactorWhereTheUvsPutThem) {
  ContextRequest request;
  request.backend = GetParam();
  std::unique_ptr<GlContext> context = createContext(request);
  FramePixels pixels;
  {
    FrameRenderer renderer(*context, 64, 64, 1);
    FrameScene scene;
    scene.camera.eye = {0.0, 0.0, 3.0};  // looking down -z, x right, y up
    scene.camera.target = {0.0, 0.0, 0.0};
    // No sun; a white fill from everywhere: colour = factor × tint × texel.
    scene.lighting.color = glm::vec3(0.0f);
    scene.lighting.ambient = scene.lighting.ground = glm::vec3(1.0f);
    scene.lighting.shadows = false;
    scene.items.push_back({renderer.addModel(texturedQuad({0.5f, 1.0f, 1.0f, 1.0f})), glm::mat4(1.0f),
                           glm::vec4(1.0f, 1.0f, 0.5f, 1.0f)});
    renderer.render(scene, false, pixels);
  }
  // The quad spans about 6..58 of 64 pixels; rows are bottom-up.
  auto at = [&](int x, int y) {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x));
    return glm::vec3(halfToFloat(pixels.rgba[i]), halfToFloat(pixels.rgba[i + 1]),
                     halfToFloat(pixels.rgba[i + 2]));
  };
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
  ContextRequest request;
  request.backend = GetParam();
  std::unique_ptr<GlContext> context = createContext(request);
  FramePixels pixels;
  {
    FrameRenderer renderer(*context, 64, 64, 1);
    FrameScene scene;
    scene.camera.eye = {0.0, 0.0, 3.0};
    scene.camera.target = {0.0, 0.0, 0.0};
    scene.lighting.direction = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));  // towards the sun
    scene.lighting.color = glm::vec3(1.0f);
    scene.lighting.ambient = scene.lighting.ground = glm::vec3(0.2f);
    scene.lighting.shadows = true;
    scene.items.push_back({renderer.addModel(texturedQuad({0.5f, 1.0f, 1.0f, 1.0f})), glm::mat4(1.0f),
                           glm::vec4(1.0f, 1.0f, 0.5f, 1.0f)});
    // A board at z = 1.5 over x in [1.4, 3.4]: outside the view (its half
    // width there is 0.62 m), its shadow along -(1, 0, 1) falls on x in [-0.1, 1.9].
    MeshPart board;
    board.name = "board";
    board.positions = {{1.4f, -2, 1.5f}, {3.4f, -2, 1.5f}, {3.4f, 2, 1.5f}, {1.4f, 2, 1.5f}};
    board.normals.assign(4, glm::vec3(0, 0, 1));
    board.indices = {0, 1, 2, 0, 2, 3};
    scene.items.push_back({renderer.addModel(Model{{board}}), glm::mat4(1.0f), glm::vec4(1.0f)});
    renderer.render(scene, false, pixels);
  }
  auto at = [&](int x, int y) {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x));
    return glm::vec3(halfToFloat(pixels.rgba[i]), halfToFloat(pixels.rgba[i + 1]),
                     halfToFloat(pixels.rgba[i + 2]));
  };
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
