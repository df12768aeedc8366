#include "liondance/animator/gltf_export.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "liondance/animator/animator.h"
#include "liondance/animator/lion_skin.h"
#include "test_scenes.h"

namespace liondance {
namespace {

struct Exported : ::testing::Test {
  Scene scene = test::laneScene();
  Motion motion = animate(scene, test::lanePlan(scene), AnimationSettings{});
  // One folder per test: ctest runs them in parallel.
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      (std::string("liondance_gltf_test_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::string path = (dir / "lion.glb").string();
  tinygltf::Model model;

  void SetUp() override {
    std::filesystem::create_directories(dir);
    exportGlb(path, scene, motion);
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path)) << err;
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  int node(const std::string& name) const {
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
      if (model.nodes[i].name == name) return static_cast<int>(i);
    return -1;
  }

  /// The values a channel's sampler holds for node `n` and `path_name`, as floats.
  std::vector<float> channel(int n, const std::string& path_name) const {
    for (const auto& c : model.animations.at(0).channels) {
      if (c.target_node != n || c.target_path != path_name) continue;
      const tinygltf::Accessor& a = model.accessors.at(static_cast<std::size_t>(
          model.animations[0].samplers.at(static_cast<std::size_t>(c.sampler)).output));
      const tinygltf::BufferView& v = model.bufferViews.at(static_cast<std::size_t>(a.bufferView));
      const auto* p =
          reinterpret_cast<const float*>(model.buffers.at(0).data.data() + v.byteOffset + a.byteOffset);
      return std::vector<float>(p, p + v.byteLength / sizeof(float));
    }
    return {};
  }
};

TEST_F(Exported, IsABinaryGltf) {
  std::ifstream in(path, std::ios::binary);
  char magic[4];
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "glTF");
  EXPECT_EQ(model.asset.version, "2.0");
}

TEST_F(Exported, HasANodeForEveryJointBoneTheHeadAndTheBody) {
  for (const char* dancer : {"head", "tail"})
    for (const char* joint : kJointNames)
      EXPECT_GE(node(std::string(dancer) + "." + joint), 0) << dancer << joint;
  EXPECT_GE(node("head.pelvis-spine"), 0);
  EXPECT_GE(node("lion_head"), 0);
  EXPECT_GE(node("lion_body.0"), 0);
  EXPECT_GE(node("pole.0"), 0);
  EXPECT_GE(node("head.l_thigh"), 0);
  EXPECT_GE(node("lion_body.cloth"), 0);
  // Bones, the head and the poles have meshes; joints and skin joints are
  // bare nodes; the leg bones are trousers and shoes.
  for (const tinygltf::Node& n : model.nodes) {
    const bool bone = n.name.find('-') != std::string::npos;
    if (bone || n.name.rfind("pole.", 0) == 0 || n.name == "lion_head") {
      EXPECT_GE(n.mesh, 0) << n.name;
    }
  }
  EXPECT_LT(node("head.l_knee-l_ankle"), 0);
  EXPECT_EQ(model.animations.size(), 1u);
}

/// Floats of accessor `index` (tightly packed).
std::vector<float> floats(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(index));
  const tinygltf::BufferView& v = m.bufferViews.at(static_cast<std::size_t>(a.bufferView));
  const auto* p = reinterpret_cast<const float*>(m.buffers.at(0).data.data() + v.byteOffset + a.byteOffset);
  return std::vector<float>(p, p + v.byteLength / sizeof(float));
}

// The skinned meshes, posed as a glTF viewer poses them (joint channels under
// the root, inverse bind matrices, JOINTS_0 / WEIGHTS_0), are the renderer's
// (poseLionSkin) at every frame.
TEST_F(Exported, SkinnedMeshesPoseAsTheRendererDraws) {
  ASSERT_EQ(model.skins.size(), 1u);
  const tinygltf::Skin& skin = model.skins[0];
  const LionSkin lion = lionSkin(motion.frames.front(), lionScale(scene.dancer.leg_length));
  ASSERT_EQ(skin.joints.size(), lion.joints.size());
  const std::vector<float> ibm = floats(model, skin.inverseBindMatrices);
  const glm::dmat4 up = glm::rotate(glm::dmat4(1.0), -3.14159265358979323846 / 2, glm::dvec3(1, 0, 0));
  std::size_t checked = 0;
  for (std::size_t i = 0; i < motion.frames.size(); i += 11) {
    std::vector<glm::dmat4> m(skin.joints.size());
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
      const std::vector<float> t = channel(skin.joints[j], "translation"),
                               r = channel(skin.joints[j], "rotation");
      const glm::dquat q(r[4 * i + 3], r[4 * i], r[4 * i + 1], r[4 * i + 2]);
      const glm::dmat4 world =
          up * glm::translate(glm::dmat4(1.0), glm::dvec3(t[3 * i], t[3 * i + 1], t[3 * i + 2])) *
          glm::mat4_cast(q);
      glm::dmat4 inverse_bind;
      for (int c = 0; c < 16; ++c) inverse_bind[c / 4][c % 4] = ibm[16 * j + static_cast<std::size_t>(c)];
      m[j] = world * inverse_bind;
    }
    const std::vector<PosedMesh> expected = poseLionSkin(lion, lionJointTransforms(lion, motion.frames[i]));
    for (std::size_t k = 0; k < lion.meshes.size(); ++k) {
      const int n = node(lion.meshes[k].name);
      ASSERT_GE(n, 0) << lion.meshes[k].name;
      EXPECT_EQ(model.nodes[static_cast<std::size_t>(n)].skin, 0);
      const tinygltf::Primitive& p =
          model.meshes.at(static_cast<std::size_t>(model.nodes[static_cast<std::size_t>(n)].mesh))
              .primitives.at(0);
      const std::vector<float> pos = floats(model, p.attributes.at("POSITION"));
      const std::vector<float> weights = floats(model, p.attributes.at("WEIGHTS_0"));
      const tinygltf::Accessor& ja =
          model.accessors.at(static_cast<std::size_t>(p.attributes.at("JOINTS_0")));
      const tinygltf::BufferView& jv = model.bufferViews.at(static_cast<std::size_t>(ja.bufferView));
      const auto* joints =
          reinterpret_cast<const std::uint16_t*>(model.buffers[0].data.data() + jv.byteOffset);
      ASSERT_EQ(pos.size(), 3 * expected[k].positions.size());
      for (std::size_t v = 0; v < expected[k].positions.size(); v += 5) {
        glm::dvec3 x(0.0);
        for (std::size_t c = 0; c < 4; ++c)
          x += double(weights[4 * v + c]) *
               glm::dvec3(m[joints[4 * v + c]] * glm::dvec4(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0));
        const glm::dvec3 want(up * glm::dvec4(glm::dvec3(expected[k].positions[v]), 1.0));
        EXPECT_LT(glm::length(x - want), 1e-4) << lion.meshes[k].name << " vertex " << v << " frame " << i;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000u);
}

TEST_F(Exported, ChannelsReproduceTheMotion) {
  const std::vector<float> pelvis = channel(node("tail.pelvis"), "translation");
  ASSERT_EQ(pelvis.size(), 3 * motion.frames.size());
  const std::vector<float> lion = channel(node("lion_head"), "rotation");
  ASSERT_EQ(lion.size(), 4 * motion.frames.size());
  const std::vector<float> toe = channel(node("head.l_toe"), "translation");
  for (std::size_t i = 0; i < motion.frames.size(); ++i) {
    const glm::dvec3& p = motion.frames[i].tail.joints[kPelvis];
    EXPECT_NEAR(pelvis[3 * i + 2], p.z, 1e-5);
    EXPECT_NEAR(toe[3 * i], motion.frames[i].head.joints[kLeftToe].x, 1e-5);
    const glm::dquat& q = motion.frames[i].lion_head.rotation;
    // The same rotation (q and −q are one rotation).
    const double dot =
        lion[4 * i] * q.x + lion[4 * i + 1] * q.y + lion[4 * i + 2] * q.z + lion[4 * i + 3] * q.w;
    EXPECT_NEAR(std::abs(dot), 1.0, 1e-5);
  }
}

TEST_F(Exported, SameMotionSameBytes) {
  const std::string again = (dir / "again.glb").string();
  exportGlb(again, scene, motion);
  std::ifstream a(path, std::ios::binary), b(again, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(a)), {}), sb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_EQ(sa, sb);
}

}  // namespace
}  // namespace liondance
