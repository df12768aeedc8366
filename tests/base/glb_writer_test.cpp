#include "liondance/base/glb_writer.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstring>

namespace liondance {
namespace {

/// A triangle with a material, under a parent node, with one rotation channel.
std::string encodeTriangle() {
  GlbWriter w("glb_writer_test");
  const int p = w.addFloats({0, 0, 0, 1, 0, 0, 0, 2, 0}, 3, 3, GlbTarget::kVertices, true);
  const int n = w.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1}, 3, 3, GlbTarget::kVertices, false);
  const int i = w.addIndices(std::vector<std::uint16_t>{0, 1, 2});  // 6 bytes: the next view is padded
  GlbMaterial m;
  m.name = "red";
  m.base_color = {1.0, 0.0, 0.0, 1.0};
  GlbNode child;
  child.name = "triangle";
  child.mesh = w.addMesh("triangle", p, n, i, w.addMaterial(m));
  const int c = w.addNode(child);
  GlbNode parent;
  parent.name = "root";
  const int r = w.addNode(parent);
  w.node(r).children = {c};
  const int t = w.addFloats({0.0f, 1.0f}, 1, 2, GlbTarget::kNone, true);
  const int q = w.addFloats({0, 0, 0, 1, 0, 0, 1, 0}, 4, 2, GlbTarget::kNone, false);
  w.addChannel(w.addAnimation("spin"), c, "rotation", t, q);
  w.addScene("s", {r});
  return w.encode();
}

TEST(GlbWriter, WritesWhatTinygltfReadsBack) {
  const std::string bytes = encodeTriangle();
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&model, &error, &warning,
                                          reinterpret_cast<const unsigned char*>(bytes.data()),
                                          static_cast<unsigned>(bytes.size())))
      << error;
  EXPECT_EQ(model.asset.generator, "glb_writer_test");
  ASSERT_EQ(model.nodes.size(), 2u);
  EXPECT_EQ(model.nodes[1].name, "root");
  EXPECT_EQ(model.nodes[1].children, std::vector<int>{0});
  ASSERT_EQ(model.accessors.size(), 5u);
  EXPECT_EQ(model.accessors[0].minValues, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(model.accessors[0].maxValues, (std::vector<double>{1, 2, 0}));
  EXPECT_TRUE(model.accessors[1].minValues.empty());
  for (const tinygltf::BufferView& v : model.bufferViews) EXPECT_EQ(v.byteOffset % 4, 0u);
  EXPECT_EQ(model.buffers.at(0).data.size() % 4, 0u);
  ASSERT_EQ(model.animations.size(), 1u);
  EXPECT_EQ(model.animations[0].channels.at(0).target_path, "rotation");
  EXPECT_EQ(model.animations[0].samplers.at(0).interpolation, "LINEAR");
  EXPECT_EQ(model.materials.at(0).pbrMetallicRoughness.baseColorFactor, (std::vector<double>{1, 0, 0, 1}));
  EXPECT_EQ(model.defaultScene, 0);
}

TEST(GlbWriter, TheSameModelGivesTheSameBytes) { EXPECT_EQ(encodeTriangle(), encodeTriangle()); }

TEST(GlbWriter, RefusesValuesThatDoNotMatchTheirCount) {
  GlbWriter w("t");
  EXPECT_THROW(w.addFloats({1, 2, 3, 4}, 3, 2, GlbTarget::kVertices, false), std::logic_error);
}

}  // namespace
}  // namespace liondance
