#pragma once
// Triangle meshes with base colours: what the renderer draws, read from and
// written to glTF 2.0 (.glb) through tinygltf, which no other file includes.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace liondance {

/// One glTF primitive with its node transforms applied: model space.
struct MeshPart {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      ///< unit length, one per position
  std::vector<std::uint32_t> indices;  ///< triangles, counter-clockwise front faces
  glm::vec4 base_color{1.0f};          ///< linear RGBA (glTF baseColorFactor)

  std::size_t triangleCount() const { return indices.size() / 3; }
};

struct Model {
  std::vector<MeshPart> parts;
};

/// Reads a .glb or .gltf file: the default scene's nodes (matrix or TRS,
/// accumulated down the tree), their meshes' triangle primitives (POSITION,
/// NORMAL, optional indices; flat normals when NORMAL is absent) and each
/// primitive's baseColorFactor. Throws InputError naming the file.
Model loadModel(const std::string& path);

/// The same from a .glb's bytes (starting "glTF") or a .gltf's text, read
/// from memory (the fuzz target's entry point): buffers and images must be
/// inside (the GLB chunk or data: URIs); one naming a file is an error.
/// `name` stands for the file in errors.
Model loadModelFromBytes(const std::string& bytes, const std::string& name);

/// Writes `model` as a binary glTF (.glb), one node and mesh per part, through
/// a temporary file. The bytes depend only on `model`.
void saveModel(const std::string& path, const Model& model);

}  // namespace liondance
