#include "liondance/offscreen/render_settings.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "liondance/offscreen/default_assets.h"
#include "liondance/base/json.h"

namespace liondance {

namespace {

glm::dvec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
std::array<double, 3> arr(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

/// A colour: three finite numbers >= 0.
glm::dvec3 color(ObjectReader& reader, const std::string& key, const glm::dvec3& fallback) {
  const glm::dvec3 c = vec(reader.numbers<3>(key, arr(fallback)));
  if (c.x < 0.0 || c.y < 0.0 || c.z < 0.0) reader.fail(key, "colour components must be >= 0 (linear RGB)");
  return c;
}

std::string assetPath(ObjectReader& reader, const std::string& key, const std::string& scene_dir,
                      const std::string& default_file) {
  const std::string given = reader.string(key, "");
  if (given.empty()) return (std::filesystem::path(defaultAssetsDir()) / default_file).string();
  std::filesystem::path p(given);
  if (p.is_relative() && !scene_dir.empty()) p = std::filesystem::path(scene_dir) / p;
  return p.string();
}

}  // namespace

const char* toString(CameraMode mode) {
  switch (mode) {
    case CameraMode::kFixed:
      return "fixed";
    case CameraMode::kFollow:
      return "follow";
    case CameraMode::kOrbit:
      return "orbit";
  }
  return "?";
}

void RenderSettings::validate(const std::string& file) const {
  auto fail = [&](const std::string& field, const std::string& why) { throw InputError(file, field, why); };
  if (width < 16 || width > 8192) fail("/render/width", "must be 16..8192 pixels");
  if (height < 16 || height > 8192) fail("/render/height", "must be 16..8192 pixels");
  if (samples != 1 && samples != 2 && samples != 4 && samples != 8 && samples != 16)
    fail("/render/samples", "must be 1, 2, 4, 8 or 16");
  if (!(camera.fov_deg > 1.0 && camera.fov_deg < 170.0))
    fail("/render/camera/fov_deg", "must be in (1, 170) degrees");
  if (!(camera.near > 0.0)) fail("/render/camera/near", "must be > 0");
  if (!(camera.far > camera.near)) fail("/render/camera/far", "must be > near");
  if (camera.mode == CameraMode::kFixed && glm::length(camera.eye - camera.target) < 1e-6)
    fail("/render/camera/eye", "must differ from target");
  if (camera.mode == CameraMode::kFollow && glm::length(camera.offset) < 1e-6)
    fail("/render/camera/offset", "must not be zero");
  if (glm::length(light.direction) < 1e-9) fail("/render/light/direction", "must not be zero");
}

RenderSettings parseRenderSettings(const Scene& scene) {
  RenderSettings s;
  // Defaults from the layout: look at its centre from the front (-y), far
  // enough back to see all of it.
  if (!scene.poles.empty()) {
    glm::dvec2 lo(1e300), hi(-1e300);
    double mean_height = 0.0;
    for (const Pole& p : scene.poles) {
      lo = glm::min(lo, glm::dvec2(p.x - p.radius, p.y - p.radius));
      hi = glm::max(hi, glm::dvec2(p.x + p.radius, p.y + p.radius));
      mean_height += p.height;
    }
    mean_height /= static_cast<double>(scene.poles.size());
    const glm::dvec2 centre = (lo + hi) * 0.5;
    const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
    const double distance = 1.2 * extent + 4.0;
    s.camera.target = {centre.x, centre.y, mean_height};
    s.camera.eye = {centre.x, centre.y - distance, mean_height + 0.5 * distance};
    s.camera.radius = distance;
  } else {
    s.camera.target = {0.0, 0.0, 1.0};
    s.camera.eye = {0.0, -8.0, 5.0};
  }

  ObjectReader r(scene.render, scene.file, "/render");
  s.width = static_cast<int>(r.integer("width", s.width, 16, 8192));
  s.height = static_cast<int>(r.integer("height", s.height, 16, 8192));
  s.samples = static_cast<int>(r.integer("samples", s.samples, 1, 16));
  s.ground_margin = r.number("ground_margin", s.ground_margin, 0.0, 1e4);
  if (const nlohmann::json* camera = r.raw("camera")) {
    ObjectReader c(*camera, scene.file, r.pointerTo("camera"));
    const std::string mode = c.string("mode", "fixed", {"fixed", "follow", "orbit"});
    s.camera.mode = mode == "follow"  ? CameraMode::kFollow
                    : mode == "orbit" ? CameraMode::kOrbit
                                      : CameraMode::kFixed;
    s.camera.fov_deg = c.number("fov_deg", s.camera.fov_deg, 1.0, 170.0);
    s.camera.near = c.positive("near", s.camera.near);
    s.camera.far = c.positive("far", s.camera.far);
    s.camera.eye = vec(c.numbers<3>("eye", arr(s.camera.eye)));
    s.camera.target = vec(c.numbers<3>("target", arr(s.camera.target)));
    s.camera.offset = vec(c.numbers<3>("offset", arr(s.camera.offset)));
    s.camera.radius = c.positive("radius", s.camera.radius);
    s.camera.height = c.number("height", s.camera.height);
    s.camera.period = c.positive("period", s.camera.period);
    s.camera.start_angle_deg = c.number("start_angle_deg", s.camera.start_angle_deg);
    c.finish();
  }
  if (const nlohmann::json* light = r.raw("light")) {
    ObjectReader l(*light, scene.file, r.pointerTo("light"));
    s.light.direction = vec(l.numbers<3>("direction", arr(s.light.direction)));
    s.light.color = color(l, "color", s.light.color);
    s.light.ambient = color(l, "ambient", s.light.ambient);
    s.light.background = color(l, "background", s.light.background);
    l.finish();
  }
  const std::string scene_dir =
      scene.file.empty() ? std::string() : std::filesystem::path(scene.file).parent_path().string();
  const nlohmann::json no_assets = nlohmann::json::object();  // outlives the reader, which keeps a reference
  const nlohmann::json* assets = r.raw("assets");
  ObjectReader a(assets ? *assets : no_assets, scene.file, r.pointerTo("assets"));
  s.assets.ground = assetPath(a, "ground", scene_dir, "ground.glb");
  s.assets.pole = assetPath(a, "pole", scene_dir, "pole.glb");
  s.assets.bone = assetPath(a, "bone", scene_dir, "bone.glb");
  s.assets.lion_head = assetPath(a, "lion_head", scene_dir, "lion_head.glb");
  s.assets.lion_body = assetPath(a, "lion_body", scene_dir, "lion_body.glb");
  a.finish();
  r.finish();
  s.validate(scene.file);
  if (glm::length(s.light.direction) > 0.0) s.light.direction = glm::normalize(s.light.direction);
  return s;
}

nlohmann::json renderSettingsToJson(const RenderSettings& s) {
  nlohmann::json camera = {{"mode", toString(s.camera.mode)},
                           {"fov_deg", s.camera.fov_deg},
                           {"near", s.camera.near},
                           {"far", s.camera.far},
                           {"eye", arr(s.camera.eye)},
                           {"target", arr(s.camera.target)},
                           {"offset", arr(s.camera.offset)},
                           {"radius", s.camera.radius},
                           {"height", s.camera.height},
                           {"period", s.camera.period},
                           {"start_angle_deg", s.camera.start_angle_deg}};
  nlohmann::json light = {{"direction", arr(s.light.direction)},
                          {"color", arr(s.light.color)},
                          {"ambient", arr(s.light.ambient)},
                          {"background", arr(s.light.background)}};
  nlohmann::json assets = nlohmann::json::object();
  const std::pair<const char*, const std::string*> named[] = {{"ground", &s.assets.ground},
                                                              {"pole", &s.assets.pole},
                                                              {"bone", &s.assets.bone},
                                                              {"lion_head", &s.assets.lion_head},
                                                              {"lion_body", &s.assets.lion_body}};
  for (const auto& [key, path] : named) {
    const std::string fallback =
        (std::filesystem::path(defaultAssetsDir()) / (std::string(key) + ".glb")).string();
    if (*path != fallback) assets[key] = *path;
  }
  return {
      {"width", s.width}, {"height", s.height}, {"samples", s.samples}, {"ground_margin", s.ground_margin},
      {"camera", camera}, {"light", light},     {"assets", assets}};
}

}  // namespace liondance
