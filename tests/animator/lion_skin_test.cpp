// The lion's skinned meshes (lion_skin.h): the cloth covers the dancers'
// torsos and never cuts through them, over every frame of every shipped scene;
// the skinning itself is checked on its own.

#include "liondance/animator/lion_skin.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "../shipped_scenes.h"
#include "body_dimensions.h"
#include "liondance/animator/animator.h"
#include "liondance/base/closest_points.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "routine_fixture.h"
#include "test_scenes.h"

namespace liondance {
namespace {

// ---- The dancers' bodies: capsules round the motion's joints ----

struct Capsule {
  glm::dvec3 a, b;
  double radius;
  const char* what;
};

/// What the cloth must stay out of, for R = 0.95 m (scaled with R): each
/// dancer's torso (pelvis-spine-chest 0.11 m, chest-neck 0.08 m), shoulders
/// (0.06 m round the line between the shoulder joints) and hips (0.09 m
/// round the line between the hip joints), and the tail dancer's head
/// (0.10 m round neck-head). Not the head dancer's head (it is inside the
/// lion's head, in front of the cloth), the arms (the head dancer's reach
/// out to the lion's head, the tail dancer's to the head dancer's waist) or
/// the legs (they leave through the open bottom).
std::vector<Capsule> dancerBodies(const MotionFrame& f, double k) {
  std::vector<Capsule> out;
  for (int d = 0; d < 2; ++d) {
    const auto& j = d == 0 ? f.head.joints : f.tail.joints;
    out.push_back({j[kPelvis], j[kSpine], 0.11 * k,
                   d == 0 ? "head dancer's lower torso" : "tail dancer's lower torso"});
    out.push_back(
        {j[kSpine], j[kChest], 0.11 * k, d == 0 ? "head dancer's upper torso" : "tail dancer's upper torso"});
    out.push_back({j[kChest], j[kNeck], 0.08 * k, d == 0 ? "head dancer's neck" : "tail dancer's neck"});
    out.push_back({j[kLeftShoulder], j[kRightShoulder], 0.06 * k,
                   d == 0 ? "head dancer's shoulders" : "tail dancer's shoulders"});
    out.push_back(
        {j[kLeftHip], j[kRightHip], 0.09 * k, d == 0 ? "head dancer's hips" : "tail dancer's hips"});
  }
  out.push_back({f.tail.joints[kNeck], f.tail.joints[kHeadJoint], 0.10 * k, "tail dancer's head"});
  return out;
}

// ---- The check, over a whole motion ----

struct Clearance {
  double least = std::numeric_limits<double>::infinity();  ///< m, cloth surface to a body's surface
  int frame = -1;
  std::string what;
  int uncovered = 0;  ///< frames where a torso joint has no cloth above it
  std::string uncovered_what;
  std::map<std::string, double> per_body;  ///< least clearance of each body part
  std::map<std::string, int> uncovered_joints;
};

/// The cloth and fringe exactly as the renderer draws them (lionSkin +
/// poseLionSkin), every triangle against every body capsule of every frame.
Clearance clothClearance(const Motion& motion, double k,
                         const LionSkinDimensions& dims = LionSkinDimensions{}) {
  Clearance out;
  for (std::size_t fi = 0; fi < motion.frames.size(); ++fi) {
    const MotionFrame& f = motion.frames[fi];
    const LionSkin skin = lionSkin(f, k, dims);  // as buildFrame (scene_view.cpp) does
    const std::vector<PosedMesh> posed = poseLionSkin(skin, lionJointTransforms(skin, f));
    const std::vector<Capsule> bodies = dancerBodies(f, k);
    // Joints the cloth must be over: the tail dancer's back, the head dancer's upper back.
    const glm::dvec3 torso_joints[] = {f.tail.joints[kPelvis], f.tail.joints[kSpine], f.tail.joints[kChest],
                                       f.head.joints[kChest]};
    bool covered[4] = {false, false, false, false};
    for (std::size_t m = 0; m < skin.meshes.size(); ++m) {
      const LionMaterial material = skin.meshes[m].material;
      if (material != LionMaterial::kCloth && material != LionMaterial::kFringe) continue;
      const std::vector<std::uint32_t>& idx = skin.meshes[m].indices;
      const std::vector<glm::vec3>& pos = posed[m].positions;
      for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
        const glm::dvec3 a(pos[idx[t]]), b(pos[idx[t + 1]]), c(pos[idx[t + 2]]);
        const glm::dvec3 centre = (a + b + c) / 3.0;
        const double reach =
            std::max({glm::length(a - centre), glm::length(b - centre), glm::length(c - centre)});
        for (const Capsule& body : bodies) {
          // A lower bound first: most triangles are far from most capsules.
          if (pointSegmentDistance(centre, body.a, body.b) - reach - body.radius >= out.least) continue;
          const double d = segmentTriangleDistance(body.a, body.b, a, b, c) - body.radius;
          auto [it, fresh] = out.per_body.emplace(body.what, d);
          if (!fresh) it->second = std::min(it->second, d);
          if (d < out.least) {
            out.least = d;
            out.frame = static_cast<int>(fi);
            out.what =
                body.what + std::string(" / ") + skin.meshes[m].name + " triangle " + std::to_string(t / 3);
          }
        }
        if (material == LionMaterial::kCloth)
          for (int j = 0; j < 4; ++j)
            if (!covered[j] && upwardRayHits(torso_joints[j], a, b, c)) covered[j] = true;
      }
    }
    for (int j = 0; j < 4; ++j)
      if (!covered[j]) ++out.uncovered_joints[std::to_string(j)];
    for (int j = 0; j < 4; ++j)
      if (!covered[j]) {
        if (out.uncovered == 0)
          out.uncovered_what = std::string(j < 3 ? "tail dancer's " : "head dancer's ") +
                               (j == 0   ? "pelvis"
                                : j == 1 ? "spine"
                                         : "chest") +
                               " at frame " + std::to_string(fi);
        ++out.uncovered;
        break;
      }
  }
  return out;
}

/// m between the cloth (and its fringe) and a dancer's body, for R = 0.95 m.
constexpr double kClothMargin = 0.02;

std::vector<std::string> sceneFiles() { return test::shippedSceneFiles(LIONDANCE_SCENES_DIR); }

class ClothOnEveryScene : public ::testing::TestWithParam<std::string> {};

// Every frame of every shipped scene that has a path: the cloth stays at
// least kClothMargin (scaled) outside every body capsule, and the dancers'
// torsos are under it.
TEST_P(ClothOnEveryScene, CoversTheTorsosAndNeverCutsThroughThem) {
  const Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/" + GetParam());
  const Plan plan = planScene(scene);
  if (plan.status != SearchStatus::kFound) GTEST_SKIP() << GetParam() << " has no path";
  const Motion motion = animate(scene, plan, parseAnimationSettings(scene));
  const double k = scene.dancer.leg_length / kReferenceLegLength;
  const Clearance c = clothClearance(motion, k);
  std::printf("%s: %zu frames, least clearance %.4f m (%s, frame %d); %d frame(s) uncovered\n",
              GetParam().c_str(), motion.frames.size(), c.least, c.what.c_str(), c.frame, c.uncovered);
  for (const auto& [what, d] : c.per_body) std::printf("  %-28s %.4f\n", what.c_str(), d);
  for (const auto& [what, n] : c.uncovered_joints)
    std::printf("  joint %s uncovered in %d frames\n", what.c_str(), n);
  EXPECT_GE(c.least, kClothMargin * k) << c.what << " at frame " << c.frame;
  EXPECT_EQ(c.uncovered, 0) << c.uncovered_what;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ClothOnEveryScene, ::testing::ValuesIn(sceneFiles()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string name = p.param.substr(0, p.param.find('.'));
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// The same through a routine's gestures and the green: bows, the sleep's
// slump, the rise (the head dancer lifted high), the reach for the bunch.
TEST(ClothOnARoutine, CoversTheTorsosAndNeverCutsThroughThem) {
  const Scene scene = test::routineScene();
  const Motion motion = animate(scene, test::routinePlan(scene), AnimationSettings{});
  const Clearance c = clothClearance(motion, 1.0);
  std::printf("routine: %zu frames, least clearance %.4f m (%s, frame %d); %d frame(s) uncovered (%s)\n",
              motion.frames.size(), c.least, c.what.c_str(), c.frame, c.uncovered, c.uncovered_what.c_str());
  EXPECT_GE(c.least, kClothMargin) << c.what << " at frame " << c.frame;
  EXPECT_EQ(c.uncovered, 0) << c.uncovered_what;
}

// A bunch hung over the head dancer's own left pole, beside and behind the
// lion's head (as routine_competition hangs it): reaching back for it the
// lion's head must not fold the cloth's front onto the dancers.
TEST(ClothOnARoutine, StaysClearWhenTheGreenHangsBesideTheHead) {
  Scene scene = test::routineScene(120.0, 1.5);
  scene.routine->steps[9].green_pole = test::leftPole(7);  // the head dancer's left foot at the green
  const Motion motion = animate(scene, test::routinePlan(scene), AnimationSettings{});
  const Clearance c = clothClearance(motion, 1.0);
  std::printf("green beside the head: least clearance %.4f m (%s, frame %d)\n", c.least, c.what.c_str(),
              c.frame);
  EXPECT_GE(c.least, kClothMargin) << c.what << " at frame " << c.frame;
  EXPECT_EQ(c.uncovered, 0) << c.uncovered_what;
}

// The check can fail: the same cloth made narrower cuts through the dancers
// on the default scene.
TEST(ClothClearance, ANarrowerClothCutsThroughTheDancers) {
  const Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/default.json");
  const Motion motion = animate(scene, planScene(scene), parseAnimationSettings(scene));
  LionSkinDimensions narrow;
  narrow.cloth_half_width *= 0.6;
  const Clearance c = clothClearance(motion, 1.0, narrow);
  std::printf("narrow cloth: least clearance %.4f m (%s, frame %d)\n", c.least, c.what.c_str(), c.frame);
  EXPECT_LT(c.least, 0.0);
  LionSkinDimensions shallow;
  shallow.cloth_rise = -0.25;  // the ridge sunk into the backs
  EXPECT_LT(clothClearance(motion, 1.0, shallow).least, 0.0);
}

// ---- The skinning on its own ----

struct Skinned : ::testing::Test {
  Scene scene = test::laneScene();
  Motion motion = animate(scene, test::lanePlan(scene), AnimationSettings{});
  LionSkin skin = lionSkin(motion.frames.at(0), 1.0);
};

TEST_F(Skinned, WeightsAreNormalisedOverDistinctJointsAsGltfWants) {
  for (const SkinnedMesh& m : skin.meshes) {
    ASSERT_EQ(m.joints.size(), m.positions.size()) << m.name;
    ASSERT_EQ(m.weights.size(), m.positions.size()) << m.name;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      float sum = 0.0f;
      for (int i = 0; i < 4; ++i) {
        EXPECT_GE(m.weights[v][i], 0.0f);
        EXPECT_LT(m.joints[v][i], skin.joints.size());
        sum += m.weights[v][i];
        if (m.weights[v][i] == 0.0f) {
          EXPECT_EQ(m.joints[v][i], 0) << m.name << " vertex " << v;
        }
        for (int j = 0; j < i; ++j) {
          if (m.weights[v][i] > 0.0f && m.weights[v][j] > 0.0f) {
            EXPECT_NE(m.joints[v][i], m.joints[v][j]) << m.name << " vertex " << v;
          }
        }
      }
      EXPECT_NEAR(sum, 1.0f, 1e-6f);
    }
    for (std::uint32_t i : m.indices) EXPECT_LT(i, m.positions.size()) << m.name;
  }
}

// glTF's front faces wind counter-clockwise: every triangle's winding agrees
// with its vertices' normals (Blender shades a face wound against them dark,
// as it did the cloth and the shoes).
TEST_F(Skinned, TrianglesWindCounterClockwiseAroundTheirNormals) {
  for (const SkinnedMesh& m : skin.meshes) {
    int against = 0, triangles = 0;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]),
          c(m.positions[m.indices[t + 2]]);
      const glm::dvec3 n = glm::dvec3(m.normals[m.indices[t]]) + glm::dvec3(m.normals[m.indices[t + 1]]) +
                           glm::dvec3(m.normals[m.indices[t + 2]]);
      const glm::dvec3 face = glm::cross(b - a, c - a);
      if (glm::length(face) < 1e-12) continue;  // degenerate (a shoe's closed end)
      ++triangles;
      if (glm::dot(face, n) < 0.0) ++against;
    }
    EXPECT_GT(triangles, 0) << m.name;
    EXPECT_EQ(against, 0) << m.name << ": " << against << " of " << triangles
                          << " triangles wound against their normals";
  }
}

// The cloth's ends sit on the curve's ends; the ridge follows the body curve
// (a cubic B-spline of its points); the shoes stay on the feet.
TEST_F(Skinned, MeshesFollowTheirJoints) {
  for (std::size_t i = 0; i < motion.frames.size(); i += 7) {
    const MotionFrame& f = motion.frames[i];
    const std::vector<glm::dmat4> joints = lionJointTransforms(skin, f);
    ASSERT_EQ(joints.size(), skin.joints.size());
    const std::vector<PosedMesh> posed = poseLionSkin(skin, joints);
    for (std::size_t m = 0; m < skin.meshes.size(); ++m) {
      const SkinnedMesh& mesh = skin.meshes[m];
      for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        EXPECT_NEAR(glm::length(posed[m].normals[v]), 1.0f, 1e-4f);
        ASSERT_TRUE(std::isfinite(posed[m].positions[v].x));
      }
      if (mesh.name.find("_shoe") != std::string::npos) {
        const bool left = mesh.name.find(".l_") != std::string::npos;
        const DancerPose& pose = mesh.name.rfind("head.", 0) == 0 ? f.head : f.tail;
        const glm::dvec3 ankle = pose.joints[left ? kLeftAnkle : kRightAnkle];
        for (const glm::vec3& p : posed[m].positions) EXPECT_LT(glm::length(glm::dvec3(p) - ankle), 0.3);
      }
    }
    // The cloth's top row (the ridge, middle of the cross-section) starts at
    // the back of the head and ends near the tail.
    const SkinnedMesh& cloth = skin.meshes.at(0);
    ASSERT_EQ(cloth.material, LionMaterial::kCloth);
    double nearest_head = 1e9, nearest_tail = 1e9;
    for (const glm::vec3& p : posed[0].positions) {
      nearest_head = std::min(nearest_head, glm::length(glm::dvec3(p) - f.body.front()));
      nearest_tail = std::min(nearest_tail, glm::length(glm::dvec3(p) - f.body.back()));
    }
    EXPECT_LT(nearest_head, 0.05);
    EXPECT_LT(nearest_tail, 0.08);
  }
}

}  // namespace
}  // namespace liondance
