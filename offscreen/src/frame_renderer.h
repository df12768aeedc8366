#pragma once
// One GL 3.3 core code path for every back end: draws the sun's shadow map,
// then a list of placed meshes and the sky behind them into a multisampled
// framebuffer (linear RGBA16F + 32-bit float depth), resolves colour and
// depth, and reads both back. The steps are passes (render_passes.h), the
// shaders offscreen/shaders/*.glsl (shaders.h).

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "context.h"
#include "liondance/offscreen/model.h"

namespace liondance {

/// A pinhole camera, world space, metres, z up.
struct Camera {
  glm::dvec3 eye{0.0, -8.0, 4.0};
  glm::dvec3 target{0.0};
  double fov_deg = 45.0;  ///< vertical
  double near = 0.05;
  double far = 200.0;
};

/// One directional light (the sun, casting shadows), a sky/ground
/// hemisphere fill and a sky gradient behind everything; linear RGB.
struct Lighting {
  glm::vec3 direction{0.0f, 0.0f, 1.0f};  ///< unit vector towards the light
  glm::vec3 color{1.0f};
  glm::vec3 ambient{0.3f};                 ///< fill from the sky, on surfaces facing up (n_z = 1)
  glm::vec3 ground{0.1f};                  ///< fill bounced off the ground, on surfaces facing down
  glm::vec3 background{0.5f, 0.6f, 0.8f};  ///< sky at the horizon (and below it)
  glm::vec3 zenith{0.2f, 0.35f, 0.7f};     ///< sky straight up
  bool shadows = true;                     ///< the sun casts shadows (a depth map from the sun)
  int shadow_map_size = 2048;              ///< texels per side of the sun's depth map
  float exposure = 1.0f;                   ///< scales linear light before the PNG's tone map
};

/// A model placed in the world.
struct DrawItem {
  int model = 0;             ///< index returned by FrameRenderer::addModel
  glm::mat4 transform{1};    ///< model to world
  glm::vec4 tint{1.0f};      ///< multiplies every part's base colour
  bool casts_shadow = true;  ///< drawn into the sun's depth map (the floor and impostors are not)
  bool drawn = true;         ///< drawn by the camera (false: it only casts a shadow)
};

/// New geometry for a model whose shape changes from frame to frame (the
/// lion's skinned meshes): one entry per part, in the model's order; the
/// parts keep the base colours they were added with.
struct ModelUpdate {
  int model = 0;
  std::vector<MeshPart> parts;
};

struct FrameScene {
  Camera camera;
  Lighting lighting;
  std::vector<ModelUpdate> updates;  ///< applied before anything is drawn
  std::vector<DrawItem> items;
};

/// What one frame leaves in memory: rows bottom-up as GL reads them.
struct FramePixels {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> rgba;  ///< half floats, linear, 4 per pixel (ColorOutput::kLinear)
  /// 8-bit RGBA, 4 per pixel (ColorOutput::kDisplay): the square root of
  /// the tone-mapped value, sqrt(filmicToneMap(exposure x linear)) x 255;
  /// each is filled when its output was asked for (ColorOutputs), else empty.
  std::vector<std::uint8_t> display;
  std::vector<float> depth;            ///< window depth in [0, 1], 1 per pixel; empty unless asked for
  glm::dmat4 inverse_projection{1.0};  ///< clip -> eye space of the frame's camera
  float exposure = 1.0f;               ///< for the PNG's tone map (frame_image.h); `rgba` is not scaled
};

/// Seconds spent in each step of the last frame (glFinish between steps),
/// and what it drew.
struct FrameTimings {
  double draw = 0.0;
  double resolve = 0.0;
  double read_back = 0.0;
  std::size_t triangles = 0;  ///< drawn, after frustum culling
};

/// What the colour buffer holds. kLinear: linear light, RGBA16F, for EXR
/// (and PNG tone mapped on the CPU from it). kDisplay: what a PNG shows,
/// exposure and the filmic tone map applied per sample in the shader, stored
/// as its square root in 8 bits (GL_RGBA8; encodePng maps each code to the
/// nearest sRGB code). On llvmpipe with 4x MSAA this is a quarter of the
/// frame's CPU cost less than RGBA16F: half the bytes per sample, and 8-bit
/// unorm has llvmpipe's fast paths, where GL_SRGB8_ALPHA8 costs more than it
/// saves (measured, offscreen/PERFORMANCE.md). The square root is the cheap
/// perceptual encoding (one instruction; sRGB's power costs a tenth of the
/// frame): 8 bits of it are within one code of sRGB's everywhere. The two
/// outputs differ where samples of one pixel differ (edges): kDisplay
/// averages encoded tone-mapped colours, kLinear tone-maps the average.
enum class ColorOutput { kLinear, kDisplay };
/// The outputs a renderer draws, each into its own target: with both, the
/// frame is drawn twice (sharing the shadow map), so that a PNG is the same
/// bytes whether or not an EXR is written beside it.
struct ColorOutputs {
  bool display = false;  ///< FramePixels::display (PNG)
  bool linear = true;    ///< FramePixels::rgba (EXR, and PNG without `display`)
};

class FrameRenderer {
 public:
  /// `context` must stay current on this thread while the renderer lives.
  /// Throws InputError when the size or sample count exceeds the context's
  /// limits, std::runtime_error on GL failures.
  FrameRenderer(GlContext& context, int width, int height, int samples, ColorOutputs outputs = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// Uploads a model's parts; returns its index for DrawItem::model.
  int addModel(const Model& model);
  /// Triangles of one model, for statistics.
  std::size_t triangleCount(int model) const;

  /// Replaces the vertices and triangles of `update.model`'s parts (same
  /// number of parts) and its bounding sphere. render() does this for each of
  /// a scene's `updates`.
  void updateModel(const ModelUpdate& update);

  /// Draws `scene` (items outside the camera's view frustum are culled, the
  /// rest drawn instanced, one draw per model part), resolves and reads back into `out` (depth only when
  /// `with_depth`). Reuses `out`'s storage.
  void render(const FrameScene& scene, bool with_depth, FramePixels& out, FrameTimings* timings = nullptr);

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  struct Gpu;
  std::unique_ptr<Gpu> gpu_;
  int width_;
  int height_;
  int samples_;
};

/// The projection the renderer uses for `camera` at `aspect` (width / height).
glm::dmat4 projectionMatrix(const Camera& camera, double aspect);
glm::dmat4 viewMatrix(const Camera& camera);

/// True when the sphere (world space, metres) lies wholly outside the view
/// frustum of `view_projection`: it cannot cover a pixel.
bool sphereOutsideFrustum(const glm::dmat4& view_projection, const glm::dvec3& centre, double radius);

}  // namespace liondance
