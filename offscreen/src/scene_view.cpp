#include "liondance/offscreen/scene_view.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "default_assets.h"
#include "frame_renderer.h"
#include "liondance/animator/lion_parts.h"
#include "liondance/animator/lion_skin.h"
#include "liondance/offscreen/model.h"

namespace liondance {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The dancers' tints and limb radii are lion_parts.h's (the export draws them too).

void addDancer(const DancerPose& pose, const SceneModels& models, const glm::vec4& tint,
               std::vector<DrawItem>& items) {
  for (const Bone& bone : kBones) {
    if (models.lion_body >= 0 && isCoveredLegBone(bone)) continue;  // trousers and shoes
    const glm::dvec3& a = pose.joints[static_cast<std::size_t>(bone.parent)];
    const glm::dvec3& b = pose.joints[static_cast<std::size_t>(bone.child)];
    if (glm::length(b - a) < 1e-6) continue;
    items.push_back({models.bone, segmentTransform(a, b, dancerBoneRadius(bone)), tint});
  }
}

/// The head's parts split into the moving ones (by name, lion_parts.h)
/// and the rest; each group that has parts becomes a model (-1: none).
void addLionHead(FrameRenderer& renderer, const Model& head, SceneModels& m) {
  Model groups[4];  // by LionHeadPart
  for (const MeshPart& part : head.parts)
    groups[static_cast<int>(lionHeadPart(part.name))].parts.push_back(part);
  const Model& still = groups[static_cast<int>(LionHeadPart::kStill)];
  const Model& jaw = groups[static_cast<int>(LionHeadPart::kJaw)];
  const Model& left = groups[static_cast<int>(LionHeadPart::kEyelidLeft)];
  const Model& right = groups[static_cast<int>(LionHeadPart::kEyelidRight)];
  auto add = [&](const Model& model) { return model.parts.empty() ? -1 : renderer.addModel(model); };
  m.lion_head = add(still);
  m.lion_jaw = add(jaw);
  m.lion_eyelid_left = add(left);
  m.lion_eyelid_right = add(right);
}

/// The floor, laid in tiles of the ground mesh ([-1, 1]^2, about 2 m as laid)
/// over the layout's bounding box plus `ground_margin`: the tiles are scaled
/// to cover the rectangle exactly, so each is culled on its own and the far
/// ones get the seamless level of detail. The floor receives shadows but
/// casts none (nothing is under it).
void addFloor(const Scene& scene, const RenderSettings& settings, const SceneModels& models,
              const Camera& camera, double pixels_per_metre, std::vector<DrawItem>& items) {
  for (const glm::dmat4& placed : floorTiles(scene, settings)) {
    const glm::dvec2 c(placed[3]);
    const glm::dvec2 tile_half(placed[0][0], placed[1][1]);
    int model = models.ground;
    if (models.ground_coarse >= 0) {
      // The tile's nearest point is at least this far from the eye.
      const double distance =
          std::max(glm::length(glm::dvec3(c, 0.0) - camera.eye) - glm::length(tile_half), 1e-6);
      if (kFloorSeamWidth * tile_half.x * pixels_per_metre < kFloorSeamBelowPixels * distance)
        model = models.ground_coarse;
    }
    DrawItem tile{model, glm::mat4(placed), glm::vec4(1.0f)};
    tile.casts_shadow = false;
    items.push_back(tile);
  }
}

/// The transform turning a pole's impostor (facing -y) about its axis so
/// that it faces `towards` (horizontal; any way when that is zero).
glm::dmat4 facing(const Pole& p, glm::dvec2 towards) {
  towards = glm::length(towards) > 1e-9 ? glm::normalize(towards) : glm::dvec2(0.0, -1.0);
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(p.x, p.y, 0.0));
  glm::dmat4 turn(1.0);
  turn[0] = glm::dvec4(-towards.y, towards.x, 0.0, 0.0);
  turn[1] = glm::dvec4(-towards.x, -towards.y, 0.0, 0.0);
  return glm::scale(m * turn, glm::dvec3(p.radius, p.radius, p.height));
}

/// Every pole at its real height, scaled to its plate radius, with the
/// level of detail its plate's projected radius calls for (scene_view.h):
/// the full mesh near, the banded impostors, and the bare one farthest. An
/// impostor faces the camera and casts no shadow; a bare twin turned to the
/// sun (which the camera does not draw) casts the pole's shadow instead.
void addPoles(const Scene& scene, const RenderSettings& settings, const SceneModels& models,
              const Camera& camera, double pixels_per_metre, std::vector<DrawItem>& items) {
  const glm::dvec2 sun(settings.light.direction);
  for (const Pole& p : scene.poles) {
    const glm::dvec3 top(p.x, p.y, p.height);
    const double distance = std::max(glm::length(top - camera.eye), 1e-6);
    const double plate_pixels = p.radius * pixels_per_metre / distance;
    int impostor = -1;
    if (plate_pixels < kFarPoleBelowPixels)
      impostor = models.pole_far;
    else if (plate_pixels < kMidPoleBelowPixels)
      impostor = models.pole_mid;
    else if (plate_pixels < kCoarsePoleBelowPixels)
      impostor = models.pole_coarse;
    if (impostor < 0) {
      items.push_back({models.pole,
                       glm::mat4(glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(p.x, p.y, 0.0)),
                                            glm::dvec3(p.radius, p.radius, p.height))),
                       glm::vec4(1.0f)});
      continue;
    }
    DrawItem seen{impostor, glm::mat4(facing(p, glm::dvec2(camera.eye) - glm::dvec2(p.x, p.y))),
                  glm::vec4(1.0f)};
    seen.casts_shadow = false;
    items.push_back(seen);
    const int twin = impostor == models.pole_far || models.pole_twin < 0 ? models.pole_far : models.pole_twin;
    DrawItem shadow{twin, glm::mat4(facing(p, sun)), glm::vec4(1.0f)};
    shadow.drawn = false;
    items.push_back(shadow);
  }
}

/// The green (採青), as the glTF export places it (gltf_export.h): the rod's
/// stand, the cord while the bunch hangs, the bunch, the spat-out leaves.
void addGreen(const SceneModels& models, const MotionFrame* frame, const GreenRod* rod,
              std::vector<DrawItem>& items) {
  const GreenPose* green = frame && frame->green ? &*frame->green : nullptr;
  if (!rod && !green && (!frame || frame->leaves.empty())) return;  // no green in this motion
  const GreenLook& look = greenLook();
  const auto add = [&](int model, const Trs& trs) {
    if (model >= 0) items.push_back({model, glm::mat4(trs.matrix()), glm::vec4(1.0f)});
  };
  if (rod) {
    for (const GreenStandPiece& piece : greenStand(*rod, look))
      add(piece.kind == GreenStandPiece::kRing ? models.green_ring : models.green_rod, piece.trs);
    const Trs cord = greenCord(*rod, green, look);
    if (cord.scale.z > 0.0) add(models.green_cord, cord);
  }
  if (green && green->scale >= 1e-3) add(models.green_bunch, greenBunch(*green));
  if (frame)
    for (const LeafPose& leaf : frame->leaves) add(models.green_leaf, greenLeaf(leaf));
}

/// The stage: the poles, then the floor under them (drawn after the poles,
/// so the floor behind them fails the depth test before it is shaded).
void addStage(const Scene& scene, const RenderSettings& settings, const SceneModels& models,
              const Camera& camera, std::vector<DrawItem>& items) {
  // Pixels per metre at unit distance, for the levels of detail.
  const double pixels_per_metre = 0.5 * settings.height / std::tan(glm::radians(camera.fov_deg) / 2.0);
  addPoles(scene, settings, models, camera, pixels_per_metre, items);
  addFloor(scene, settings, models, camera, pixels_per_metre, items);
}

}  // namespace

const GreenLook& greenLook() {
  static const GreenLook look = makeGreenLook();
  return look;
}

glm::vec4 lionFurColor(const AssetSettings& assets) {
  const Model body = loadModel(assets.body_material.empty() ? assets.lion_body : assets.body_material);
  return body.parts.empty() ? glm::vec4(1.0f) : body.parts.front().base_color;
}

SceneModels loadSceneModels(FrameRenderer& renderer, const AssetSettings& assets, bool green) {
  SceneModels m;
  m.ground = renderer.addModel(loadModel(assets.ground));
  m.pole = renderer.addModel(loadModel(assets.pole));
  // Levels of detail only for the shipped meshes (a scene's own are drawn as they are).
  const std::filesystem::path shipped(defaultAssetsDir());
  if (std::filesystem::path(assets.pole) == shipped / "pole.glb") {
    m.pole_coarse = renderer.addModel(makePoleImpostor(true, kCoarsePlateCorners));
    m.pole_mid = renderer.addModel(makePoleImpostor(true, kMidPlateCorners));
    m.pole_far = renderer.addModel(makePoleImpostor(false, kFarPlateCorners));
    m.pole_twin = renderer.addModel(makePoleImpostor(false, kTwinPlateCorners));
  }
  if (std::filesystem::path(assets.ground) == shipped / "ground.glb")
    m.ground_coarse = renderer.addModel(makeGroundCoarse());
  m.bone = renderer.addModel(loadModel(assets.bone));
  addLionHead(renderer, loadModel(assets.lion_head), m);
  // The skinned meshes, shaped every frame; the cloth and trousers take the
  // body material's colour (the skin has no texture coordinates).
  const glm::vec4 fur = lionFurColor(assets);
  Model lion;
  for (const SkinnedMesh& mesh : lionSkin(MotionFrame{}, 1.0).meshes) {
    MeshPart part;
    part.name = mesh.name;
    const std::array<float, 4> c = lionMaterialColor(mesh.material);
    part.base_color = mesh.material == LionMaterial::kCloth || mesh.material == LionMaterial::kTrousers
                          ? fur
                          : glm::vec4(c[0], c[1], c[2], c[3]);
    part.double_sided = lionMaterialDoubleSided(mesh.material);
    lion.parts.push_back(part);
  }
  m.lion_body = renderer.addModel(lion);
  // The green's, last and only where there is one: a motion without one
  // uploads and draws what it did before.
  if (!green) return m;
  const GreenLook& look = greenLook();
  m.green_rod = renderer.addModel(look.rod);
  m.green_ring = renderer.addModel(look.ring);
  m.green_cord = renderer.addModel(look.cord);
  m.green_bunch = renderer.addModel(look.bunch);
  m.green_leaf = renderer.addModel(look.leaf);
  return m;
}

std::vector<glm::dmat4> floorTiles(const Scene& scene, const RenderSettings& settings) {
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
  const glm::dvec2 half = glm::max(0.5 * (hi - lo) + glm::dvec2(settings.ground_margin), glm::dvec2(0.5));
  const glm::ivec2 tiles(std::max(1, static_cast<int>(std::lround(half.x / kFloorTileHalf))),
                         std::max(1, static_cast<int>(std::lround(half.y / kFloorTileHalf))));
  const glm::dvec2 tile_half = half / glm::dvec2(tiles);
  std::vector<glm::dmat4> out;
  for (int j = 0; j < tiles.y; ++j)
    for (int i = 0; i < tiles.x; ++i) {
      const glm::dvec2 c = centre - half + tile_half * glm::dvec2(2 * i + 1, 2 * j + 1);
      out.push_back(
          glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(c, 0.0)), glm::dvec3(tile_half, 1.0)));
    }
  return out;
}

std::vector<glm::dvec3> lionPoints(const MotionFrame& frame) {
  std::vector<glm::dvec3> points(frame.head.joints.begin(), frame.head.joints.end());
  points.insert(points.end(), frame.tail.joints.begin(), frame.tail.joints.end());
  points.push_back(frame.lion_head.position);
  points.insert(points.end(), frame.body.begin(), frame.body.end());
  return points;
}

std::vector<Camera> cameraTrack(const RenderSettings& settings, const Motion* motion) {
  const CameraSettings& c = settings.camera;
  Camera base;
  base.fov_deg = c.fov_deg;
  base.near = c.near;
  base.far = c.far;
  const std::size_t n = motion ? motion->frames.size() : 1;
  std::vector<Camera> track(n, base);
  auto timeOf = [&](std::size_t i) { return motion ? motion->frames[i].time : 0.0; };
  const bool framing = c.mode != CameraMode::kFixed && c.mode != CameraMode::kOrbit;
  if (!framing || !motion || n == 0) {
    for (std::size_t i = 0; i < n; ++i) {
      Camera& camera = track[i];
      if (c.mode == CameraMode::kOrbit) {
        const double angle = glm::radians(c.start_angle_deg) + 2.0 * kPi * timeOf(i) / c.period;
        camera.target = c.target;
        camera.eye = c.target + glm::dvec3(c.radius * std::cos(angle), c.radius * std::sin(angle), c.height);
      } else if (c.mode == CameraMode::kFixed) {
        camera.eye = c.eye;
        camera.target = c.target;
      } else {
        camera.target = c.target;
        camera.eye = c.target + c.offset;
      }
    }
    return track;
  }

  // Per frame: the centre of the lion's bounding box and the radius of the
  // sphere around it holding every point.
  std::vector<glm::dvec3> centre(n);
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<glm::dvec3> points = lionPoints(motion->frames[i]);
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::dvec3& p : points) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    centre[i] = 0.5 * (lo + hi);
    double r = 0.0;
    for (const glm::dvec3& p : points) r = std::max(r, glm::length(p - centre[i]));
    radius[i] = std::max(r, 0.1);
  }
  // Centred smoothing over the whole motion: frame i's camera sees as far
  // ahead as behind, so it neither lags nor depends on which frames render.
  const double sigma = c.smoothing * motion->fps;  // frames
  if (sigma > 1e-6) {
    const auto reach = static_cast<std::ptrdiff_t>(std::ceil(3.0 * sigma));
    const auto hold = static_cast<std::ptrdiff_t>(std::ceil(2.0 * sigma));
    const auto last = static_cast<std::ptrdiff_t>(n) - 1;
    std::vector<double> held(n);
    for (std::ptrdiff_t i = 0; i <= last; ++i) {
      double m = 0.0;
      for (std::ptrdiff_t j = std::max<std::ptrdiff_t>(0, i - hold); j <= std::min(last, i + hold); ++j)
        m = std::max(m, radius[static_cast<std::size_t>(j)]);
      held[static_cast<std::size_t>(i)] = m;
    }
    std::vector<glm::dvec3> smooth_centre(n);
    std::vector<double> smooth_radius(n);
    for (std::ptrdiff_t i = 0; i <= last; ++i) {
      glm::dvec3 sc(0.0);
      double sr = 0.0, sw = 0.0;
      // Truncated at the ends and renormalised: the first and last frames
      // weigh only what exists.
      for (std::ptrdiff_t j = std::max<std::ptrdiff_t>(0, i - reach); j <= std::min(last, i + reach); ++j) {
        const double d = static_cast<double>(j - i);
        const double w = std::exp(-0.5 * d * d / (sigma * sigma));
        sc += w * centre[static_cast<std::size_t>(j)];
        sr += w * held[static_cast<std::size_t>(j)];
        sw += w;
      }
      smooth_centre[static_cast<std::size_t>(i)] = sc / sw;
      smooth_radius[static_cast<std::size_t>(i)] = sr / sw;
    }
    centre = std::move(smooth_centre);
    radius = std::move(smooth_radius);
  }

  glm::dvec2 travel(centre.back() - centre.front());
  travel = glm::length(travel) > 1e-6 ? glm::normalize(travel) : glm::dvec2(0.0, 1.0);
  constexpr double kRise = 0.35;  // tan(19°): side and front look slightly down
  glm::dvec3 direction(0.0, 0.0, 1.0);
  switch (c.mode) {
    case CameraMode::kFollow:
      direction = glm::normalize(c.offset);
      break;
    case CameraMode::kSide:
      direction = glm::normalize(glm::dvec3(travel.y, -travel.x, kRise));
      break;
    case CameraMode::kFront:
      direction = glm::normalize(glm::dvec3(travel.x, travel.y, kRise));
      break;
    default:
      break;
  }
  // The half angle of the image's smaller side, and the distance at which a
  // sphere of radius 1 covers `fill` of it.
  const double aspect = static_cast<double>(settings.width) / settings.height;
  const double half_v = glm::radians(c.fov_deg) / 2.0;
  const double half = std::min(half_v, std::atan(aspect * std::tan(half_v)));
  const double unit_distance = 1.0 / std::sin(std::atan(c.fill * std::tan(half)));
  for (std::size_t i = 0; i < n; ++i) {
    track[i].target = centre[i];
    track[i].eye = centre[i] + direction * (radius[i] * unit_distance);
  }
  return track;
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
                      const MotionFrame* frame, const Camera& camera, const GreenRod* rod) {
  FrameScene out;
  out.camera = camera;
  out.lighting.direction = glm::vec3(settings.light.direction);
  out.lighting.color = glm::vec3(settings.light.color);
  out.lighting.ambient = glm::vec3(settings.light.ambient);
  out.lighting.ground = glm::vec3(settings.light.ground);
  out.lighting.background = glm::vec3(settings.light.background);
  out.lighting.zenith = glm::vec3(settings.light.zenith);
  out.lighting.shadows = settings.light.shadows;
  out.lighting.shadow_map_size = settings.light.shadow_map_size;
  out.lighting.exposure = static_cast<float>(settings.light.exposure);

  addStage(scene, settings, models, camera, out.items);
  if (!frame) {
    addGreen(models, frame, rod, out.items);
    return out;
  }

  addDancer(frame->head, models, kHeadDancerTint, out.items);
  addDancer(frame->tail, models, kTailDancerTint, out.items);
  const glm::dmat4 head =
      glm::translate(glm::dmat4(1.0), frame->lion_head.position) * glm::mat4_cast(frame->lion_head.rotation);
  if (models.lion_head >= 0) out.items.push_back({models.lion_head, glm::mat4(head), glm::vec4(1.0f)});
  const auto moving = [&](int model, LionHeadPart part) {
    if (model < 0) return;
    const glm::dmat4 local = lionHeadPartTransform(part, frame->lion_head.jaw, frame->lion_head.eyelids);
    out.items.push_back({model, glm::mat4(head * local), glm::vec4(1.0f)});
  };
  moving(models.lion_jaw, LionHeadPart::kJaw);
  moving(models.lion_eyelid_left, LionHeadPart::kEyelidLeft);
  moving(models.lion_eyelid_right, LionHeadPart::kEyelidRight);
  if (models.lion_body >= 0) {
    const LionSkin skin = lionSkin(*frame, lionScale(scene.dancer.leg_length));
    std::vector<PosedMesh> posed = poseLionSkin(skin, lionJointTransforms(skin, *frame));
    ModelUpdate update;
    update.model = models.lion_body;
    for (std::size_t i = 0; i < posed.size(); ++i) {
      MeshPart part;
      part.name = skin.meshes[i].name;
      part.positions = std::move(posed[i].positions);
      part.normals = std::move(posed[i].normals);
      part.indices = skin.meshes[i].indices;
      update.parts.push_back(std::move(part));
    }
    out.updates.push_back(std::move(update));
    out.items.push_back({models.lion_body, glm::mat4(1.0f), glm::vec4(1.0f)});
  }
  addGreen(models, frame, rod, out.items);
  return out;
}

}  // namespace liondance
