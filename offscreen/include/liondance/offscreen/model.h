#pragma once
// Triangle meshes with base colours and base-colour textures (the types are
// base's, liondance/base/mesh.h): what the renderer draws, read from glTF 2.0
// (.glb/.gltf) and written to .glb through tinygltf, which no other file
// includes. saveModel writes the base colour factors only (no default asset
// has a texture).

#include <cstddef>
#include <string>

#include "liondance/base/mesh.h"

namespace liondance {

/// The caps loadModel enforces.
constexpr std::size_t kMaxGltfFileBytes = std::size_t{256} << 20;  ///< the .glb/.gltf, and each file it names
constexpr std::size_t kMaxGltfBufferBytes = std::size_t{256} << 20;  ///< all buffers' byteLength together
constexpr std::size_t kMaxGltfAccessorCount = std::size_t{1} << 24;  ///< elements of one accessor
constexpr int kMaxGltfImageSide = 8192;                              ///< pixels, each side of an image
constexpr std::size_t kMaxGltfImagePixels = std::size_t{1} << 24;  ///< pixels of one image (64 MiB as RGBA8)
/// What all the parts hold together, as placed: a mesh that n nodes place
/// (or a primitive listed n times) counts n times, so a small file that
/// reuses one accessor cannot expand to gigabytes.
constexpr std::size_t kMaxGltfModelParts = std::size_t{1} << 16;
constexpr std::size_t kMaxGltfModelVertices = std::size_t{1} << 24;
constexpr std::size_t kMaxGltfModelTriangles = std::size_t{1} << 24;

/// The caps on a model's parts together (kMaxGltfModel* unless a test lowers them).
struct GltfModelCaps {
  std::size_t parts = kMaxGltfModelParts;
  std::size_t vertices = kMaxGltfModelVertices;
  std::size_t triangles = kMaxGltfModelTriangles;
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
Model loadModelFromBytes(const std::string& bytes, const std::string& name, const GltfModelCaps& caps = {});

/// Writes `model` as a binary glTF (.glb), one node and mesh per part, through
/// a temporary file. The bytes depend only on `model`. Base colour factors
/// only: a part with a texture is std::invalid_argument, not dropped.
void saveModel(const std::string& path, const Model& model);

}  // namespace liondance
