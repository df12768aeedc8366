#include "liondance/animator/gltf_export.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gltf_reading.h"
#include "liondance/animator/animator.h"
#include "liondance/animator/lion_parts.h"
#include "liondance/animator/lion_skin.h"
#include "liondance/offscreen/model.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/offscreen/scene_view.h"
#include "test_scenes.h"

namespace liondance {
namespace {

/// The shipped meshes (scenes/assets), as `animate --glb` loads them for a
/// scene without render.assets.
ExportLook shippedLook() {
  const std::string assets = std::string(LIONDANCE_SCENES_DIR) + "/assets/";
  ExportLook look;
  look.head = loadModel(assets + "lion_head.glb");
  look.pole = loadModel(assets + "pole.glb");
  look.bone = loadModel(assets + "bone.glb");
  look.fur = loadModel(assets + "lion_body.glb").parts.front().base_color;
  return look;
}

/// Triangles of every mesh in the subtree of node `n`.
std::size_t subtreeTriangles(const tinygltf::Model& m, int n) {
  const tinygltf::Node& node = m.nodes.at(static_cast<std::size_t>(n));
  std::size_t count = 0;
  if (node.mesh >= 0)
    for (const tinygltf::Primitive& p : m.meshes.at(static_cast<std::size_t>(node.mesh)).primitives)
      count += m.accessors.at(static_cast<std::size_t>(p.indices)).count / 3;
  for (int c : node.children) count += subtreeTriangles(m, c);
  return count;
}

struct Exported : ::testing::Test {
  ExportLook look = shippedLook();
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
    exportGlb(path, scene, motion, look);
    ASSERT_TRUE(reload());
  }

  /// Reads `path` into `model`, afresh.
  ::testing::AssertionResult reload() {
    model = tinygltf::Model();
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    if (!loader.LoadBinaryFromFile(&model, &err, &warn, path)) return ::testing::AssertionFailure() << err;
    return ::testing::AssertionSuccess();
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  int node(const std::string& name) const { return test::nodeNamed(model, name); }

  std::vector<float> channel(int n, const std::string& path_name) const {
    return test::channelValues(model, n, path_name);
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
  // Bones, the head and the poles carry their meshes' parts as children;
  // joints and skin joints are bare nodes; the leg bones are trousers and shoes.
  for (const tinygltf::Node& n : model.nodes) {
    const bool bone = n.name.find('-') != std::string::npos;
    if (n.name.find('/') != std::string::npos) continue;  // "pole.0/pole.bands": a part's node
    if (bone || n.name.rfind("pole.", 0) == 0 || n.name == "lion_head") {
      EXPECT_EQ(n.mesh, -1) << n.name;
      EXPECT_GT(subtreeTriangles(model, node(n.name)), 0u) << n.name;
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

/// Positions of the mesh of node `n` (one primitive).
std::vector<glm::dvec3> meshPositions(const tinygltf::Model& m, int n) {
  const tinygltf::Mesh& mesh =
      m.meshes.at(static_cast<std::size_t>(m.nodes.at(static_cast<std::size_t>(n)).mesh));
  const std::vector<float> p = floats(m, mesh.primitives.at(0).attributes.at("POSITION"));
  std::vector<glm::dvec3> out;
  for (std::size_t i = 0; i + 2 < p.size(); i += 3) out.emplace_back(p[i], p[i + 1], p[i + 2]);
  return out;
}

glm::dvec3 vec3At(const std::vector<float>& v, std::size_t i) {
  return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}
glm::dquat quatAt(const std::vector<float>& v, std::size_t i) {
  return {v[4 * i + 3], v[4 * i], v[4 * i + 1], v[4 * i + 2]};
}

// The head is lion_head.glb's, every triangle and colour of it.
TEST_F(Exported, HeadCarriesEveryPartOfTheHeadMesh) {
  const int head = node("lion_head");
  ASSERT_GE(head, 0);
  std::size_t want = 0;
  for (const MeshPart& part : look.head.parts) want += part.triangleCount();
  ASSERT_GT(want, 1000u);
  EXPECT_EQ(subtreeTriangles(model, head), want);
  // Each part's material is its base colour, one- or double-sided as the
  // renderer draws it (the open shell both, the closed eyes front only).
  int double_sided = 0;
  for (const MeshPart& part : look.head.parts) {
    const int n = node(part.name);
    ASSERT_GE(n, 0) << part.name;
    const tinygltf::Mesh& mesh =
        model.meshes.at(static_cast<std::size_t>(model.nodes[static_cast<std::size_t>(n)].mesh));
    const tinygltf::Material& material =
        model.materials.at(static_cast<std::size_t>(mesh.primitives.at(0).material));
    const std::vector<double>& c = material.pbrMetallicRoughness.baseColorFactor;
    ASSERT_EQ(c.size(), 4u);
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(c[static_cast<std::size_t>(k)], part.base_color[k], 1e-6) << part.name;
    EXPECT_EQ(material.doubleSided, part.double_sided) << part.name;
    double_sided += part.double_sided ? 1 : 0;
  }
  EXPECT_GT(double_sided, 0);
  EXPECT_LT(double_sided, static_cast<int>(look.head.parts.size()));
}

// The jaw and the eyelids turn on hinge nodes: at every frame, the node chain
// (hinge translation, rotation channel) over the exported vertices puts each
// vertex where the renderer's transform (lionHeadPartTransform) puts the
// shipped mesh's vertex, in the head's frame, for the frame's jaw and eyelids
// (swept here over more than 0..1, which both clamp).
TEST_F(Exported, JawAndEyelidsTurnAsTheRendererTurnsThem) {
  Motion swept = motion;
  for (std::size_t i = 0; i < swept.frames.size(); ++i) {
    swept.frames[i].lion_head.jaw = -0.2 + 1.4 * std::fmod(0.037 * static_cast<double>(i), 1.0);
    swept.frames[i].lion_head.eyelids = -0.2 + 1.4 * std::fmod(0.053 * static_cast<double>(i) + 0.5, 1.0);
  }
  exportGlb(path, scene, swept, look);
  ASSERT_TRUE(reload());
  const int head = node("lion_head");
  const std::pair<LionHeadPart, const char*> hinges[] = {
      {LionHeadPart::kJaw, "lion_head.jaw_hinge"},
      {LionHeadPart::kEyelidLeft, "lion_head.eyelid_left_hinge"},
      {LionHeadPart::kEyelidRight, "lion_head.eyelid_right_hinge"}};
  std::size_t checked = 0, turned = 0;
  for (const auto& [part, name] : hinges) {
    const int n = node(name);
    ASSERT_GE(n, 0) << name;
    const auto& head_children = model.nodes[static_cast<std::size_t>(head)].children;
    EXPECT_NE(std::find(head_children.begin(), head_children.end(), n), head_children.end()) << name;
    const tinygltf::Node& hinge = model.nodes[static_cast<std::size_t>(n)];
    ASSERT_EQ(hinge.translation.size(), 3u);
    const glm::dvec3 pivot(hinge.translation[0], hinge.translation[1], hinge.translation[2]);
    const std::vector<float> turn = channel(n, "rotation");
    ASSERT_EQ(turn.size(), 4 * swept.frames.size());
    // The hinge's parts, in the mesh's order.
    std::vector<const MeshPart*> parts;
    for (const MeshPart& p : look.head.parts)
      if (lionHeadPart(p.name) == part) parts.push_back(&p);
    ASSERT_FALSE(parts.empty()) << name;
    ASSERT_EQ(hinge.children.size(), parts.size()) << name;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const int child = hinge.children[k];
      EXPECT_EQ(model.nodes[static_cast<std::size_t>(child)].name, parts[k]->name);
      const std::vector<glm::dvec3> exported = meshPositions(model, child);
      ASSERT_EQ(exported.size(), parts[k]->positions.size()) << parts[k]->name;
      for (std::size_t i = 0; i < swept.frames.size(); ++i) {
        const LionHeadPose& pose = swept.frames[i].lion_head;
        const glm::dmat4 chain = glm::translate(glm::dmat4(1.0), pivot) * glm::mat4_cast(quatAt(turn, i));
        const glm::dmat4 renderer = lionHeadPartTransform(part, pose.jaw, pose.eyelids);
        if (k == 0 && std::abs(glm::angle(quatAt(turn, i))) > 0.1) ++turned;
        for (std::size_t v = i % 3; v < exported.size(); v += 3) {
          const glm::dvec3 got(chain * glm::dvec4(exported[v], 1.0));
          const glm::dvec3 want(renderer * glm::dvec4(glm::dvec3(parts[k]->positions[v]), 1.0));
          ASSERT_LT(glm::length(got - want), 1e-5) << parts[k]->name << " vertex " << v << " frame " << i;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_GT(turned, swept.frames.size());  // the hinges did turn, most frames
}

// Each pole is pole.glb placed and scaled as the renderer lays it (radius ×
// radius × height from the floor), one mesh per part shared by every pole.
TEST_F(Exported, PolesAreThePoleMeshScaledToEachPole) {
  std::vector<int> first_meshes;
  for (std::size_t i = 0; i < scene.poles.size(); ++i) {
    const int n = node("pole." + std::to_string(i));
    ASSERT_GE(n, 0);
    const tinygltf::Node& pole = model.nodes[static_cast<std::size_t>(n)];
    const Pole& p = scene.poles[i];
    ASSERT_EQ(pole.translation.size(), 3u);
    ASSERT_EQ(pole.scale.size(), 3u);
    EXPECT_NEAR(pole.translation[0], p.x, 1e-12);
    EXPECT_NEAR(pole.translation[1], p.y, 1e-12);
    EXPECT_EQ(pole.translation[2], 0.0);
    EXPECT_NEAR(pole.scale[0], p.radius, 1e-12);
    EXPECT_NEAR(pole.scale[1], p.radius, 1e-12);
    EXPECT_NEAR(pole.scale[2], p.height, 1e-12);
    ASSERT_EQ(pole.children.size(), look.pole.parts.size());
    std::vector<int> meshes;
    for (int c : pole.children) meshes.push_back(model.nodes[static_cast<std::size_t>(c)].mesh);
    if (i == 0) first_meshes = meshes;
    EXPECT_EQ(meshes, first_meshes);
  }
  std::size_t want = 0;
  for (const MeshPart& part : look.pole.parts) want += part.triangleCount();
  EXPECT_EQ(subtreeTriangles(model, node("pole.0")), want);
}

// The floor is ground.glb laid tile by tile where the renderer lays it
// (floorTiles), one mesh per part shared by every tile.
TEST_F(Exported, FloorIsTheGroundMeshOnTheRenderersTiles) {
  EXPECT_LT(node("ground.0"), 0);  // no tiles given, no floor
  look.ground = loadModel(std::string(LIONDANCE_SCENES_DIR) + "/assets/ground.glb");
  const std::vector<glm::dmat4> tiles = floorTiles(scene, parseRenderSettings(scene));
  ASSERT_GT(tiles.size(), 4u);
  for (const glm::dmat4& m : tiles)
    look.ground_tiles.push_back({glm::dvec2(m[3]), glm::dvec2(m[0][0], m[1][1])});
  exportGlb(path, scene, motion, look);
  ASSERT_TRUE(reload());
  std::size_t want = 0;
  for (const MeshPart& part : look.ground.parts) want += part.triangleCount();
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const int n = node("ground." + std::to_string(k));
    ASSERT_GE(n, 0) << k;
    const tinygltf::Node& tile = model.nodes[static_cast<std::size_t>(n)];
    ASSERT_EQ(tile.translation.size(), 3u);
    ASSERT_EQ(tile.scale.size(), 3u);
    const glm::dmat4 m =
        glm::scale(glm::translate(glm::dmat4(1.0),
                                  glm::dvec3(tile.translation[0], tile.translation[1], tile.translation[2])),
                   glm::dvec3(tile.scale[0], tile.scale[1], tile.scale[2]));
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(m[c][r], tiles[k][c][r], 1e-12) << k;
    EXPECT_EQ(subtreeTriangles(model, n), want);
  }
  EXPECT_LT(node("ground." + std::to_string(tiles.size())), 0);
}

// A limb is bone.glb from its parent joint to its child joint, at the
// renderer's radius, at every frame.
TEST_F(Exported, BonesSpanTheirJointsAtTheRenderersRadius) {
  std::size_t checked = 0;
  for (const Bone& bone : kBones) {
    if (isCoveredLegBone(bone)) continue;
    const int n = node(std::string("tail.") + kJointNames[bone.parent] + "-" + kJointNames[bone.child]);
    ASSERT_GE(n, 0);
    EXPECT_EQ(subtreeTriangles(model, n), [&] {
      std::size_t t = 0;
      for (const MeshPart& part : look.bone.parts) t += part.triangleCount();
      return t;
    }());
    const std::vector<float> t = channel(n, "translation"), r = channel(n, "rotation"),
                             sc = channel(n, "scale");
    ASSERT_EQ(sc.size(), 3 * motion.frames.size());
    for (std::size_t i = 0; i < motion.frames.size(); i += 7) {
      const glm::dmat4 m = glm::translate(glm::dmat4(1.0), vec3At(t, i)) * glm::mat4_cast(quatAt(r, i)) *
                           glm::scale(glm::dmat4(1.0), vec3At(sc, i));
      const glm::dvec3 a = motion.frames[i].tail.joints[bone.parent],
                       b = motion.frames[i].tail.joints[bone.child];
      EXPECT_LT(glm::length(glm::dvec3(m * glm::dvec4(0, 0, 0, 1)) - a), 1e-5);
      EXPECT_LT(glm::length(glm::dvec3(m * glm::dvec4(0, 0, 1, 1)) - b), 1e-5);
      const glm::dvec3 side = glm::dvec3(m * glm::dvec4(1, 0, 0, 1)) - a;
      EXPECT_NEAR(glm::length(side), dancerBoneRadius(bone), 1e-5);
      EXPECT_NEAR(glm::dot(side, glm::normalize(b - a)), 0.0, 1e-5);
      ++checked;
    }
  }
  EXPECT_GT(checked, 50u);
}

// The cloth and the trousers wear the body material's colour; a head part's
// base-colour texture is embedded, and the renderer's loader reads it back
// from the export texel for texel.
TEST_F(Exported, FurColourAndTexturesComeThrough) {
  look.fur = {0.1f, 0.2f, 0.3f, 1.0f};
  MeshPart patch;
  patch.name = "lion_head.patch";
  patch.positions = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0, 0.1f}};
  patch.normals = {{0, -1, 0}, {0, -1, 0}, {0, -1, 0}};
  patch.indices = {0, 1, 2};
  patch.uvs = {{0, 0}, {1, 0}, {0, 1}};
  auto texture = std::make_shared<Texture>();
  texture->width = 2;
  texture->height = 2;
  texture->rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 10, 20, 30, 40};
  texture->wrap_s = 33071;
  patch.base_color_texture = texture;
  look.head.parts.push_back(patch);
  exportGlb(path, scene, motion, look);
  ASSERT_TRUE(reload());
  for (LionMaterial m : {LionMaterial::kCloth, LionMaterial::kTrousers}) {
    bool found = false;
    for (const tinygltf::Material& material : model.materials) {
      if (material.name != lionMaterialName(m)) continue;
      found = true;
      const std::vector<double>& c = material.pbrMetallicRoughness.baseColorFactor;
      ASSERT_EQ(c.size(), 4u);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(c[static_cast<std::size_t>(k)], look.fur[k], 1e-6);
    }
    EXPECT_TRUE(found) << lionMaterialName(m);
  }
  // The open sheets and tubes are double-sided, the closed shoes not.
  for (LionMaterial m :
       {LionMaterial::kCloth, LionMaterial::kFringe, LionMaterial::kTrousers, LionMaterial::kShoes})
    for (const tinygltf::Material& material : model.materials) {
      if (material.name != lionMaterialName(m)) continue;
      EXPECT_EQ(material.doubleSided, m != LionMaterial::kShoes) << material.name;
    }
  EXPECT_EQ(model.images.size(), 1u);
  const Model back = loadModel(path);
  const MeshPart* read = nullptr;
  for (const MeshPart& part : back.parts)
    if (part.name == "lion_head.patch") read = &part;
  ASSERT_NE(read, nullptr);
  ASSERT_TRUE(read->base_color_texture);
  EXPECT_EQ(read->base_color_texture->width, 2);
  EXPECT_EQ(read->base_color_texture->rgba, texture->rgba);
  EXPECT_EQ(read->base_color_texture->wrap_s, 33071);
  EXPECT_EQ(read->uvs, patch.uvs);
}

TEST_F(Exported, SameMotionSameBytes) {
  const std::string again = (dir / "again.glb").string();
  exportGlb(again, scene, motion, look);
  std::ifstream a(path, std::ios::binary), b(again, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(a)), {}), sb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_EQ(sa, sb);
}

}  // namespace
}  // namespace liondance
