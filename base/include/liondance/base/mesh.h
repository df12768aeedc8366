#pragma once
// Triangle meshes with base colours and base-colour textures, as plain data:
// what the renderer draws (offscreen/model.h reads them from glTF) and what
// the animator's glTF export writes, so neither stage needs the other's
// headers for them.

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
  /// glTF material doubleSided: false (glTF's default) draws front faces
  /// only, for closed surfaces, whose back faces are never seen; true for an
  /// open one seen from both sides (a disc, a cloth).
  bool double_sided = false;

  std::size_t triangleCount() const { return indices.size() / 3; }
};

struct Model {
  std::vector<MeshPart> parts;
};

}  // namespace liondance
