#pragma once
// The scene file's "render" section (see offscreen/README.md): image size,
// samples, camera, light and which meshes to draw. Parsed once with the
// scene's error conventions (file + JSON pointer, unknown keys rejected).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "liondance/base/enum_names.h"
#include "liondance/base/settings_table.h"
#include "liondance/planner/scene.h"

namespace liondance {

/// fixed and orbit ignore the lion; follow, side, front and top keep the
/// whole lion in frame (scene_view.h: cameraTrack).
enum class CameraMode { kFixed, kFollow, kOrbit, kSide, kFront, kTop };
/// "fixed", "follow", "orbit", "side", "front", "top".
extern const std::array<EnumName<CameraMode>, 6> kCameraModeNames;
const char* toString(CameraMode mode);

struct CameraSettings {
  CameraMode mode = CameraMode::kFixed;
  double fov_deg = 45.0;  ///< vertical field of view, degrees, in (1, 170)
  double near = 0.05;     ///< near clip distance, metres, > 0
  double far = 200.0;     ///< far clip distance, metres, > near
  /// fixed: camera position and the point it looks at, world space, metres.
  /// Defaults from the pole layout: target at the layout's centre at mean
  /// pole height, eye in front of it (-y) and above.
  glm::dvec3 eye{0.0};
  glm::dvec3 target{0.0};
  /// follow: the direction from the lion to the eye, world axes (its length
  /// is not used: the distance frames the lion). A still looks at `target`
  /// from `target + offset`.
  glm::dvec3 offset{0.0, -6.0, 3.0};
  /// follow, side, front, top: the lion's bounding sphere covers this
  /// fraction of the image's smaller side, in (0, 1].
  double fill = 0.6;
  /// follow, side, front, top: standard deviation in seconds of the centred
  /// Gaussian that smooths the lion's centre and size over the whole motion
  /// (no lag); >= 0, 0 = no smoothing.
  double smoothing = 0.5;
  /// orbit: circles `target` at `radius` (metres) and `height` (metres above
  /// the target), one turn per `period` seconds counter-clockwise seen from
  /// above, starting at `start_angle_deg` (0 = +x, 90 = +y... default -90: in front).
  double radius = 8.0;
  double height = 3.0;
  double period = 12.0;
  double start_angle_deg = -90.0;
};

struct LightSettings {
  glm::dvec3 direction{-0.4, -0.6, 0.7};  ///< towards the sun, world space (normalised when parsed)
  glm::dvec3 color{2.6, 2.45, 2.2};       ///< sun irradiance, linear RGB
  glm::dvec3 ambient{0.35, 0.40, 0.50};   ///< fill from the sky on surfaces facing up, linear RGB
  glm::dvec3 ground{0.22, 0.19, 0.16};    ///< fill bounced off the ground on surfaces facing down, linear RGB
  glm::dvec3 background{0.45, 0.62, 0.85};  ///< sky colour at the horizon, linear RGB
  glm::dvec3 zenith{0.16, 0.32, 0.70};      ///< sky colour straight up, linear RGB
  bool shadows = true;                      ///< the sun casts shadows; false: the plain look
  int shadow_map_size = 2048;               ///< texels per side of the sun's depth map, 256..8192
  double exposure = 1.0;                    ///< scale on linear light before the PNG's tone map, > 0
};

/// Mesh files (.glb/.gltf); relative paths are relative to the scene file.
struct AssetSettings {
  std::string ground, pole, bone, lion_head, lion_body;
  /// A .glb whose first material (baseColorFactor and baseColorTexture)
  /// dresses the lion's cloth body instead of lion_body's own; "": none.
  std::string body_material;
};

struct RenderSettings {
  int width = 1280;  ///< pixels, 16..8192
  int height = 720;  ///< pixels, 16..8192
  int samples = 4;   ///< MSAA samples: 1, 2, 4, 8 or 16 (and at most GL_MAX_SAMPLES)
  CameraSettings camera;
  LightSettings light;
  AssetSettings assets;        ///< absolute or scene-relative paths; defaults are the shipped .glb files
  double ground_margin = 3.0;  ///< metres the ground extends past the outermost poles
};

/// What the command line may override; unset fields keep the scene's value.
struct RenderOverrides {
  std::optional<int> width, height, samples;
  std::optional<CameraMode> camera;
};

/// Checks each override against the same table as the scene file's field
/// (InputError naming the setting: "render.size: width must be 16..8192
/// pixels", "render.samples: ..."; the command line names its flag) and
/// applies it.
void applyRenderOverrides(const RenderOverrides& overrides, RenderSettings& settings);

/// Parses `scene.render`, filling defaults (some from the pole layout). Every
/// value is checked against one table per object (renderSettingsDocs);
/// InputError names the scene file and the field's JSON pointer.
RenderSettings parseRenderSettings(const Scene& scene);

/// The confinement rule for the scene's own asset paths (`render.assets`,
/// offscreen/README.md "Assets stay in their folder"): each one the scene
/// names must, once `..` and symbolic links are resolved, lie inside the
/// scene file's folder (the working directory for the built-in scene) or
/// inside one of `assets_roots` (the setting assets_roots; render
/// --assets-root DIR). Otherwise InputError naming the scene file, the
/// field's JSON pointer and the path.
/// The shipped default assets are not the scene's and are not checked.
void confineSceneAssets(const Scene& scene, const RenderSettings& settings,
                        const std::vector<std::string>& assets_roots);

/// The section's fields, its camera's, light's and assets' (name, unit,
/// range, default, meaning): `liondance scene --settings` and
/// offscreen/README.md's table. The same tables drive parseRenderSettings,
/// applyRenderOverrides and renderSettingsToJson.
std::vector<SettingDoc> renderSettingsDocs();

/// The section with every default filled in (for `liondance scene
/// --resolved`); parsing it again gives the same settings. Asset paths are
/// written only where the scene names its own mesh, so the output does not
/// depend on where the default assets are installed.
nlohmann::json renderSettingsToJson(const RenderSettings& settings);

}  // namespace liondance
