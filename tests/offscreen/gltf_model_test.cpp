// glTF through the thin wrapper: node transforms, base colours, flat normals
// when NORMAL is missing, errors naming the file.

#include <gtest/gtest.h>

#include <fstream>

#include "liondance/base/input_error.h"
#include "liondance/offscreen/model.h"
#include "test_support.h"

namespace liondance {
namespace {

// One triangle (0,0,0) (1,0,0) (0,1,0) under a parent node translated by
// (0, 0, 2) and a child scaled by 3, red material, no NORMAL, no indices.
const char* const kTriangleGltf = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0]}],
  "nodes": [{"translation": [0, 0, 2], "children": [1]}, {"scale": [3, 3, 3], "mesh": 0}],
  "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 1]}}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]
})";

TEST(GltfModelValidity, UnreadableFileNamesIt) {
  const auto dir = test::scratchDir();
  const std::string path = (dir / "missing.glb").string();
  try {
    loadModel(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
  }
  std::ofstream(dir / "junk.glb") << "not a glb";
  EXPECT_THROW(loadModel((dir / "junk.glb").string()), InputError);
}

TEST(GltfModel, AppliesNodeTransformsAndMaterials) {
  const auto dir = test::scratchDir();
  std::ofstream(dir / "tri.gltf") << kTriangleGltf;
  const Model model = loadModel((dir / "tri.gltf").string());
  ASSERT_EQ(model.parts.size(), 1u);
  const MeshPart& part = model.parts[0];
  ASSERT_EQ(part.positions.size(), 3u);
  EXPECT_EQ(part.positions[1], glm::vec3(3.0f, 0.0f, 2.0f));
  EXPECT_EQ(part.positions[2], glm::vec3(0.0f, 3.0f, 2.0f));
  EXPECT_EQ(part.base_color, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  ASSERT_EQ(part.normals.size(), 3u);  // flat normals from the winding
  EXPECT_EQ(part.normals[0], glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(part.triangleCount(), 1u);
}

TEST(GltfModel, SavesAndLoadsBack) {
  Model model;
  MeshPart part;
  part.name = "quad";
  part.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  part.normals.assign(4, glm::vec3(0, 0, 1));
  part.indices = {0, 1, 2, 0, 2, 3};
  part.base_color = {0.25f, 0.5f, 0.75f, 1.0f};
  model.parts.push_back(part);
  const auto dir = test::scratchDir();
  const std::string path = (dir / "quad.glb").string();
  saveModel(path, model);
  const Model back = loadModel(path);
  ASSERT_EQ(back.parts.size(), 1u);
  EXPECT_EQ(back.parts[0].positions, part.positions);
  EXPECT_EQ(back.parts[0].normals, part.normals);
  EXPECT_EQ(back.parts[0].indices, part.indices);
  EXPECT_EQ(back.parts[0].base_color, part.base_color);
  EXPECT_TRUE(test::leftoverTemporaries(dir).empty());
}

}  // namespace
}  // namespace liondance
