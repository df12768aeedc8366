#pragma once
// What one frame shows: the ground, every pole (its real height and plate
// radius), both dancers' bones, the lion's head and cloth body, seen by the
// render section's camera at the frame's time.

#include "liondance/animator/motion.h"
#include "liondance/offscreen/frame_renderer.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/planner/scene.h"

namespace liondance {

/// Model indices in a FrameRenderer, one per asset.
struct SceneModels {
  int ground = -1, pole = -1, bone = -1, lion_head = -1, lion_body = -1;
};

/// Loads the assets named by `settings` (InputError naming a bad file) and
/// uploads them.
SceneModels loadSceneModels(FrameRenderer& renderer, const AssetSettings& assets);

/// The point the follow camera tracks: the midpoint of the two pelvises.
glm::dvec3 lionCentre(const MotionFrame& frame);

/// The camera at `time` seconds; `frame` is null for a still of the poles.
Camera cameraAt(const RenderSettings& settings, double time, const MotionFrame* frame);

/// Everything drawn at one frame; `frame` null draws only ground and poles.
FrameScene buildFrame(const Scene& scene, const RenderSettings& settings, const SceneModels& models,
                      const MotionFrame* frame, double time);

/// Model matrix placing the unit cylinder (radius 1, z from 0 to 1) of the
/// default assets between `a` and `b` with `radius`; metres, world space.
glm::mat4 segmentTransform(const glm::dvec3& a, const glm::dvec3& b, double radius);

}  // namespace liondance
