// The shipped meshes under scenes/assets are exactly what the tool writes.

#include "default_assets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <glm/geometric.hpp>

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

// The renderer draws only the front faces of a part that is not
// double-sided: each of its triangles must wind counter-clockwise seen from
// the side its vertex normals point to (outwards), or culling would drop what
// should show. Open parts are double-sided and may wind either way.
TEST(DefaultAssets, OneSidedPartsWindTheirFrontFacesOutwards) {
  std::vector<std::pair<std::string, Model>> models;
  for (const DefaultAsset& asset : defaultAssets()) models.emplace_back(asset.file, asset.make());
  for (bool banded : {false, true})
    for (int corners : {4, 6, 8}) models.emplace_back("impostor", makePoleImpostor(banded, corners));
  models.emplace_back("coarse ground", makeGroundCoarse());
  const GreenLook green = makeGreenLook();
  for (const Model* model : {&green.rod, &green.ring, &green.cord, &green.bunch, &green.leaf})
    models.emplace_back("green", *model);
  int one_sided = 0, two_sided = 0;
  for (const auto& [what, model] : models)
    for (const MeshPart& part : model.parts) {
      ++(part.double_sided ? two_sided : one_sided);
      if (part.double_sided) continue;
      int against = 0;
      for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
        const std::uint32_t a = part.indices[t], b = part.indices[t + 1], c = part.indices[t + 2];
        const glm::vec3 face =
            glm::cross(part.positions[b] - part.positions[a], part.positions[c] - part.positions[a]);
        if (glm::dot(face, part.normals[a] + part.normals[b] + part.normals[c]) <= 0.0f) ++against;
      }
      EXPECT_EQ(against, 0) << what << " part " << part.name << ": " << against << " of "
                            << part.triangleCount() << " triangles face inwards";
    }
  EXPECT_GT(one_sided, 0);
  EXPECT_GT(two_sided, 0);
}

TEST(DefaultAssets, PoleIsAPaintedPostUnderAPlateOfRadiusOne) {
  const Model pole = defaultAssets()[1].make();
  ASSERT_EQ(defaultAssets()[1].file, "pole.glb");
  float max_radius = 0.0f, max_z = 0.0f, post_radius = 0.0f;
  for (const MeshPart& part : pole.parts)
    for (const glm::vec3& p : part.positions) {
      const float r = std::sqrt(p.x * p.x + p.y * p.y);
      max_radius = std::max(max_radius, r);
      max_z = std::max(max_z, p.z);
      if (p.z < 1.0f - kPlateThickness - 1e-6f) post_radius = std::max(post_radius, r);
    }
  EXPECT_NEAR(max_radius, 1.0f, 1e-6f);  // the plate: the scene's radius
  EXPECT_NEAR(max_z, 1.0f, 1e-6f);       // its top: the scene's height
  EXPECT_NEAR(post_radius, kPostRadius, 1e-6f);
  EXPECT_EQ(pole.parts.back().name, "plate");
  ASSERT_EQ(pole.parts.size(), 4u);
  EXPECT_EQ(pole.parts[1].name, "pole.bands");
  EXPECT_GT(pole.parts[1].base_color.g, pole.parts[0].base_color.g);  // gold bands on a red post
}

TEST(DefaultAssets, ImpostorPlatesHaveTheDiscsAreaWithTheirCorners) {
  for (int corners : {4, 6, 8}) {
    for (bool banded : {false, true}) {
      const Model impostor = makePoleImpostor(banded, corners);
      ASSERT_EQ(impostor.parts.size(), banded ? 3u : 2u);
      const MeshPart& plate = impostor.parts.back();
      EXPECT_EQ(plate.name, "plate");
      EXPECT_EQ(plate.positions.size(), static_cast<std::size_t>(corners));
      EXPECT_EQ(plate.triangleCount(), static_cast<std::size_t>(corners - 2));
      // The fan's area against the unit disc's (pi): the same within float error.
      double area = 0.0;
      for (std::size_t t = 0; t + 2 < plate.indices.size(); t += 3) {
        const glm::vec3 a = plate.positions[plate.indices[t]], b = plate.positions[plate.indices[t + 1]],
                        c = plate.positions[plate.indices[t + 2]];
        area += 0.5 * glm::cross(b - a, c - a).z;
      }
      EXPECT_NEAR(area, 3.14159265358979, 1e-5) << corners << " corners";
      EXPECT_NEAR(plate.positions[0].x, plateImpostorRadius(corners), 1e-6f);  // a corner at +x
      // The post: 1 ribbon bare, 3 banded, 2 triangles each.
      std::size_t post_triangles = 0;
      for (std::size_t i = 0; i + 1 < impostor.parts.size(); ++i)
        post_triangles += impostor.parts[i].triangleCount();
      EXPECT_EQ(post_triangles, banded ? 6u : 2u);
    }
  }
  EXPECT_NEAR(plateImpostorRadius(4), std::sqrt(3.14159265358979 / 2.0), 1e-6);  // a square of area pi
  EXPECT_THROW(makePoleImpostor(false, 2), std::invalid_argument);
}

TEST(DefaultAssets, FloorTileIsBoardsAndSeamsWithoutOverlap) {
  const Model ground = defaultAssets()[0].make();
  ASSERT_EQ(defaultAssets()[0].file, "ground.glb");
  ASSERT_EQ(ground.parts.size(), 2u);
  EXPECT_EQ(ground.parts[0].name, "ground");
  EXPECT_EQ(ground.parts[1].name, "ground.seams");
  // Every quad lies in z = 0 inside [-1, 1]^2 and together they cover the
  // tile once: the areas add up to 4.
  double area = 0.0;
  for (const MeshPart& part : ground.parts)
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      const glm::vec3 a = part.positions[part.indices[t]], b = part.positions[part.indices[t + 1]],
                      c = part.positions[part.indices[t + 2]];
      const glm::vec3 n = glm::cross(b - a, c - a);
      EXPECT_GT(n.z, 0.0f);  // facing up
      area += 0.5 * n.z;
      for (const glm::vec3& p : {a, b, c}) {
        EXPECT_EQ(p.z, 0.0f);
        EXPECT_LE(std::abs(p.x), 1.0f);
        EXPECT_LE(std::abs(p.y), 1.0f);
      }
    }
  EXPECT_NEAR(area, 4.0, 1e-4);
}

}  // namespace
}  // namespace liondance
