#include "liondance/offscreen/render_settings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "default_assets.h"
#include "liondance/base/confined_path.h"
#include "liondance/base/format.h"
#include "liondance/base/json.h"
#include "liondance/base/settings_table.h"

namespace liondance {

namespace {

bool isSampleCount(std::int64_t n) { return n == 1 || n == 2 || n == 4 || n == 8 || n == 16; }

// Every setting of the section, described once: name, unit, range, default
// and meaning. These tables drive reading the scene file, checking
// command-line overrides, the --resolved output, `liondance scene
// --settings` and offscreen/README.md's table. Within each, the order is
// the order fields are checked in.
using R = RenderSettings;
const SettingsTable<RenderSettings> kRenderTable{
    "render",
    Wording::kWithUnit,
    {
        integer<&R::width>("width", "pixels", inRange(16, 8192), "image width (`--size` overrides)"),
        integer<&R::height>("height", "pixels", inRange(16, 8192), "image height (`--size` overrides)"),
        integer<&R::samples>("samples", "", inRange(1, 16),
                             "MSAA samples, at most the context's `GL_MAX_SAMPLES` (`--samples` overrides)",
                             "1, 2, 4, 8 or 16", isSampleCount),
        number<&R::ground_margin>("ground_margin", "m", inRange(0.0, 1e4),
                                  "how far the floor extends past the outermost poles (laid in tiles of "
                                  "about 2 m, scaled to end there exactly)"),
    }};

using C = CameraSettings;
const SettingsTable<CameraSettings> kCameraTable{
    "render.camera",
    Wording::kWithUnit,
    {
        choice<&C::mode, kCameraModeNames>("mode", "how the camera moves (see *Framing cameras*)"),
        number<&C::fov_deg>("fov_deg", "degrees", inRange(1.0, 170.0, true, true), "vertical field of view"),
        number<&C::near>("near", "m", above(0.0), "near clip distance"),
        number<&C::far>("far", "m", above(0.0), "far clip distance; must be > `near`"),
        number<&C::radius>("radius", "m", above(0.0), "orbit: circle radius")
            .withDefault("as far as the default eye"),
        number<&C::height>("height", "m", anyNumber(), "orbit: eye height above the target"),
        number<&C::period>("period", "s", above(0.0),
                           "orbit: one counter-clockwise turn (seen from above) per period"),
        number<&C::fill>("fill", "", inRange(0.0, 1.0, true, false),
                         "follow, side, front, top: the lion's bounding sphere covers this fraction of the "
                         "image's smaller side"),
        number<&C::smoothing>(
            "smoothing", "s", inRange(0.0, 60.0),
            "follow, side, front, top: σ of the centred Gaussian over the lion's centre and size (0: none)"),
        number<&C::start_angle_deg>(
            "start_angle_deg", "degrees", anyNumber(),
            "orbit: angle at t = 0, from +x towards +y (-90: in front, on the -y side)"),
        point<&C::eye>("eye", "m", "fixed: camera position; must differ from `target`")
            .withDefault("in front of the layout (-y) and above, far enough back to see all of it"),
        point<&C::target>("target", "m", "fixed: the point looked at; orbit: the centre of the circle")
            .withDefault("the layout's centre at mean pole height"),
        point<&C::offset>("offset", "m",
                          "follow: the direction from the lion to the eye (the distance frames the lion), "
                          "not zero; a still looks at `target` from `target + offset`"),
    }};

using L = LightSettings;
const SettingsTable<LightSettings> kLightTable{
    "render.light",
    Wording::kWithUnit,
    {
        integer<&L::shadow_map_size>("shadow_map_size", "texels per side of the sun's depth map",
                                     inRange(256, 8192), "the shadow map's resolution"),
        number<&L::exposure>("exposure", "", inRange(0.0, 100.0, true, false),
                             "scale on linear light before the PNG's tone map (EXR is not scaled)"),
        boolean<&L::shadows>("shadows", "",
                             "the sun casts shadows; `false` is the plain look (no shadow map)"),
        point<&L::direction>("direction", "", "towards the sun (normalised), not zero"),
        colour<&L::color>("color", "the sun's irradiance"),
        colour<&L::ambient>("ambient",
                            "fill from the sky, on surfaces facing up (hemisphere: blended with "
                            "`render.light.ground` by n_z)"),
        colour<&L::ground>("ground", "fill bounced off the ground, on surfaces facing down"),
        colour<&L::background>("background",
                               "sky colour at the horizon (and below it, past the ground's edge)"),
        colour<&L::zenith>("zenith", "sky colour straight up"),
    }};

// The asset paths as written; parseRenderSettings resolves them (kAssetFields).
using S = AssetSettings;
const SettingsTable<AssetSettings> kAssetsTable{
    "render.assets",
    Wording::kWithUnit,
    {
        text<&S::ground>("ground", "path", "floor tile mesh").withDefault("the shipped `ground.glb`"),
        text<&S::pole>("pole", "path", "pole mesh").withDefault("the shipped `pole.glb`"),
        text<&S::bone>("bone", "path", "bone mesh of the dancers").withDefault("the shipped `bone.glb`"),
        text<&S::lion_head>("lion_head", "path", "the lion's head")
            .withDefault("the shipped `lion_head.glb`"),
        text<&S::lion_body>("lion_body", "path", "the lion's fur colour (its first part's base colour)")
            .withDefault("the shipped `lion_body.glb`"),
        text<&S::body_material>(
            "body_material", "path",
            "a `.glb`/`.gltf` whose first primitive's material (`baseColorFactor`, `baseColorTexture`) "
            "dresses every part of the cloth body instead of `lion_body`'s own"),
    }};

/// Why `value` is not allowed for the integer field `f`, or "".
std::string rangeError(const Setting<RenderSettings>& f, std::int64_t value) {
  return integerReason(f, value);
}

const Setting<RenderSettings>& intField(const char* key) {
  for (const Setting<RenderSettings>& f : kRenderTable.fields)
    if (f.kind == SettingKind::kInteger && std::string(f.key) == key) return f;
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

std::string assetPath(const std::string& given, const std::string& scene_dir,
                      const std::string& default_file) {
  if (given.empty() && default_file.empty()) return "";
  if (given.empty()) return (std::filesystem::path(defaultAssetsDir()) / default_file).string();
  std::filesystem::path p(given);
  if (p.is_relative() && !scene_dir.empty()) p = std::filesystem::path(scene_dir) / p;
  return p.string();
}

}  // namespace

const std::array<EnumName<CameraMode>, 6> kCameraModeNames{{{CameraMode::kFixed, "fixed"},
                                                            {CameraMode::kFollow, "follow"},
                                                            {CameraMode::kOrbit, "orbit"},
                                                            {CameraMode::kSide, "side"},
                                                            {CameraMode::kFront, "front"},
                                                            {CameraMode::kTop, "top"}}};

const char* toString(CameraMode mode) { return nameOf(kCameraModeNames, mode); }

void checkRenderOverride(const char* key, int value, const std::string& setting) {
  if (const std::string why = rangeError(intField(key), value); !why.empty())
    throw InputError::setting(setting,
                              std::string(std::string(key) == "samples" ? "" : std::string(key) + " ") + why);
}

void applyRenderOverrides(const RenderOverrides& overrides, RenderSettings& settings) {
  if (overrides.width) {
    checkRenderOverride("width", *overrides.width, "render.size");
    settings.width = *overrides.width;
  }
  if (overrides.height) {
    checkRenderOverride("height", *overrides.height, "render.size");
    settings.height = *overrides.height;
  }
  if (overrides.samples) {
    checkRenderOverride("samples", *overrides.samples, "render.samples");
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
  readSettings(kRenderTable, r, s);
  if (const nlohmann::json* camera = r.raw("camera")) {
    ObjectReader c(*camera, scene.file, r.pointerTo("camera"));
    readSettings(kCameraTable, c, s.camera);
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
    readSettings(kLightTable, l, s.light);
    if (glm::length(s.light.direction) < 1e-9) l.fail("direction", "must not be zero");
    l.finish();
  }
  const std::string scene_dir =
      scene.file.empty() ? std::string() : std::filesystem::path(scene.file).parent_path().string();
  const nlohmann::json no_assets = nlohmann::json::object();  // outlives the reader, which keeps a reference
  const nlohmann::json* assets = r.raw("assets");
  ObjectReader a(assets ? *assets : no_assets, scene.file, r.pointerTo("assets"));
  AssetSettings given;
  readSettings(kAssetsTable, a, given);
  for (const AssetField& f : kAssetFields)
    s.assets.*f.member = assetPath(given.*f.member, scene_dir, f.default_file);
  a.finish();
  r.finish();
  if (glm::length(s.light.direction) > 0.0) s.light.direction = glm::normalize(s.light.direction);
  return s;
}

std::vector<SettingDoc> renderSettingsDocs() {
  std::vector<SettingDoc> rows = describeSettings(kRenderTable);
  for (std::vector<SettingDoc> more :
       {describeSettings(kCameraTable), describeSettings(kLightTable), describeSettings(kAssetsTable)})
    rows.insert(rows.end(), more.begin(), more.end());
  return rows;
}

nlohmann::json renderSettingsToJson(const RenderSettings& s) {
  nlohmann::json camera = nlohmann::json::object();
  settingsToJson(kCameraTable, s.camera, camera);
  nlohmann::json light = nlohmann::json::object();
  settingsToJson(kLightTable, s.light, light);
  nlohmann::json assets = nlohmann::json::object();
  for (const AssetField& f : kAssetFields) {
    const std::string& path = s.assets.*f.member;
    const std::string fallback =
        *f.default_file ? (std::filesystem::path(defaultAssetsDir()) / f.default_file).string() : "";
    if (path != fallback) assets[f.key] = path;
  }
  nlohmann::json out = nlohmann::json::object();
  settingsToJson(kRenderTable, s, out);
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
      why += "; name a folder that holds it with assets_roots";
    } else {
      why += " and outside every folder of assets_roots (";
      for (std::size_t i = 0; i < assets_roots.size(); ++i)
        why += (i ? ", " : "") + resolvedLocation(assets_roots[i]).string();
      why += ")";
    }
    throw InputError(scene.file, "/render/assets/" + std::string(f.key), why);
  }
}

}  // namespace liondance
