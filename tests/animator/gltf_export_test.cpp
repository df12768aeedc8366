#include "liondance/animator/gltf_export.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <glm/geometric.hpp>

#include "liondance/animator/animator.h"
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
  for (const tinygltf::Node& n : model.nodes)
    if (n.name != "liondance") {
      EXPECT_GE(n.mesh, 0) << n.name;
    }
  EXPECT_EQ(model.animations.size(), 1u);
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
