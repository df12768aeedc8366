#pragma once
// The passes FrameRenderer::render runs, in order, and what they share:
// - culling (cullToFrustum) and the sun's shadow fit (fitSunShadow): which
//   items each pass draws, on the CPU;
// - ShadowPass: the sun's depth map;
// - ColorPass: the scene into each colour output's target (multisampled with
//   MSAA), in the colour program's variants;
// - SkyResolvePass: the sky under what was drawn, with MSAA the resolve into
//   the single-sampled target that is read back, and the depth read back.
// Each pass owns its programs (shaders.h) and its render targets, made when
// the pass is built; the shadow map when its size changes (ShadowPass::resize,
// before a frame draws anything).

#include <glad/gl.h>

#include <cstddef>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "frame_renderer.h"
#include "gl_objects.h"
#include "shaders.h"

namespace liondance {

struct GpuPart {
  GlVertexArray vao;
  GlBuffer vertices;
  GlBuffer indices;
  GLsizei index_count = 0;
  glm::vec4 base_color{1.0f};
  GLuint texture = 0;         ///< base-colour texture, owned by the renderer; 0: none
  bool double_sided = false;  ///< MeshPart::double_sided: else back faces are culled
};
/// Per model (FrameRenderer::addModel's index), its parts.
using GpuModels = std::vector<std::vector<GpuPart>>;

/// Drawn items of a frame, grouped by model: one instanced draw per part.
struct InstanceBatch {
  int model;
  std::size_t first, count;
  bool mirrored;  ///< its transforms turn space inside out: clockwise front faces
};
struct InstanceSet {
  GlBuffer buffer;
  std::vector<float> data;  // reused from frame to frame
  std::vector<InstanceBatch> batches;
};

/// Fills `set` with the items `keep` lists (grouped by model, and within it
/// by handedness, in the order of each group's first item, so the draw order
/// is the items' wherever no transform mirrors) and uploads them; returns the
/// triangles it holds. `by_model` is scratch, one list per model and handedness.
std::size_t fillInstances(const FrameScene& scene, const std::vector<std::size_t>& keep,
                          const std::vector<std::size_t>& model_triangles,
                          std::vector<std::vector<std::size_t>>& by_model, InstanceSet& set);

/// One variant of the colour program and its uniforms' locations (-1:
/// not in this variant, which glUniform ignores).
struct ColorProgram {
  GlProgram program;
  GLint u_base_color = -1, u_view_projection = -1, u_eye = -1, u_light_direction = -1, u_light_color = -1,
        u_ambient = -1, u_ground = -1, u_display = -1, u_exposure = -1;
  GLint u_shadow_matrix = -1, u_normal_offset = -1, u_shadow_texel = -1, u_shadow_fade = -1;
};

/// One instanced draw per part of each model of `set`. `color` null: the
/// program in use draws (depth only); else `color[variant]`, or its textured
/// variant for a textured part, with the part's colour. With `cull`, a part
/// that is not double-sided draws its front faces only (counter-clockwise,
/// clockwise for a mirrored batch); the sun's map draws both, as it always
/// did (its bias is tuned for them).
void drawBatches(const GpuModels& models, const InstanceSet& set, const ColorProgram* color, int variant,
                 bool cull);

/// The items a frame's camera may see.
struct Culled {
  std::vector<glm::dvec4> spheres;  ///< per item of the scene: world bounding sphere, centre xyz and radius
  std::vector<std::size_t> seen;    ///< drawn items whose sphere touches the view frustum
};
/// Culls on the CPU: an item whose bounding sphere lies outside the view
/// frustum of `view_projection` draws no pixel. `bounds`: per model, its
/// bounding sphere in model space.
Culled cullToFrustum(const FrameScene& scene, const std::vector<glm::vec4>& bounds,
                     const glm::dmat4& view_projection);

/// The sun's depth map for one frame, and which items each pass draws.
struct SunShadow {
  bool shadows = false;                   ///< a map is drawn (lighting.shadows, and something in reach)
  glm::mat4 light_view_projection{1.0f};  ///< world -> the map's clip space
  glm::mat4 shadow_matrix{1.0f};          ///< world -> the map's [0, 1]^3
  float texel_world = 0.0f;               ///< a texel's side, m
  float fade = 1.0f;                      ///< where the map's edge fade starts (1: none)
  std::vector<std::size_t> casters;       ///< drawn into the map
  std::vector<std::size_t> mapped;        ///< seen, where the map reaches: drawn with the lookups
  std::vector<std::size_t> unshadowed;    ///< seen beside the map: drawn without them
};
/// Fits the map to what the camera sees (`culled`) within the shadows' reach:
/// an orthographic view along the light, the light-space box around the
/// seen items' spheres, extended towards the sun over every item whose sphere
/// overlaps it (a caster out of view still shades what is in view).
SunShadow fitSunShadow(const FrameScene& scene, const Culled& culled);

/// The sun's depth map (GL_DEPTH_COMPONENT24, hardware comparison) and the
/// depth-only program that draws it.
class ShadowPass {
 public:
  ShadowPass();
  /// Makes the map `size` texels a side, when it is not already.
  void resize(int size);
  /// Draws `casters` into the map (resize first).
  void draw(const GpuModels& models, const InstanceSet& casters, const glm::mat4& light_view_projection);
  GLuint map() const { return map_.id(); }

 private:
  GlProgram program_;
  GLint u_view_projection_ = -1;
  GlFramebuffer fbo_;
  GlTexture map_;
  int size_ = 0;
};

/// Where one ColorOutput is drawn: a multisampled colour and depth target
/// (with more than one sample) and the single-sampled one that is read back
/// (drawn into directly with one sample).
struct ColorTarget {
  ColorOutput output = ColorOutput::kLinear;
  GlFramebuffer msaa_fbo;
  GlTexture msaa_color, msaa_depth;
  GlFramebuffer resolve_fbo;
  GlRenderbuffer resolve_color, resolve_depth;
};

/// The scene seen by the camera, lit, into each output's target.
class ColorPass {
 public:
  /// Links the colour program's variants and makes a target per output
  /// asked for (kDisplay first, then kLinear).
  ColorPass(int width, int height, int samples, ColorOutputs outputs);
  const std::vector<ColorTarget>& targets() const { return targets_; }
  /// By ColorVariant, for drawBatches.
  const ColorProgram* programs() const { return programs_; }
  /// Clears `target` and draws `mapped` (with the sun's map when it is
  /// drawn) and `unshadowed` (without) into it.
  void draw(const ColorTarget& target, const FrameScene& scene, const glm::mat4& view_projection,
            const SunShadow& sun, GLuint shadow_map, const GpuModels& models, const InstanceSet& mapped,
            const InstanceSet& unshadowed) const;

 private:
  int width_, height_, samples_;
  ColorProgram programs_[kColorVariants];
  std::vector<ColorTarget> targets_;
};

/// The sky under what the colour pass drew, one sample a pixel (sky.vert.glsl),
/// which with MSAA is also the resolve into the single-sampled target; and
/// with MSAA the depth read back, from a depth-only pass (depth.frag.glsl).
class SkyResolvePass {
 public:
  explicit SkyResolvePass(int samples);
  /// The sky (and resolve) into `target`'s single-sampled framebuffer.
  void draw(const ColorTarget& target, const glm::dmat4& view_projection, const Lighting& light) const;
  /// The read-back depth into `target` (with MSAA; with one sample the
  /// colour pass drew it there).
  void drawDepth(const ColorTarget& target, const glm::mat4& view_projection, const GpuModels& models,
                 const InstanceSet& mapped, const InstanceSet& unshadowed) const;

 private:
  int samples_;
  GlProgram sky_;
  GLint u_inverse_view_projection_ = -1, u_horizon_ = -1, u_zenith_ = -1, u_display_ = -1, u_exposure_ = -1;
  GlVertexArray sky_vao_;  // no attributes: the sky's triangle comes from gl_VertexID
  GlProgram depth_;        // with MSAA only
  GLint depth_u_view_projection_ = -1;
};

/// Reads `target`'s colour (and depth when `with_depth`) into `out`, sized
/// `width` x `height`.
void readBack(const ColorTarget& target, int width, int height, bool with_depth, FramePixels& out);

/// "0x0502" for GL error and status codes.
std::string glHex(GLenum value);

}  // namespace liondance
