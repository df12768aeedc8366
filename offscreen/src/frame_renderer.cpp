#include "frame_renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl_objects.h"
#include "liondance/base/input_error.h"

namespace liondance {

namespace {

// Lighting is computed per vertex (Gouraud): Lambert with one directional
// light and a sky/ground hemisphere fill, in linear space; the fragment
// shader only looks up the sun's shadow and multiplies. With MSAA,
// llvmpipe's fragment code tests depth per sample but does not skip a quad
// whose samples all fail (its source, lp_state_fs.c), and shades partly
// covered edge pixels too: at 720p with 4x MSAA the fragment shader costs
// 45 ms a frame against 23 with one sample (measured), so per-pixel normals
// and a 4-tap filter cost more than the rest of the frame (offscreen/README.md). The
// meshes are tessellated finely enough that the interpolated lighting is
// smooth; the floor and plates are flat, where it is exact.
// Two-sided: a surface seen from behind (bones, discs, the cloth's inside)
// is lit on the side facing the camera.
// Compiled in variants (ColorVariant): LIONDANCE_SHADOWED looks up the
// sun's shadow, LIONDANCE_TEXTURED the base-colour texture. They are not
// uniform switches because llvmpipe runs both sides of a branch under a
// mask: `if (u_shadows)` still paid for the four taps where it was false
// (shadows off, 720p: 48.7 ms a frame against 37.2 with the variant,
// measured), `if (u_textured)` for a fetch.
const char* const kVertexShader = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
// Per instance (kInstanceFloats): model to world, its normal matrix, tint.
layout(location = 2) in mat4 i_model;
layout(location = 6) in mat3 i_normal_matrix;
layout(location = 9) in vec4 i_tint;
layout(location = 10) in vec2 a_uv;  // TEXCOORD_0 (0 where the part has none)
uniform vec4 u_base_color;
uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform mat4 u_shadow_matrix;  // world -> sun depth map [0, 1]^3
uniform vec3 u_light_direction;
uniform vec3 u_light_color;
uniform vec3 u_ambient;
uniform vec3 u_ground;
uniform float u_normal_offset;  // metres, at grazing light
// centroid: with MSAA a pixel partly covered is shaded inside the triangle,
// not extrapolated past its edge (thin triangles would overshoot).
// The base colour is constant over a triangle, so it multiplies the light
// here: v_fill is base x fill (and the sun's share where nothing shades
// it), v_sun base x sun: two inputs fewer, and each costs llvmpipe set-up
// per triangle and interpolation per pixel.
centroid out vec3 v_fill;
#ifdef LIONDANCE_SHADOWED
centroid out vec3 v_sun;
out vec3 v_shadow;
#endif
#ifdef LIONDANCE_TEXTURED
out vec2 v_uv;
#endif
void main() {
#ifdef LIONDANCE_TEXTURED
  v_uv = a_uv;
#endif
  vec4 world = i_model * vec4(a_position, 1.0);
  vec3 n = normalize(i_normal_matrix * a_normal);
  if (dot(n, u_eye - world.xyz) < 0.0) n = -n;
  vec3 base = u_base_color.rgb * i_tint.rgb;
  vec3 fill = base * mix(u_ground, u_ambient, 0.5 + 0.5 * n.z);
  float c = dot(n, u_light_direction);
  vec3 sun = base * (u_light_color * max(c, 0.0));
#ifndef LIONDANCE_SHADOWED
  v_fill = fill + sun;
#else
  v_fill = fill;
  v_sun = sun;
  // Normal offset: the depth map is looked up a little off the surface,
  // towards the light side, by up to u_normal_offset where the light grazes
  // it (sin of the angle), nothing where it faces the light.
  vec3 towards = c < 0.0 ? -n : n;
  float grazing = sqrt(max(1.0 - c * c, 0.0));
  v_shadow = (u_shadow_matrix * vec4(world.xyz + towards * (u_normal_offset * grazing), 1.0)).xyz;
#endif
  gl_Position = u_view_projection * world;
}
)";

// The colour a sample stores: linear light (kLinear), or for display
// (kDisplay) exposure and the filmic tone map, per sample, then the square
// root, stored in 8 bits (frame_renderer.h, ColorOutput). The tone curve
// must match filmicToneMap (frame_image.cpp).
#define LIONDANCE_OUTPUT_GLSL                                                                 \
  "uniform bool u_display;\n"                                                                 \
  "uniform float u_exposure;\n"                                                               \
  "vec3 toOutput(vec3 linear) {\n"                                                            \
  "  if (!u_display) return linear;\n"                                                        \
  "  vec3 x = u_exposure * linear;\n"                                                         \
  "  return sqrt(clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0));\n" \
  "}\n"

// The sun's shadow, percentage-closer: 4 taps at +-0.5 texel, each a
// hardware bilinear 2x2 comparison, so a 3x3-texel tent filter (one tap
// costs as much with MSAA here and speckles where the cloth shades itself).
const char* const kFragmentShader = LIONDANCE_OUTPUT_GLSL R"(
centroid in vec3 v_fill;
#ifdef LIONDANCE_TEXTURED
in vec2 v_uv;
uniform sampler2D u_base_texture;
#endif
#ifdef LIONDANCE_SHADOWED
centroid in vec3 v_sun;
in vec3 v_shadow;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;  // 1 / map size
uniform float u_shadow_fade;   // where the map's edge fade starts (1: none), see kShadowReach
#endif
layout(location = 0) out vec4 o_color;
void main() {
  vec3 light = v_fill;
#ifdef LIONDANCE_SHADOWED
  {
    vec2 d = vec2(0.5 * u_shadow_texel);
    float visible = 0.25 * (texture(u_shadow_map, vec3(v_shadow.xy + vec2(-d.x, -d.y), v_shadow.z)) +
                            texture(u_shadow_map, vec3(v_shadow.xy + vec2(d.x, -d.y), v_shadow.z)) +
                            texture(u_shadow_map, vec3(v_shadow.xy + vec2(-d.x, d.y), v_shadow.z)) +
                            texture(u_shadow_map, vec3(v_shadow.xy + vec2(d.x, d.y), v_shadow.z)));
    if (u_shadow_fade < 1.0) {
      vec2 e = abs(v_shadow.xy - 0.5) * 2.0;
      visible = mix(visible, 1.0, smoothstep(u_shadow_fade, 1.0, max(e.x, e.y)));
    }
    light += v_sun * visible;
  }
#endif
#ifdef LIONDANCE_TEXTURED
  light *= texture(u_base_texture, v_uv).rgb;
#endif
  o_color = vec4(toOutput(light), 1.0);
}
)";

// The sky where nothing was drawn, one sample a pixel: the colour buffer
// was cleared to (0, 0, 0, 0) and every drawn sample has alpha 1, so a
// resolved pixel holds its drawn samples' mean and alpha its coverage, and
// the sky goes under it: mean + (1 - coverage) x sky, which is what drawing
// the sky into the uncovered samples gives, at a quarter of the cost with 4x
// MSAA. With MSAA this pass is also the resolve: it reads the samples
// (texelFetch) and writes the single-sampled target, one full-screen pass
// where a blit and then a blended sky were two (about 4 ms a 720p frame
// less on llvmpipe, measured). With one sample the sky is blended under what
// was drawn (ONE_MINUS_DST_ALPHA, ONE). One triangle over the screen;
// horizon to zenith by the elevation of each pixel's view ray: mix(horizon,
// zenith, sqrt(max(e, 0))). The view ray is interpolated unnormalised (for
// a pinhole camera it is linear across the screen), so a pixel costs one
// normalisation.
const char* const kSkyVertexShader = R"(#version 330 core
uniform mat4 u_inverse_view_projection;
out vec3 v_ray;
void main() {
  vec2 ndc = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  vec4 near = u_inverse_view_projection * vec4(ndc, -1.0, 1.0);
  vec4 far = u_inverse_view_projection * vec4(ndc, 1.0, 1.0);
  v_ray = far.xyz / far.w - near.xyz / near.w;
  gl_Position = vec4(ndc, 1.0, 1.0);
}
)";
// LIONDANCE_SAMPLES (defined before this with MSAA): the samples to resolve.
const char* const kSkyFragmentShader = LIONDANCE_OUTPUT_GLSL R"(
in vec3 v_ray;
uniform vec3 u_horizon;
uniform vec3 u_zenith;
#ifdef LIONDANCE_SAMPLES
uniform sampler2DMS u_drawn;
#endif
layout(location = 0) out vec4 o_color;
void main() {
  float e = normalize(v_ray).z;
  vec3 sky = toOutput(mix(u_horizon, u_zenith, sqrt(max(e, 0.0))));
#ifdef LIONDANCE_SAMPLES
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 drawn = vec4(0.0);
  for (int i = 0; i < LIONDANCE_SAMPLES; ++i) drawn += texelFetch(u_drawn, pixel, i);
  drawn *= 1.0 / float(LIONDANCE_SAMPLES);
  o_color = vec4(drawn.rgb + (1.0 - drawn.a) * sky, 1.0);
#else
  o_color = vec4(sky, 1.0);
#endif
}
)";

// Colour is resolved by the sky pass above (the mean of the samples, in
// linear light for the linear target). Depth cannot be averaged (an
// edge would get a surface that is not there) and a depth blit keeps a sample
// of the driver's choosing; a shader that reads the samples costs llvmpipe
// more than drawing again. So the depth that is read back comes from a
// depth-only pass without multisampling: the depth at each pixel's centre.
const char* const kDepthFragmentShader = R"(#version 330 core
void main() {}
)";

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void checkGl(const char* what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", error);
    throw std::runtime_error(std::string("OpenGL error ") + code + " in " + what);
  }
}

GlShader compile(GLenum type, const std::string& source) {
  GlShader shader = GlShader::create(type);
  const char* text = source.c_str();
  glShaderSource(shader.id(), 1, &text, nullptr);
  glCompileShader(shader.id());
  GLint ok = 0;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader.id(), sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader does not compile: ") + log);
  }
  return shader;
}

GlProgram link(const std::string& vertex, const std::string& fragment) {
  const GlShader vs = compile(GL_VERTEX_SHADER, vertex);
  const GlShader fs = compile(GL_FRAGMENT_SHADER, fragment);
  GlProgram program = GlProgram::create();
  glAttachShader(program.id(), vs.id());
  glAttachShader(program.id(), fs.id());
  glLinkProgram(program.id());
  // Detached, the shaders are deleted with their owners below, not kept
  // alive by the program.
  glDetachShader(program.id(), vs.id());
  glDetachShader(program.id(), fs.id());
  GLint linked = 0;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[2048];
    glGetProgramInfoLog(program.id(), sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader program does not link: ") + log);
  }
  return program;
}

std::string hex(GLenum value) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", value);
  return code;
}

// One instance in the instance buffer: mat4 model, mat3 normal matrix, vec4 tint.
constexpr int kInstanceFloats = 16 + 9 + 4;
constexpr GLsizei kInstanceStride = kInstanceFloats * sizeof(float);

/// Points the per-instance attributes (locations 2..9) of the bound vertex
/// array at the bound GL_ARRAY_BUFFER, starting at instance `first`.
void pointInstances(std::size_t first) {
  const std::size_t base = first * kInstanceStride;
  auto at = [base](std::size_t floats) {
    return reinterpret_cast<const void*>(base + floats * sizeof(float));
  };
  for (GLuint c = 0; c < 4; ++c)
    glVertexAttribPointer(2 + c, 4, GL_FLOAT, GL_FALSE, kInstanceStride, at(4 * c));
  for (GLuint c = 0; c < 3; ++c)
    glVertexAttribPointer(6 + c, 3, GL_FLOAT, GL_FALSE, kInstanceStride, at(16 + 3 * c));
  glVertexAttribPointer(9, 4, GL_FLOAT, GL_FALSE, kInstanceStride, at(25));
}

// The sun's depth map, against acne and floating shadows (measured on
// llvmpipe with the default scene and the tests' lit planes):
// - slope-scaled polygon offset when drawing the map: factor 4 (four texels'
//   worth of the surface's depth slope: the filter reaches 1.5 texels, taps
//   at +-0.5 plus bilinear comparison, and the cloth's creases, where smooth
//   vertex normals and the facets disagree, speckled at 2), units 4 (4 x
//   2^-24 of the map's depth range, i.e. micrometres);
// - normal offset of the lookup: 2 texels (world size) times the sine of
//   the light's angle to the surface, so grazing surfaces are lifted most.
// Both stay under 2 cm at the default scene's ~8 mm texels, so feet on the
// plates and poles on the floor stay joined to their shadows.
constexpr float kShadowSlopeFactor = 4.0f;
constexpr float kShadowUnits = 4.0f;
constexpr double kShadowNormalOffsetTexels = 2.0;

// How far the sun's shadows reach: the map is fitted to what the camera sees
// within kShadowReach times the distance from the eye to the point it looks
// at (the lion, for the framing cameras). Past it nothing is shadowed, so the
// shadow pass costs what the near view holds, not the whole field; where the
// reach cuts the view, the map is widened by kShadowFadePad of its side on
// each side and the shadows fade out over that margin instead of ending on a
// line. The default scene's views lie within the reach.
constexpr double kShadowReach = 4.0;
constexpr double kShadowFadePad = 0.125;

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

struct GpuPart {
  GlVertexArray vao;
  GlBuffer vertices;
  GlBuffer indices;
  GLsizei index_count = 0;
  glm::vec4 base_color{1.0f};
  GLuint texture = 0;         ///< base-colour texture, owned by Gpu::textures; 0: none
  bool double_sided = false;  ///< MeshPart::double_sided: else back faces are culled
};

/// The colour program's variants (see kVertexShader), a bit each.
enum ColorVariant : int { kShadowed = 1, kTextured = 2 };
constexpr int kColorVariants = 4;

/// One variant of the colour program and its uniforms' locations (-1:
/// not in this variant, which glUniform ignores).
struct ColorProgram {
  GlProgram program;
  GLint u_base_color = -1, u_view_projection = -1, u_eye = -1, u_light_direction = -1, u_light_color = -1,
        u_ambient = -1, u_ground = -1, u_display = -1, u_exposure = -1;
  GLint u_shadow_matrix = -1, u_normal_offset = -1, u_shadow_texel = -1, u_shadow_fade = -1;
};

ColorProgram linkColorProgram(int variant) {
  std::string defines = "#version 330 core\n";
  if (variant & kShadowed) defines += "#define LIONDANCE_SHADOWED\n";
  if (variant & kTextured) defines += "#define LIONDANCE_TEXTURED\n";
  ColorProgram c;
  c.program = link(defines + kVertexShader, defines + kFragmentShader);
  const GLuint id = c.program.id();
  auto at = [id](const char* name) { return glGetUniformLocation(id, name); };
  c.u_base_color = at("u_base_color");
  c.u_view_projection = at("u_view_projection");
  c.u_eye = at("u_eye");
  c.u_light_direction = at("u_light_direction");
  c.u_light_color = at("u_light_color");
  c.u_ambient = at("u_ambient");
  c.u_ground = at("u_ground");
  c.u_display = at("u_display");
  c.u_exposure = at("u_exposure");
  c.u_shadow_matrix = at("u_shadow_matrix");
  c.u_normal_offset = at("u_normal_offset");
  c.u_shadow_texel = at("u_shadow_texel");
  c.u_shadow_fade = at("u_shadow_fade");
  // The samplers' units never change: the shadow map on 0, the base colour on 1.
  glUseProgram(id);
  glUniform1i(at("u_shadow_map"), 0);
  glUniform1i(at("u_base_texture"), 1);
  glUseProgram(0);
  return c;
}

/// A base-colour texture uploaded once, however many parts use it.
struct GpuTexture {
  std::weak_ptr<const Texture> source;
  GlTexture texture;
};

}  // namespace

// Every GL name is owned by one of these members (gl_objects.h): when the
// constructor or an upload throws part-way, what was created is deleted.
struct FrameRenderer::Gpu {
  ColorProgram color[kColorVariants];  // by ColorVariant
  GlProgram depth_program;
  GLint depth_u_view_projection = -1;
  GlProgram sky_program;
  GLint sky_u_inverse_view_projection = -1, sky_u_horizon = -1, sky_u_zenith = -1, sky_u_display = -1,
        sky_u_exposure = -1;
  GlVertexArray sky_vao;  // no attributes: the sky's triangle comes from gl_VertexID
  // The sun's depth map (GL_DEPTH_COMPONENT24, hardware comparison), made
  // when a frame first asks for its size.
  GlFramebuffer shadow_fbo;
  GlTexture shadow_map;
  int shadow_map_size = 0;
  // Seen by the camera, where the sun's map reaches them and where it does
  // not (drawn without the lookups); casting into the camera's view.
  InstanceSet camera_items, unshadowed_items, shadow_items;
  std::vector<std::vector<std::size_t>> by_model;  // item indices per model and handedness, reused
  std::vector<ColorTarget> targets;                // kDisplay first, then kLinear, as asked for
  std::vector<std::vector<GpuPart>> models;
  std::vector<GpuTexture> textures;
  std::vector<std::size_t> triangles;
  std::vector<glm::vec4> bounds;  // per model: bounding sphere, centre xyz and radius, model space
};

bool sphereOutsideFrustum(const glm::dmat4& view_projection, const glm::dvec3& centre, double radius) {
  // The six clip planes (Gribb and Hartmann): row 3 ± row k of the matrix.
  const glm::dmat4 m = glm::transpose(view_projection);
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) {
      const glm::dvec4 plane = m[3] + sign * m[k];
      const double length = glm::length(glm::dvec3(plane));
      if (glm::dot(glm::dvec3(plane), centre) + plane.w < -radius * length) return true;
    }
  return false;
}

glm::dmat4 projectionMatrix(const Camera& camera, double aspect) {
  return glm::perspective(glm::radians(camera.fov_deg), aspect, camera.near, camera.far);
}

glm::dmat4 viewMatrix(const Camera& camera) {
  const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
  // Looking straight down or up: z cannot be "up", use +y.
  const glm::dvec3 up = std::abs(forward.z) > 0.999 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
  return glm::lookAt(camera.eye, camera.target, up);
}

FrameRenderer::FrameRenderer(GlContext& context, int width, int height, int samples, ColorOutputs outputs)
    : gpu_(std::make_unique<Gpu>()), width_(width), height_(height), samples_(samples) {
  context.makeCurrent();
  GLint max_samples = 0, max_size = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (samples < 1 || samples > max_samples)
    throw InputError("", "samples",
                     std::to_string(samples) + " samples: " + context.renderer() + " allows 1.." +
                         std::to_string(max_samples));
  if (width < 1 || height < 1 || width > max_size || height > max_size)
    throw InputError("", "size",
                     std::to_string(width) + "x" + std::to_string(height) + ": " + context.renderer() +
                         " allows at most " + std::to_string(max_size) + " per side");
  Gpu& g = *gpu_;

  for (int variant = 0; variant < kColorVariants; ++variant) g.color[variant] = linkColorProgram(variant);
  const std::string sky_fragment =
      std::string("#version 330 core\n") +
      (samples > 1 ? "#define LIONDANCE_SAMPLES " + std::to_string(samples) + "\n" : std::string()) +
      kSkyFragmentShader;
  g.sky_program = link(kSkyVertexShader, sky_fragment);
  if (samples > 1) {  // the samples come from texture unit 0, every frame
    glUseProgram(g.sky_program.id());
    glUniform1i(glGetUniformLocation(g.sky_program.id(), "u_drawn"), 0);
    glUseProgram(0);
  }
  g.sky_u_inverse_view_projection = glGetUniformLocation(g.sky_program.id(), "u_inverse_view_projection");
  g.sky_u_horizon = glGetUniformLocation(g.sky_program.id(), "u_horizon");
  g.sky_u_zenith = glGetUniformLocation(g.sky_program.id(), "u_zenith");
  g.sky_u_display = glGetUniformLocation(g.sky_program.id(), "u_display");
  g.sky_u_exposure = glGetUniformLocation(g.sky_program.id(), "u_exposure");
  g.sky_vao = GlVertexArray::create();
  g.depth_program = link(std::string("#version 330 core\n") + kVertexShader, kDepthFragmentShader);
  g.depth_u_view_projection = glGetUniformLocation(g.depth_program.id(), "u_view_projection");

  auto complete = [](const char* what) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error(std::string(what) + " framebuffer incomplete: " + hex(status));
  };
  if (!outputs.display && !outputs.linear)
    throw std::invalid_argument("FrameRenderer: no colour output asked for");
  for (ColorOutput output : {ColorOutput::kDisplay, ColorOutput::kLinear}) {
    if (!(output == ColorOutput::kDisplay ? outputs.display : outputs.linear)) continue;
    ColorTarget t;
    t.output = output;
    const GLenum color_format = output == ColorOutput::kDisplay ? GL_RGBA8 : GL_RGBA16F;
    t.resolve_fbo = GlFramebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, t.resolve_fbo.id());
    t.resolve_color = GlRenderbuffer::create();
    glBindRenderbuffer(GL_RENDERBUFFER, t.resolve_color.id());
    glRenderbufferStorage(GL_RENDERBUFFER, color_format, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.resolve_color.id());
    t.resolve_depth = GlRenderbuffer::create();
    glBindRenderbuffer(GL_RENDERBUFFER, t.resolve_depth.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.resolve_depth.id());
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    complete("resolve");
    if (samples > 1) {
      t.msaa_fbo = GlFramebuffer::create();
      glBindFramebuffer(GL_FRAMEBUFFER, t.msaa_fbo.id());
      t.msaa_color = GlTexture::create();
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.msaa_color.id());
      glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, color_format, width, height, GL_TRUE);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                             t.msaa_color.id(), 0);
      t.msaa_depth = GlTexture::create();
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.msaa_depth.id());
      glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_DEPTH_COMPONENT32F, width, height,
                              GL_TRUE);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE,
                             t.msaa_depth.id(), 0);
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
      complete("multisampled");
    }
    g.targets.push_back(std::move(t));
  }
  g.camera_items.buffer = GlBuffer::create();
  g.shadow_items.buffer = GlBuffer::create();
  g.unshadowed_items.buffer = GlBuffer::create();
  checkGl("framebuffer setup");
}

FrameRenderer::~FrameRenderer() {
  // A program still in use is only flagged for deletion: stop using it so
  // that deleting it (with the rest of gpu_) frees it.
  glUseProgram(0);
}

namespace {

/// Interleaved position, normal and texture coordinates (0 without) of each vertex.
std::vector<float> vertexData(const MeshPart& part) {
  std::vector<float> vertices;
  vertices.reserve(part.positions.size() * 8);
  for (std::size_t i = 0; i < part.positions.size(); ++i) {
    const glm::vec3 n = i < part.normals.size() ? part.normals[i] : glm::vec3(0.0f, 0.0f, 1.0f);
    const glm::vec2 uv = i < part.uvs.size() ? part.uvs[i] : glm::vec2(0.0f);
    vertices.insert(vertices.end(), {part.positions[i].x, part.positions[i].y, part.positions[i].z, n.x, n.y,
                                     n.z, uv.x, uv.y});
  }
  return vertices;
}

void uploadPart(const MeshPart& part, GLenum usage) {
  const std::vector<float> vertices = vertexData(part);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
               vertices.empty() ? nullptr : vertices.data(), usage);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(part.indices.size() * sizeof(std::uint32_t)),
               part.indices.empty() ? nullptr : part.indices.data(), usage);
}

glm::vec4 boundingSphere(const std::vector<MeshPart>& parts) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const MeshPart& part : parts)
    for (const glm::vec3& p : part.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  glm::vec4 sphere(0.0f);
  if (lo.x <= hi.x) {
    const glm::vec3 centre = 0.5f * (lo + hi);
    float radius = 0.0f;
    for (const MeshPart& part : parts)
      for (const glm::vec3& p : part.positions) radius = std::max(radius, glm::length(p - centre));
    sphere = glm::vec4(centre, radius);
  }
  return sphere;
}

GLint glWrap(int gltf_wrap) {
  switch (gltf_wrap) {
    case 33071:
      return GL_CLAMP_TO_EDGE;
    case 33648:
      return GL_MIRRORED_REPEAT;
    default:
      return GL_REPEAT;
  }
}

/// The GL texture for `texture`, uploaded on first use (sRGB, mipmapped,
/// trilinear, the glTF sampler's wrap modes).
GLuint uploadTexture(std::vector<GpuTexture>& textures, const std::shared_ptr<const Texture>& texture) {
  for (const GpuTexture& t : textures)
    if (!t.source.expired() && !t.source.owner_before(texture) && !texture.owner_before(t.source))
      return t.texture.id();
  if (texture->width < 1 || texture->height < 1 ||
      texture->rgba.size() !=
          4 * static_cast<std::size_t>(texture->width) * static_cast<std::size_t>(texture->height))
    throw std::logic_error("texture without its texels");
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (texture->width > max_size || texture->height > max_size)
    throw std::runtime_error("a " + std::to_string(texture->width) + "x" + std::to_string(texture->height) +
                             " texture exceeds GL_MAX_TEXTURE_SIZE " + std::to_string(max_size));
  GpuTexture t{texture, GlTexture::create()};
  glBindTexture(GL_TEXTURE_2D, t.texture.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, texture->width, texture->height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, texture->rgba.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(texture->wrap_s));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(texture->wrap_t));
  glBindTexture(GL_TEXTURE_2D, 0);
  textures.push_back(std::move(t));
  return textures.back().texture.id();
}

}  // namespace

int FrameRenderer::addModel(const Model& model) {
  std::vector<GpuPart> parts;
  std::size_t triangles = 0;
  for (const MeshPart& part : model.parts) {
    GpuPart g;
    g.base_color = part.base_color;
    g.double_sided = part.double_sided;
    g.index_count = static_cast<GLsizei>(part.indices.size());
    const bool textured = part.base_color_texture && part.uvs.size() == part.positions.size();
    if (textured) g.texture = uploadTexture(gpu_->textures, part.base_color_texture);
    g.vao = GlVertexArray::create();
    glBindVertexArray(g.vao.id());
    g.vertices = GlBuffer::create();
    glBindBuffer(GL_ARRAY_BUFFER, g.vertices.id());
    g.indices = GlBuffer::create();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices.id());
    uploadPart(part, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 8 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(10);
    glVertexAttribPointer(10, 2, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                          reinterpret_cast<const void*>(6 * sizeof(float)));
    for (GLuint location = 2; location <= 9; ++location) {
      glEnableVertexAttribArray(location);
      glVertexAttribDivisor(location, 1);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    triangles += part.triangleCount();
    parts.push_back(std::move(g));
  }
  checkGl("mesh upload");  // on failure `parts` deletes what was uploaded
  gpu_->models.push_back(std::move(parts));
  gpu_->triangles.push_back(triangles);
  gpu_->bounds.push_back(boundingSphere(model.parts));
  return static_cast<int>(gpu_->models.size() - 1);
}

void FrameRenderer::updateModel(const ModelUpdate& update) {
  std::vector<GpuPart>& parts = gpu_->models.at(static_cast<std::size_t>(update.model));
  if (parts.size() != update.parts.size())
    throw std::logic_error("FrameRenderer::updateModel: " + std::to_string(update.parts.size()) +
                           " parts for a model of " + std::to_string(parts.size()));
  std::size_t triangles = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const MeshPart& part = update.parts[i];
    // The element buffer belongs to the vertex array: bind that first.
    glBindVertexArray(parts[i].vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, parts[i].vertices.id());
    uploadPart(part, GL_STREAM_DRAW);
    parts[i].index_count = static_cast<GLsizei>(part.indices.size());
    triangles += part.triangleCount();
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  checkGl("mesh update");
  gpu_->triangles[static_cast<std::size_t>(update.model)] = triangles;
  gpu_->bounds[static_cast<std::size_t>(update.model)] = boundingSphere(update.parts);
}

std::size_t FrameRenderer::triangleCount(int model) const {
  return gpu_->triangles.at(static_cast<std::size_t>(model));
}

namespace {

/// World-space bounding sphere of an item: centre xyz, radius.
glm::dvec4 itemSphere(const DrawItem& item, const glm::vec4& sphere) {
  const glm::dvec3 centre(item.transform * glm::vec4(glm::vec3(sphere), 1.0f));
  const glm::mat3 linear(item.transform);
  const double scale = std::max({glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])});
  return glm::dvec4(centre, 1.0001 * scale * sphere.w + 1e-6);
}

/// Fills `set` with the items `keep` lists (grouped by model, and within it
/// by handedness, in the order of each group's first item, so the draw order
/// is the items' wherever no transform mirrors) and uploads them; returns the
/// triangles it holds.
std::size_t fillInstances(const FrameScene& scene, const std::vector<std::size_t>& keep,
                          const std::vector<std::size_t>& model_triangles,
                          std::vector<std::vector<std::size_t>>& by_model, InstanceSet& set) {
  for (std::vector<std::size_t>& list : by_model) list.clear();
  std::vector<InstanceBatch>& batches = set.batches;
  std::vector<float>& data = set.data;
  batches.clear();
  std::vector<std::size_t> order;  // 2 x model + mirrored
  for (std::size_t i : keep) {
    const DrawItem& item = scene.items[i];
    const bool mirrored = glm::determinant(glm::mat3(item.transform)) < 0.0f;
    const std::size_t group = 2 * static_cast<std::size_t>(item.model) + (mirrored ? 1 : 0);
    std::vector<std::size_t>& list = by_model[group];
    if (list.empty()) order.push_back(group);
    list.push_back(i);
  }
  data.clear();
  std::size_t triangles = 0, next = 0;
  for (std::size_t group : order) {
    const std::vector<std::size_t>& list = by_model[group];
    const std::size_t model = group / 2;
    batches.push_back({static_cast<int>(model), next, list.size(), group % 2 == 1});
    next += list.size();
    triangles += list.size() * model_triangles[model];
    for (std::size_t i : list) {
      const DrawItem& item = scene.items[i];
      const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(item.transform));
      const float* m = glm::value_ptr(item.transform);
      const float* n = glm::value_ptr(normal_matrix);
      const float* t = glm::value_ptr(item.tint);
      data.insert(data.end(), m, m + 16);
      data.insert(data.end(), n, n + 9);
      data.insert(data.end(), t, t + 4);
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, set.buffer.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)),
               data.empty() ? nullptr : data.data(), GL_STREAM_DRAW);
  return triangles;
}

}  // namespace

void FrameRenderer::render(const FrameScene& scene, bool with_depth, FramePixels& out,
                           FrameTimings* timings) {
  Gpu& g = *gpu_;
  auto start = std::chrono::steady_clock::now();
  for (const ModelUpdate& update : scene.updates) updateModel(update);
  const glm::dmat4 projection = projectionMatrix(scene.camera, static_cast<double>(width_) / height_);
  const glm::dmat4 view_projection_d = projection * viewMatrix(scene.camera);
  const glm::mat4 view_projection(view_projection_d);
  const Lighting& light = scene.lighting;

  // Cull on the CPU: an item whose bounding sphere lies outside the view
  // frustum draws no pixel.
  std::vector<glm::dvec4> spheres(scene.items.size());
  std::vector<std::size_t> seen;
  for (std::size_t i = 0; i < scene.items.size(); ++i) {
    spheres[i] = itemSphere(scene.items[i], g.bounds.at(static_cast<std::size_t>(scene.items[i].model)));
    if (scene.items[i].drawn &&
        !sphereOutsideFrustum(view_projection_d, glm::dvec3(spheres[i]), spheres[i].w))
      seen.push_back(i);
  }
  g.by_model.resize(2 * g.models.size());
  auto upload = [&g, &scene](InstanceSet& set, const std::vector<std::size_t>& keep) {
    return fillInstances(scene, keep, g.triangles, g.by_model, set);
  };
  // One instanced draw per part of each model. `variant` < 0: the program
  // in use draws (depth only); else the colour program of that variant, and
  // of its textured variant for a textured part, with the part's colour.
  // With `cull`, a part that is not double-sided draws its front faces only
  // (counter-clockwise, clockwise for a mirrored batch); the sun's map draws
  // both, as it always did (its bias is tuned for them).
  auto drawBatches = [&g](const InstanceSet& set, int variant, bool cull) {
    glBindBuffer(GL_ARRAY_BUFFER, set.buffer.id());
    for (const InstanceBatch& batch : set.batches) {
      if (cull) glFrontFace(batch.mirrored ? GL_CW : GL_CCW);
      for (const GpuPart& part : g.models[static_cast<std::size_t>(batch.model)]) {
        if (cull && !part.double_sided)
          glEnable(GL_CULL_FACE);
        else
          glDisable(GL_CULL_FACE);
        if (variant >= 0) {
          const ColorProgram& program = g.color[variant | (part.texture != 0 ? kTextured : 0)];
          glUseProgram(program.program.id());
          glUniform4fv(program.u_base_color, 1, glm::value_ptr(part.base_color));
          if (part.texture != 0) {
            glActiveTexture(GL_TEXTURE1);
            glBindTexture(GL_TEXTURE_2D, part.texture);
            glActiveTexture(GL_TEXTURE0);
          }
        }
        glBindVertexArray(part.vao.id());
        pointInstances(batch.first);
        glDrawElementsInstanced(GL_TRIANGLES, part.index_count, GL_UNSIGNED_INT, nullptr,
                                static_cast<GLsizei>(batch.count));
      }
    }
    glBindVertexArray(0);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
  };
  std::vector<std::size_t> unshadowed;  // seen where the sun's map does not reach

  // The sun's depth map, an orthographic view along the light fitted to what
  // the camera sees: the light-space box around the seen items' spheres,
  // extended towards the sun over every item whose sphere overlaps it (a
  // caster out of view still shades what is in view).
  glm::mat4 shadow_matrix(1.0f);
  float texel_world = 0.0f, shadow_fade = 1.0f;
  const double reach = kShadowReach * glm::length(scene.camera.target - scene.camera.eye);
  std::vector<std::size_t> shaded;  // seen within the shadows' reach
  for (std::size_t i : seen)
    if (glm::length(glm::dvec3(spheres[i]) - scene.camera.eye) - spheres[i].w <= reach) shaded.push_back(i);
  const bool shadows = light.shadows && !shaded.empty();
  if (shadows) {
    const glm::dvec3 towards_sun = glm::normalize(glm::dvec3(light.direction));
    const glm::dvec3 up =
        std::abs(towards_sun.z) > 0.999 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
    const glm::dmat4 light_view = glm::lookAt(glm::dvec3(0.0), -towards_sun, up);  // view z = towards the sun
    glm::dvec3 lo(1e300), hi(-1e300);
    for (std::size_t i : shaded) {
      const glm::dvec3 c(light_view * glm::dvec4(glm::dvec3(spheres[i]), 1.0));
      lo = glm::min(lo, c - spheres[i].w);
      hi = glm::max(hi, c + spheres[i].w);
    }
    if (shaded.size() < seen.size()) {
      const glm::dvec2 pad = kShadowFadePad * glm::dvec2(hi - lo);
      lo -= glm::dvec3(pad, 0.0);
      hi += glm::dvec3(pad, 0.0);
      shadow_fade = static_cast<float>(1.0 / (1.0 + 2.0 * kShadowFadePad));
    }
    std::vector<std::size_t> casters;
    for (std::size_t i = 0; i < scene.items.size(); ++i) {
      if (!scene.items[i].casts_shadow) continue;
      const glm::dvec3 c(light_view * glm::dvec4(glm::dvec3(spheres[i]), 1.0));
      const double r = spheres[i].w;
      if (c.x + r < lo.x || c.x - r > hi.x || c.y + r < lo.y || c.y - r > hi.y || c.z + r < lo.z) continue;
      casters.push_back(i);
      hi.z = std::max(hi.z, c.z + r);
    }
    // What lies beside the map in the light's view (its sphere outside the
    // map's rectangle, with the filter's and the normal offset's reach) looks
    // up only its lit border: drawn without the lookups, the same pixels.
    {
      const double margin =
          (2.0 + kShadowNormalOffsetTexels) * std::max(hi.x - lo.x, hi.y - lo.y) / light.shadow_map_size;
      std::vector<std::size_t> mapped;
      for (std::size_t i : seen) {
        const glm::dvec3 c(light_view * glm::dvec4(glm::dvec3(spheres[i]), 1.0));
        const double r = spheres[i].w + margin;
        const bool beside = c.x + r < lo.x || c.x - r > hi.x || c.y + r < lo.y || c.y - r > hi.y;
        (beside ? unshadowed : mapped).push_back(i);
      }
      seen.swap(mapped);
    }
    const double pad = 1e-3 * (hi.z - lo.z) + 1e-3;
    const glm::dmat4 light_projection = glm::ortho(lo.x, hi.x, lo.y, hi.y, -hi.z - pad, -lo.z + pad);
    const glm::mat4 light_view_projection(light_projection * light_view);
    const int size = light.shadow_map_size;
    texel_world = static_cast<float>(std::max(hi.x - lo.x, hi.y - lo.y) / size);
    if (g.shadow_map_size != size) {
      g.shadow_map = GlTexture::create();
      glBindTexture(GL_TEXTURE_2D, g.shadow_map.id());
      glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT,
                   nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
      const float lit[4] = {1.0f, 1.0f, 1.0f, 1.0f};  // outside the map: nothing in front of the sun
      glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, lit);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
      glBindTexture(GL_TEXTURE_2D, 0);
      g.shadow_fbo = GlFramebuffer::create();
      glBindFramebuffer(GL_FRAMEBUFFER, g.shadow_fbo.id());
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, g.shadow_map.id(), 0);
      glDrawBuffer(GL_NONE);
      glReadBuffer(GL_NONE);
      const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
      if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("shadow map framebuffer incomplete: " + hex(status));
      g.shadow_map_size = size;
    }
    upload(g.shadow_items, casters);
    glBindFramebuffer(GL_FRAMEBUFFER, g.shadow_fbo.id());
    glViewport(0, 0, size, size);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(kShadowSlopeFactor, kShadowUnits);
    glUseProgram(g.depth_program.id());
    glUniformMatrix4fv(g.depth_u_view_projection, 1, GL_FALSE, glm::value_ptr(light_view_projection));
    drawBatches(g.shadow_items, -1, false);
    glDisable(GL_POLYGON_OFFSET_FILL);
    // Clip space -> texture coordinates and depth in [0, 1].
    const glm::mat4 bias =
        glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
    shadow_matrix = bias * light_view_projection;
  }
  const std::size_t triangles = upload(g.camera_items, seen) + upload(g.unshadowed_items, unshadowed);

  out.width = width_;
  out.height = height_;
  out.inverse_projection = glm::inverse(projection);
  out.exposure = light.exposure;
  out.rgba.clear();
  out.display.clear();
  out.depth.clear();
  const std::size_t pixels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  if (timings) {
    timings->triangles = triangles;
    timings->draw = timings->resolve = timings->read_back = 0.0;
  }
  // Each output draws the frame (sharing the shadow map); the depth comes
  // with the last.
  for (std::size_t k = 0; k < g.targets.size(); ++k) {
    const ColorTarget& target = g.targets[k];
    const bool display = target.output == ColorOutput::kDisplay;
    const bool depth_here = with_depth && k + 1 == g.targets.size();
    glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? target.msaa_fbo.id() : target.resolve_fbo.id());
    glViewport(0, 0, width_, height_);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    // Alpha 0 where nothing is drawn: the sky goes there after the resolve.
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const ColorProgram& c : g.color) {
      glUseProgram(c.program.id());
      glUniformMatrix4fv(c.u_view_projection, 1, GL_FALSE, glm::value_ptr(view_projection));
      glUniform3fv(c.u_light_direction, 1, glm::value_ptr(light.direction));
      glUniform3fv(c.u_light_color, 1, glm::value_ptr(light.color));
      glUniform3fv(c.u_ambient, 1, glm::value_ptr(light.ambient));
      glUniform3fv(c.u_ground, 1, glm::value_ptr(light.ground));
      glUniform3fv(c.u_eye, 1, glm::value_ptr(glm::vec3(scene.camera.eye)));
      glUniform1i(c.u_display, display ? 1 : 0);
      glUniform1f(c.u_exposure, light.exposure);
      glUniform1f(c.u_shadow_texel, shadows ? 1.0f / static_cast<float>(light.shadow_map_size) : 0.0f);
      glUniformMatrix4fv(c.u_shadow_matrix, 1, GL_FALSE, glm::value_ptr(shadow_matrix));
      glUniform1f(c.u_normal_offset, static_cast<float>(kShadowNormalOffsetTexels) * texel_world);
      glUniform1f(c.u_shadow_fade, shadow_fade);
    }
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, shadows ? g.shadow_map.id() : 0);
    drawBatches(g.camera_items, shadows ? kShadowed : 0, true);
    drawBatches(g.unshadowed_items, 0, true);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
    if (timings) {
      glFinish();
      timings->draw += seconds(start);
      start = std::chrono::steady_clock::now();
    }

    // The sky, and with MSAA the resolve (see kSkyFragmentShader), one sample a pixel.
    glBindFramebuffer(GL_FRAMEBUFFER, target.resolve_fbo.id());
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    if (samples_ > 1) {
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, target.msaa_color.id());
    } else {
      glEnable(GL_BLEND);
      glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    }
    glUseProgram(g.sky_program.id());
    const glm::mat4 inverse_view_projection(glm::inverse(view_projection_d));
    glUniformMatrix4fv(g.sky_u_inverse_view_projection, 1, GL_FALSE, glm::value_ptr(inverse_view_projection));
    glUniform3fv(g.sky_u_horizon, 1, glm::value_ptr(light.background));
    glUniform3fv(g.sky_u_zenith, 1, glm::value_ptr(light.zenith));
    glUniform1i(g.sky_u_display, display ? 1 : 0);
    glUniform1f(g.sky_u_exposure, light.exposure);
    glBindVertexArray(g.sky_vao.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    if (samples_ > 1 && depth_here) {
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glDepthFunc(GL_LESS);
      glClear(GL_DEPTH_BUFFER_BIT);
      glUseProgram(g.depth_program.id());
      glUniformMatrix4fv(g.depth_u_view_projection, 1, GL_FALSE, glm::value_ptr(view_projection));
      drawBatches(g.camera_items, -1, true);
      drawBatches(g.unshadowed_items, -1, true);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    if (timings) {
      glFinish();
      timings->resolve += seconds(start);
      start = std::chrono::steady_clock::now();
    }

    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.resolve_fbo.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    if (display) {
      out.display.resize(4 * pixels);
      glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.display.data());
    } else {
      out.rgba.resize(4 * pixels);
      glReadPixels(0, 0, width_, height_, GL_RGBA, GL_HALF_FLOAT, out.rgba.data());
    }
    if (depth_here) {
      out.depth.resize(pixels);
      glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, out.depth.data());
    }
    if (timings) {
      timings->read_back += seconds(start);
      start = std::chrono::steady_clock::now();
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  checkGl("frame");
}

}  // namespace liondance
