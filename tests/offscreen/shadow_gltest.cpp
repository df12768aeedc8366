// Shadows fall: on the demo (scenes/travel.json, its follow camera, 640x360),
// the floor where the lion's shadow must lie is darker than open floor near
// it. Where the shadow lies is found without the renderer: the lion's head
// and cloth body (their centres, so the samples sit inside the shadow, clear
// of its filtered edge) are projected along the sun's direction onto the
// floor (z = 0), and those floor points through the frame's camera into the
// picture. Open floor: floor points 1.5..4 m from that shadow, outside every
// lion point's and pole's shadow. Both kinds are kept only where the camera
// sees the floor: the ray from the eye passes no pole and no lion point.
// The same frames rendered with `light.shadows` false are the control: the
// same samples are then as bright as open floor, so the check fails when the
// shadow does not fall.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "frame_image.h"
#include "liondance/offscreen/render_job.h"
#include "liondance/offscreen/scene_view.h"
#include "test_support.h"

namespace liondance {
namespace {

// Measured on the demo (llvmpipe; the light as merged on 2026-12-14, sun 2.6,
// sky fill 0.35; the board floor; the plan of the coupled-pair rules, 274
// frames), at frames 100-260 every 20: where the camera sees the lion's
// shadow past the poles (from frame 180 on; before, the poles and the lion
// hide it), the shadow samples' brightness (PNG, tone-mapped sRGB) is
// 0.34-0.37 of open floor's with shadows, 0.88-0.97 without. A shadow must
// bring the floor to at most 0.6 of open floor's brightness in each frame
// checked: clear of both, so tuning the light or the floor's colour does not
// trip it, while a missing, faint or misplaced shadow does.
constexpr double kMaxShadowRatio = 0.6;
constexpr int kWidth = 640, kHeight = 360;
const std::vector<int> kFrames = {180, 220, 260};

struct FloorSamples {
  std::vector<glm::dvec3> shadow, open;
};

// The ray from `eye` to the floor point `f` is clear of every pole (a
// cylinder from the floor to its top, 5 cm wider) and of every lion point
// (within 0.5 m: the head, the cloth's radius, limbs).
bool visible(const glm::dvec3& eye, const glm::dvec3& f, const Scene& scene,
             const std::vector<glm::dvec3>& lion) {
  for (int k = 1; k < 200; ++k) {
    const glm::dvec3 p = f + (eye - f) * (static_cast<double>(k) / 200.0);
    for (const Pole& pole : scene.poles)
      if (p.z <= pole.height + 0.05 && std::hypot(p.x - pole.x, p.y - pole.y) < pole.radius + 0.05)
        return false;
    for (const glm::dvec3& q : lion)
      if (glm::length(p - q) < 0.5) return false;
  }
  return true;
}

// Distance in the floor plane from `p` to the segment a..b.
double distanceToSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-12), 0.0, 1.0);
  return glm::length(p - (a + t * ab));
}

FloorSamples floorSamples(const Scene& scene, const RenderSettings& s, const MotionFrame& frame,
                          const Camera& camera) {
  const glm::dvec3 sun = glm::normalize(s.light.direction);  // towards the sun
  auto onFloor = [&](const glm::dvec3& p) { return p - sun * (p.z / sun.z); };
  const std::vector<glm::dvec3> lion = lionPoints(frame);
  std::vector<glm::dvec3> casters = frame.body;
  casters.push_back(frame.lion_head.position);
  FloorSamples out;
  glm::dvec2 centre(0.0);
  for (const glm::dvec3& p : casters) {
    const glm::dvec3 f = onFloor(p);
    centre += glm::dvec2(f) / static_cast<double>(casters.size());
    if (visible(camera.eye, f, scene, lion)) out.shadow.push_back(f);
  }
  std::vector<glm::dvec2> lion_shadow;
  for (const glm::dvec3& p : lion) lion_shadow.emplace_back(onFloor(p));
  for (double dx = -4.0; dx <= 4.0; dx += 0.25)
    for (double dy = -4.0; dy <= 4.0; dy += 0.25) {
      const glm::dvec2 f = centre + glm::dvec2(dx, dy);
      bool open = glm::length(f - centre) <= 4.0;
      for (const glm::dvec2& q : lion_shadow) open = open && glm::length(f - q) > 1.5;
      for (const Pole& pole : scene.poles) {
        const glm::dvec2 base(pole.x, pole.y);
        const glm::dvec2 tip = base - glm::dvec2(sun) * (pole.height / sun.z);
        open = open && distanceToSegment(f, base, tip) > pole.radius + 0.3;
      }
      if (open && visible(camera.eye, glm::dvec3(f, 0.0), scene, lion)) out.open.emplace_back(f, 0.0);
    }
  return out;
}

// Mean brightness (the PNG's R, G, B averaged) of the 3x3 pixels around each
// point's projection; points off the picture (or by its edge) are left out.
double meanBrightness(const ImageData& image, const glm::dmat4& view_projection,
                      const std::vector<glm::dvec3>& points, int& used) {
  double sum = 0.0;
  used = 0;
  for (const glm::dvec3& p : points) {
    const glm::dvec4 clip = view_projection * glm::dvec4(p, 1.0);
    if (clip.w <= 0.0) continue;
    const int x = static_cast<int>(std::floor((clip.x / clip.w + 1.0) * 0.5 * image.width));
    const int y = static_cast<int>(std::floor((1.0 - clip.y / clip.w) * 0.5 * image.height));
    if (x < 2 || y < 2 || x > image.width - 3 || y > image.height - 3) continue;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        for (int c = 0; c < 3; ++c) sum += image.at(x + dx, y + dy, c) / 27.0;
    ++used;
  }
  return used ? sum / used : 0.0;
}

// The shadow samples' brightness over open floor's in each of kFrames (1 where
// the shadow cannot be seen, which fails the check).
std::vector<double> shadowRatios(bool shadows) {
  Scene scene = test::demoScene();
  scene.render["light"]["shadows"] = shadows;
  const Motion& motion = test::demoMotion();
  const auto dir = test::scratchDir() / (shadows ? "on" : "off");
  RenderOptions o;
  o.context.backend = Backend::kEgl;
  o.output = dir.string();
  o.render.width = kWidth;
  o.render.height = kHeight;
  std::string frames;
  for (int f : kFrames) frames += (frames.empty() ? "" : ",") + std::to_string(f);
  o.frames = frames;
  renderSequence(scene, &motion, o, nullptr);

  RenderSettings s = parseRenderSettings(scene);
  applyRenderOverrides(o.render, s);
  const std::vector<Camera> track = cameraTrack(s, &motion);
  std::vector<double> ratios;
  for (int f : kFrames) {
    const auto index = static_cast<std::size_t>(f);
    const FloorSamples samples = floorSamples(scene, s, motion.frames[index], track[index]);
    const glm::dmat4 vp =
        projectionMatrix(track[index], static_cast<double>(kWidth) / kHeight) * viewMatrix(track[index]);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", f);
    const ImageData image = readImage((dir / name).string());
    int shadow_used = 0, open_used = 0;
    const double shadow = meanBrightness(image, vp, samples.shadow, shadow_used);
    const double open = meanBrightness(image, vp, samples.open, open_used);
    // Enough of each for a mean: the cloth has 8+ control points, the open ring hundreds.
    EXPECT_GE(shadow_used, 3) << "frame " << f << ": the lion's shadow is hidden from this camera";
    EXPECT_GE(open_used, 20) << "frame " << f;
    EXPECT_GT(open, 0.05) << "frame " << f;
    const double ratio = open > 0.0 && shadow_used > 0 ? shadow / open : 1.0;
    std::printf("frame %d, shadows %s: shadow %.3f (%d samples), open floor %.3f (%d), ratio %.3f\n", f,
                shadows ? "on" : "off", shadow, shadow_used, open, open_used, ratio);
    ratios.push_back(ratio);
  }
  return ratios;
}

TEST(Shadows, FallOnTheFloorUnderTheLion) {
  for (double ratio : shadowRatios(true)) EXPECT_LE(ratio, kMaxShadowRatio);
}

// The control: without shadows the same samples are as bright as open floor,
// so the check above measures the shadow and nothing else.
TEST(Shadows, WithoutShadowsTheCheckFails) {
  for (double ratio : shadowRatios(false)) EXPECT_GT(ratio, kMaxShadowRatio);
}

}  // namespace
}  // namespace liondance
