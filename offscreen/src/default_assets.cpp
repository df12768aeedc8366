#include "liondance/offscreen/default_assets.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <glm/geometric.hpp>

namespace liondance {

namespace {

constexpr float kPi = 3.14159265358979f;

void addQuad(MeshPart& part, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  const auto base = static_cast<std::uint32_t>(part.positions.size());
  for (const glm::vec3& v : {a, b, c, d}) {
    part.positions.push_back(v);
    part.normals.push_back(n);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) part.indices.push_back(base + i);
}

/// An axis-aligned box from `lo` to `hi`, flat-shaded.
void addBox(MeshPart& part, glm::vec3 lo, glm::vec3 hi) {
  const glm::vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                          {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  addQuad(part, p[0], p[3], p[2], p[1]);  // -z
  addQuad(part, p[4], p[5], p[6], p[7]);  // +z
  addQuad(part, p[0], p[1], p[5], p[4]);  // -y
  addQuad(part, p[2], p[3], p[7], p[6]);  // +y
  addQuad(part, p[1], p[2], p[6], p[5]);  // +x
  addQuad(part, p[3], p[0], p[4], p[7]);  // -x
}

/// The side of a unit cylinder (radius 1, z from 0 to 1), smooth-shaded.
MeshPart cylinderSide(const std::string& name, int segments, glm::vec4 colour) {
  MeshPart part;
  part.name = name;
  part.base_color = colour;
  for (int i = 0; i <= segments; ++i) {
    const float a = 2.0f * kPi * static_cast<float>(i % segments) / static_cast<float>(segments);
    const glm::vec3 n(std::cos(a), std::sin(a), 0.0f);
    part.positions.push_back({n.x, n.y, 0.0f});
    part.normals.push_back(n);
    part.positions.push_back({n.x, n.y, 1.0f});
    part.normals.push_back(n);
  }
  for (int i = 0; i < segments; ++i) {
    const auto b = static_cast<std::uint32_t>(2 * i);
    for (std::uint32_t k : {b, b + 2, b + 3, b, b + 3, b + 1}) part.indices.push_back(k);
  }
  return part;
}

/// A disc of radius 1 at height z, facing up (+z) or down.
MeshPart disc(const std::string& name, int segments, float z, bool up, glm::vec4 colour) {
  MeshPart part;
  part.name = name;
  part.base_color = colour;
  const glm::vec3 n(0.0f, 0.0f, up ? 1.0f : -1.0f);
  part.positions.push_back({0.0f, 0.0f, z});
  part.normals.push_back(n);
  for (int i = 0; i < segments; ++i) {
    const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
    part.positions.push_back({std::cos(a), std::sin(a), z});
    part.normals.push_back(n);
  }
  for (int i = 0; i < segments; ++i) {
    const auto a = static_cast<std::uint32_t>(1 + i);
    const auto b = static_cast<std::uint32_t>(1 + (i + 1) % segments);
    part.indices.push_back(0);
    part.indices.push_back(up ? a : b);
    part.indices.push_back(up ? b : a);
  }
  return part;
}

// Base colours are linear RGB (glTF baseColorFactor).
Model makeGround() {
  MeshPart part;
  part.name = "ground";
  part.base_color = {0.18f, 0.20f, 0.16f, 1.0f};
  addQuad(part, {-1.0f, -1.0f, 0.0f}, {1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, {-1.0f, 1.0f, 0.0f});
  return Model{{part}};
}

Model makePole() { return makePoleMesh(32); }

Model makeBone() {
  return Model{{cylinderSide("bone", 12, {1.0f, 1.0f, 1.0f, 1.0f}),
                disc("bone_end", 12, 1.0f, true, {1.0f, 1.0f, 1.0f, 1.0f}),
                disc("bone_start", 12, 0.0f, false, {1.0f, 1.0f, 1.0f, 1.0f})}};
}

Model makeLionBody() { return Model{{cylinderSide("cloth", 24, {0.80f, 0.45f, 0.04f, 1.0f})}}; }

Model makeLionHead() {
  MeshPart head;
  head.name = "head";
  head.base_color = {0.75f, 0.08f, 0.04f, 1.0f};
  addBox(head, {-0.25f, -0.25f, -0.22f}, {0.25f, 0.25f, 0.22f});
  MeshPart mouth;
  mouth.name = "mouth";
  mouth.base_color = {0.85f, 0.75f, 0.55f, 1.0f};
  addBox(mouth, {-0.18f, 0.25f, -0.22f}, {0.18f, 0.38f, -0.05f});
  MeshPart eyes;
  eyes.name = "eyes";
  eyes.base_color = {0.9f, 0.9f, 0.85f, 1.0f};
  addBox(eyes, {-0.17f, 0.25f, 0.05f}, {-0.06f, 0.30f, 0.14f});
  addBox(eyes, {0.06f, 0.25f, 0.05f}, {0.17f, 0.30f, 0.14f});
  MeshPart horn;
  horn.name = "horn";
  horn.base_color = {0.9f, 0.7f, 0.1f, 1.0f};
  addBox(horn, {-0.05f, 0.05f, 0.22f}, {0.05f, 0.15f, 0.36f});
  return Model{{head, mouth, eyes, horn}};
}

}  // namespace

Model makePoleMesh(int segments) {
  return Model{{cylinderSide("pole", segments, {0.45f, 0.05f, 0.03f, 1.0f}),
                disc("plate", segments, 1.0f, true, {0.62f, 0.42f, 0.18f, 1.0f})}};
}

const std::vector<DefaultAsset>& defaultAssets() {
  static const std::vector<DefaultAsset> assets = {{"ground.glb", &makeGround},
                                                   {"pole.glb", &makePole},
                                                   {"bone.glb", &makeBone},
                                                   {"lion_head.glb", &makeLionHead},
                                                   {"lion_body.glb", &makeLionBody}};
  return assets;
}

std::string defaultAssetsDir() {
  if (const char* dir = std::getenv("LIONDANCE_ASSETS_DIR"); dir && *dir) return dir;
  // Installed: <prefix>/bin/liondance beside <prefix>/share/liondance/assets.
  // The build tree stages the same folder (<build>/share/liondance/assets)
  // for its programs at <build>/cli/, <build>/tests/offscreen/... : the
  // nearest of the executable's folder and its three parents that holds it.
  const std::filesystem::path relative = std::filesystem::path("share") / "liondance" / "assets";
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return relative.string();
  const std::filesystem::path installed = exe.parent_path().parent_path() / relative;
  std::filesystem::path dir = exe.parent_path();
  for (int level = 0; level < 4 && !dir.empty() && dir != dir.root_path(); ++level, dir = dir.parent_path()) {
    const std::filesystem::path candidate = dir / relative;
    if (std::filesystem::is_directory(candidate, error)) return candidate.string();
  }
  return installed.string();
}

}  // namespace liondance
