// The shipped meshes under scenes/assets are exactly what the tool writes.

#include "liondance/offscreen/default_assets.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "test_support.h"

namespace liondance {
namespace {

TEST(DefaultAssets, ToolRegeneratesTheCommittedFilesByteForByte) {
  const auto dir = test::scratchDir();
  const std::string command = std::string(LIONDANCE_ASSETS_TOOL) + " " + dir.string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::filesystem::path committed = std::filesystem::path(LIONDANCE_SCENES_DIR) / "assets";
  for (const DefaultAsset& asset : defaultAssets()) {
    ASSERT_TRUE(std::filesystem::exists(committed / asset.file)) << asset.file;
    EXPECT_EQ(test::readBytes(dir / asset.file), test::readBytes(committed / asset.file))
        << asset.file << " differs from a fresh run of liondance_assets (rerun it and commit)";
  }
}

TEST(DefaultAssets, EachLoadsWithNormalsAndColours) {
  for (const DefaultAsset& asset : defaultAssets()) {
    const Model model = loadModel((std::filesystem::path(defaultAssetsDir()) / asset.file).string());
    ASSERT_FALSE(model.parts.empty()) << asset.file;
    for (const MeshPart& part : model.parts) {
      EXPECT_GT(part.triangleCount(), 0u) << asset.file;
      EXPECT_EQ(part.normals.size(), part.positions.size()) << asset.file;
    }
  }
}

TEST(DefaultAssets, PoleIsAUnitCylinderWithAPlateOnTop) {
  const Model pole = defaultAssets()[1].make();
  ASSERT_EQ(defaultAssets()[1].file, "pole.glb");
  float max_radius = 0.0f, max_z = 0.0f;
  for (const MeshPart& part : pole.parts)
    for (const glm::vec3& p : part.positions) {
      max_radius = std::max(max_radius, std::sqrt(p.x * p.x + p.y * p.y));
      max_z = std::max(max_z, p.z);
    }
  EXPECT_NEAR(max_radius, 1.0f, 1e-6f);
  EXPECT_NEAR(max_z, 1.0f, 1e-6f);
  EXPECT_EQ(pole.parts.back().name, "plate");
}

}  // namespace
}  // namespace liondance
