#pragma once
// Triangle meshes with base colours and base-colour textures: what the
// renderer draws, read from glTF 2.0 (.glb/.gltf) and written to .glb through
// tinygltf, which no other file includes. saveModel writes the base colour
// factors only (no default asset has a texture).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace liondance {

/// A base-colour texture: 8-bit RGBA texels in sRGB encoding (as glTF stores
/// colour textures), rows top first (glTF's UV origin is the top left).
/// The renderer decodes them to linear light when sampling.
struct Texture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< 4 × width × height bytes
  /// glTF sampler wrap modes (10497 repeat, 33071 clamp to edge, 33648 mirrored repeat).
  int wrap_s = 10497, wrap_t = 10497;
};

/// One glTF primitive with its node transforms applied: model space.
struct MeshPart {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      ///< unit length, one per position
  std::vector<std::uint32_t> indices;  ///< triangles, counter-clockwise front faces
  glm::vec4 base_color{1.0f};          ///< linear RGBA (glTF baseColorFactor)
  /// glTF baseColorTexture, multiplied with base_color; null for none. Parts
  /// of one file that use the same image share it.
  std::shared_ptr<const Texture> base_color_texture;
  std::vector<glm::vec2> uvs;  ///< TEXCOORD_0, one per position when textured, else empty

  std::size_t triangleCount() const { return indices.size() / 3; }
};

struct Model {
  std::vector<MeshPart> parts;
};

/// Reads a .glb or .gltf file: the default scene's nodes (matrix or TRS,
/// accumulated down the tree), their meshes' triangle primitives (POSITION,
/// NORMAL, optional indices; flat normals when NORMAL is absent) and each
/// primitive's baseColorFactor and baseColorTexture (with TEXCOORD_0).
/// Confined (offscreen/README.md, "Assets stay in their folder"): buffer and
/// image URIs must be data: URIs or relative paths that stay inside the
/// file's folder once `..` and symbolic links are resolved, and declared
/// sizes are capped (kMaxGltf*) before anything is allocated. Throws
/// InputError naming the file, the JSON pointer and, for a URI, the URI.
Model loadModel(const std::string& path);

/// The same from a .glb's bytes (starting "glTF") or a .gltf's text, read
/// from memory (the fuzz target's entry point): buffers and images must be
/// inside (the GLB chunk or data: URIs); one naming a file is an error.
/// `name` stands for the file in errors.
Model loadModelFromBytes(const std::string& bytes, const std::string& name);

/// The caps loadModel enforces.
constexpr std::size_t kMaxGltfFileBytes = std::size_t{256} << 20;  ///< the .glb/.gltf, and each file it names
constexpr std::size_t kMaxGltfBufferBytes = std::size_t{256} << 20;  ///< all buffers' byteLength together
constexpr std::size_t kMaxGltfAccessorCount = std::size_t{1} << 24;  ///< elements of one accessor
constexpr int kMaxGltfImageSide = 8192;                              ///< pixels, each side of an image
constexpr std::size_t kMaxGltfImagePixels = std::size_t{1} << 24;  ///< pixels of one image (64 MiB as RGBA8)

/// Writes `model` as a binary glTF (.glb), one node and mesh per part, through
/// a temporary file. The bytes depend only on `model`. Base colour factors
/// only: a part with a texture is std::invalid_argument, not dropped.
void saveModel(const std::string& path, const Model& model);

}  // namespace liondance
