#include "liondance/offscreen/scene_view.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "liondance/offscreen/model.h"

namespace liondance {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Tints multiply the assets' base colours (linear RGB).
const glm::vec4 kHeadDancerTint{0.75f, 0.12f, 0.08f, 1.0f};
const glm::vec4 kTailDancerTint{0.85f, 0.62f, 0.12f, 1.0f};
constexpr double kTorsoRadius = 0.11;  ///< m, pelvis to neck
constexpr double kLimbRadius = 0.05;   ///< m, arms, legs, neck
constexpr double kClothRadius = 0.30;  ///< m, the lion's cloth body

bool isTorso(const Bone& bone) {
  return (bone.parent == kPelvis && bone.child == kSpine) || (bone.parent == kSpine && bone.child == kChest);
}

void addDancer(const DancerPose& pose, const SceneModels& models, const glm::vec4& tint,
               std::vector<DrawItem>& items) {
  for (const Bone& bone : kBones) {
    const glm::dvec3& a = pose.joints[static_cast<std::size_t>(bone.parent)];
    const glm::dvec3& b = pose.joints[static_cast<std::size_t>(bone.child)];
    if (glm::length(b - a) < 1e-6) continue;
    items.push_back({models.bone, segmentTransform(a, b, isTorso(bone) ? kTorsoRadius : kLimbRadius), tint});
  }
}

}  // namespace

SceneModels loadSceneModels(FrameRenderer& renderer, const AssetSettings& assets) {
  SceneModels m;
  m.ground = renderer.addModel(loadModel(assets.ground));
  m.pole = renderer.addModel(loadModel(assets.pole));
  m.bone = renderer.addModel(loadModel(assets.bone));
  m.lion_head = renderer.addModel(loadModel(assets.lion_head));
  m.lion_body = renderer.addModel(loadModel(assets.lion_body));
  return m;
}

glm::dvec3 lionCentre(const MotionFrame& frame) {
  return 0.5 * (frame.head.joints[kPelvis] + frame.tail.joints[kPelvis]);
}

Camera cameraAt(const RenderSettings& settings, double time, const MotionFrame* frame) {
  const CameraSettings& c = settings.camera;
  Camera camera;
  camera.fov_deg = c.fov_deg;
  camera.near = c.near;
  camera.far = c.far;
  switch (c.mode) {
    case CameraMode::kFixed:
      camera.eye = c.eye;
      camera.target = c.target;
      break;
    case CameraMode::kFollow:
      camera.target = frame ? lionCentre(*frame) : c.target;
      camera.eye = camera.target + c.offset;
      break;
    case CameraMode::kOrbit: {
      const double angle = glm::radians(c.start_angle_deg) + 2.0 * kPi * time / c.period;
      camera.target = c.target;
      camera.eye = c.target + glm::dvec3(c.radius * std::cos(angle), c.radius * std::sin(angle), c.height);
      break;
    }
  }
  return camera;
}

glm::mat4 segmentTransform(const glm::dvec3& a, const glm::dvec3& b, double radius) {
  const glm::dvec3 axis = b - a;
  const double length = glm::length(axis);
  const glm::dvec3 z = axis / length;
  // Any unit x perpendicular to z; the cylinder is round, so which one is free.
  const glm::dvec3 helper = std::abs(z.z) < 0.9 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(1.0, 0.0, 0.0);
  const glm::dvec3 x = glm::normalize(glm::cross(helper, z));
  const glm::dvec3 y = glm::cross(z, x);
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(x * radius, 0.0);
  m[1] = glm::dvec4(y * radius, 0.0);
  m[2] = glm::dvec4(axis, 0.0);
  m[3] = glm::dvec4(a, 1.0);
  return glm::mat4(m);
}

FrameScene buildFrame(const Scene& scene, const RenderSettings& settings, const SceneModels& models,
                      const MotionFrame* frame, double time) {
  FrameScene out;
  out.camera = cameraAt(settings, time, frame);
  out.lighting.direction = glm::vec3(settings.light.direction);
  out.lighting.color = glm::vec3(settings.light.color);
  out.lighting.ambient = glm::vec3(settings.light.ambient);
  out.lighting.background = glm::vec3(settings.light.background);

  glm::dvec2 lo(0.0), hi(0.0);
  if (!scene.poles.empty()) {
    lo = glm::dvec2(1e300);
    hi = glm::dvec2(-1e300);
    for (const Pole& p : scene.poles) {
      lo = glm::min(lo, glm::dvec2(p.x - p.radius, p.y - p.radius));
      hi = glm::max(hi, glm::dvec2(p.x + p.radius, p.y + p.radius));
    }
  }
  const glm::dvec2 centre = 0.5 * (lo + hi);
  const glm::dvec2 half = 0.5 * (hi - lo) + glm::dvec2(settings.ground_margin);
  out.items.push_back({models.ground,
                       glm::mat4(glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(centre, 0.0)),
                                            glm::dvec3(std::max(half.x, 0.5), std::max(half.y, 0.5), 1.0))),
                       glm::vec4(1.0f)});
  for (const Pole& p : scene.poles)
    out.items.push_back({models.pole,
                         glm::mat4(glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(p.x, p.y, 0.0)),
                                              glm::dvec3(p.radius, p.radius, p.height))),
                         glm::vec4(1.0f)});
  if (!frame) return out;

  addDancer(frame->head, models, kHeadDancerTint, out.items);
  addDancer(frame->tail, models, kTailDancerTint, out.items);
  const glm::dmat4 head =
      glm::translate(glm::dmat4(1.0), frame->lion_head.position) * glm::mat4_cast(frame->lion_head.rotation);
  out.items.push_back({models.lion_head, glm::mat4(head), glm::vec4(1.0f)});
  for (std::size_t i = 0; i + 1 < frame->body.size(); ++i) {
    if (glm::length(frame->body[i + 1] - frame->body[i]) < 1e-6) continue;
    // Tapers towards the tail.
    const double taper = 1.0 - 0.4 * static_cast<double>(i) / static_cast<double>(frame->body.size());
    out.items.push_back({models.lion_body,
                         segmentTransform(frame->body[i], frame->body[i + 1], kClothRadius * taper),
                         glm::vec4(1.0f)});
  }
  return out;
}

}  // namespace liondance
