// The glTF export of a motion with a green (採青), made up (../green_fixture.h)
// over the lane scene's motion: the rod, the cord, the bunch and the spray's
// leaves are nodes with the renderer's meshes, animated as the renderer
// places them (gltf_export.h), and the file passes the Khronos validator with
// no error and no warning. A motion without a green exports the bytes it did.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "../green_fixture.h"
#include "gltf_reading.h"
#include "liondance/animator/animator.h"
#include "liondance/animator/gltf_export.h"
#include "liondance/offscreen/model.h"
#include "liondance/offscreen/scene_view.h"
#include "test_scenes.h"

namespace liondance {
namespace {

constexpr std::size_t kLeaves = 40;

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::size_t triangles(const Model& model) {
  std::size_t n = 0;
  for (const MeshPart& part : model.parts) n += part.triangleCount();
  return n;
}

struct ExportedGreen : ::testing::Test {
  Scene scene = test::laneScene();
  Motion plain = animate(scene, test::lanePlan(scene), AnimationSettings{});
  Motion motion = plain;
  test::GreenFixture green;
  ExportLook look;
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              (std::string("liondance_gltf_green_test_") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::string path = (dir / "green.glb").string();
  tinygltf::Model model;

  void SetUp() override {
    const std::string assets = std::string(LIONDANCE_SCENES_DIR) + "/assets/";
    look.head = loadModel(assets + "lion_head.glb");
    look.pole = loadModel(assets + "pole.glb");
    look.bone = loadModel(assets + "bone.glb");
    look.green = greenLook();
    const Pole& pole = scene.poles.at(0);
    green = test::addGreen(motion, pole.x, pole.y, pole.height + 1.0, kLeaves, {pole.x + 0.8, pole.y - 0.8});
    std::filesystem::create_directories(dir);
    exportGlb(path, scene, motion, look);
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path)) << err;
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  int node(const std::string& name) const { return test::nodeNamed(model, name); }
  std::size_t subtreeTriangles(int n) const {
    const tinygltf::Node& nd = model.nodes.at(static_cast<std::size_t>(n));
    std::size_t count = 0;
    if (nd.mesh >= 0)
      for (const tinygltf::Primitive& p : model.meshes.at(static_cast<std::size_t>(nd.mesh)).primitives)
        count += model.accessors.at(static_cast<std::size_t>(p.indices)).count / 3;
    for (int c : nd.children) count += subtreeTriangles(c);
    return count;
  }
  std::vector<float> channel(int n, const std::string& path_name) const {
    return test::channelValues(model, n, path_name);
  }
  /// Node `n`'s transform at frame `i` from its channels.
  glm::dmat4 at(int n, std::size_t i) const {
    const std::vector<float> t = channel(n, "translation"), r = channel(n, "rotation"),
                             s = channel(n, "scale");
    Trs trs;
    trs.translation = {t.at(3 * i), t.at(3 * i + 1), t.at(3 * i + 2)};
    trs.rotation = glm::dquat(r.at(4 * i + 3), r.at(4 * i), r.at(4 * i + 1), r.at(4 * i + 2));
    trs.scale = {s.at(3 * i), s.at(3 * i + 1), s.at(3 * i + 2)};
    return trs.matrix();
  }
};

bool near(const glm::dmat4& a, const glm::dmat4& b, double tolerance) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (std::abs(a[c][r] - b[c][r]) > tolerance) return false;
  return true;
}

TEST_F(ExportedGreen, HasTheRodTheCordTheBunchAndEveryLeaf) {
  const std::vector<GreenStandPiece> stand = greenStand(*motion.green_rod, look.green);
  std::size_t rings = 0;
  for (const GreenStandPiece& piece : stand) rings += piece.kind == GreenStandPiece::kRing ? 1 : 0;
  ASSERT_GT(rings, 3u);
  EXPECT_EQ(subtreeTriangles(node("green_rod")), triangles(look.green.rod));
  EXPECT_EQ(subtreeTriangles(node("green_rod.arm")), triangles(look.green.rod));
  for (std::size_t k = 0; k < rings; ++k)
    EXPECT_EQ(subtreeTriangles(node("green_rod.ring." + std::to_string(k))), triangles(look.green.ring)) << k;
  EXPECT_LT(node("green_rod.ring." + std::to_string(rings)), 0);
  EXPECT_EQ(subtreeTriangles(node("green_cord")), triangles(look.green.cord));
  EXPECT_EQ(subtreeTriangles(node("green")), triangles(look.green.bunch));
  for (std::size_t k = 0; k < kLeaves; ++k)
    EXPECT_EQ(subtreeTriangles(node("green.leaf." + std::to_string(k))), triangles(look.green.leaf)) << k;
  EXPECT_LT(node("green.leaf." + std::to_string(kLeaves)), 0);
  // One animation; each piece's meshes are shared (the rod's by the arm, the
  // leaf's by every leaf): a mesh per part of each of the five models.
  EXPECT_EQ(model.animations.size(), 1u);
  tinygltf::Model before;
  {
    const std::string plain_path = (dir / "plain.glb").string();
    exportGlb(plain_path, scene, plain, look);
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&before, &err, &warn, plain_path)) << err;
  }
  const std::size_t parts = look.green.rod.parts.size() + look.green.ring.parts.size() +
                            look.green.cord.parts.size() + look.green.bunch.parts.size() +
                            look.green.leaf.parts.size();
  EXPECT_EQ(model.meshes.size(), before.meshes.size() + parts);
  // Named nodes (green_rod, its rings and arm, green_cord, green, the
  // leaves), and under each a node per part of its model.
  EXPECT_EQ(model.nodes.size(), before.nodes.size() + 4 + rings + kLeaves + 2 * look.green.rod.parts.size() +
                                    rings * look.green.ring.parts.size() + look.green.cord.parts.size() +
                                    look.green.bunch.parts.size() + kLeaves * look.green.leaf.parts.size());
  // The animated ones have translation, rotation and scale channels; the stand is still.
  EXPECT_EQ(model.animations[0].channels.size(), before.animations[0].channels.size() + 3 * (2 + kLeaves));
  EXPECT_TRUE(channel(node("green_rod"), "translation").empty());
}

TEST_F(ExportedGreen, ChannelsPlaceThePiecesAsTheRendererDoes) {
  const int bunch = node("green"), cord = node("green_cord"), first = node("green.leaf.0"),
            last = node("green.leaf." + std::to_string(kLeaves - 1));
  const GreenRod& rod = *motion.green_rod;
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < motion.frames.size(); ++i) {
    const MotionFrame& f = motion.frames[i];
    // The bunch: at its pose while it exists, scale 0 before and after.
    if (f.green) {
      EXPECT_TRUE(near(at(bunch, i), greenBunch(*f.green).matrix(), 1e-5)) << i;
      ++drawn;
    } else {
      EXPECT_EQ(channel(bunch, "scale").at(3 * i), 0.0f) << i;
    }
    // The cord: to the bunch's knot while it hangs, none once bitten off.
    const Trs c = greenCord(rod, f.green ? &*f.green : nullptr, look.green);
    if (c.scale.z > 0.0)
      EXPECT_TRUE(near(at(cord, i), c.matrix(), 1e-5)) << i;
    else
      EXPECT_EQ(channel(cord, "scale").at(3 * i + 2), 0.0f) << i;
    EXPECT_EQ(c.scale.z > 0.0, i < green.bite) << i;
    // The leaves: none before the spit, then at their poses.
    for (int n : {first, last}) {
      const std::size_t k = n == first ? 0 : kLeaves - 1;
      if (i < green.spit) {
        EXPECT_EQ(channel(n, "scale").at(3 * i), 0.0f) << i;
        EXPECT_TRUE(f.leaves.empty());
      } else {
        EXPECT_TRUE(near(at(n, i), greenLeaf(f.leaves.at(k)).matrix(), 1e-5)) << i;
      }
    }
  }
  EXPECT_EQ(drawn, green.spit);
  // Before the spit a leaf waits, unseen, where it will first fly from (no
  // sweep from the origin when it appears).
  const std::vector<float> t = channel(first, "translation");
  EXPECT_NEAR(t.at(0), motion.frames[green.spit].leaves[0].position.x, 1e-5);
  // Every rotation is a unit quaternion (the validator checks them too).
  for (int n : {bunch, cord, first, last}) {
    const std::vector<float> r = channel(n, "rotation");
    for (std::size_t i = 0; i + 3 < r.size(); i += 4)
      EXPECT_NEAR(r[i] * r[i] + r[i + 1] * r[i + 1] + r[i + 2] * r[i + 2] + r[i + 3] * r[i + 3], 1.0, 1e-5);
  }
}

TEST_F(ExportedGreen, WithoutAGreenTheBytesAreThoseOfBefore) {
  // The look's green is unused when the motion has none: the file is the one
  // a look without it gives, which is what the export wrote before the green.
  const std::string a = (dir / "a.glb").string(), b = (dir / "b.glb").string();
  exportGlb(a, scene, plain, look);
  ExportLook bare = look;
  bare.green = GreenLook{};
  exportGlb(b, scene, plain, bare);
  EXPECT_EQ(bytesOf(a), bytesOf(b));
  // And with a green, the same input gives the same bytes.
  exportGlb(a, scene, motion, look);
  EXPECT_EQ(bytesOf(a), bytesOf(path));
}

// The Khronos glTF validator (scripts/setup-node.sh installs it, pinned)
// reports no error and no warning on the export with a green.
TEST_F(ExportedGreen, PassesTheKhronosValidator) {
  const std::string source = LIONDANCE_SOURCE_DIR;
  const std::string log = (dir / "validator.txt").string();
  const std::string command = "bash '" + source + "/scripts/setup-node.sh' && node '" + source +
                              "/tests/animator/node/validate_glb.js' '" + path + "' > '" + log + "' 2>&1";
  const int status = std::system(command.c_str());
  const std::string report = bytesOf(log);
  std::printf("%s", report.c_str());
  EXPECT_EQ(status, 0) << report;
  EXPECT_NE(report.find("0 errors, 0 warnings"), std::string::npos) << report;
}

}  // namespace
}  // namespace liondance
