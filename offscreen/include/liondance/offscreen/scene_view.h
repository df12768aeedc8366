#pragma once
// What one frame shows: the ground, every pole (its real height and plate
// radius), both dancers' bones, the lion's head and cloth body, seen by the
// render section's camera at the frame's time.

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "liondance/animator/gltf_export.h"
#include "liondance/animator/motion.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/planner/scene.h"

namespace liondance {

// The renderer's types (frame_renderer.h, private to offscreen/src).
struct Camera;
struct FrameScene;
class FrameRenderer;

/// Model indices in a FrameRenderer, one per asset. Levels of detail, made
/// only when the scene uses the shipped mesh (-1: none): `pole_coarse` and
/// `pole_mid` (banded impostors), `pole_far` (the bare one) and `pole_twin`
/// (bare, casting the shadow of a coarse or mid impostor) for the poles,
/// `ground_coarse` (the floor tile without seams) for the far floor.
/// The lion head's moving parts (default_assets.h: the jaw, the eyelids) are
/// models of their own when its file has them (-1: none; `lion_head` is then
/// the whole head, drawn as one piece). `lion_body` is the lion's skinned
/// meshes (lion_skin.h: cloth, fringe, trousers, shoes), reshaped every frame;
/// the cloth and the trousers take the colour of the scene's body material.
/// The green's (greenLook()) are always loaded, and drawn only for a motion
/// that has a green (-1: not loaded, not drawn).
struct SceneModels {
  int ground = -1, pole = -1, pole_coarse = -1, bone = -1, lion_head = -1, lion_body = -1;
  int lion_jaw = -1, lion_eyelid_left = -1, lion_eyelid_right = -1;
  int pole_far = -1, ground_coarse = -1, pole_mid = -1, pole_twin = -1;
  int green_rod = -1, green_ring = -1, green_cord = -1, green_bunch = -1, green_leaf = -1;
};

/// The poles' levels of detail, by the radius in pixels their plate projects
/// to. Each impostor (default_assets.h) is turned to face the camera: the
/// post's outline is exact (a cylinder's silhouette is a band of its width)
/// and the plate a polygon with the disc's area, whose outline stays within
/// 0.76 px of the circle's in its range (plateImpostorRadius). Triangles
/// matter: llvmpipe pays per triangle (setup and binning) as much as for a
/// few pixels, and the field's camera sees 2 000–2 700 poles, most of them
/// far. Below kCoarsePoleBelowPixels the banded impostor with an 8-cornered
/// plate (12 triangles; the full mesh has 90–216); below kMidPoleBelowPixels
/// the same with 6 corners (10); below kFarPoleBelowPixels the bare post
/// with a 4-cornered plate (4). The impostors cast no shadow: a bare twin
/// turned to the sun does, with a 6-cornered plate (`pole_twin`, 6
/// triangles), the far poles' twin being their own impostor.
constexpr double kCoarsePoleBelowPixels = 14.0;
constexpr double kMidPoleBelowPixels = 7.5;
constexpr double kFarPoleBelowPixels = 3.0;
constexpr int kCoarsePlateCorners = 8;
constexpr int kMidPlateCorners = 6;
constexpr int kFarPlateCorners = 4;
constexpr int kTwinPlateCorners = 6;
/// Half the side of a floor tile as laid (m): tiles are about 2 m square.
constexpr double kFloorTileHalf = 1.0;
/// A floor tile whose nearest point is so far that its seams project under
/// this many pixels wide is drawn without them.
constexpr double kFloorSeamBelowPixels = 1.0;

/// The colour of the lion's cloth and trousers: the first part's base colour
/// of `body_material`, else of `lion_body` (InputError naming a bad file).
/// The renderer's and the glTF export's (liondance animate --glb).
glm::vec4 lionFurColor(const AssetSettings& assets);

/// The green's meshes and sizes (採青), built in code (default_assets.h),
/// once: what the renderer draws and `animate --glb` exports (ExportLook::green).
const GreenLook& greenLook();

/// Loads the assets named by `settings` (InputError naming a bad file) and
/// uploads them, with the coarse pole when the pole is the default asset,
/// and the green's meshes only when `green` (a motion with a green's rod):
/// a renderer without a green holds what it held before the routine.
SceneModels loadSceneModels(FrameRenderer& renderer, const AssetSettings& assets, bool green = false);

/// The floor's tiles as the renderer lays them (every level of detail alike):
/// the model matrix, translate · scale, of each ground tile ([-1, 1]^2 at
/// z = 0) covering the layout's bounding box plus `ground_margin`, in tiles of
/// about 2 m (kFloorTileHalf). For the glTF export; a test holds it to what
/// buildFrame draws.
std::vector<glm::dmat4> floorTiles(const Scene& scene, const RenderSettings& settings);

/// The points a framing camera keeps in the picture: every joint of both
/// dancers, the lion's head and the cloth body's control points. World space, m.
std::vector<glm::dvec3> lionPoints(const MotionFrame& frame);

/// The camera of every frame of `motion` (one camera, at t = 0, when `motion`
/// is null: a still). Framing modes (follow, side, front, top) look at the
/// lion's centre, the middle of the points' bounding box, from a distance at
/// which the points' bounding sphere covers `camera.fill` of the image's
/// smaller side; centre and radius are smoothed over the whole motion by a
/// centred Gaussian (`camera.smoothing` seconds; the radius after a moving
/// maximum over ±2 σ, so it never shrinks under the lion), which neither lags
/// nor cuts. Directions: follow along `camera.offset`; side from the right of
/// the lion's travel (first to last frame's centre, +y when it does not
/// move), front from ahead of it looking back, both 19° above; top from
/// straight above. A frame's camera depends only on the motion, so any
/// subset of frames (shards, --frames) renders the same pictures.
std::vector<Camera> cameraTrack(const RenderSettings& settings, const Motion* motion);

/// Everything drawn at one frame seen by `camera`; `frame` null draws only
/// ground and poles. With a frame, the lion's skinned meshes posed for it
/// (lionSkin, lionJointTransforms, poseLionSkin: what the cloth tests check)
/// are the scene's update of `models.lion_body`; the dancers' legs below the
/// hips are those meshes, not bones. The green (motion 1.3), after the lion:
/// with `rod` (Motion::green_rod) its stand (greenStand) and, while the
/// frame's green is on the rod, the cord (greenCord); the frame's green
/// (greenBunch) unless its scale is under 1e-3; each leaf of its spray
/// (greenLeaf). All cast and receive shadows. Without any, the items are
/// those of a motion before 1.3.
FrameScene buildFrame(const Scene& scene, const RenderSettings& settings, const SceneModels& models,
                      const MotionFrame* frame, const Camera& camera, const GreenRod* rod = nullptr);

/// Model matrix placing the unit cylinder (radius 1, z from 0 to 1) of the
/// default assets between `a` and `b` with `radius`; metres, world space.
glm::mat4 segmentTransform(const glm::dvec3& a, const glm::dvec3& b, double radius);

}  // namespace liondance
