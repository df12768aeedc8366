#include "render_passes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace liondance {

namespace {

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

/// World-space bounding sphere of an item: centre xyz, radius.
glm::dvec4 itemSphere(const DrawItem& item, const glm::vec4& sphere) {
  const glm::dvec3 centre(item.transform * glm::vec4(glm::vec3(sphere), 1.0f));
  const glm::mat3 linear(item.transform);
  const double scale = std::max({glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])});
  return glm::dvec4(centre, 1.0001 * scale * sphere.w + 1e-6);
}

void checkComplete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(std::string(what) + " framebuffer incomplete: " + glHex(status));
}

ColorProgram linkColorProgram(int variant) {
  ColorProgram c;
  c.program = linkProgram(colorProgramSource(variant));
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

}  // namespace

std::string glHex(GLenum value) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", value);
  return code;
}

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

void drawBatches(const GpuModels& models, const InstanceSet& set, const ColorProgram* color, int variant,
                 bool cull) {
  glBindBuffer(GL_ARRAY_BUFFER, set.buffer.id());
  for (const InstanceBatch& batch : set.batches) {
    if (cull) glFrontFace(batch.mirrored ? GL_CW : GL_CCW);
    for (const GpuPart& part : models[static_cast<std::size_t>(batch.model)]) {
      if (cull && !part.double_sided)
        glEnable(GL_CULL_FACE);
      else
        glDisable(GL_CULL_FACE);
      if (color) {
        const ColorProgram& program = color[variant | (part.texture != 0 ? kTextured : 0)];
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
}

Culled cullToFrustum(const FrameScene& scene, const std::vector<glm::vec4>& bounds,
                     const glm::dmat4& view_projection) {
  Culled culled;
  culled.spheres.resize(scene.items.size());
  for (std::size_t i = 0; i < scene.items.size(); ++i) {
    const glm::dvec4& sphere = culled.spheres[i] =
        itemSphere(scene.items[i], bounds.at(static_cast<std::size_t>(scene.items[i].model)));
    if (scene.items[i].drawn && !sphereOutsideFrustum(view_projection, glm::dvec3(sphere), sphere.w))
      culled.seen.push_back(i);
  }
  return culled;
}

SunShadow fitSunShadow(const FrameScene& scene, const Culled& culled) {
  const Lighting& light = scene.lighting;
  const std::vector<glm::dvec4>& spheres = culled.spheres;
  SunShadow sun;
  sun.mapped = culled.seen;
  const double reach = kShadowReach * glm::length(scene.camera.target - scene.camera.eye);
  std::vector<std::size_t> shaded;  // seen within the shadows' reach
  for (std::size_t i : culled.seen)
    if (glm::length(glm::dvec3(spheres[i]) - scene.camera.eye) - spheres[i].w <= reach) shaded.push_back(i);
  sun.shadows = light.shadows && !shaded.empty();
  if (!sun.shadows) return sun;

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
  if (shaded.size() < culled.seen.size()) {
    const glm::dvec2 pad = kShadowFadePad * glm::dvec2(hi - lo);
    lo -= glm::dvec3(pad, 0.0);
    hi += glm::dvec3(pad, 0.0);
    sun.fade = static_cast<float>(1.0 / (1.0 + 2.0 * kShadowFadePad));
  }
  for (std::size_t i = 0; i < scene.items.size(); ++i) {
    if (!scene.items[i].casts_shadow) continue;
    const glm::dvec3 c(light_view * glm::dvec4(glm::dvec3(spheres[i]), 1.0));
    const double r = spheres[i].w;
    if (c.x + r < lo.x || c.x - r > hi.x || c.y + r < lo.y || c.y - r > hi.y || c.z + r < lo.z) continue;
    sun.casters.push_back(i);
    hi.z = std::max(hi.z, c.z + r);
  }
  // What lies beside the map in the light's view (its sphere outside the
  // map's rectangle, with the filter's and the normal offset's reach) looks
  // up only its lit border: drawn without the lookups, the same pixels.
  const double margin =
      (2.0 + kShadowNormalOffsetTexels) * std::max(hi.x - lo.x, hi.y - lo.y) / light.shadow_map_size;
  sun.mapped.clear();
  for (std::size_t i : culled.seen) {
    const glm::dvec3 c(light_view * glm::dvec4(glm::dvec3(spheres[i]), 1.0));
    const double r = spheres[i].w + margin;
    const bool beside = c.x + r < lo.x || c.x - r > hi.x || c.y + r < lo.y || c.y - r > hi.y;
    (beside ? sun.unshadowed : sun.mapped).push_back(i);
  }
  const double pad = 1e-3 * (hi.z - lo.z) + 1e-3;
  const glm::dmat4 light_projection = glm::ortho(lo.x, hi.x, lo.y, hi.y, -hi.z - pad, -lo.z + pad);
  sun.light_view_projection = glm::mat4(light_projection * light_view);
  sun.texel_world = static_cast<float>(std::max(hi.x - lo.x, hi.y - lo.y) / light.shadow_map_size);
  // Clip space -> texture coordinates and depth in [0, 1].
  const glm::mat4 bias =
      glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
  sun.shadow_matrix = bias * sun.light_view_projection;
  return sun;
}

ShadowPass::ShadowPass() {
  program_ = linkProgram(depthProgramSource());
  u_view_projection_ = glGetUniformLocation(program_.id(), "u_view_projection");
}

void ShadowPass::resize(int size) {
  if (size == size_) return;
  map_ = GlTexture::create();
  glBindTexture(GL_TEXTURE_2D, map_.id());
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
  fbo_ = GlFramebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, map_.id(), 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  checkComplete("shadow map");
  size_ = size;
}

void ShadowPass::draw(const GpuModels& models, const InstanceSet& casters,
                      const glm::mat4& light_view_projection) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, size_, size_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(kShadowSlopeFactor, kShadowUnits);
  glUseProgram(program_.id());
  glUniformMatrix4fv(u_view_projection_, 1, GL_FALSE, glm::value_ptr(light_view_projection));
  drawBatches(models, casters, nullptr, -1, false);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

ColorPass::ColorPass(int width, int height, int samples, ColorOutputs outputs)
    : width_(width), height_(height), samples_(samples) {
  for (int variant = 0; variant < kColorVariants; ++variant) programs_[variant] = linkColorProgram(variant);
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
    checkComplete("resolve");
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
      checkComplete("multisampled");
    }
    targets_.push_back(std::move(t));
  }
}

void ColorPass::draw(const ColorTarget& target, const FrameScene& scene, const glm::mat4& view_projection,
                     const SunShadow& sun, GLuint shadow_map, const GpuModels& models,
                     const InstanceSet& mapped, const InstanceSet& unshadowed) const {
  const Lighting& light = scene.lighting;
  const bool display = target.output == ColorOutput::kDisplay;
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? target.msaa_fbo.id() : target.resolve_fbo.id());
  glViewport(0, 0, width_, height_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // Alpha 0 where nothing is drawn: the sky goes there after the resolve.
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (const ColorProgram& c : programs_) {
    glUseProgram(c.program.id());
    glUniformMatrix4fv(c.u_view_projection, 1, GL_FALSE, glm::value_ptr(view_projection));
    glUniform3fv(c.u_light_direction, 1, glm::value_ptr(light.direction));
    glUniform3fv(c.u_light_color, 1, glm::value_ptr(light.color));
    glUniform3fv(c.u_ambient, 1, glm::value_ptr(light.ambient));
    glUniform3fv(c.u_ground, 1, glm::value_ptr(light.ground));
    glUniform3fv(c.u_eye, 1, glm::value_ptr(glm::vec3(scene.camera.eye)));
    glUniform1i(c.u_display, display ? 1 : 0);
    glUniform1f(c.u_exposure, light.exposure);
    glUniform1f(c.u_shadow_texel, sun.shadows ? 1.0f / static_cast<float>(light.shadow_map_size) : 0.0f);
    glUniformMatrix4fv(c.u_shadow_matrix, 1, GL_FALSE, glm::value_ptr(sun.shadow_matrix));
    glUniform1f(c.u_normal_offset, static_cast<float>(kShadowNormalOffsetTexels) * sun.texel_world);
    glUniform1f(c.u_shadow_fade, sun.fade);
  }
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, sun.shadows ? shadow_map : 0);
  drawBatches(models, mapped, programs_, sun.shadows ? kShadowed : 0, true);
  drawBatches(models, unshadowed, programs_, 0, true);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, 0);
}

SkyResolvePass::SkyResolvePass(int samples) : samples_(samples) {
  sky_ = linkProgram(skyProgramSource(samples));
  if (samples > 1) {  // the samples come from texture unit 0, every frame
    glUseProgram(sky_.id());
    glUniform1i(glGetUniformLocation(sky_.id(), "u_drawn"), 0);
    glUseProgram(0);
  }
  u_inverse_view_projection_ = glGetUniformLocation(sky_.id(), "u_inverse_view_projection");
  u_horizon_ = glGetUniformLocation(sky_.id(), "u_horizon");
  u_zenith_ = glGetUniformLocation(sky_.id(), "u_zenith");
  u_display_ = glGetUniformLocation(sky_.id(), "u_display");
  u_exposure_ = glGetUniformLocation(sky_.id(), "u_exposure");
  sky_vao_ = GlVertexArray::create();
  if (samples > 1) {
    depth_ = linkProgram(depthProgramSource());
    depth_u_view_projection_ = glGetUniformLocation(depth_.id(), "u_view_projection");
  }
}

void SkyResolvePass::draw(const ColorTarget& target, const glm::dmat4& view_projection,
                          const Lighting& light) const {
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
  glUseProgram(sky_.id());
  const glm::mat4 inverse_view_projection(glm::inverse(view_projection));
  glUniformMatrix4fv(u_inverse_view_projection_, 1, GL_FALSE, glm::value_ptr(inverse_view_projection));
  glUniform3fv(u_horizon_, 1, glm::value_ptr(light.background));
  glUniform3fv(u_zenith_, 1, glm::value_ptr(light.zenith));
  glUniform1i(u_display_, target.output == ColorOutput::kDisplay ? 1 : 0);
  glUniform1f(u_exposure_, light.exposure);
  glBindVertexArray(sky_vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
}

void SkyResolvePass::drawDepth(const ColorTarget& target, const glm::mat4& view_projection,
                               const GpuModels& models, const InstanceSet& mapped,
                               const InstanceSet& unshadowed) const {
  if (samples_ <= 1) return;
  glBindFramebuffer(GL_FRAMEBUFFER, target.resolve_fbo.id());
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthFunc(GL_LESS);
  glClear(GL_DEPTH_BUFFER_BIT);
  glUseProgram(depth_.id());
  glUniformMatrix4fv(depth_u_view_projection_, 1, GL_FALSE, glm::value_ptr(view_projection));
  drawBatches(models, mapped, nullptr, -1, true);
  drawBatches(models, unshadowed, nullptr, -1, true);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void readBack(const ColorTarget& target, int width, int height, bool with_depth, FramePixels& out) {
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target.resolve_fbo.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  if (target.output == ColorOutput::kDisplay) {
    out.display.resize(4 * pixels);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.display.data());
  } else {
    out.rgba.resize(4 * pixels);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_HALF_FLOAT, out.rgba.data());
  }
  if (with_depth) {
    out.depth.resize(pixels);
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, out.depth.data());
  }
}

}  // namespace liondance
