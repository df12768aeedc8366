#include "liondance/offscreen/render_settings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "liondance/base/confined_path.h"
#include "liondance/base/format.h"
#include "liondance/base/json.h"
#include "liondance/offscreen/default_assets.h"

namespace liondance {

namespace {

glm::dvec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
std::array<double, 3> arr(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// Every numeric setting of the section, described once: where it lives, its
// range and unit. This one table drives reading the scene file, checking
// command-line overrides, the --resolved output and the README's table.
struct IntField {
  const char* section;  ///< "" (the render section itself) or a sub-object
  const char* key;
  int& (*get)(RenderSettings&);
  int min, max;  ///< inclusive
  const char* unit;
};
struct NumberField {
  const char* section;
  const char* key;
  double& (*get)(RenderSettings&);
  double min, max;  ///< the range
  bool open_min;    ///< min itself is not allowed
  bool open_max;    ///< max itself is not allowed
  const char* unit;
};
struct BoolField {
  const char* section;
  const char* key;
  bool& (*get)(RenderSettings&);
  const char* meaning;
};
struct VectorField {
  const char* section;
  const char* key;
  glm::dvec3& (*get)(RenderSettings&);
  bool colour;  ///< components >= 0 (linear RGB)
};

constexpr double kHuge = 1e300;

const IntField kIntFields[] = {
    {"", "width", [](RenderSettings& s) -> int& { return s.width; }, 16, 8192, "pixels"},
    {"", "height", [](RenderSettings& s) -> int& { return s.height; }, 16, 8192, "pixels"},
    {"", "samples", [](RenderSettings& s) -> int& { return s.samples; }, 1, 16,
     "MSAA samples (1, 2, 4, 8 or 16)"},
    {"light", "shadow_map_size", [](RenderSettings& s) -> int& { return s.light.shadow_map_size; }, 256, 8192,
     "texels per side of the sun's depth map"},
};

const BoolField kBoolFields[] = {
    {"light", "shadows", [](RenderSettings& s) -> bool& { return s.light.shadows; },
     "the sun casts shadows (false: the plain look)"},
};

const NumberField kNumberFields[] = {
    {"", "ground_margin", [](RenderSettings& s) -> double& { return s.ground_margin; }, 0.0, 1e4, false,
     false, "m"},
    {"camera", "fov_deg", [](RenderSettings& s) -> double& { return s.camera.fov_deg; }, 1.0, 170.0, true,
     true, "degrees"},
    {"camera", "near", [](RenderSettings& s) -> double& { return s.camera.near; }, 0.0, kHuge, true, false,
     "m"},
    {"camera", "far", [](RenderSettings& s) -> double& { return s.camera.far; }, 0.0, kHuge, true, false,
     "m"},
    {"camera", "radius", [](RenderSettings& s) -> double& { return s.camera.radius; }, 0.0, kHuge, true,
     false, "m"},
    {"camera", "height", [](RenderSettings& s) -> double& { return s.camera.height; }, -kHuge, kHuge, false,
     false, "m"},
    {"camera", "period", [](RenderSettings& s) -> double& { return s.camera.period; }, 0.0, kHuge, true,
     false, "s"},
    {"camera", "fill", [](RenderSettings& s) -> double& { return s.camera.fill; }, 0.0, 1.0, true, false,
     "fraction of the image's smaller side"},
    {"camera", "smoothing", [](RenderSettings& s) -> double& { return s.camera.smoothing; }, 0.0, 60.0, false,
     false, "s"},
    {"camera", "start_angle_deg", [](RenderSettings& s) -> double& { return s.camera.start_angle_deg; },
     -kHuge, kHuge, false, false, "degrees"},
    {"light", "exposure", [](RenderSettings& s) -> double& { return s.light.exposure; }, 0.0, 100.0, true,
     false, "scale on linear light before the PNG's tone map"},
};

const VectorField kVectorFields[] = {
    {"camera", "eye", [](RenderSettings& s) -> glm::dvec3& { return s.camera.eye; }, false},
    {"camera", "target", [](RenderSettings& s) -> glm::dvec3& { return s.camera.target; }, false},
    {"camera", "offset", [](RenderSettings& s) -> glm::dvec3& { return s.camera.offset; }, false},
    {"light", "direction", [](RenderSettings& s) -> glm::dvec3& { return s.light.direction; }, false},
    {"light", "color", [](RenderSettings& s) -> glm::dvec3& { return s.light.color; }, true},
    {"light", "ambient", [](RenderSettings& s) -> glm::dvec3& { return s.light.ambient; }, true},
    {"light", "ground", [](RenderSettings& s) -> glm::dvec3& { return s.light.ground; }, true},
    {"light", "background", [](RenderSettings& s) -> glm::dvec3& { return s.light.background; }, true},
    {"light", "zenith", [](RenderSettings& s) -> glm::dvec3& { return s.light.zenith; }, true},
};

/// Why `value` is not allowed for `f`, or "".
std::string rangeError(const IntField& f, std::int64_t value) {
  if (std::string(f.key) == "samples") {
    if (value != 1 && value != 2 && value != 4 && value != 8 && value != 16)
      return "must be 1, 2, 4, 8 or 16";
    return "";
  }
  if (value < f.min || value > f.max)
    return "must be " + std::to_string(f.min) + ".." + std::to_string(f.max) + " " + f.unit;
  return "";
}

std::string rangeError(const NumberField& f, double value) {
  const bool low = f.open_min ? !(value > f.min) : !(value >= f.min);
  const bool high = f.open_max ? !(value < f.max) : !(value <= f.max);
  if (!low && !high) return "";
  if (f.max >= kHuge) return std::string("must be ") + (f.open_min ? "> " : ">= ") + formatShort(f.min);
  return "must be in " + std::string(f.open_min ? "(" : "[") + formatShort(f.min) + ", " + formatShort(f.max) +
         (f.open_max ? ")" : "]") + " " + f.unit;
}

const IntField& intField(const char* key) {
  for (const IntField& f : kIntFields)
    if (std::string(f.key) == key) return f;
  throw std::logic_error("no render field " + std::string(key));
}

// The render section's asset fields: key, member, shipped default ("": none).
struct AssetField {
  const char* key;
  std::string AssetSettings::*member;
  const char* default_file;
};
const AssetField kAssetFields[] = {
    {"ground", &AssetSettings::ground, "ground.glb"},
    {"pole", &AssetSettings::pole, "pole.glb"},
    {"bone", &AssetSettings::bone, "bone.glb"},
    {"lion_head", &AssetSettings::lion_head, "lion_head.glb"},
    {"lion_body", &AssetSettings::lion_body, "lion_body.glb"},
    {"body_material", &AssetSettings::body_material, ""},
};

std::string assetPath(ObjectReader& reader, const std::string& key, const std::string& scene_dir,
                      const std::string& default_file) {
  const std::string given = reader.string(key, "");
  if (given.empty() && default_file.empty()) return "";
  if (given.empty()) return (std::filesystem::path(defaultAssetsDir()) / default_file).string();
  std::filesystem::path p(given);
  if (p.is_relative() && !scene_dir.empty()) p = std::filesystem::path(scene_dir) / p;
  return p.string();
}

/// Reads the table's fields that live in `section` from `reader`.
void readFields(ObjectReader& reader, const std::string& section, RenderSettings& s) {
  for (const IntField& f : kIntFields) {
    if (section != f.section) continue;
    int& v = f.get(s);
    const std::int64_t read = reader.integer(f.key, v, INT32_MIN, INT32_MAX);
    if (const std::string why = rangeError(f, read); !why.empty()) reader.fail(f.key, why);
    v = static_cast<int>(read);
  }
  for (const NumberField& f : kNumberFields) {
    if (section != f.section) continue;
    double& v = f.get(s);
    v = reader.number(f.key, v);
    if (const std::string why = rangeError(f, v); !why.empty()) reader.fail(f.key, why);
  }
  for (const BoolField& f : kBoolFields)
    if (section == f.section) f.get(s) = reader.boolean(f.key, f.get(s));
  for (const VectorField& f : kVectorFields) {
    if (section != f.section) continue;
    glm::dvec3& v = f.get(s);
    v = vec(reader.numbers<3>(f.key, arr(v)));
    if (f.colour && (v.x < 0.0 || v.y < 0.0 || v.z < 0.0))
      reader.fail(f.key, "colour components must be >= 0 (linear RGB)");
  }
}

/// The table's fields that live in `section`, as JSON.
void writeFields(const RenderSettings& settings, const std::string& section, nlohmann::json& out) {
  RenderSettings& s = const_cast<RenderSettings&>(settings);  // the getters only read here
  for (const IntField& f : kIntFields)
    if (section == f.section) out[f.key] = f.get(s);
  for (const NumberField& f : kNumberFields)
    if (section == f.section) out[f.key] = f.get(s);
  for (const BoolField& f : kBoolFields)
    if (section == f.section) out[f.key] = f.get(s);
  for (const VectorField& f : kVectorFields)
    if (section == f.section) out[f.key] = arr(f.get(s));
}

}  // namespace

const std::array<EnumName<CameraMode>, 6> kCameraModeNames{{{CameraMode::kFixed, "fixed"},
                                                            {CameraMode::kFollow, "follow"},
                                                            {CameraMode::kOrbit, "orbit"},
                                                            {CameraMode::kSide, "side"},
                                                            {CameraMode::kFront, "front"},
                                                            {CameraMode::kTop, "top"}}};

const char* toString(CameraMode mode) { return nameOf(kCameraModeNames, mode); }

void checkRenderOverride(const char* key, int value, const std::string& option) {
  if (const std::string why = rangeError(intField(key), value); !why.empty())
    throw InputError::option(option,
                             std::string(std::string(key) == "samples" ? "" : std::string(key) + " ") + why);
}

void applyRenderOverrides(const RenderOverrides& overrides, RenderSettings& settings) {
  if (overrides.width) {
    checkRenderOverride("width", *overrides.width, "--size");
    settings.width = *overrides.width;
  }
  if (overrides.height) {
    checkRenderOverride("height", *overrides.height, "--size");
    settings.height = *overrides.height;
  }
  if (overrides.samples) {
    checkRenderOverride("samples", *overrides.samples, "--samples");
    settings.samples = *overrides.samples;
  }
  if (overrides.camera) settings.camera.mode = *overrides.camera;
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
  readFields(r, "", s);
  if (const nlohmann::json* camera = r.raw("camera")) {
    ObjectReader c(*camera, scene.file, r.pointerTo("camera"));
    s.camera.mode = c.name("mode", CameraMode::kFixed, kCameraModeNames);
    readFields(c, "camera", s);
    // Relations between fields, after all of them are read.
    if (!(s.camera.far > s.camera.near)) c.fail("far", "must be > near");
    if (s.camera.mode == CameraMode::kFixed && glm::length(s.camera.eye - s.camera.target) < 1e-6)
      c.fail("eye", "must differ from target");
    if (s.camera.mode == CameraMode::kFollow && glm::length(s.camera.offset) < 1e-6)
      c.fail("offset", "must not be zero");
    c.finish();
  }
  if (const nlohmann::json* light = r.raw("light")) {
    ObjectReader l(*light, scene.file, r.pointerTo("light"));
    readFields(l, "light", s);
    if (glm::length(s.light.direction) < 1e-9) l.fail("direction", "must not be zero");
    l.finish();
  }
  const std::string scene_dir =
      scene.file.empty() ? std::string() : std::filesystem::path(scene.file).parent_path().string();
  const nlohmann::json no_assets = nlohmann::json::object();  // outlives the reader, which keeps a reference
  const nlohmann::json* assets = r.raw("assets");
  ObjectReader a(assets ? *assets : no_assets, scene.file, r.pointerTo("assets"));
  for (const AssetField& f : kAssetFields)
    s.assets.*f.member = assetPath(a, f.key, scene_dir, f.default_file);
  a.finish();
  r.finish();
  if (glm::length(s.light.direction) > 0.0) s.light.direction = glm::normalize(s.light.direction);
  return s;
}

std::string renderSettingsTable() {
  std::string out = "| field | range | unit |\n|---|---|---|\n";
  auto name = [](const char* section, const char* key) {
    return std::string("`") + (*section ? std::string(section) + "." : std::string()) + key + "`";
  };
  for (const IntField& f : kIntFields)
    out += "| " + name(f.section, f.key) + " | " +
           (std::string(f.key) == "samples" ? std::string("1, 2, 4, 8, 16")
                                            : std::to_string(f.min) + "..." + std::to_string(f.max)) +
           " | " + f.unit + " |\n";
  for (const NumberField& f : kNumberFields) {
    std::string range =
        f.max >= kHuge ? (f.min <= -kHuge ? std::string("any") : (f.open_min ? "> " : ">= ") + formatShort(f.min))
                       : std::string(f.open_min ? "(" : "[") + formatShort(f.min) + ", " + formatShort(f.max) +
                             (f.open_max ? ")" : "]");
    out += "| " + name(f.section, f.key) + " | " + range + " | " + f.unit + " |\n";
  }
  for (const BoolField& f : kBoolFields)
    out += "| " + name(f.section, f.key) + " | true, false | " + f.meaning + " |\n";
  for (const VectorField& f : kVectorFields)
    out += "| " + name(f.section, f.key) + " | " + (f.colour ? "3 numbers >= 0" : "3 numbers") + " | " +
           (f.colour ? "linear RGB" : "m, world space") + " |\n";
  return out;
}

nlohmann::json renderSettingsToJson(const RenderSettings& s) {
  nlohmann::json camera = {{"mode", toString(s.camera.mode)}};
  writeFields(s, "camera", camera);
  nlohmann::json light = nlohmann::json::object();
  writeFields(s, "light", light);
  nlohmann::json assets = nlohmann::json::object();
  for (const AssetField& f : kAssetFields) {
    const std::string& path = s.assets.*f.member;
    const std::string fallback =
        *f.default_file ? (std::filesystem::path(defaultAssetsDir()) / f.default_file).string() : "";
    if (path != fallback) assets[f.key] = path;
  }
  nlohmann::json out = nlohmann::json::object();
  writeFields(s, "", out);
  out["camera"] = camera;
  out["light"] = light;
  out["assets"] = assets;
  return out;
}

void confineSceneAssets(const Scene& scene, const RenderSettings& settings,
                        const std::vector<std::string>& assets_roots) {
  const auto render = scene.render.is_object() ? scene.render.find("assets") : scene.render.end();
  if (!scene.render.is_object() || render == scene.render.end() || !render->is_object()) return;
  std::filesystem::path scene_dir =
      scene.file.empty() ? std::filesystem::path() : std::filesystem::path(scene.file).parent_path();
  if (scene_dir.empty()) scene_dir = ".";
  std::vector<std::filesystem::path> folders{scene_dir};
  for (const std::string& root : assets_roots) folders.emplace_back(root);
  for (const AssetField& f : kAssetFields) {
    const auto given = render->find(f.key);
    if (given == render->end() || !given->is_string() || given->get<std::string>().empty()) continue;
    const std::string& path = settings.assets.*f.member;
    if (folderHolding(path, folders) >= 0) continue;
    std::string why = "\"" + given->get<std::string>() + "\" resolves to " + resolvedLocation(path).string() +
                      ", outside the scene's folder " + resolvedLocation(scene_dir).string();
    if (assets_roots.empty()) {
      why += "; name a folder that holds it with --assets-root DIR";
    } else {
      why += " and outside every --assets-root (";
      for (std::size_t i = 0; i < assets_roots.size(); ++i)
        why += (i ? ", " : "") + resolvedLocation(assets_roots[i]).string();
      why += ")";
    }
    throw InputError(scene.file, "/render/assets/" + std::string(f.key), why);
  }
}

}  // namespace liondance
