#include "frame_renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl_objects.h"
#include "liondance/base/input_error.h"
#include "render_passes.h"

namespace liondance {

namespace {

// A frame is a short sequence of passes (render_passes.h): cull, fit the
// sun's map, draw it (ShadowPass), then for each colour output draw the scene
// (ColorPass), the sky and resolve and the depth (SkyResolvePass), and read
// back. The shaders are offscreen/shaders/*.glsl (shaders.h).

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

/// A base-colour texture uploaded once, however many parts use it.
struct GpuTexture {
  std::weak_ptr<const Texture> source;
  GlTexture texture;
};

}  // namespace

// Every GL name is owned by one of these members (gl_objects.h): when the
// constructor or an upload throws part-way, what was created is deleted.
struct FrameRenderer::Gpu {
  Gpu(int width, int height, int samples, ColorOutputs outputs)
      : color(width, height, samples, outputs), sky(samples) {}
  ShadowPass shadow;
  ColorPass color;
  SkyResolvePass sky;
  // Seen by the camera, where the sun's map reaches them and where it does
  // not (drawn without the lookups); casting into the camera's view.
  InstanceSet camera_items, unshadowed_items, shadow_items;
  std::vector<std::vector<std::size_t>> by_model;  // item indices per model and handedness, reused
  GpuModels models;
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
    : width_(width), height_(height), samples_(samples) {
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
  if (!outputs.display && !outputs.linear)
    throw std::invalid_argument("FrameRenderer: no colour output asked for");
  gpu_ = std::make_unique<Gpu>(width, height, samples, outputs);
  Gpu& g = *gpu_;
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

void FrameRenderer::render(const FrameScene& scene, bool with_depth, FramePixels& out,
                           FrameTimings* timings) {
  Gpu& g = *gpu_;
  auto start = std::chrono::steady_clock::now();
  for (const ModelUpdate& update : scene.updates) updateModel(update);
  const Lighting& light = scene.lighting;
  if (light.shadows) g.shadow.resize(light.shadow_map_size);
  const glm::dmat4 projection = projectionMatrix(scene.camera, static_cast<double>(width_) / height_);
  const glm::dmat4 view_projection_d = projection * viewMatrix(scene.camera);
  const glm::mat4 view_projection(view_projection_d);

  const Culled culled = cullToFrustum(scene, g.bounds, view_projection_d);
  const SunShadow sun = fitSunShadow(scene, culled);
  g.by_model.resize(2 * g.models.size());
  auto upload = [&g, &scene](InstanceSet& set, const std::vector<std::size_t>& keep) {
    return fillInstances(scene, keep, g.triangles, g.by_model, set);
  };
  if (sun.shadows) {
    upload(g.shadow_items, sun.casters);
    g.shadow.draw(g.models, g.shadow_items, sun.light_view_projection);
  }
  const std::size_t triangles =
      upload(g.camera_items, sun.mapped) + upload(g.unshadowed_items, sun.unshadowed);

  out.width = width_;
  out.height = height_;
  out.inverse_projection = glm::inverse(projection);
  out.exposure = light.exposure;
  out.rgba.clear();
  out.display.clear();
  out.depth.clear();
  if (timings) {
    timings->triangles = triangles;
    timings->draw = timings->resolve = timings->read_back = 0.0;
  }
  // Each output draws the frame (sharing the shadow map); the depth comes
  // with the last.
  const std::vector<ColorTarget>& targets = g.color.targets();
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const ColorTarget& target = targets[k];
    const bool depth_here = with_depth && k + 1 == targets.size();
    g.color.draw(target, scene, view_projection, sun, g.shadow.map(), g.models, g.camera_items,
                 g.unshadowed_items);
    if (timings) {
      glFinish();
      timings->draw += seconds(start);
      start = std::chrono::steady_clock::now();
    }
    g.sky.draw(target, view_projection_d, light);
    if (depth_here) g.sky.drawDepth(target, view_projection, g.models, g.camera_items, g.unshadowed_items);
    if (timings) {
      glFinish();
      timings->resolve += seconds(start);
      start = std::chrono::steady_clock::now();
    }
    readBack(target, width_, height_, depth_here, out);
    if (timings) {
      timings->read_back += seconds(start);
      start = std::chrono::steady_clock::now();
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  checkGl("frame");
}

}  // namespace liondance
